"""The explorers' views without widgets: they draw, refuse out-of-range inputs, and import no plotting library."""
from __future__ import annotations
import subprocess
import sys
import pytest

pytest.importorskip("ipywidgets")
pytest.importorskip("matplotlib")

import matplotlib  # noqa: E402

matplotlib.use("Agg")
from gbcore.views import explore  # noqa: E402


def test_plain_plotting_functions_draw_without_widgets():
    import matplotlib.pyplot as plt

    from gbcore.views.plotting import ausman as pa, film as pf, orings as po, rig as pr, stability as ps

    for draw, view in ((pf.plot_film_explorer, explore.film_view()),
                       (po.plot_oring_test, explore.oring_test_view(material="viton 60")),
                       (pa.plot_zones_explorer, explore.zones_view()),
                       (pr.plot_rig_explorer, explore.rig_view("rigid", 30.0)),
                       (ps.plot_stability_explorer, explore.stability_view(support_damping=10.0))):
        fig = draw(view)
        assert fig.axes and all(ax.has_data() for ax in fig.axes)
        plt.close(fig)


def test_views_refuse_out_of_range_inputs():
    with pytest.raises(ValueError, match="eccentricity ε0"):
        explore.film_view(eccentricity=0.95)
    with pytest.raises(ValueError, match="rotor_mass Q"):
        explore.stability_view(rotor_mass=1.0)
    with pytest.raises(ValueError, match="noise"):
        explore.oring_test_view(noise=0.9)
    with pytest.raises(ValueError, match="gauge_psi"):
        explore.rig_view(gauge_psi=5.0)
    with pytest.raises(ValueError, match="inertia_ratio"):
        explore.zones_view(inertia_ratio=0.0)


def test_summary_round_trip_and_no_negative_zero():
    v = explore.film_view(eccentricity=0.05, compressibility=0.1)
    parsed = explore.parse_summary(v.summary())
    assert list(parsed) == list(v.key_numbers())
    assert not any(val.startswith("-0.0000") for val in parsed.values())


def test_explore_imports_neither_matplotlib_nor_ipywidgets():
    code = ("import sys, gbcore.views.explore; "
            "print('matplotlib' in sys.modules, 'ipywidgets' in sys.modules)")
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True).stdout
    assert out.split() == ["False", "False"]
