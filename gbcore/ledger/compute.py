"""Computing the whole ledger: the claims in this process, and the slowest shared with a second one.

:func:`ledger` is what ``python -m gbcore ledger`` and the book call.  Computed cold, it hands the
values of :func:`worker_tasks` to a fresh interpreter that fills the shared results cache
(:mod:`gbcore.theory.cache`) while this process computes the others; when this process is done
with its own, it takes the worker's tasks from the other end of the list.  Each task is claimed
by creating a file of its own (:func:`gbcore.ledger.compute.claim_task`), so that no value is computed twice, whatever
the number of tasks and however their costs fall.

Examples
--------
>>> from gbcore.ledger.compute import ledger
>>> [(e.id, e.status) for e in ledger("design")][:2]
[('design.load', 'agrees'), ('design.Q', 'agrees')]
"""
from __future__ import annotations

import os
import shutil
import tempfile

from ..theory.cache import cache_dir
from .judging import _book_value, evaluate
from .registry import Claim, Entry, _load_claims, _REGISTRY, declared

#: claims shared with a second process when the ledger is computed cold: the ROSS cross-checks (ROSS's import
#: and the five thresholds, ~13 s) and the full film's checks (its transient orbits, ~4 s); with every value of
#: the ``full film`` judge (its own searches, ~50 s) they are the second process's list, which this one joins
#: from the other end once the rest is computed
PARALLEL_PREFIXES = ("ross.", "verify.full_film.")
#: the judge whose values the second process computes for every claim
PARALLEL_JUDGE = "full film"
#: set to "0" to compute every claim in this process
WORKERS_ENV = "GBCORE_LEDGER_WORKERS"


def _own_judges(c: Claim) -> list[str]:
    return [m for m, j in c.judges.items() if j.same_as is None]


def claim_task(claims_dir: str, n: int) -> bool:
    """Claim task ``n`` of a ledger's shared list: True for the one process that creates its claim file first.

    Examples
    --------
    >>> import tempfile
    >>> with tempfile.TemporaryDirectory() as d:
    ...     claim_task(d, 3), claim_task(d, 3), claim_task(d, 4)
    (True, False, True)
    """
    try:
        os.close(os.open(os.path.join(claims_dir, f"{int(n)}.claimed"), os.O_CREAT | os.O_EXCL | os.O_WRONLY))
    except FileExistsError:
        return False
    return True


def _worker_main(argv=None) -> int:
    """Entry point of the worker process: ``CLAIMS_DIR id<TAB>judge ...``; computes, from the front of the list,
    every value it can claim (:func:`gbcore.ledger.compute.claim_task`) into the shared disk cache."""
    import sys

    args = list(sys.argv[1:] if argv is None else argv)
    claims_dir, tasks = args[0], args[1:]
    _load_claims()
    for n, task in enumerate(tasks):
        i, _, m = task.partition("\t")
        if i in _REGISTRY and claim_task(claims_dir, n):
            try:
                _book_value(i, m)
            except Exception:  # the main process computes it again and reports the failure
                pass
    return 0


def _cached(c: Claim, judges=None) -> bool:
    """Whether every judge's own value of a claim (or of ``judges``) is already in the disk cache (as entries that
    pass its checks)."""
    from ..theory.cache import is_cached

    return all(is_cached("ledger-claim", (c.id, m), {}) for m in (judges or _own_judges(c)))


def _start_worker(claims_dir: str, tasks: list):
    """A fresh interpreter computing the ``tasks`` (``(id, judge)`` pairs) it claims in ``claims_dir`` into the
    disk cache (None if it cannot be started)."""
    import subprocess
    import sys

    try:
        return subprocess.Popen([sys.executable, "-c", "import sys; from gbcore.ledger.compute import "
                                 "_worker_main; sys.exit(_worker_main())", claims_dir,
                                 *(f"{i}\t{m}" for i, m in tasks)],
                                stdin=subprocess.DEVNULL, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    except OSError:
        return None


def worker_tasks(claims: list[Claim]) -> list[tuple[str, str]]:
    """The ``(id, judge)`` values of ``claims`` that :func:`ledger` hands to a second process: every judge of the
    claims of :data:`PARALLEL_PREFIXES` and the :data:`PARALLEL_JUDGE` of the others, those not yet in the disk
    cache, when this process has other values to compute meanwhile (else none: a worker would only make this
    process wait, and import ROSS a second time where this one goes on to use it).

    Examples
    --------
    The design chapter, a ROSS cross-check and a threshold the full film judges, on a fresh cache and two
    CPUs: the ROSS check and the full film's value go to the second process, the rest stay here.

    >>> import os, tempfile
    >>> from unittest import mock
    >>> from gbcore.ledger.registry import declared
    >>> claims = (declared("design") + declared("ross")[:1]
    ...           + [c for c in declared("stability") if c.id == "stability.printout.kp10.threshold"])
    >>> fresh = dict(GBCORE_CACHE=tempfile.mkdtemp(), XDG_CONFIG_HOME=tempfile.mkdtemp())
    >>> with mock.patch.dict(os.environ, fresh), mock.patch("os.cpu_count", return_value=2):
    ...     worker_tasks(claims)
    [('ross.ps2_kp3_cp1_rotor_onset', 'reference'), ('stability.printout.kp10.threshold', 'full film')]

    With the cache off (as in the test suite), or ``GBCORE_LEDGER_WORKERS=0``, nothing is shared:

    >>> with mock.patch.dict(os.environ, GBCORE_CACHE="off"):
    ...     worker_tasks(claims)
    []
    >>> with mock.patch.dict(os.environ, fresh, GBCORE_LEDGER_WORKERS="0"):
    ...     worker_tasks(claims)
    []
    """
    if cache_dir() is None or (os.cpu_count() or 1) < 2 or os.environ.get(WORKERS_ENV) == "0":
        return []
    tasks, rest = [], 0
    for c in claims:
        for m in _own_judges(c):
            if _cached(c, [m]):
                continue
            if c.id.startswith(PARALLEL_PREFIXES) or m == PARALLEL_JUDGE:
                tasks.append((c.id, m))
            else:
                rest += 1
    return tasks if rest else []


def worker_claims(claims: list[Claim]) -> list[str]:
    """The ids of the claims one of whose values :func:`worker_tasks` hands to the second process.

    Examples
    --------
    On a fresh cache and two CPUs, of the design chapter and one ROSS cross-check:

    >>> import os, tempfile
    >>> from unittest import mock
    >>> from gbcore.ledger.registry import declared
    >>> fresh = dict(GBCORE_CACHE=tempfile.mkdtemp(), XDG_CONFIG_HOME=tempfile.mkdtemp())
    >>> with mock.patch.dict(os.environ, fresh), mock.patch("os.cpu_count", return_value=2):
    ...     worker_claims(declared("design") + declared("ross")[:1])
    ['ross.ps2_kp3_cp1_rotor_onset']
    """
    return list(dict.fromkeys(i for i, _ in worker_tasks(claims)))


def ledger(chapter: str | None = None) -> list[Entry]:
    """Compute the ledger now: every claim's live book values and statuses.

    With the disk cache on and more than one CPU, the values of ``worker_tasks`` (ROSS, with its import, the
    full film's transient orbits and the full-film judge's searches) are shared with a second Python process:
    it takes them from the front of the list while this one computes the rest, and then takes them from the
    back, each claimed once (:func:`gbcore.ledger.compute.claim_task`).  The worker's values reach this process through the cache (a
    value the worker could not compute is computed, and its failure reported, here).

    Examples
    --------
    >>> from gbcore.ledger.compute import ledger
    >>> rows = ledger("design")
    >>> len(rows) > 0, sorted({e.chapter for e in rows})
    (True, ['design'])
    """
    claims = declared(chapter)
    # the worker's own kind first (ROSS, with its import), so that this process, joining from the back, need not
    # import ROSS too
    tasks = sorted(worker_tasks(claims), key=lambda t: not t[0].startswith(PARALLEL_PREFIXES))
    waiting = {i for i, _ in tasks}
    claims_dir = tempfile.mkdtemp(prefix="gbcore-ledger-") if tasks else None
    worker = _start_worker(claims_dir, tasks) if tasks else None
    try:
        done = {}
        for c in claims:
            if worker is None or c.id not in waiting:
                done[c.id] = evaluate(c)
            else:                 # this process's share of a claim the worker also computes for
                for m in _own_judges(c):
                    if (c.id, m) not in tasks:
                        _try_value(c.id, m)
        if worker is not None:
            for n in reversed(range(len(tasks))):      # the worker's tasks it has not yet claimed, from the back
                if worker.poll() is None and claim_task(claims_dir, n):
                    _try_value(*tasks[n])
            worker.wait()
        return [done[c.id] if c.id in done else evaluate(c) for c in claims]
    finally:
        if worker is not None and worker.poll() is None:
            worker.kill()
            worker.wait()
        if claims_dir is not None:
            shutil.rmtree(claims_dir, ignore_errors=True)


def _try_value(claim_id: str, judge: str) -> None:
    """Compute one value into the cache; a failure is left for :func:`evaluate` to compute again and report."""
    try:
        _book_value(claim_id, judge)
    except Exception:
        pass
