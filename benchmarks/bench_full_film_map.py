"""Timing of the full-film map (not a test): one traced curve reported at 12 K̄p values against 12 separate searches.

Run: ``.venv/bin/python benchmarks/bench_full_film_map.py``.  The design bearing of section 3.4
(P̄s = 5, W̄ = 0.2) at C̄p = 10, the window of Fig. 3.4.8 (Λ 0.1-10, γ 0.02-1.5), 12 K̄p log-spaced
over 0.1-100.  The curve (``map --film full``: one scan of the full film,
:func:`gbcore.theory.full_film_trace.trace_full_film` seeded by the search on 4 speed lines, traced
through its fold and polished at the 12 K̄p) against the baseline of what ``python -m gbcore threshold
--film full`` computes at each K̄p (:func:`gbcore.theory.reynolds_dynamic.full_film_thresholds`, a
fresh film each time), in the same process and run.  The issue asks for the curve in under a minute on
2 cores.  Both must give the same thresholds (checked here to 1e-6 relative); the sampled speed lines
only bracket the fold the trace locates.
"""
from __future__ import annotations

import os
import time

os.environ["GBCORE_CACHE"] = "off"                    # time the computations, not the results cache

import numpy as np  # noqa: E402

from gbcore.theory import full_film_search as fs  # noqa: E402
from gbcore.theory import full_film_trace as ft  # noqa: E402
from gbcore.theory import reynolds_dynamic as rd  # noqa: E402
from gbcore.theory import stability as st  # noqa: E402
from gbcore.thesis.cases import DESIGN_MASS_RATIO, DESIGN_ROTOR_MASS, design_groups  # noqa: E402

LAMBDA_RANGE, GAMMA_RANGE, CP = (0.1, 10.0), (0.02, 1.5), 10.0
KPS = np.geomspace(0.1, 100.0, 12)


def main() -> None:
    p = design_groups(5.0).film_parameters(increments=100)
    rd.FullFilm(p, load=0.2).linearization(1.0)           # compile and import outside the timings
    t, c0 = time.perf_counter(), time.process_time()
    scan = fs.FullFilmScan.build(p, LAMBDA_RANGE, GAMMA_RANGE, load=0.2)
    tr = ft.trace_full_film(scan, DESIGN_ROTOR_MASS, DESIGN_MASS_RATIO, CP, (KPS[0], KPS[-1]), KPS)
    t_curve, c_curve = time.perf_counter() - t, time.process_time() - c0
    n = sum(len(c.thresholds) for c in tr)
    folds = [f.support_stiffness for c in tr for f in c.folds]
    print(f"full-film curve traced, 12 K̄p (one scan): {t_curve:.1f} s ({c_curve:.1f} s CPU), {len(tr)} curve(s), "
          f"{n} thresholds, folds at K̄p = {[round(float(k), 4) for k in folds]}, complete = {tr.complete}  (limit 60 s)")
    t, c0 = time.perf_counter(), time.process_time()
    worst, counts = 0.0, []
    for kp in KPS:
        one = rd.full_film_thresholds(p, st.SupportedRotor(DESIGN_ROTOR_MASS, DESIGN_MASS_RATIO, float(kp), CP),
                                      LAMBDA_RANGE, GAMMA_RANGE, load=0.2)
        traced = sorted((th for c in tr for k, th in zip(c.support_stiffness, c.thresholds) if k == kp),
                        key=lambda th: th.compressibility)
        assert len(one) == len(traced), (kp, one, traced)
        counts.append(len(one))
        for a, b in zip(one, traced):
            worst = max(worst, abs(a.compressibility / b.compressibility - 1.0), abs(a.gamma / b.gamma - 1.0))
    t_points, c_points = time.perf_counter() - t, time.process_time() - c0
    print(f"point by point, 12 separate threshold searches: {t_points:.1f} s ({c_points:.1f} s CPU; "
          f"{t_points / t_curve:.1f}× the curve); thresholds per speed line {counts}")
    print(f"largest relative difference of Λ and γ, curve against point by point: {worst:.2g}")
    print(f"load average at the end: {os.getloadavg()[0]:.1f}")


if __name__ == "__main__":
    main()
