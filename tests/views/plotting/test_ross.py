"""The ROSS cross-check figure against its baseline (see tests/views/plotting/test_stability.py for the method)."""
from __future__ import annotations

from types import SimpleNamespace as NS
import pytest
from tests.views.plotting.test_stability import _map, compare

pytest.importorskip("matplotlib")
pytest.importorskip("pytest_mpl")

import matplotlib  # noqa: E402

matplotlib.use("Agg")
from gbcore.views.plotting import ross as pross  # noqa: E402


# --------------------------------------------------------------------------- chapter 3c: ROSS


@compare
def test_keyed_thresholds():
    m = _map()[10.0]
    pts = [NS(kind="onset", support_stiffness=k, compressibility=1.2, gamma=0.3) for k in (10.0, 30.0, 100.0)] + \
          [NS(kind="cessation", support_stiffness=k, compressibility=2.4, gamma=0.2) for k in (10.0, 30.0, 100.0)]
    return pross.plot_keyed_thresholds(m, {"keyed to speed (exact)": pts},
                                       [(2.0, NS(compressibility=3.1, gamma=0.11)), (30.0, NS(compressibility=1.0, gamma=0.48))])
