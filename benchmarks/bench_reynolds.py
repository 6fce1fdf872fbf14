"""Timing of the full Reynolds solver (not a test): one solve, the chapter-2 comparison grid, the ledger.

Run: ``.venv/bin/python benchmarks/bench_reynolds.py``.  The issue requires the full-solution
grid of the comparison table to run in under 60 s on one core.
"""
from __future__ import annotations

import os
import time

os.environ["GBCORE_CACHE"] = "off"                    # time the computations, not the results cache

from gbcore.theory import reynolds as R  # noqa: E402
from gbcore.verify import linearization as lin  # noqa: E402


def _time(fn, repeat=1):
    best = float("inf")
    for _ in range(repeat):
        t = time.perf_counter()
        fn()
        best = min(best, time.perf_counter() - t)
    return best


def main() -> None:
    b = R.ReynoldsBearing(1.0, 5.0, 1.0)
    for grid in (R.ReynoldsGrid(72, 24), lin.COMPARISON_GRID, R.ReynoldsGrid(192, 48)):
        t = _time(lambda: R.solve_reynolds(b, 5.0, 0.6, grid), repeat=3)
        print(f"one solve, P̄s = 5, Λ = 5, ε = 0.6, grid {grid.n_theta}×{grid.n_zeta}: {t:.3f} s")
    lin._full.cache_clear()
    lin.comparison_table.cache_clear()
    n = len(lin.comparison_cases()) * len(lin.COMPARISON_ECCENTRICITIES)
    t = _time(lin.comparison_table)
    print(f"comparison table ({n} full solutions + linearized): {t:.2f} s  (limit 60 s)")
    lin._full.cache_clear()
    t = _time(lambda: [lin.validity_limit(bb, lam) for bb, lam in lin.comparison_cases().values()])
    print(f"validity limits of the ledger (8 cases): {t:.2f} s")


if __name__ == "__main__":
    main()
