"""Timing of a Fig. 6-size conical stability map (gbcore.theory.ausman), one core.

Fig. 6 of the 1969 paper: onset and cessation of whirl against the stiffness ratio τ' for several
damping ratios ν'.  The book's Fig. 6 uses 6 damping ratios × 25 stiffness ratios, each scanned
over 0.2 ≤ H ≤ 16 on 160 tracked grid points with every crossing bisected and the sleeve energy
share computed.  Target (issue 8): under 10 s on one core.

Run: ``OMP_NUM_THREADS=1 OPENBLAS_NUM_THREADS=1 .venv/bin/python benchmarks/bench_ausman.py``
"""
from __future__ import annotations

import os

for _v in ("OMP_NUM_THREADS", "OPENBLAS_NUM_THREADS", "MKL_NUM_THREADS"):
    os.environ.setdefault(_v, "1")
os.environ["GBCORE_CACHE"] = "off"                    # time the computations, not the results cache

import time  # noqa: E402

import numpy as np  # noqa: E402

from gbcore.theory import ausman as a  # noqa: E402
from gbcore.thesis import appendix2 as a2

STIFFNESS = np.geomspace(0.003, 1.0, 25)
DAMPING = (0.0, 0.001, 0.003, 0.01, 0.03, 0.1)


def main() -> None:
    t0 = time.perf_counter()
    base = a2.fig4_system()          # includes the Fig. 4 calibration
    t1 = time.perf_counter()
    best = float("inf")
    for _ in range(3):              # best of 3 repeats
        ta = time.perf_counter()
        m = a.stability_map(base, STIFFNESS, DAMPING)
        best = min(best, time.perf_counter() - ta)
    print(f"Fig. 4 calibration (Y/H², τ', ν'), first call: {t1 - t0:.2f} s")
    print(f"Fig. 6 map, {len(DAMPING)} × {len(STIFFNESS)} systems, 160 H each, best of 3: {best:.2f} s "
          f"({'under' if best < 10 else 'OVER'} the 10 s target)")
    print(f"stable everywhere at {int(m.stable_everywhere.sum())} grid points")


if __name__ == "__main__":
    main()
