"""Benchmark: gas-film coefficients at 100 (Λ, γ) points (one core).

Run from the repository root::

    .venv/bin/python benchmarks/bench_film.py

Prints the best-of-repeats wall time of :func:`gbcore.theory.film.film_impedance`
(K̄, C̄ and Z̄ = K̄ + jγC̄ at 100 points, design bearing of section 3.4,
m = 10 increments), plus the load inversion and an m = 200 run for scale.
The target (issue: gas-film model) is well under 50 ms for 100 points.
"""
from __future__ import annotations

import os
import timeit

os.environ.setdefault("OMP_NUM_THREADS", "1")

import numpy as np  # noqa: E402

from gbcore.theory import film  # noqa: E402
from gbcore.thesis.cases import DESIGN_FEEDING_PARAMETER, DESIGN_LINE_FEED_FACTOR  # noqa: E402


def best_ms(fn, number: int = 20, repeat: int = 7) -> float:
    """Best of ``repeat`` means over ``number`` calls, in milliseconds."""
    return min(timeit.repeat(fn, number=number, repeat=repeat)) / number * 1e3


def main() -> None:
    p = film.FilmParameters(5.0, 1.0, DESIGN_FEEDING_PARAMETER, line_feed_factor=DESIGN_LINE_FEED_FACTOR)
    p200 = film.FilmParameters(5.0, 1.0, DESIGN_FEEDING_PARAMETER, line_feed_factor=DESIGN_LINE_FEED_FACTOR,
                               increments=200)
    rng = np.random.default_rng(0)
    lam = rng.uniform(0.1, 10.0, 100)
    gam = rng.uniform(0.0, 2.0, 100)
    grid_l, grid_g = np.meshgrid(np.linspace(0.1, 10, 10), np.linspace(0, 2, 10))
    film.film_impedance(p, lam, 0.136, gam)  # warm the feed-plane cache
    rows = [
        ("film_impedance, 100 scattered (Λ, γ), m = 10", best_ms(lambda: film.film_impedance(p, lam, 0.136, gam))),
        ("film_impedance, 10 × 10 (Λ, γ) grid, m = 10",
         best_ms(lambda: film.film_impedance(p, grid_l, 0.136, grid_g))),
        ("film_impedance, 1 point, m = 10", best_ms(lambda: film.film_impedance(p, 1.0, 0.136, 0.5))),
        ("film_impedance, 100 points, m = 200", best_ms(lambda: film.film_impedance(p200, lam, 0.136, gam), 5)),
        ("eccentricity_for_load, 100 Λ, m = 10", best_ms(lambda: film.eccentricity_for_load(p, lam, 0.2), 5)),
    ]
    w = max(len(r[0]) for r in rows)
    for name, ms in rows:
        print(f"{name:<{w}}  {ms:8.3f} ms")


if __name__ == "__main__":
    main()
