"""Appendix II's figures against their baselines (see tests/views/plotting/test_stability.py for the method)."""
from __future__ import annotations

import numpy as np
import pytest
from tests.views.plotting.test_stability import compare

pytest.importorskip("matplotlib")
pytest.importorskip("pytest_mpl")

import matplotlib  # noqa: E402

matplotlib.use("Agg")
from gbcore.views.plotting import ausman as pa  # noqa: E402


# --------------------------------------------------------------------------- Appendix II and chapter 7


@compare
def test_ausman_locus():
    return pa.plot_locus(load_parameters=(0.1, 0.4), h_values=np.geomspace(0.05, 50, 60))


@compare
def test_zone_boundaries():
    taus = np.geomspace(0.004, 0.2, 12)

    class Map:
        stiffness = taus
        h_range = (0.2, 16.0)
        stable_everywhere = np.array([[False] * 10 + [True] * 2])

        def boundaries(self, i):
            return 0.5 + 0 * taus, 6 - 10 * taus, 3.8 + 5 * taus, np.minimum(10.3 + 0 * taus, 15)

    return pa.plot_zone_boundaries([("ν′ = 0.03", Map(), 0)])
