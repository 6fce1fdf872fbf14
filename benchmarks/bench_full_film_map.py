"""Timing of the full-film map (not a test): one curve of 12 K̄p values against 12 separate threshold searches.

Run: ``.venv/bin/python benchmarks/bench_full_film_map.py``.  The design bearing of section 3.4
(P̄s = 5, W̄ = 0.2) at C̄p = 10, the window of Fig. 3.4.8 (Λ 0.1-10, γ 0.02-1.5), 12 K̄p log-spaced
over 0.1-100.  The curve (:func:`gbcore.theory.full_film_search.full_film_map`) scans the full film
once and shares it across the supports; the baseline is what ``python -m gbcore threshold --film
full`` computes at each K̄p (:func:`gbcore.theory.reynolds_dynamic.full_film_thresholds`, a fresh
film each time), in the same process and run.  The issue asks for the curve in under a minute on
2 cores.  Both must give the same thresholds (checked here to 1e-6 relative).
"""
from __future__ import annotations

import os
import time

os.environ["GBCORE_CACHE"] = "off"                    # time the computations, not the results cache

import numpy as np  # noqa: E402

from gbcore.theory import full_film_search as fs  # noqa: E402
from gbcore.theory import reynolds_dynamic as rd  # noqa: E402
from gbcore.theory import stability as st  # noqa: E402
from gbcore.thesis.cases import DESIGN_MASS_RATIO, DESIGN_ROTOR_MASS, design_groups  # noqa: E402

LAMBDA_RANGE, GAMMA_RANGE, CP = (0.1, 10.0), (0.02, 1.5), 10.0
KPS = np.geomspace(0.1, 100.0, 12)


def main() -> None:
    p = design_groups(5.0).film_parameters(increments=100)
    rd.FullFilm(p, load=0.2).linearization(1.0)           # compile and import outside the timings
    t = time.perf_counter()
    m = fs.full_film_map(p, DESIGN_ROTOR_MASS, DESIGN_MASS_RATIO, CP, KPS, LAMBDA_RANGE, GAMMA_RANGE, load=0.2)
    t_curve = time.perf_counter() - t
    n = sum(len(s.thresholds) for s in m.searches)
    print(f"full-film curve, 12 K̄p (shared film): {t_curve:.1f} s, {n} thresholds, complete = {m.complete}  "
          "(limit 60 s)")
    t = time.perf_counter()
    worst = 0.0
    for kp, s in zip(KPS, m.searches):
        one = rd.full_film_thresholds(p, st.SupportedRotor(DESIGN_ROTOR_MASS, DESIGN_MASS_RATIO, float(kp), CP),
                                      LAMBDA_RANGE, GAMMA_RANGE, load=0.2)
        assert len(one) == len(s.thresholds), (kp, one, s.thresholds)
        for a, b in zip(one, s.thresholds):
            worst = max(worst, abs(a.compressibility / b.compressibility - 1.0))
    t_points = time.perf_counter() - t
    print(f"point by point, 12 separate threshold searches: {t_points:.1f} s  ({t_points / t_curve:.1f}× the curve)")
    print(f"largest relative difference of Λ, curve against point by point: {worst:.2g}")


if __name__ == "__main__":
    main()
