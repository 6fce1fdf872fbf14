"""Benchmark: the gas film, numpy reference against the compiled kernel, in one process (one core).

Run from the repository root::

    .venv/bin/python benchmarks/bench_film.py            # add --profile for the map's profile

Times, after a warm-up call of each (so the kernel's one-off compilation or
cache load is not counted), the best-of-repeats wall time of

* :func:`gbcore.theory.film.film_impedance` at 5 and at 10,000 scattered
  (Λ, γ) points of the design bearing of section 3.4 (m = 10), with
  ``engine="numpy"`` (the vectorised numpy implementation) and the default
  compiled kernel (:mod:`gbcore.theory.film_kernel`);
* :func:`gbcore.theory.film.eccentricity_for_load` at 100 Λ;
* :meth:`gbcore.theory.stability.LoadedFilm.impedance_at` on the 5-point Newton
  stencil of the threshold search and the boundary tracer (ε₀ from the load, then Z̄);
* a five-curve stability map: :func:`gbcore.theory.stability.trace_boundaries`
  for C̄p = 0, 0.1, 1, 10, 100 on the design bearing at P̄s = 5, W̄ = 0.2, as
  :func:`gbcore.thesis.maps.boundaries` draws it (its impedance grid included).

The "numpy" film of the map is the LoadedFilm this project had before the
kernel: ε₀ from ``eccentricity_for_load(engine="numpy")`` cached per Λ, then
``film_impedance(engine="numpy")``.  Both maps are compared point by point.

Targets (one core): film impedance at 5 points < 0.05 ms, at 10,000 points
< 20 ms; the map <= 0.6 s.
"""
from __future__ import annotations

import os

os.environ.setdefault("OMP_NUM_THREADS", "1")
os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")
os.environ["GBCORE_CACHE"] = "off"                    # time the computations, not the results cache

import argparse  # noqa: E402
import cProfile  # noqa: E402
import dataclasses  # noqa: E402
import platform  # noqa: E402
import pstats  # noqa: E402
import time  # noqa: E402
import timeit  # noqa: E402

import numpy as np  # noqa: E402

from gbcore.theory import film  # noqa: E402
from gbcore.theory import stability as st  # noqa: E402

#: the design bearing of section 3.4 (as gbcore.thesis.maps describes it): L/D = 1, Λ_s = 1, λ = 1.5,
#: C_D = 1, orifice feed, m = 10; W̄ = 0.2, Q = 524.9, m̄ = 0.1
DESIGN = dict(length_to_diameter=1.0, feeding_parameter=1.0, line_feed_factor=1.5, discharge_coefficient=1.0,
              increments=10)
LOAD, ROTOR_MASS, MASS_RATIO = 0.2, 524.9, 0.1
CPS = (0.0, 0.1, 1.0, 10.0, 100.0)
KP_RANGE, LAMBDA_RANGE, GAMMA_RANGE = (0.1, 100.0), (0.1, 10.0), (0.02, 1.5)


@dataclasses.dataclass(frozen=True, eq=False)
class NumpyLoadedFilm(st.LoadedFilm):
    """LoadedFilm as it was before the kernel: numpy engine, ε₀ cached per Λ in a dict."""

    def __post_init__(self):
        super().__post_init__()
        object.__setattr__(self, "_cache", {})

    def eccentricity(self, compressibility, *, engine="numpy"):
        lam = np.asarray(compressibility, dtype=float)
        if self.eps0 is not None:
            return np.full(lam.shape, float(self.eps0))
        flat = lam.ravel()
        out = np.empty(flat.shape)
        missing = [i for i, x in enumerate(flat) if float(x) not in self._cache]
        if missing:
            xs = np.unique(flat[missing])
            eps = film.eccentricity_for_load(self.params, xs, self.load, engine="numpy").eccentricity
            for x, e in zip(xs, np.atleast_1d(eps)):
                self._cache[float(x)] = float(e)
        for i, x in enumerate(flat):
            out[i] = self._cache[float(x)]
        return out.reshape(lam.shape)

    def impedance(self, compressibility, gamma, *, engine="numpy"):
        lam, gam = np.broadcast_arrays(np.asarray(compressibility, float), np.asarray(gamma, float))
        return film.film_impedance(self.params, lam, self.eccentricity(lam), gam, engine="numpy")

    def impedance_at(self, compressibility, gamma):
        """The solvers' point-by-point calls go to the numpy engine too (the inherited one calls the kernel)."""
        return self.impedance(compressibility, gamma)


def design_film(supply_pressure: float) -> film.FilmParameters:
    return film.FilmParameters(supply_pressure, **DESIGN)


def best_ms(fn, number: int, repeat: int = 7) -> float:
    """Best of ``repeat`` means over ``number`` calls, in milliseconds (after one warm-up call)."""
    fn()
    return min(timeit.repeat(fn, number=number, repeat=repeat)) / number * 1e3


def film_rows():
    p = design_film(5.0)
    rng = np.random.default_rng(0)
    rows = []
    for n, number in ((5, 500), (10_000, 3)):
        lam, gam = rng.uniform(0.1, 10.0, n), rng.uniform(0.0, 2.0, n)
        rows.append((f"film_impedance, {n:,} points",
                     best_ms(lambda lam=lam, gam=gam: film.film_impedance(p, lam, 0.136, gam, engine="numpy"),
                             number),
                     best_ms(lambda lam=lam, gam=gam: film.film_impedance(p, lam, 0.136, gam), number)))
    lam = rng.uniform(0.1, 10.0, 100)
    rows.append(("eccentricity_for_load, 100 Λ",
                 best_ms(lambda: film.eccentricity_for_load(p, lam, 0.2, engine="numpy"), 20),
                 best_ms(lambda: film.eccentricity_for_load(p, lam, 0.2), 20)))
    h = 1e-6
    stencil_l = np.array([2.0, 2.0 + h, 2.0 - h, 2.0, 2.0])
    stencil_g = np.array([0.4, 0.4, 0.4, 0.4 + h, 0.4 - h])
    counter = iter(range(10**9))

    def fresh_stencil(lf):
        # a new Λ every call, as in a Newton iteration (the old per-Λ cache misses)
        s = 1.0 + 1e-9 * next(counter)
        return lambda: lf.impedance_at(stencil_l * s, stencil_g)

    old, new = NumpyLoadedFilm(p, load=0.2), st.LoadedFilm(p, load=0.2)
    rows.append(("LoadedFilm.impedance_at, 5-point Newton stencil",
                 best_ms(lambda: fresh_stencil(old)(), 300), best_ms(lambda: fresh_stencil(new)(), 300)))
    return rows


def five_curve_map(lf):
    """The map of gbcore.thesis.maps.boundaries at P̄s = 5 (C̄p = 0 ... 100), with its grid; (seconds, maps)."""
    t = time.perf_counter()
    grid = st.ImpedanceGrid.build(lf, LAMBDA_RANGE, GAMMA_RANGE)
    maps = [st.trace_boundaries(lf, ROTOR_MASS, MASS_RATIO, cp, KP_RANGE, LAMBDA_RANGE,
                                GAMMA_RANGE, grid=grid) for cp in CPS]
    return time.perf_counter() - t, maps


def map_difference(a, b) -> tuple[int, float]:
    """(points compared, largest relative difference of Λ, γ, K̄p) between two lists of BoundaryMaps."""
    npts, worst = 0, 0.0
    for ma, mb in zip(a, b):
        ca, cb = list(ma), list(mb)
        if len(ca) != len(cb):
            return npts, float("inf")
        for x, y in zip(ca, cb):
            for f in ("compressibility", "gamma", "support_stiffness"):
                u, v = getattr(x, f), getattr(y, f)
                if u.shape != v.shape:
                    return npts, float("inf")
                npts += u.size if f == "gamma" else 0
                worst = max(worst, float(np.max(np.abs(u - v) / np.maximum(np.abs(u), 1e-300), initial=0.0)))
    return npts, worst


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--profile", action="store_true", help="print the kernel map's cProfile (top 25, tottime)")
    ap.add_argument("--no-map", action="store_true", help="skip the stability map")
    args = ap.parse_args()
    cores = len(os.sched_getaffinity(0)) if hasattr(os, "sched_getaffinity") else os.cpu_count()
    model = ""
    try:
        with open("/proc/cpuinfo") as f:
            model = next((ln.split(":", 1)[1].strip() for ln in f if ln.startswith("model name")), "")
    except OSError:
        pass
    print(f"machine: {platform.processor() or platform.machine()}{f' ({model})' if model else ''}, {cores} cores usable "
          f"({os.cpu_count()} in all), Python {platform.python_version()}, numpy {np.__version__}")
    film.film_impedance(film.FilmParameters(2.0, 1.0, 1.0), 1.0, 0.1, 0.5)   # compile or load the kernel
    rows = film_rows()
    if not args.no_map:
        lf_new = st.LoadedFilm(design_film(5.0), load=LOAD)
        lf_old = NumpyLoadedFilm(design_film(5.0), load=LOAD)
        five_curve_map(st.LoadedFilm(design_film(5.0), load=LOAD))   # warm-up
        t_old, maps_old = five_curve_map(lf_old)
        t_new, maps_new = five_curve_map(lf_new)
        rows.append(("stability map, 5 curves (P̄s = 5)", t_old * 1e3, t_new * 1e3))
    w = max(len(r[0]) for r in rows)
    print(f"{'':<{w}}  {'numpy':>11}  {'kernel':>11}  {'ratio':>7}")
    for name, a, b in rows:
        print(f"{name:<{w}}  {a:8.3f} ms  {b:8.3f} ms  {a / b:6.1f}×")
    if not args.no_map:
        n, worst = map_difference(maps_old, maps_new)
        print(f"map: {n} boundary points, largest relative difference numpy vs kernel {worst:.2g}")
    if args.profile:
        lf = st.LoadedFilm(design_film(5.0), load=LOAD)
        prof = cProfile.Profile()
        prof.enable()
        five_curve_map(lf)
        prof.disable()
        pstats.Stats(prof).sort_stats("tottime").print_stats(25)


if __name__ == "__main__":
    main()
