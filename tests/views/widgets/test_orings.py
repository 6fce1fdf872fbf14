"""The O-ring explorer: its reductions are gbcore.thesis.oring_tests', with and without noise."""
from __future__ import annotations

import numpy as np
import pytest
from tests.views.widgets.test_static import numbers
from tests.views.widgets.test_film import check_moves

pytest.importorskip("ipywidgets")
pytest.importorskip("matplotlib")

import matplotlib  # noqa: E402

matplotlib.use("Agg")
from gbcore.thesis import oring_tests as o  # noqa: E402
from gbcore.views.widgets.orings import oring_explorer  # noqa: E402


# --------------------------------------------------------------------------- O-ring test (chapter 5)

def test_oring_explorer_noise_free_reductions_equal_gbcore():
    ex = oring_explorer(noise=0.0)
    sup = o.support_at("nitrile 60")
    ap = o.THESIS_APPARATUS.with_weight(10.0, 0.915)
    fn = o.resonance_frequency(sup, ap.equivalent_mass())
    f = fn * np.linspace(0.6, 1.4, 15)
    red = o.reduce_resonance_curve(f, o.apparatus_response(f, sup, ap).amplitude_in, ap)
    got = numbers(ex)
    assert got["natural frequency fₙ (c/s)"] == f"{fn:.2f}"
    assert got["model k at fₙ (lbf/in)"] == f"{float(sup.stiffness(np.asarray(fn))):.0f}"
    assert got["k by eq. 5.1.3 (lbf/in)"] == f"{red.stiffness_lbf_in:.0f}"
    assert got["c by bandwidth, eq. 5.1.1 (lbf s/in)"] == f"{red.damping_bandwidth_lbf_s_in:.3f}"
    assert got["c by energy, eq. 5.1.2 (lbf s/in)"] == f"{red.damping_energy_lbf_s_in:.3f}"

    check_moves(ex, "loading_weight_lbf", 4.0)
    fn4 = o.resonance_frequency(sup, o.THESIS_APPARATUS.with_weight(4.0).equivalent_mass())
    assert numbers(ex)["natural frequency fₙ (c/s)"] == f"{fn4:.2f}"
    assert fn4 > fn                       # a lighter weight resonates higher


def test_oring_explorer_noise_and_reading_sets():
    ex = oring_explorer(noise=0.0)
    clean = numbers(ex)["c by bandwidth, eq. 5.1.1 (lbf s/in)"]
    check_moves(ex, "noise", 0.1)
    noisy = numbers(ex)["c by bandwidth, eq. 5.1.1 (lbf s/in)"]
    check_moves(ex, "seed", 3)
    assert noisy != clean and numbers(ex)["c by bandwidth, eq. 5.1.1 (lbf s/in)"] != noisy
    # the model's values at f_n do not depend on the readings
    assert numbers(ex)["model c at fₙ (lbf s/in)"] == f"{float(o.support_at('nitrile 60').damping(np.asarray(o.resonance_frequency(o.support_at('nitrile 60'), o.THESIS_APPARATUS.equivalent_mass())))):.3f}"


def test_oring_explorer_viton_has_no_clear_peak_message():
    """Viton's curve does not fall to half power below its peak (the thesis saw the same): a message, no numbers."""
    ex = oring_explorer()
    ex.controls["material"].value = "viton 60"
    assert "no clear peak" in ex.message
    assert numbers(ex)["c by energy, eq. 5.1.2 (lbf s/in)"] == "not reduced"
    with pytest.raises(o.ResonanceCurveError):
        v = ex.current
        o.reduce_resonance_curve(v.frequency_hz, v.readings_in, o.THESIS_APPARATUS)
