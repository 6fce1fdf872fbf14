"""The rig's figures (chapters 4-6) against their baselines (see tests/views/plotting/test_stability.py for the method)."""
from __future__ import annotations

from types import SimpleNamespace as NS

import numpy as np
import pytest
from tests.views.plotting.test_stability import compare

pytest.importorskip("matplotlib")
pytest.importorskip("pytest_mpl")

import matplotlib  # noqa: E402

matplotlib.use("Agg")
from gbcore.views.plotting import rig as pr  # noqa: E402


# --------------------------------------------------------------------------- chapters 4 and 6, the design page


def _thresholds(name, scale):
    p = np.arange(30.0, 81.0, 10.0)
    return [NS(gauge_psi=x, speed_rpm=scale * (20000 + 500 * x), synchronous_rpm={"lower": 7000 + 30 * x}) for x in p]


@compare
def test_film_stiffness():
    p = np.arange(30.0, 81.0, 10.0)
    return pr.plot_film_stiffness(p, {cd: cd * 600 * p for cd in (1.0, 0.8, 0.6)})


@compare
def test_threshold_speeds():
    curves = {"silicon 75": _thresholds("silicon 75", 1.3), "rigid (Araldite)": _thresholds("rigid", 0.8)}
    return pr.plot_threshold_speeds(curves, thesis_points=[(45.0, 40000.0, "thesis")],
                                    bounds=[(45.0, 42500.0, "measured: stable")],
                                    dashed={"viton 60, another model": _thresholds("viton", 1.1)})


@compare
def test_turbine_balance():
    n = np.linspace(1000, 190000, 50)
    return pr.plot_turbine_balance(n, {"η = 1": 1e-6 * n * (190000 - n), "η = 0.25": 0.25e-6 * n * (190000 - n)},
                                   1e-9 * n ** 2, marks=[(42500, "42,500 rpm")])


@compare
def test_design_sweep():
    x = np.array([0.5, 2.0, 10.0, 50.0, 200.0])
    results = [NS(thresholds=[NS(kind="onset", speed_rpm=s)], search_rpm=(1000.0, 100000.0), first_onset_rpm=s,
                  synchronous_rpm={"lower": 8400.0}) for s in (20700.0, 21900.0, 28500.0, 35100.0, 25500.0)]
    results.append(NS(thresholds=[], search_rpm=(1000.0, 100000.0), first_onset_rpm=None, synchronous_rpm={"lower": 8500.0}))
    return pr.plot_design_sweep(np.append(x, 500.0), results, "support damping per bearing, lbf s/in",
                                operating_rpm=30000.0, logx=True)
