"""Benchmark: one recomputation of each explorer (view + figure + PNG), cold and warm caches (one core).

Run from the repository root::

    .venv/bin/python benchmarks/bench_widgets.py

For each explorer of :mod:`gbcore.views.widgets` the time from a control's change to the new figure and
numbers, measured as the explorer itself measures it (``Explorer.elapsed_s``): first a setting never
computed before (cold: e.g. a new stability map is traced), then the same setting again (warm: only
what is not cached is recomputed).  This is what decides which sliders update only on release and
when the busy indicator (shown after 1 s) appears; no test depends on these times.
"""
from __future__ import annotations

import os

os.environ.setdefault("OMP_NUM_THREADS", "1")
os.environ.setdefault("MPLBACKEND", "Agg")
os.environ["GBCORE_CACHE"] = "off"                    # time the computations, not the results cache

from gbcore.views.widgets.ausman import zones_explorer  # noqa: E402
from gbcore.views.widgets.film import film_explorer  # noqa: E402
from gbcore.views.widgets.orings import oring_explorer  # noqa: E402
from gbcore.views.widgets.rig import rig_explorer  # noqa: E402
from gbcore.views.widgets.stability import stability_explorer  # noqa: E402

CASES = (
    ("gas film (ch. 3)", film_explorer, "supply_pressure", 7.0, 5.0),
    ("stability map (ch. 3): new C̄p", stability_explorer, "support_damping", 10.0, 1.0),
    ("stability map (ch. 3): operating point only", stability_explorer, "support_stiffness", 10.0, 1.0),
    ("O-ring test (ch. 5)", oring_explorer, "loading_weight_lbf", 4.0, 10.0),
    ("rig threshold (ch. 6): new support", rig_explorer, "material", "viton 60", "nitrile 60"),
    ("Appendix II zones: new damping", zones_explorer, "damping", 0.01, None),
)


def main() -> None:
    print(f"{'explorer, control changed':<48} {'first build':>11} {'cold':>8} {'warm':>8}")
    for label, make, name, value, back in CASES:
        ex = make()
        first = ex.elapsed_s
        back = ex.controls[name].value if back is None else back
        ex.controls[name].value = value
        cold = ex.elapsed_s
        ex.controls[name].value = back
        ex.controls[name].value = value
        warm = ex.elapsed_s
        print(f"{label:<48} {first:>10.2f}s {cold:>7.2f}s {warm:>7.2f}s")


if __name__ == "__main__":
    main()
