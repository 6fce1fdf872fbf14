"""Computing the whole ledger: the claims in this process, and the slowest in a second one.

:func:`ledger` is what ``python -m gbcore ledger`` and the book call.  Computed cold, it hands the
claims of :data:`PARALLEL_PREFIXES` to a fresh interpreter that fills the shared results cache
(:mod:`gbcore.theory.cache`) while this process computes the others.

Examples
--------
>>> from gbcore.ledger.compute import ledger
>>> [(e.id, e.status) for e in ledger("design")][:2]
[('design.load', 'agrees'), ('design.Q', 'agrees')]
"""
from __future__ import annotations

import os

from ..theory.cache import cache_dir
from .registry import Claim, Entry, _book_value, _load_claims, _REGISTRY, declared, evaluate

#: claims computed by a second process when the ledger is computed cold: the ROSS cross-checks (ROSS's import
#: and the five thresholds, ~13 s) and the full film's checks (its transient orbits, ~4 s); the second process
#: also computes every value of the ``full film`` judge (its own searches, ~50 s), so that this one computes the
#: rest meanwhile
PARALLEL_PREFIXES = ("ross.", "verify.full_film.")
#: the judge whose values the second process computes for every claim
PARALLEL_JUDGE = "full film"
#: set to "0" to compute every claim in this process
WORKERS_ENV = "GBCORE_LEDGER_WORKERS"


def _own_judges(c: Claim) -> list[str]:
    return [m for m, j in c.judges.items() if j.same_as is None]


def _worker_main(argv=None) -> int:
    """Entry point of the worker process: compute the named ``id<TAB>judge`` values into the shared disk cache."""
    import sys

    tasks = list(sys.argv[1:] if argv is None else argv)
    _load_claims()
    for task in tasks:
        i, _, m = task.partition("\t")
        if i in _REGISTRY:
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


def _start_worker(tasks: list):
    """A fresh interpreter computing ``tasks`` (``(id, judge)`` pairs) into the disk cache (None if it cannot be
    started)."""
    import subprocess
    import sys

    try:
        return subprocess.Popen([sys.executable, "-c", "import sys; from gbcore.ledger.compute import "
                                 "_worker_main; sys.exit(_worker_main())", *(f"{i}\t{m}" for i, m in tasks)],
                                stdin=subprocess.DEVNULL, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    except OSError:
        return None


def worker_tasks(claims: list[Claim]) -> list[tuple[str, str]]:
    """The ``(id, judge)`` values of ``claims`` that :func:`ledger` hands to a second process: every judge of the
    claims of :data:`PARALLEL_PREFIXES` and the :data:`PARALLEL_JUDGE` of the others, those not yet in the disk
    cache, when this process has other values to compute meanwhile (else none: a worker would only make this
    process wait, and import ROSS a second time where this one goes on to use it)."""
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
    """The ids of the claims one of whose values :func:`worker_tasks` hands to the second process."""
    return list(dict.fromkeys(i for i, _ in worker_tasks(claims)))


def ledger(chapter: str | None = None) -> list[Entry]:
    """Compute the ledger now: every claim's live book values and statuses.

    With the disk cache on and more than one CPU, the values of ``worker_tasks`` (ROSS, with its import, the
    full film's transient orbits and the full-film judge's searches) are computed by a second Python process
    while this one computes the rest; their values reach this process through the cache (a value the worker
    could not compute is computed, and its failure reported, here).

    Examples
    --------
    >>> from gbcore.ledger.compute import ledger
    >>> rows = ledger("design")
    >>> len(rows) > 0, sorted({e.chapter for e in rows})
    (True, ['design'])
    """
    claims = declared(chapter)
    tasks = worker_tasks(claims)
    waiting = {i for i, _ in tasks}
    worker = _start_worker(tasks) if tasks else None
    try:
        done = {}
        for c in claims:
            if worker is None or c.id not in waiting:
                done[c.id] = evaluate(c)
            else:                 # this process's share of a claim the worker also computes for
                for m in _own_judges(c):
                    if (c.id, m) not in tasks:
                        try:
                            _book_value(c.id, m)
                        except Exception:   # evaluate() below computes it again and reports the failure
                            pass
        if worker is not None:
            worker.wait()
        return [done[c.id] if c.id in done else evaluate(c) for c in claims]
    finally:
        if worker is not None and worker.poll() is None:
            worker.kill()
            worker.wait()
