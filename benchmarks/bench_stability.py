"""Benchmark: one full stability map of chapter 3, traced, against a brute-force grid (one core).

Run from the repository root::

    OMP_NUM_THREADS=1 .venv/bin/python benchmarks/bench_stability.py

The map: design bearing of section 3.4 at P̄s = 5 (W̄ = 0.2, Q = 524.9, m̄ = 0.1), five support
dampings C̄p = 0, 0.1, 1, 10, 100, both boundaries, K̄p from 0.1 to 100, Λ from 0.1 to 10,
by :func:`gbcore.theory.stability.trace_boundaries` (target: under 5 s on one core, with at least
40 points per curve).

The brute-force alternative samples the same map on 40 speed lines per C̄p (200 lines): on each it
evaluates the film on a fresh 61 × 151 (Λ, γ) grid and polishes a root from the centre of every grid
cell with Newton's method (no marching squares, no reuse).  It is far too slow to run in full here,
so the script times it on a few speed lines and extrapolates to the 200 of the map; the printed
ratio says so.
"""
from __future__ import annotations

import os
import time

os.environ.setdefault("OMP_NUM_THREADS", "1")
os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")

import numpy as np  # noqa: E402

from gbcore.theory import stability as st  # noqa: E402
from gbcore.thesis.printout import design_film  # noqa: E402

Q, MB = 524.9, 0.1
CPS = (0.0, 0.1, 1.0, 10.0, 100.0)


def traced_map():
    lf = st.LoadedFilm(design_film(supply_pressure=5.0), load=0.2)
    t = time.perf_counter()
    grid = st.ImpedanceGrid.build(lf, (0.1, 10.0), (0.02, 1.5))
    maps = [st.trace_boundaries(lf, Q, MB, cp, (0.1, 100.0), (0.1, 10.0), grid=grid) for cp in CPS]
    elapsed = time.perf_counter() - t
    npts = [len(c.support_stiffness) for m in maps for c in m]
    return elapsed, len(npts), min(npts), sum(npts)


def brute_force_line(kp: float, cp: float, n_lambda: int = 61, n_gamma: int = 151) -> float:
    lf = st.LoadedFilm(design_film(supply_pressure=5.0), load=0.2)
    rotor = st.SupportedRotor(Q, MB, kp, cp)
    t = time.perf_counter()
    lam = np.linspace(0.1, 10.0, n_lambda)
    gam = np.linspace(0.02, 1.5, n_gamma)
    lf.impedance(lam[:, None], gam[None, :])
    for i in range(n_lambda - 1):
        for j in range(n_gamma - 1):
            for k in range(2):
                st._polish(lf, rotor, k, 0.5 * (lam[i] + lam[i + 1]), 0.5 * (gam[j] + gam[j + 1]),
                           (0.1, 10.0), (0.02, 1.5), max_iter=8)
    return time.perf_counter() - t


def main() -> None:
    elapsed, ncurves, minpts, total = traced_map()
    print(f"traced map, P̄s = 5, {len(CPS)} C̄p values: {elapsed:.2f} s for {ncurves} curves, "
          f"{total} points (fewest on a curve: {minpts})")
    # brute force: a strip of the grid on one speed line, scaled up to the full grid and 200 lines
    t = time.perf_counter()
    strip = brute_force_line(1.0, 1.0, n_lambda=4, n_gamma=151)
    per_cell = strip / (3 * 150)
    full_line = per_cell * 60 * 150
    total_bf = full_line * 40 * len(CPS)
    print(f"brute force: {per_cell * 1e3:.2f} ms per cell (measured on 3 x 150 cells in "
          f"{time.perf_counter() - t:.1f} s) -> {full_line:.0f} s per speed line, "
          f"{total_bf / 60:.0f} min for 40 lines x {len(CPS)} C̄p (extrapolated)")
    print(f"ratio brute force / traced: {total_bf / elapsed:.0f} (extrapolated)")


if __name__ == "__main__":
    main()
