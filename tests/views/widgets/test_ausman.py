"""The Appendix II explorer: its zone ends are gbcore.theory.ausman's."""
from __future__ import annotations
import pytest
from tests.views.widgets.test_film import check_moves
from tests.views.widgets.test_static import numbers

pytest.importorskip("ipywidgets")
pytest.importorskip("matplotlib")

import matplotlib  # noqa: E402

matplotlib.use("Agg")

from gbcore.theory import ausman as a  # noqa: E402
from gbcore.views.widgets.ausman import zones_explorer  # noqa: E402
from gbcore.thesis import appendix2 as a2


# --------------------------------------------------------------------------- Appendix II

def test_zones_explorer_zone_ends_equal_gbcore_ausman():
    ex = zones_explorer()
    base = a2.fig4_system()
    lower, upper = a.classify_zones(a.whirl_zones(base))
    got = numbers(ex)
    assert got["lower (rotor-mode) zone onset H"] == f"{lower.onset:.4f}"
    assert got["upper (bearing-mode) zone cessation H"] == f"{upper.cessation:.4f}"
    for name, value in (("stiffness", 0.3), ("damping", 0.01), ("inertia_ratio", 0.05)):
        check_moves(ex, name, value)
    v = ex.values()
    lower, upper = a.classify_zones(a.whirl_zones(base.with_(stiffness=v["stiffness"], damping=v["damping"],
                                                             mass_ratio=v["inertia_ratio"])))
    got = numbers(ex)
    for z, key in ((lower, "lower (rotor-mode) zone onset H"), (upper, "upper (bearing-mode) zone onset H")):
        assert got[key] == ("no zone" if z is None else "below 0.2" if z.onset is None else f"{z.onset:.4f}")
