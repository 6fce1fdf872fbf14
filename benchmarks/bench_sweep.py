"""Timing of a sweep of the support damping of the thesis' rig bearing (gbcore.sweep), one core.

A sweep over the support alone keeps the film: the points share its impedance grid over the search
window (built once, by the cache of :func:`gbcore.model.analysis.analyse`), and each point only searches
the mode functions on it.  The baseline in the same run is the same points with the grid built again for
each (the cache cleared before every point), which is what a sweep over a quantity of the film costs.

Run: ``OMP_NUM_THREADS=1 OPENBLAS_NUM_THREADS=1 .venv/bin/python benchmarks/bench_sweep.py``
"""
from __future__ import annotations

import os

for _v in ("OMP_NUM_THREADS", "OPENBLAS_NUM_THREADS", "MKL_NUM_THREADS"):
    os.environ.setdefault(_v, "1")
os.environ["GBCORE_CACHE"] = "off"                    # time the computations, not the results cache

import time  # noqa: E402

import numpy as np  # noqa: E402

import gbcore  # noqa: E402
from gbcore.model import analysis  # noqa: E402

DAMPING = tuple(np.geomspace(1000.0, 16000.0, 8))      # N s/m (the rig's O-rings: 4,063)


def main() -> None:
    b = gbcore.Bearing.from_toml(os.path.join(os.path.dirname(__file__), "..", "examples", "rig.toml"))
    gbcore.analyse(b, speed_rpm=30000)                  # compile / load the kernels first
    shared, alone = [], []
    for _ in range(3):                                  # best of 3, interleaved
        analysis._film_and_grid.cache_clear()
        t0 = time.perf_counter()
        s = gbcore.sweep(b, speed_rpm=30000, support_damping=DAMPING)
        shared.append(time.perf_counter() - t0)
        t0 = time.perf_counter()
        rows = []
        for c in DAMPING:
            analysis._film_and_grid.cache_clear()
            rows.append(gbcore.analyse(b.with_(support=gbcore.Support(b.support.stiffness, c)), speed_rpm=30000))
        alone.append(time.perf_counter() - t0)
    assert [a.first_onset_rpm for a in rows] == [a.first_onset_rpm for a in s.analyses]
    print(f"sweep of {len(DAMPING)} support dampings, one shared grid: {min(shared):.2f} s (best of 3)")
    print(f"the same points, the grid built for each:        {min(alone):.2f} s (best of 3)")
    print(f"sharing the grid: {min(alone) / min(shared):.1f} x faster")


if __name__ == "__main__":
    main()
