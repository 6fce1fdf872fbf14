"""Chapter 2's Reynolds figures against their baselines (see tests/views/plotting/test_stability.py for the method)."""
from __future__ import annotations

from types import SimpleNamespace as NS

import numpy as np
import pytest
from tests.views.plotting.test_stability import compare

pytest.importorskip("matplotlib")
pytest.importorskip("pytest_mpl")

import matplotlib  # noqa: E402

matplotlib.use("Agg")
from gbcore.views.plotting import reynolds as prey  # noqa: E402


# --------------------------------------------------------------------------- chapter 2: the full film


@compare
def test_reynolds_comparison():
    e = np.array([0.05, 0.1, 0.2, 0.3, 0.4, 0.5, 0.6])
    table = [NS(label=f"case {k}", eccentricity=e, load_full=(k + 1) * e, load_linearized=(k + 1) * e * (1 + s * e ** 2),
                load_gap_percent=100 * s * e ** 2, attitude_full_deg=70 - 20 * k - 30 * e,
                attitude_linearized_deg=70 - 20 * k - 25 * e) for k, s in enumerate((-0.5, 0.3, 1.2))]
    return prey.comparison(table)


@compare
def test_pressure_field():
    th = np.linspace(0, 2 * np.pi, 48, endpoint=False)
    z = np.linspace(0, 1, 12)
    p = 1 + 3 * (1 - z[None, :]) * (1 + 0.3 * np.cos(th[:, None] - 3))
    sol = NS(theta=th, zeta=z, pressure=p, bearing=NS(supply_pressure=5.0), compressibility=5.0, eccentricity=0.5)
    return prey.pressure_field(sol)
