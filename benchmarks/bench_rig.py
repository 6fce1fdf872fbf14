"""Benchmark: the Fig. 6.3.1 sweep and one design-calculator run (one core, cold caches).

Run from the repository root::

    .venv/bin/python benchmarks/bench_rig.py

Times, with every cache of :mod:`gbcore.thesis.rig` and :mod:`gbcore.model.analysis` cleared
before each repeat: the full Fig. 6.3.1 sweep (6 supports × 11 supply pressures,
30-80 psig, reference theory, with the synchronous speeds), and
:func:`gbcore.analyse` of :meth:`gbcore.Bearing.from_toml` on ``examples/rig.toml`` and
``examples/turbocharger.toml``.  The notebook budget is well under 60 s.
"""
from __future__ import annotations

import os
import time

os.environ.setdefault("OMP_NUM_THREADS", "1")
os.environ["GBCORE_CACHE"] = "off"                    # time the computations, not the results cache

import numpy as np  # noqa: E402

import gbcore  # noqa: E402
from gbcore.model import analysis  # noqa: E402
from gbcore.thesis import rig  # noqa: E402


def _clear():
    for f in (rig._threshold_cached, rig._sync_cached, analysis._film_and_grid):
        f.cache_clear()


def best_s(fn, repeat: int = 3) -> float:
    best = float("inf")
    for _ in range(repeat):
        _clear()
        t0 = time.perf_counter()
        fn()
        best = min(best, time.perf_counter() - t0)
    return best


def main() -> None:
    pressures = np.arange(30.0, 80.1, 5.0)

    def sweep():
        for s in rig.FIG_631_SUPPORTS:
            rig.threshold_curve(s, pressures)

    rows = [("Fig. 6.3.1 sweep, 6 supports x 11 pressures", best_s(sweep)),
            ("gbcore.analyse(examples/rig.toml)",
             best_s(lambda: gbcore.analyse(gbcore.Bearing.from_toml("examples/rig.toml")))),
            ("gbcore.analyse(examples/turbocharger.toml)",
             best_s(lambda: gbcore.analyse(gbcore.Bearing.from_toml("examples/turbocharger.toml"))))]
    for name, t in rows:
        print(f"{name:<48} {t:8.2f} s")


if __name__ == "__main__":
    main()
