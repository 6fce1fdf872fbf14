"""Chapter 5's O-ring figures against their baselines (see tests/views/plotting/test_stability.py for the method)."""
from __future__ import annotations

from types import SimpleNamespace as NS

import numpy as np
import pytest
from tests.views.plotting.test_stability import compare

pytest.importorskip("matplotlib")
pytest.importorskip("pytest_mpl")

import matplotlib  # noqa: E402

matplotlib.use("Agg")
from gbcore.views.plotting import orings as po  # noqa: E402


# --------------------------------------------------------------------------- chapter 5: O-rings


@compare
def test_resonance_curves():
    f = np.linspace(40, 300, 120)

    def response(fn, zeta):
        r = f / fn
        amp = 1e-4 / np.sqrt((1 - r ** 2) ** 2 + (2 * zeta * r) ** 2)
        return NS(frequency_hz=f, amplitude_in=amp, phase_rad=np.arctan2(2 * zeta * r, 1 - r ** 2))

    return po.plot_resonance_curves([("nitrile 60, 10 lbf", response(80, 0.1)), ("silicon 75, 3 lbf", response(130, 0.2))])


@compare
def test_frequency_trend():
    pts = [NS(material="nitrile 60", source="worked example", frequency_hz=80.0, stiffness_lbf_in=12774.0,
              damping_lbf_s_in=6.83),
           NS(material="silicon 75", source="table", frequency_hz=128.0, stiffness_lbf_in=5400.0, damping_lbf_s_in=0.83),
           NS(material="viton 60", source="section 6.3", frequency_hz=250.0, stiffness_lbf_in=None, damping_lbf_s_in=11.6)]

    class Law:
        def __init__(self, v, n):
            self.v, self.exponent = v, n

        def __call__(self, f):
            return self.v * (np.asarray(f) / 80.0) ** self.exponent

    return po.plot_frequency_trend(pts, (Law(12774.0, 0.44), Law(6.83, -0.34)))


@compare
def test_reduction_study():
    rng = np.random.default_rng(0)
    studies = [(name, NS(damping_bandwidth=b + 0.03 * rng.standard_normal(40), damping_energy=1 + 0.02 * rng.standard_normal(40),
                         true_damping_lbf_s_in=1.0)) for name, b in (("viscous", 1.0), ("rubber, fitted", 1.37))]
    return po.plot_reduction_study(studies)
