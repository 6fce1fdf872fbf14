"""The tolerance study: a bearing's designs under manufacturing tolerance, on Dask.

:func:`tolerance_study` samples the designs (:mod:`.sampling`), decides each
(:func:`.design.evaluate`: the first onset of whirl and the verdict at the
operating speed, with the physics of :func:`~gbcore.model.analysis.analyse`), and forms the
statistics (:mod:`.result`).  The designs run in chunks as Dask tasks
(dask.distributed): on a ``LocalCluster`` of this machine by default, on any
running scheduler whose address is given (``tcp://HOST:PORT``), or in this
process (``scheduler="synchronous"``).  Every design's result depends on the
design alone, so the same seed gives the same answer however and wherever the
chunks run.  Each worker loads the compiled film kernel once, when it starts
(``worker.WarmKernels``), never per task; the workers of the LocalCluster are
forked from this process, which has loaded them already.

With ``out``, every chunk is written to that directory as it finishes
(:class:`.store.ChunkStore`), and a study started again with the same
arguments computes only the chunks that are missing.

>>> import gbcore
>>> s = gbcore.tolerance_study("examples/rig-tolerances.toml", samples=4, seed=1, scheduler="synchronous")
>>> s.designs, s.failed, 0.0 <= s.unstable_fraction <= 1.0
(28, 0, True)

Examples
--------
>>> from gbcore.model.tolerance.study import tolerance_study
>>> r = tolerance_study("examples/rig-tolerances.toml", samples=2, seed=0,
...                     scheduler="synchronous", progress=False)
>>> r.samples, r.designs, round(r.operating_rpm)
(2, 14, 30000)
"""
from __future__ import annotations

import math
import sys
from pathlib import Path

import numpy as np

from . import sampling
from .design import RESULT_COLUMNS, evaluate, nominal_start
from .result import StudyResult, summarise
from .spec import Tolerance, apply_factors, load_study_file, parse_tolerances

__all__ = ["tolerance_study", "design_frame", "DEFAULT_CHUNK_GROUPS"]

#: Saltelli groups per chunk (a chunk of the rig with five tolerances: 448 designs, about a second of CPU)
DEFAULT_CHUNK_GROUPS = 64


def design_frame(nominal, tolerances, start, first: int, x: np.ndarray):
    """The results of designs ``first`` ... ``first + len(x) − 1`` (their factors ``x``) as a DataFrame:
    the sample index, one ``f_<quantity>`` column per factor, and :data:`.design.RESULT_COLUMNS`.

    This is one chunk of a study, as a Dask task runs it.

    Examples
    --------
    The first Saltelli group's A design and its AB_1 and AB_2 (clearance, then supply pressure, taken
    from B) on the rig under tolerance:

    >>> from gbcore.model.analysis import analyse
    >>> from gbcore.model.tolerance.design import nominal_start
    >>> from gbcore.model.tolerance.sampling import factors
    >>> nominal, tol = load_study_file("examples/rig-tolerances.toml")
    >>> start = nominal_start(analyse(nominal, synchronous=False))
    >>> frame = design_frame(nominal, tol, start, 0, factors(tol, samples=2, seed=0)[:3])
    >>> frame[["sample", "f_clearance", "f_supply_pressure"]].round(3).to_numpy().tolist()
    [[0.0, 1.021, 1.044], [1.0, 1.003, 1.044], [2.0, 1.021, 0.994]]
    >>> frame["onset_rpm"].round(-1).tolist(), frame["path"].tolist()
    ([34470.0, 35220.0, 33530.0], ['continued', 'continued', 'continued'])
    """
    import pandas as pd

    rows = []
    for f in x:
        rows.append(evaluate(apply_factors(nominal, tolerances, f), start).row())
    frame = pd.DataFrame(rows, columns=list(RESULT_COLUMNS))
    frame.insert(0, "sample", np.arange(first, first + len(x), dtype=np.int64))
    for i, t in enumerate(tolerances):
        frame.insert(1 + i, f"f_{t.key}", np.asarray(x[:, i], float))
    frame["stable"] = frame["stable"].astype(object)
    return frame


def _client(scheduler, workers: int):
    """A dask.distributed client: a new LocalCluster (``scheduler`` None) or a running scheduler's."""
    import logging

    from distributed import Client, LocalCluster

    if scheduler is None:
        import multiprocessing

        import dask

        # forked from this process, the workers start with its modules and compiled kernels in memory (in
        # about a second, against ten or more for a fresh interpreter that imports and loads them again)
        method = "fork" if "fork" in multiprocessing.get_all_start_methods() else "spawn"
        with dask.config.set({"distributed.worker.multiprocessing-method": method}):
            cluster = LocalCluster(n_workers=workers, threads_per_worker=1, processes=True, dashboard_address=None,
                                   silence_logs=logging.ERROR)
        return Client(cluster), cluster
    if not isinstance(scheduler, str) or "://" not in scheduler:
        raise ValueError(f"scheduler must be an address such as tcp://HOST:PORT, or 'synchronous'; "
                         f"got {scheduler!r}")
    try:
        return Client(scheduler, timeout="10s"), None
    except (OSError, TimeoutError) as exc:
        raise ValueError(f"scheduler {scheduler!r}: cannot connect ({' '.join(str(exc).split())})") from None


def _progress(total: int, initial: int, show):
    from tqdm.auto import tqdm

    show = sys.stderr.isatty() if show is None else bool(show)
    return tqdm(total=total, initial=initial, unit="design", disable=not show, file=sys.stderr,
                desc="tolerance study", smoothing=0.1)


def tolerance_study(subject, tolerances=None, *, samples: int = 1024, seed: int = 0, scheduler=None,
                    workers: int = 2, out=None, chunk_groups: int = DEFAULT_CHUNK_GROUPS,
                    progress: bool | None = None) -> StudyResult:
    """The whirl onset of a bearing's designs under manufacturing tolerance: Monte Carlo and Sobol indices.

    Parameters
    ----------
    subject : Bearing or path
        The nominal bearing (with its operating speed), or a design file with a ``[tolerances]`` table
        (:func:`.spec.load_study_file`).
    tolerances : dict or tuple of Tolerance, optional
        With a Bearing: the ``[tolerances]`` table (as a dict) or its parsed form.
    samples : int
        N, the Saltelli groups (a power of two); the study has N(D + 2) designs for D quantities.
    seed : int
        Scrambles the Sobol' sequence and seeds the bootstrap of the indices' intervals.
    scheduler : None, "synchronous" or str
        None: a LocalCluster of ``workers`` processes; "synchronous": in this process;
        ``tcp://HOST:PORT``: a running Dask scheduler.
    workers : int
        Workers of the LocalCluster.
    out : path, optional
        Directory for the chunk files (resumable; :mod:`.store`).
    chunk_groups : int
        Saltelli groups per chunk (part of the study's identity on disk).
    progress : bool, optional
        A progress bar on stderr (default: when stderr is a terminal).

    Returns
    -------
    StudyResult
        Its ``frame`` holds every design's factors and results.

    Examples
    --------
    >>> from gbcore.model.tolerance.study import tolerance_study
    >>> r = tolerance_study("examples/rig-tolerances.toml", samples=8, seed=0, scheduler="synchronous", progress=False)
    >>> r.designs, r.unstable_fraction, sorted(r.sobol)[:2]
    (56, 0.0, ['clearance', 'discharge_coefficient'])
    """
    from ..analysis import analyse
    from ..bearing import Bearing

    if isinstance(subject, Bearing):
        nominal = subject
        if tolerances is None:
            raise ValueError("tolerances: give the [tolerances] table (a dict) with a Bearing")
        tol = (tuple(tolerances) if isinstance(tolerances, (tuple, list)) and all(
            isinstance(t, Tolerance) for t in tolerances) else parse_tolerances(tolerances, nominal))
        if nominal.speed_rpm is None:
            raise ValueError("speed_rpm: the bearing needs an operating speed (the study's verdict is there)")
    elif isinstance(subject, (str, Path)):
        if tolerances is not None:
            raise ValueError("tolerances: a design file carries its own [tolerances] table")
        nominal, tol = load_study_file(subject)
    else:
        raise ValueError(f"subject must be a Bearing or a design file; got {type(subject).__name__}")
    samples = sampling.check_samples(samples)
    seed = sampling.check_seed(seed)
    if isinstance(workers, bool) or not isinstance(workers, int) or not 1 <= workers <= 256:
        raise ValueError(f"workers must be a whole number in [1, 256]; got {workers!r}")
    if isinstance(chunk_groups, bool) or not isinstance(chunk_groups, int) or not 1 <= chunk_groups <= 2**16:
        raise ValueError(f"chunk_groups must be a whole number in [1, 65536]; got {chunk_groups!r}")

    with np.errstate(over="raise", invalid="raise", divide="raise"):
        a = analyse(nominal, synchronous=False)
    start = nominal_start(a)
    x = sampling.factors(tol, samples, seed)
    n, size = len(x), chunk_groups * sampling.group_size(tol)
    chunks = {c: (np.arange(c * size, min(n, (c + 1) * size), dtype=np.int64), x[c * size:(c + 1) * size])
              for c in range(math.ceil(n / size))}
    store = None
    held = {}
    if out is not None:
        from ... import __version__
        from .store import ChunkStore

        spec = {"bearing": repr(nominal), "tolerances": [t.as_dict() | {"key": t.key} for t in tol],
                "samples": samples, "seed": seed, "chunk_groups": chunk_groups, "gbcore": __version__}
        store = ChunkStore(out, spec)
        held = store.read(chunks)
    missing = [c for c in chunks if c not in held]
    bar = _progress(n, sum(len(held[c]) for c in held), progress)
    try:
        if scheduler == "synchronous":
            from .worker import warm

            warm()
            for c in missing:
                frame = design_frame(nominal, tol, start, int(chunks[c][0][0]), chunks[c][1])
                held[c] = frame
                if store is not None:
                    store.write(c, frame)
                bar.update(len(frame))
        elif missing:
            from distributed import as_completed

            from .worker import WarmKernels

            client, cluster = _client(scheduler, workers)
            try:
                client.register_plugin(WarmKernels())
                futures = {client.submit(design_frame, nominal, tol, start, int(chunks[c][0][0]), chunks[c][1],
                                         key=f"gbcore-tolerance-{c}-{store.id[:12] if store else seed}",
                                         pure=False): c for c in missing}
                for fut in as_completed(futures):
                    c = futures[fut]
                    frame = fut.result()
                    held[c] = frame
                    if store is not None:
                        store.write(c, frame)
                    bar.update(len(frame))
            finally:
                client.close()
                if cluster is not None:
                    cluster.close()
    finally:
        bar.close()
    import pandas as pd

    frame = pd.concat([held[c] for c in sorted(held)], ignore_index=True)
    if not np.array_equal(frame["sample"].to_numpy(), np.arange(n)):
        raise RuntimeError("the chunks do not cover every sample exactly once")      # a defect, never input
    v = a.verdict
    nominal_out = {"onset_rpm": a.first_onset_rpm, "stable": v.stable, "margin_rpm": v.margin_rpm,
                   "searched_to_rpm": a.search_rpm[1]}
    return summarise(frame, tol, sampling.problem(tol), samples, seed, nominal.title, nominal.speed_rpm,
                     nominal_out)
