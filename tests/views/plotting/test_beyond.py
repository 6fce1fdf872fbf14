"""The figures beyond the thesis against their baselines (see tests/views/plotting/test_stability.py for the method)."""
from __future__ import annotations

from types import SimpleNamespace as NS

import numpy as np
import pytest
from tests.views.plotting.test_stability import compare

pytest.importorskip("matplotlib")
pytest.importorskip("pytest_mpl")

import matplotlib  # noqa: E402

matplotlib.use("Agg")
from gbcore.views.plotting import beyond as pb  # noqa: E402


@compare
def test_error_map():
    e = np.array([0.05, 0.1, 0.2, 0.3])
    sweeps = [NS(label=f"bearing {k}", lambda_full=0.9 + e, eccentricity_full=e, eccentricity_linearized=e * 0.98,
                 lambda_linearized=(0.9 + e) * (1 + k * e ** 2 + e ** 2), gap_percent=100 * (k * e ** 2 + e ** 2))
              for k in (1, 2)]
    return pb.error_map(sweeps, [NS(eccentricity_full=0.2, percent=5.0), NS(eccentricity_full=0.15, percent=5.0)])


@compare
def test_growth_against_speed():
    lam = np.linspace(0.75, 1.25, 6)
    curve = NS(compressibility=lam, growth_per_period=0.1 * (lam - 0.975), grid=(48, 12))
    orbits = [NS(compressibility=0.82, growth_per_period=-0.029), NS(compressibility=1.14, growth_per_period=0.032)]
    return pb.growth_against_speed(curve, orbits, linearized_threshold=0.979, full_threshold=0.975)
