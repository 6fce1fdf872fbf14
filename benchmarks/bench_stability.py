"""Benchmark: the stability maps of chapter 3, traced, against the brute-grid method, in one process (one core).

Run from the repository root::

    .venv/bin/python benchmarks/bench_stability.py

The map is Fig. 3.4.8's: the design bearing of section 3.4 at P̄s = 5 (W̄ = 0.2, Q = 524.9, m̄ = 0.1),
five support dampings C̄p = 0, 0.1, 1, 10, 100, both boundaries, K̄p from 0.1 to 30, Λ from 0.1 to 10.

* **traced**: :func:`gbcore.theory.stability.trace_boundaries` for the five C̄p on one shared film grid
  (the film grid included in the time);
* **brute grid**, the baseline: what one would write without continuation — the same K̄p resolution as
  the traced curves (as many log-spaced K̄p per C̄p as the traced curves of that C̄p have points), and on
  every such speed line the mode functions on a 61 × 151 (Λ, γ) grid, marching squares for the cells
  where a root lies, and a Newton polish from those cells only.  The baseline shares the traced map's
  advantages: the same compiled film, the film impedance on its grid computed once and reused for every
  support.  It is run in full, not extrapolated, and its thresholds are checked against the traced
  boundaries, and the crossings of the traced curves with its speed lines that it misses are counted;
* **full search on every speed line**, the second baseline: what the library itself does for one speed
  (:func:`gbcore.theory.stability.search_thresholds`, which refines every suspect cell and misses
  nothing), repeated on the same speed lines, the film grid again shared;
* the same two as **whole processes** (``python -m gbcore map --cp 0 0.1 1 10 100 --kp-range 0.1 30``
  against this script's ``--brute-process``), import and compile-cache load included;
* **all eleven maps** of Figs 3.4.6-3.4.16 as the chapter draws them (:mod:`gbcore.thesis.maps`).

Targets (one core): the five-curve map <= 0.6 s in process; as a whole process at least 25 x faster
than the brute-grid method on the same curves; the eleven maps together < 5 s.
"""
from __future__ import annotations

import os

os.environ.setdefault("OMP_NUM_THREADS", "1")
os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")
os.environ["GBCORE_CACHE"] = "off"                    # time the computations, not the results cache

import argparse  # noqa: E402
import platform  # noqa: E402
import subprocess  # noqa: E402
import sys  # noqa: E402
import time  # noqa: E402

import numpy as np  # noqa: E402

from gbcore.theory import stability as st  # noqa: E402
from gbcore.theory.stability.thresholds import _polish, _root_cells  # noqa: E402
from gbcore.thesis.cases import DESIGN_MASS_RATIO, DESIGN_ROTOR_MASS, design_groups  # noqa: E402

CPS = (0.0, 0.1, 1.0, 10.0, 100.0)
KP_RANGE, LAMBDA_RANGE, GAMMA_RANGE = (0.1, 30.0), (0.1, 10.0), (0.02, 1.5)


def film():
    return design_groups(5.0).loaded_film()


def traced(lf):
    grid = st.ImpedanceGrid.build(lf, LAMBDA_RANGE, GAMMA_RANGE)
    return [st.trace_boundaries(lf, DESIGN_ROTOR_MASS, DESIGN_MASS_RATIO, cp, KP_RANGE, LAMBDA_RANGE, GAMMA_RANGE,
                                grid=grid) for cp in CPS]


def brute(lf, points_per_cp):
    """The brute-grid map: every speed line on a 61 × 151 grid, marching squares, Newton from the marked cells."""
    lam = np.linspace(*LAMBDA_RANGE, 61)
    gam = np.linspace(*GAMMA_RANGE, 151)
    L, G = np.meshgrid(lam, gam, indexing="ij")
    Z = lf.impedance(L, G)
    out = []
    for cp, n in zip(CPS, points_per_cp):
        for kp in np.geomspace(*KP_RANGE, n):
            rotor = st.SupportedRotor(DESIGN_ROTOR_MASS, DESIGN_MASS_RATIO, float(kp), cp)
            h = st.mode_functions(Z, L, G, rotor)
            for k in (0, 1):
                for (ci, cj), guess in _root_cells(h[..., k], lam, gam):
                    r = _polish(lf, rotor, k, guess[0], guess[1], (2 * (lam[1] - lam[0]), 2 * (gam[1] - gam[0])))
                    if r is not None:
                        out.append((cp, float(kp), r[0], r[1], k))
    return out


def searched(lf, points_per_cp):
    """The same speed lines, each searched in full by :func:`gbcore.theory.stability.search_thresholds`.

    What the library does for one speed (``gbcore.analyse``), repeated on every line: the geometric grid,
    marching squares, the suspect cells refined, nothing missed.  The film grid is shared, as above.
    """
    grid = st.ImpedanceGrid.build(lf, LAMBDA_RANGE, GAMMA_RANGE)
    out = []
    for cp, n in zip(CPS, points_per_cp):
        for kp in np.geomspace(*KP_RANGE, n):
            rotor = st.SupportedRotor(DESIGN_ROTOR_MASS, DESIGN_MASS_RATIO, float(kp), cp)
            out += [(cp, float(kp), t.compressibility, t.gamma, st.WHIRL_SENSES.index(t.whirl))
                    for t in st.search_thresholds(lf, rotor, LAMBDA_RANGE, GAMMA_RANGE, grid=grid).thresholds]
    return out


def missed(roots, curves, points_per_cp):
    """Crossings of the traced curves with the speed lines, inside the Λ window, with no root within 2 % in Λ,
    and the largest relative Λ difference of those that have one (the traced curve interpolated in log K̄p)."""
    count, worst = 0, 0.0
    for cp, m, n in zip(CPS, curves, points_per_cp):
        for kp in np.geomspace(*KP_RANGE, n):
            got = [(k, lam) for c, kk, lam, _g, k in roots if c == cp and abs(kk - kp) <= 1e-12 * kp]
            for c in m:
                x = np.log(c.support_stiffness) - np.log(kp)
                for i in np.nonzero(np.sign(x[:-1]) != np.sign(x[1:]))[0]:
                    lam = c.compressibility[i] + x[i] / (x[i] - x[i + 1]) * (c.compressibility[i + 1]
                                                                             - c.compressibility[i])
                    if not LAMBDA_RANGE[0] <= lam <= LAMBDA_RANGE[1]:
                        continue                       # a traced curve ends just past the window
                    k = st.WHIRL_SENSES.index(c.whirl)
                    near = [abs(g - lam) / lam for kk, g in got if kk == k and abs(g - lam) < 0.02 * lam]
                    count += not near
                    worst = max([worst, *near])
    return count, worst


def once(fn, *args):
    """Wall time of one call (for the long baselines, run after the kernels are warm) and its value."""
    t = time.perf_counter()
    value = fn(*args)
    return time.perf_counter() - t, value


def best(fn, *args, repeat=3):
    """Best wall time of ``repeat`` calls after a warm-up call, and the value."""
    fn(*args)                                          # warm-up: compile-cache load, first-call costs
    times = []
    for _ in range(repeat):
        t = time.perf_counter()
        value = fn(*args)
        times.append(time.perf_counter() - t)
    return min(times), value


def eleven_maps():
    """Figs 3.4.6-3.4.16 as chapter 3 draws them: Figs 3.4.6-3.4.9 (and their frequency ratios, Figs 3.4.11-3.4.14,
    the same curves) at four P̄s and five C̄p; Fig. 3.4.10, P̄s = 5 and C̄p = 1 at m̄ = 0.05 and 0.2 (0.1 is Fig. 3.4.8's);
    Figs 3.4.15-3.4.16, the synchronous speeds at four P̄s and at m̄ = 0.05 and 0.2."""
    from gbcore.thesis import maps

    maps.loaded_film.cache_clear()                     # the films and their grids are part of the time
    maps.impedance_grid.cache_clear()
    for ps in maps.MAP_PRESSURES:
        for cp in maps.MAP_DAMPINGS:
            maps.boundaries.__wrapped__(ps, cp)
        maps.synchronous_curves.__wrapped__(ps)
    for mb in (0.05, 0.2):
        maps.boundaries.__wrapped__(5.0, 1.0, mb)
        maps.synchronous_curves.__wrapped__(5.0, mb)


def process_time(args):
    t = time.perf_counter()
    subprocess.run(args, check=True, capture_output=True)
    return time.perf_counter() - t


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("--brute-process", action="store_true", help="run the brute-grid map once and exit")
    ap.add_argument("--points", type=int, nargs=len(CPS), help=argparse.SUPPRESS)
    a = ap.parse_args()
    lf = film()
    if a.brute_process:
        brute(lf, a.points)
        return
    print(f"machine: {platform.processor() or platform.machine()}, {os.cpu_count()} cores, Python "
          f"{platform.python_version()}, OMP_NUM_THREADS={os.environ['OMP_NUM_THREADS']}")
    t_traced, maps_ = best(traced, lf)
    curves = [list(m) for m in maps_]
    points = [sum(len(c.support_stiffness) for c in m) for m in curves]
    per_cp = [max(len(c.support_stiffness) for c in m) if m else 0 for m in curves]
    print(f"traced map, 5 C̄p: {t_traced:.3f} s ({sum(points)} points on {sum(len(m) for m in curves)} curves)")
    t_brute, roots = once(brute, lf, per_cp)
    n_missed, worst = missed(roots, curves, per_cp)
    print(f"brute grid, {sum(per_cp)} speed lines (as many K̄p per C̄p as the traced curves have points): "
          f"{t_brute:.3f} s, {len(roots)} roots; traced crossings it misses: {n_missed}, largest Λ difference "
          f"from the traced curves {worst:.1e} (relative)")
    print(f"ratio brute grid / traced, in process: {t_brute / t_traced:.1f}")
    t_search, found = once(searched, lf, per_cp)
    n_missed, worst = missed(found, curves, per_cp)
    print(f"full search on every speed line: {t_search:.2f} s, {len(found)} thresholds; traced crossings it "
          f"misses: {n_missed}, largest Λ difference {worst:.1e}; ratio search / traced, in process: "
          f"{t_search / t_traced:.1f}")
    exe = sys.executable
    t_map = min(process_time([exe, "-m", "gbcore", "map", "--cp", *map(str, CPS), "--kp-range", "0.1", "30",
                              "--json"]) for _ in range(3))
    t_bp = min(process_time([exe, __file__, "--brute-process", "--points", *map(str, per_cp)]) for _ in range(2))
    print(f"whole process: map command {t_map:.2f} s, brute-grid process {t_bp:.2f} s, ratio {t_bp / t_map:.1f}")
    t_eleven, _ = once(eleven_maps)
    print(f"all eleven maps of Figs 3.4.6-3.4.16 (uncached): {t_eleven:.2f} s")


if __name__ == "__main__":
    main()
