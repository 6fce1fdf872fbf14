"""Benchmark: whirl orbits on the full transient film, and the full-film thresholds (one core).

Run from the repository root::

    OMP_NUM_THREADS=1 .venv/bin/python benchmarks/bench_orbit.py          # everything (a few minutes)
    OMP_NUM_THREADS=1 .venv/bin/python benchmarks/bench_orbit.py --quick  # the timed target only

Target: one orbit of 50 whirl periods of the design bearing (section 3.4, K̄p = C̄p = 10, W̄ = 0.2)
on the book's grid (48 × 12) in under 60 s on one core.  Then, for the "Beyond the thesis"
chapter: the same orbit on 24 × 6 and on the comparison grid 96 × 24 (grid convergence of the
growth rate), at rtol = 1e-4, 1e-5, 1e-6 (time-step convergence), large whirls below the
threshold (they decay) and above it (contact), and the full-film thresholds on 96 × 24 with
their extrapolation and the 5 % crossings of the error map.
"""
from __future__ import annotations

import os
import sys
import time

os.environ.setdefault("OMP_NUM_THREADS", "1")
os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")
os.environ["GBCORE_CACHE"] = "off"                    # time the computations, not the results cache

from gbcore.theory import reynolds as rey  # noqa: E402
from gbcore.theory import transient as tr  # noqa: E402
from gbcore.verify import full_film as ff  # noqa: E402

G24, G48, G96 = rey.ReynoldsGrid(24, 6), rey.ReynoldsGrid(48, 12), rey.ReynoldsGrid(96, 24)


def run(lam, grid, periods=50.0, amplitude=0.01, rtol=1e-5, **kw):
    c = ff.design_case()
    film = c.full_film(grid=grid)
    film.eccentricity(lam)                     # the steady state outside the timing
    t = time.perf_counter()
    o = tr.orbit(film, c.rotor, lam, periods, amplitude, rtol=rtol, **kw)
    return o, time.perf_counter() - t


def show(o, dt, label):
    gap = abs(o.growth_per_period / o.linear_growth_per_period - 1)
    print(f"  {label:<34} {dt:7.2f} s  growth {o.growth_per_period:+.6f}/period "
          f"(eigenvalue {o.linear_growth_per_period:+.6f}, rel. gap {gap:.1e}), whirl ratio {o.whirl_ratio:.5f}, "
          f"{o.outcome}, {o.steps} LU")


def main(quick: bool = False) -> None:
    print("50 whirl periods, design bearing, from 0.01 clearance on the least stable mode (BDF, rtol 1e-5)")
    for lam in ff.ORBIT_SPEEDS:
        o, dt = run(lam, G48)
        show(o, dt, f"Λ = {lam:g}, 48 × 12 (book grid)")
        print(f"    target < 60 s: {'met' if dt < 60 else 'MISSED'}")
    if quick:
        return
    print("grid convergence of the orbit (Λ = 1.14, 50 periods)")
    for g in (G24, G96):
        o, dt = run(1.14, g)
        show(o, dt, f"{g.n_theta} × {g.n_zeta}")
    print("time-step convergence (Λ = 1.14, 48 × 12, 50 periods)")
    for r in (1e-4, 1e-6):
        o, dt = run(1.14, G48, rtol=r)
        show(o, dt, f"rtol = {r:g}")
    print("large whirls below the threshold (24 × 6, 30 periods)")
    for lam, a in ((0.82, 0.5), (0.82, 0.7), (0.9, 0.6)):
        o, dt = run(lam, G24, periods=30, amplitude=a, rtol=1e-4)
        print(f"  Λ = {lam:g} from {a:g}: {o.outcome}, growth {o.growth_per_period:+.4f}/period "
              f"(linear {o.linear_growth_per_period:+.4f}), amplitude {o.amplitude:.3f} after {o.periods:.0f} "
              f"periods ({dt:.1f} s)")
    print("above the threshold, from 0.3 clearance (48 × 12)")
    o, dt = run(1.14, G48, periods=60, amplitude=0.3, rtol=1e-4)
    print(f"  Λ = 1.14: {o.message}; growth over the run {o.growth_per_period:+.4f}/period "
          f"(linear {o.linear_growth_per_period:+.4f}) ({dt:.1f} s)")
    print("full-film thresholds")
    t = time.perf_counter()
    r48, r96 = ff.design_threshold(G48), ff.design_threshold(G96)
    print(f"  design bearing: extrapolated from 48 × 12: Λ = {r48.compressibility:.5f}, from 96 × 24: "
          f"{r96.compressibility:.5f}; linearized {r48.linearized_compressibility:.5f} (m = 100), gap "
          f"{r96.gap_percent:.3f} % ({time.perf_counter() - t:.1f} s)")
    for case in (ff.design_case(), ff.rig_case()):
        t = time.perf_counter()
        x = ff.gap_eccentricity(case)
        print(f"  {case.label}: 5 % gap at W̄ = {x.load:.4f}, ε0 = {x.eccentricity_full:.4f} (full), "
              f"{x.eccentricity_linearized:.4f} (linearized) ({time.perf_counter() - t:.1f} s)")
    print("verification numbers (gbcore.verify.full_film)")
    for name in ("lund_limit_gap", "static_limit_gap", "attitude_identity_gap", "growth_rate_gap"):
        t = time.perf_counter()
        v = getattr(ff, name)()
        print(f"  {name:<24} {v:.3e}  ({time.perf_counter() - t:.1f} s)")


if __name__ == "__main__":
    main(quick="--quick" in sys.argv[1:])
