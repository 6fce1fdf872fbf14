"""The stability explorer: its threshold and operating point are gbcore.theory.stability's."""
from __future__ import annotations
import pytest
from tests.views.widgets.test_film import check_moves
from tests.views.widgets.test_static import numbers

pytest.importorskip("ipywidgets")
pytest.importorskip("matplotlib")

import matplotlib  # noqa: E402

matplotlib.use("Agg")
from gbcore.theory import stability as st  # noqa: E402
from gbcore.thesis import maps as ds  # noqa: E402
from gbcore.thesis.cases import design_groups  # noqa: E402
from gbcore.views.widgets.stability import stability_explorer  # noqa: E402


# --------------------------------------------------------------------------- stability map (chapter 3b)

def first_onset(ps, cp, mb, q, kp):
    lf = design_groups(ps).loaded_film()
    found = st.thresholds(lf, st.SupportedRotor(q, mb, kp, cp), ds.lambda_window(ps), (0.02, 1.5))
    return next((t for t in found if t.kind == "onset"), None), found, lf


def test_stability_explorer_threshold_and_operating_point():
    ex = stability_explorer()
    got = numbers(ex)
    t, found, lf = first_onset(5.0, 1.0, 0.1, 524.9, 1.0)
    assert got["threshold Λ at K̄p = 1"] == f"{t.compressibility:.4f}"
    assert got["threshold γ at K̄p = 1"] == f"{t.gamma:.4f}"
    assert got["threshold mode at K̄p = 1"].startswith(t.mode)
    # the operating point Λ = 2 is above the onset at 1.23 and below the cessation (none): unstable
    assert t.compressibility < 2.0
    assert got["operating point (K̄p = 1, Λ = 2.000)"] == ("stable" if st.is_stable(
        lf, st.SupportedRotor(524.9, 0.1, 1.0, 1.0), 2.0) else "UNSTABLE") == "UNSTABLE"
    sw = st.synchronous_whirl_speeds(lf, st.SupportedRotor(524.9, 0.1, 1.0, 0.0), (0.1, 40.0), n=60)
    assert got["2 × upper synchronous Λ at K̄p = 1"] == f"{2 * sw['upper']:.4f}"

    # new support damping and rotor mass: a new map, a new threshold
    check_moves(ex, "support_damping", 10.0)
    check_moves(ex, "rotor_mass", 1000.0)
    check_moves(ex, "support_stiffness", 10.0)
    t, _, _ = first_onset(5.0, 10.0, 0.1, 1000.0, 10.0)
    got = numbers(ex)
    expect = f"{t.compressibility:.4f}" if t else "none (stable for 0.1 <= Λ <= 10)"
    assert got["threshold Λ at K̄p = 10"] == expect


def test_stability_explorer_mass_ratio_and_pressure():
    ex = stability_explorer(support_damping=0.1)
    check_moves(ex, "mass_ratio", 0.2)
    check_moves(ex, "supply_pressure", 2.0)
    t, _, _ = first_onset(2.0, 0.1, 0.2, 524.9, 1.0)
    assert numbers(ex)["threshold Λ at K̄p = 1"] == f"{t.compressibility:.4f}"


def test_stability_explorer_out_of_window_gives_a_message():
    """The self-acting map starts at Λ = 0.3: an operating Λ below it has no solution, said in the widget."""
    ex = stability_explorer(supply_pressure=1.0, compressibility=2.0)
    ex.controls["compressibility"].value = 0.3
    assert ex.message == ""
    # below the window: the view refuses, the explorer shows the reason, no exception escapes
    ex.controls["compressibility"].min = 0.1
    ex.controls["compressibility"].value = 0.2
    assert ex.current is None
    assert "No solution for this setting" in ex.message and "compressibility Λ" in ex.message
    assert "gbcore-message" in ex.status.value and ex.numbers.value == ""
    ex.controls["compressibility"].value = 2.0
    assert ex.message == "" and ex.current is not None
