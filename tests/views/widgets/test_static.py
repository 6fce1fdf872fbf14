"""The precomputed explorers of the static book: every state held is gbcore's, and its figure the one savefig draws."""
from __future__ import annotations

import html
import re

import numpy as np
import pytest

pytest.importorskip("ipywidgets")
pytest.importorskip("matplotlib")

import matplotlib  # noqa: E402

matplotlib.use("Agg")

import ipywidgets as ipw  # noqa: E402

from gbcore.theory import ausman as a  # noqa: E402
from gbcore.views import explore  # noqa: E402
from gbcore.theory import film  # noqa: E402
from gbcore.views.widgets import Explorer  # noqa: E402
from gbcore.views.widgets.ausman import zones_explorer  # noqa: E402
from gbcore.views.widgets.film import film_explorer  # noqa: E402
from gbcore.views.widgets.orings import oring_explorer  # noqa: E402
from gbcore.views.widgets.rig import rig_explorer  # noqa: E402
from gbcore.views.widgets.stability import stability_explorer  # noqa: E402

PNG = b"\x89PNG\r\n\x1a\n"


def numbers(ex: Explorer) -> dict:
    return explore.parse_summary(ex.summary)


# --------------------------------------------------------------------------- gas film (chapter 3a)

def film_reference(ps, ld, fp, eps, lam):
    p = film.FilmParameters(ps, ld, fp, "orifice", 1.5, 1.0, increments=10)
    k, c = film.dynamic_coefficients(p, lam, eps, 1.0)
    return p, np.asarray(k), np.asarray(c)
from gbcore.views.plotting import film as film_plot  # noqa: E402
from gbcore.views.widgets import Axis, StaticExplorer  # noqa: E402
from gbcore.views.widgets import ausman as w_ausman, film as w_film, orings as w_orings  # noqa: E402
from gbcore.views.widgets import rig as w_rig, stability as w_stability  # noqa: E402

LIVE_ENV = ("GBCORE_EXPLORERS", "VOILA_SERVER_URL", "VOILA_BASE_URL", "VOILA_REQUEST_URL", "VOILA_KERNEL_ID",
            "JPY_SESSION_NAME", "JPY_PARENT_PID")


@pytest.fixture
def no_reader(monkeypatch):
    """A kernel as nbconvert, Jupyter Book or nbval start it: none of the variables a server sets."""
    for name in LIVE_ENV:
        monkeypatch.delenv(name, raising=False)
    return monkeypatch


SMALL_FILM = (Axis("supply_pressure", "supply pressure P̄s", (2.0, 5.0), ".1f"),
              Axis("eccentricity", "eccentricity ε₀", (0.1, 0.3, 0.5), ".2f"))


def stacks_and_links(ex: StaticExplorer):
    """Every Stack of the explorer with its depth, and {id(stack): control} from the links."""
    out, todo = [], [(ex.stack, 0)]
    while todo:
        node, depth = todo.pop()
        if isinstance(node, ipw.Stack):
            out.append((node, depth))
            todo += [(c, depth + 1) for c in node.children]
    linked = {}
    for link in ex.links:
        (src, src_attr), (dst, dst_attr) = link.source, link.target
        assert (src_attr, dst_attr) == ("index", "selected_index")
        linked[id(dst)] = src
    return out, linked


def test_static_explorer_holds_gbcore_state_for_every_setting(no_reader):
    ex = StaticExplorer(SMALL_FILM, explore.film_view, film_plot.plot_film_explorer, "film",
                        fixed={"length_to_diameter": 1.0, "feeding_parameter": 1.0, "compressibility": 1.0},
                        start={"supply_pressure": 5.0, "eccentricity": 0.3})
    assert ex.n_states == 6 and "gbcore-explorer" in ex._dom_classes
    assert "This page holds 6 precomputed states" in ex.note.value and "make live" in ex.note.value
    ps_ctl, eps_ctl = ex.controls["supply_pressure"], ex.controls["eccentricity"]
    assert isinstance(ps_ctl, ipw.SelectionSlider) and ps_ctl.options == (("2.0", 0), ("5.0", 1))
    assert (ps_ctl.index, eps_ctl.index) == (1, 1)
    # every Stack is linked (in the browser) to the control of its depth, and opens on the control's index
    stacks, linked = stacks_and_links(ex)
    assert len(stacks) == 1 + 2 and len(linked) == 3
    for stack, depth in stacks:
        control = (ps_ctl, eps_ctl)[depth]
        assert linked[id(stack)] is control and stack.selected_index == control.index
    pngs = set()
    for ps in (2.0, 5.0):
        for eps in (0.1, 0.3, 0.5):
            leaf = ex.leaf_of(supply_pressure=ps, eccentricity=eps)
            status, image, numbers = leaf.children
            assert numbers.value.startswith("<pre class='gbcore-numbers'>")
            got = explore.parse_summary(html.unescape(re.sub("<[^>]+>", "", numbers.value)))
            _, k, c = film_reference(ps, 1.0, 1.0, eps, 1.0)
            assert got["Kxx at Λ = 1.00, γ = 1"] == f"{k[0, 0]:.4f}"
            assert got["Cyx at Λ = 1.00, γ = 1"] == f"{c[1, 0]:.4f}"
            assert "gbcore-numbers" in numbers._dom_classes and status.value == ""
            assert bytes(image.value).startswith(PNG)
            pngs.add(bytes(image.value))
    assert len(pngs) == 6, "two settings share a figure"
    # what the controls select is the state of their values
    eps_ctl.index = 2
    assert ex.shown().values["eccentricity"] == 0.5 and ex.summary == explore.film_view(
        supply_pressure=5.0, eccentricity=0.5).summary()


def test_static_state_without_solution_is_a_message(no_reader):
    axes = (Axis("compressibility", "operating Λ", (0.2,), ".1f"),)      # below the self-acting map's window
    ex = StaticExplorer(axes, explore.stability_view, lambda v: None, fixed={"supply_pressure": 1.0},
                        start={"compressibility": 0.2})
    bad = ex.states[(0,)]
    assert bad.png == b"" and bad.summary == "" and "No solution for this setting" in bad.message
    status, image, numbers = ex.leaf_of(compressibility=0.2).children
    assert "gbcore-message" in status.value and numbers.value == ""


def test_static_explorer_refuses_a_start_it_does_not_hold():
    with pytest.raises(ValueError, match="not among the precomputed values"):
        StaticExplorer(SMALL_FILM, explore.film_view, film_plot.plot_film_explorer, start={"supply_pressure": 3.0})
    with pytest.raises(ValueError, match="both fixed and on an axis"):
        StaticExplorer(SMALL_FILM, explore.film_view, film_plot.plot_film_explorer, fixed={"eccentricity": 0.2})


#: each chapter's live explorer, the static page's axes, and the keywords the live one opens with
PAGES = ((film_explorer, w_film.STATIC_AXES), (stability_explorer, w_stability.STATIC_AXES),
         (oring_explorer, w_orings.STATIC_AXES), (rig_explorer, w_rig.static_axes()),
         (zones_explorer, w_ausman.static_axes()))


@pytest.mark.parametrize("make,axes", PAGES, ids=lambda x: getattr(x, "__name__", ""))
def test_static_axes_hold_the_opening_setting(make, axes):
    """Each static page has two axes among the live explorer's controls, and opens on the live one's setting."""
    live = make()
    assert len(axes) >= 2
    opening = live.values()
    for a in axes:
        assert a.keyword in live.controls, a.keyword
        a.index(opening[a.keyword])          # a ValueError if the page cannot open where the live one does
        assert len(a.values) >= 4


def test_state_png_is_the_figure_savefig_draws(no_reader):
    """quantised_png draws a figure once on an Agg canvas: the palette PNG of exactly the pixels of ``savefig``."""
    import io

    from PIL import Image

    from gbcore.views.widgets import STATIC_DPI, figure_png, palette_png, quantised_png

    import matplotlib.pyplot as plt

    open_before = set(plt.get_fignums())     # what other tests of this process left open is not this test's
    view = explore.film_view(supply_pressure=2.0, eccentricity=0.3)
    png = quantised_png(film_plot.plot_film_explorer(view))
    reference = Image.open(io.BytesIO(figure_png(film_plot.plot_film_explorer(view), dpi=STATIC_DPI))).convert("RGB")
    got = Image.open(io.BytesIO(png))
    assert got.mode == "P" and got.size == reference.size
    assert png == palette_png(reference), "not the pixels savefig draws"
    assert set(plt.get_fignums()) == open_before, "a figure was left open"


def test_shared_renderer_keeps_nothing_of_the_last_figure(no_reader):
    """Figures of one size share a renderer: each is still the pixels savefig draws, whatever was drawn before it."""
    import io

    from PIL import Image

    from gbcore.views.widgets import STATIC_DPI, figure_png, palette_png, quantised_png

    views = [explore.film_view(supply_pressure=2.0, eccentricity=0.3),
             explore.film_view(supply_pressure=8.0, eccentricity=0.7, length_to_diameter=0.5)]
    pngs = [quantised_png(film_plot.plot_film_explorer(v)) for v in views + views[::-1]]
    assert pngs[0] != pngs[1], "the two settings draw the same figure: the test shows nothing"
    assert pngs[:2] == pngs[:1:-1], "a figure drawn after another is not the same pixels"
    for v, png in zip(views, pngs):
        reference = Image.open(io.BytesIO(figure_png(film_plot.plot_film_explorer(v), dpi=STATIC_DPI)))
        assert png == palette_png(reference.convert("RGB")), "not the pixels savefig draws"
