"""The film explorer: every control moves the figure, and its numbers are gbcore.theory.film's."""
from __future__ import annotations
import pytest
from tests.views.widgets.test_static import PNG, film_reference, numbers

pytest.importorskip("ipywidgets")
pytest.importorskip("matplotlib")

import matplotlib  # noqa: E402

matplotlib.use("Agg")

import ipywidgets as ipw  # noqa: E402
from gbcore.theory import film  # noqa: E402
from gbcore.views.widgets import Explorer  # noqa: E402
from gbcore.views.widgets.film import film_explorer  # noqa: E402


def check_moves(ex: Explorer, name: str, value):
    """Set one control; the figure must change and no message appear."""
    before_png, before_n = bytes(ex.image.value), ex.n_updates
    ex.controls[name].value = value
    assert ex.n_updates == before_n + 1, "changing a control must recompute once"
    assert ex.message == "", ex.message
    assert bytes(ex.image.value).startswith(PNG)
    assert bytes(ex.image.value) != before_png, f"the figure did not change when {name} moved"


def test_film_explorer_follows_every_control():
    ex = film_explorer()
    assert isinstance(ex, ipw.VBox) and bytes(ex.image.value).startswith(PNG)
    for setting in (dict(supply_pressure=2.0), dict(length_to_diameter=0.5), dict(feeding_parameter=2.5),
                    dict(eccentricity=0.4), dict(compressibility=3.0)):
        (name, value), = setting.items()
        check_moves(ex, name, value)
        v = ex.values()
        p, k, c = film_reference(v["supply_pressure"], v["length_to_diameter"], v["feeding_parameter"],
                                 v["eccentricity"], v["compressibility"])
        got = numbers(ex)
        lam = f"{v['compressibility']:.2f}"
        assert got[f"Kxx at Λ = {lam}, γ = 1"] == f"{k[0, 0]:.4f}"
        assert got[f"Kxy at Λ = {lam}, γ = 1"] == f"{k[0, 1]:.4f}"
        assert got[f"Cyy at Λ = {lam}, γ = 1"] == f"{c[1, 1]:.4f}"
        assert float(got["hydrostatic stiffness K(Λ = 0, ε0 → 0)"]) == pytest.approx(
            film.hydrostatic_stiffness(p), abs=6e-5)
        load = film.steady_state(p, v["compressibility"], v["eccentricity"]).load
        assert float(got[f"load W at Λ = {lam}"]) == pytest.approx(float(load), abs=6e-5)


def test_film_explorer_self_acting_bearing():
    ex = film_explorer(supply_pressure=1.0)
    assert numbers(ex)["hydrostatic stiffness K(Λ = 0, ε0 → 0)"] == "none (self-acting)"
    _, k, _ = film_reference(1.0, 1.0, 1.0, 0.1, 1.0)
    assert numbers(ex)["Kxx at Λ = 1.00, γ = 1"] == f"{k[0, 0]:.4f}"
