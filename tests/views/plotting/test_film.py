"""Chapter 3's film figures against their baselines (see tests/views/plotting/test_stability.py for the method)."""
from __future__ import annotations

import numpy as np
import pytest
from tests.views.plotting.test_stability import compare

pytest.importorskip("matplotlib")
pytest.importorskip("pytest_mpl")

import matplotlib  # noqa: E402

matplotlib.use("Agg")
from gbcore.views.plotting import film as pf  # noqa: E402


# --------------------------------------------------------------------------- chapter 3a: the film


def _coefficients(x):
    k = np.stack([np.stack([1 + 0.1 * x, 0.6 - 0.1 * x], -1), np.stack([-0.6 + 0.05 * x, 1 + 0.08 * x], -1)], -2)
    c = np.stack([np.stack([0.3 + 0.0 * x, -1.2 + 0.2 * x], -1), np.stack([1.2 - 0.2 * x, 0.25 + 0.0 * x], -1)], -2)
    return k, c


@compare
def test_load_curves():
    lam = np.linspace(0, 5, 26)
    return pf.plot_load_curves(lam, {"P̄s = 2, ε0 = 0.1": 0.3 + 0.02 * lam, "P̄s = 5, ε0 = 0.1": 0.5 + 0.01 * lam,
                                     "P̄s = 5, choked flow without √k": 0.45 + 0.01 * lam},
                               dashed=("P̄s = 5, choked flow without √k",))


@compare
def test_coefficients():
    x = np.linspace(0, 5, 21)
    k, c = _coefficients(x)
    return pf.plot_coefficients(x, k, c, "compressibility number Λ", "")


@compare
def test_frequency_dependence():
    g = np.linspace(0, 2, 21)
    return pf.plot_frequency_dependence(g, {"Λ = 5": _coefficients(g), "Λ = 10": _coefficients(2 * g)}, "")


@compare
def test_hydrostatic_stiffness():
    p = np.linspace(1, 12, 23)
    return pf.plot_hydrostatic_stiffness(p, {"clean theory": 0.25 * (p - 1) ** 0.8,
                                             "choked flow without √k": 0.22 * (p - 1) ** 0.8}, thesis_point=(5.0, 1.43))
