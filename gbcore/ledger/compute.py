"""Computing the whole ledger: the claims in this process, and the slowest in a second one.

:func:`ledger` is what ``python -m gbcore ledger`` and the book call.  Computed cold, it hands the
claims of :data:`PARALLEL_PREFIXES` to a fresh interpreter that fills the shared results cache
(:mod:`gbcore.theory.cache`) while this process computes the others.
"""
from __future__ import annotations

import os

from ..theory.cache import cache_dir
from .registry import Claim, Entry, _book_value, _load_claims, _REGISTRY, declared, evaluate

#: claims computed by a second process when the ledger is computed cold: the ROSS cross-checks (ROSS's import
#: and the five thresholds, ~13 s) and the full film's checks (its transient orbits, ~4 s), so that the two
#: processes take about as long (~17 s each, against ~21 s for all the other claims in one process)
PARALLEL_PREFIXES = ("ross.", "verify.full_film.")
#: set to "0" to compute every claim in this process
WORKERS_ENV = "GBCORE_LEDGER_WORKERS"


def _worker_main(argv=None) -> int:
    """Entry point of the worker process: compute the named claims' values into the shared disk cache."""
    import sys

    ids = list(sys.argv[1:] if argv is None else argv)
    _load_claims()
    for i in ids:
        c = _REGISTRY.get(i)
        if c is None:
            continue
        for m, j in c.judges.items():
            if j.same_as is None:
                try:
                    _book_value(i, m)
                except Exception:  # the main process computes it again and reports the failure
                    pass
    return 0


def _cached(c: Claim) -> bool:
    """Whether every model value of a claim is already in the disk cache (as entries that pass its checks)."""
    from ..theory.cache import is_cached

    return all(is_cached("ledger-claim", (c.id, m), {}) for m in c.judges if c.judges[m].same_as is None)


def _start_worker(ids: list):
    """A fresh interpreter computing ``ids`` into the disk cache (None if it cannot be started)."""
    import subprocess
    import sys

    try:
        return subprocess.Popen([sys.executable, "-c", "import sys; from gbcore.ledger.compute import "
                                 "_worker_main; sys.exit(_worker_main())", *ids],
                                stdin=subprocess.DEVNULL, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    except OSError:
        return None


def worker_claims(claims: list[Claim]) -> list[str]:
    """The ids of ``claims`` that :func:`ledger` hands to a second process: those of :data:`PARALLEL_PREFIXES`
    not yet in the disk cache, when this process has other claims to compute meanwhile (else none: a worker
    would only make this process wait, and import ROSS a second time where this one goes on to use it)."""
    if cache_dir() is None or (os.cpu_count() or 1) < 2 or os.environ.get(WORKERS_ENV) == "0":
        return []
    todo = [c for c in claims if not _cached(c)]
    heavy = [c.id for c in todo if c.id.startswith(PARALLEL_PREFIXES)]
    return heavy if len(heavy) < len(todo) else []


def ledger(chapter: str | None = None) -> list[Entry]:
    """Compute the ledger now: every claim's live book values and statuses.

    With the disk cache on and more than one CPU, the claims of :data:`PARALLEL_PREFIXES`
    (ROSS, with its import, and the full film's transient orbits) are computed by a second Python process while
    this one computes the rest (``worker_claims``); their values reach this process through the cache (a
    claim the worker could not compute is computed, and its failure reported, here).
    """
    claims = declared(chapter)
    heavy = worker_claims(claims)
    worker = _start_worker(heavy) if heavy else None
    try:
        done = {c.id: evaluate(c) for c in claims if worker is None or c.id not in heavy}
        if worker is not None:
            worker.wait()
        return [done[c.id] if c.id in done else evaluate(c) for c in claims]
    finally:
        if worker is not None and worker.poll() is None:
            worker.kill()
            worker.wait()
