"""The rig explorer: its threshold is gbcore.thesis.rig's."""
from __future__ import annotations
import pytest
from tests.views.widgets.test_film import check_moves
from tests.views.widgets.test_static import numbers

pytest.importorskip("ipywidgets")
pytest.importorskip("matplotlib")

import matplotlib  # noqa: E402

matplotlib.use("Agg")
from gbcore.thesis import rig  # noqa: E402
from gbcore.views.widgets.rig import rig_explorer  # noqa: E402


# --------------------------------------------------------------------------- rig (chapter 6)

def test_rig_explorer_threshold_equals_gbcore_rig():
    ex = rig_explorer()
    t = rig.threshold_at(rig.support("nitrile 60"), 60.0)
    assert numbers(ex)["threshold speed at 60 psig (rpm)"] == f"{t.speed_rpm:.0f}"
    check_moves(ex, "gauge_psi", 40.0)
    t = rig.threshold_at(rig.support("nitrile 60"), 40.0)
    assert numbers(ex)["threshold speed at 40 psig (rpm)"] == f"{t.speed_rpm:.0f}"
    check_moves(ex, "material", "viton 60")
    t = rig.threshold_at(rig.support("viton 60"), 40.0)
    assert numbers(ex)["threshold speed at 40 psig (rpm)"] == f"{t.speed_rpm:.0f}"
    check_moves(ex, "values", "computed")
    t = rig.threshold_at(rig.support("viton 60", "computed"), 40.0)
    assert numbers(ex)["whirl frequency at 40 psig (Hz)"] == f"{t.whirl_frequency_hz:.1f}"
