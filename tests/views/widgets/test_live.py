"""The explorers, driven headlessly the way a reader drives them: set a control, read the figure and the numbers.

Every expected number is recomputed here from the gbcore function that owns
it (not from gbcore.views.explore), so a widget wired to the wrong parameter, or
printing a stale value, fails.
"""
from __future__ import annotations

import html
import os
import re
import subprocess
import sys
import time

import numpy as np
import pytest

pytest.importorskip("ipywidgets")
pytest.importorskip("matplotlib")

import matplotlib  # noqa: E402

matplotlib.use("Agg")

import ipywidgets as ipw  # noqa: E402

from gbcore.theory import ausman as a  # noqa: E402
from gbcore.views import explore  # noqa: E402
from gbcore.theory import film, stability as st  # noqa: E402
from gbcore.thesis import oring_tests as o, rig  # noqa: E402
from gbcore.thesis import maps as ds  # noqa: E402
from gbcore.thesis.cases import design_groups  # noqa: E402
from gbcore.views.widgets import BUSY_AFTER_S, Explorer  # noqa: E402
from gbcore.views.widgets.ausman import zones_explorer  # noqa: E402
from gbcore.views.widgets.film import film_explorer  # noqa: E402
from gbcore.views.widgets.orings import oring_explorer  # noqa: E402
from gbcore.views.widgets.rig import rig_explorer  # noqa: E402
from gbcore.views.widgets.stability import stability_explorer  # noqa: E402
from gbcore.thesis import appendix2 as a2

PNG = b"\x89PNG\r\n\x1a\n"


def numbers(ex: Explorer) -> dict:
    return explore.parse_summary(ex.summary)


def sliders(ex: Explorer):
    return [c for c in ex.controls.values() if isinstance(c, (ipw.FloatSlider, ipw.FloatLogSlider,
                                                               ipw.IntSlider, ipw.SelectionSlider))]


def check_moves(ex: Explorer, name: str, value):
    """Set one control; the figure must change and no message appear."""
    before_png, before_n = bytes(ex.image.value), ex.n_updates
    ex.controls[name].value = value
    assert ex.n_updates == before_n + 1, "changing a control must recompute once"
    assert ex.message == "", ex.message
    assert bytes(ex.image.value).startswith(PNG)
    assert bytes(ex.image.value) != before_png, f"the figure did not change when {name} moved"


# --------------------------------------------------------------------------- gas film (chapter 3a)

def film_reference(ps, ld, fp, eps, lam):
    p = film.FilmParameters(ps, ld, fp, "orifice", 1.5, 1.0, increments=10)
    k, c = film.dynamic_coefficients(p, lam, eps, 1.0)
    return p, np.asarray(k), np.asarray(c)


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


# --------------------------------------------------------------------------- stability map (chapter 3b)

def first_onset(ps, cp, mb, q, kp):
    lf = design_groups(ps).loaded_film()
    found = st.thresholds(lf, st.SupportedRotor(q, mb, kp, cp), ds.lambda_window(ps), (0.02, 1.5))
    return next((t for t in found if t.kind == "onset"), None), found, lf


def test_stability_explorer_threshold_and_operating_point():
    ex = stability_explorer()
    got = numbers(ex)
    t, found, lf = first_onset(5.0, 1.0, 0.1, 524.9, 1.0)
    assert got["threshold Λ at K̄p = 1"] == f"{t.compressibility:.4f}"
    assert got["threshold γ at K̄p = 1"] == f"{t.gamma:.4f}"
    assert got["threshold mode at K̄p = 1"].startswith(t.mode)
    # the operating point Λ = 2 is above the onset at 1.23 and below the cessation (none): unstable
    assert t.compressibility < 2.0
    assert got["operating point (K̄p = 1, Λ = 2.000)"] == ("stable" if st.is_stable(
        lf, st.SupportedRotor(524.9, 0.1, 1.0, 1.0), 2.0) else "UNSTABLE") == "UNSTABLE"
    sw = st.synchronous_whirl_speeds(lf, st.SupportedRotor(524.9, 0.1, 1.0, 0.0), (0.1, 40.0), n=60)
    assert got["2 × upper synchronous Λ at K̄p = 1"] == f"{2 * sw['upper']:.4f}"

    # new support damping and rotor mass: a new map, a new threshold
    check_moves(ex, "support_damping", 10.0)
    check_moves(ex, "rotor_mass", 1000.0)
    check_moves(ex, "support_stiffness", 10.0)
    t, _, _ = first_onset(5.0, 10.0, 0.1, 1000.0, 10.0)
    got = numbers(ex)
    expect = f"{t.compressibility:.4f}" if t else "none (stable for 0.1 <= Λ <= 10)"
    assert got["threshold Λ at K̄p = 10"] == expect


def test_stability_explorer_mass_ratio_and_pressure():
    ex = stability_explorer(support_damping=0.1)
    check_moves(ex, "mass_ratio", 0.2)
    check_moves(ex, "supply_pressure", 2.0)
    t, _, _ = first_onset(2.0, 0.1, 0.2, 524.9, 1.0)
    assert numbers(ex)["threshold Λ at K̄p = 1"] == f"{t.compressibility:.4f}"


def test_stability_explorer_out_of_window_gives_a_message():
    """The self-acting map starts at Λ = 0.3: an operating Λ below it has no solution, said in the widget."""
    ex = stability_explorer(supply_pressure=1.0, compressibility=2.0)
    ex.controls["compressibility"].value = 0.3
    assert ex.message == ""
    # below the window: the view refuses, the explorer shows the reason, no exception escapes
    ex.controls["compressibility"].min = 0.1
    ex.controls["compressibility"].value = 0.2
    assert ex.current is None
    assert "No solution for this setting" in ex.message and "compressibility Λ" in ex.message
    assert "gbcore-message" in ex.status.value and ex.numbers.value == ""
    ex.controls["compressibility"].value = 2.0
    assert ex.message == "" and ex.current is not None


# --------------------------------------------------------------------------- O-ring test (chapter 5)

def test_oring_explorer_noise_free_reductions_equal_gbcore():
    ex = oring_explorer(noise=0.0)
    sup = o.support_at("nitrile 60")
    ap = o.THESIS_APPARATUS.with_weight(10.0, 0.915)
    fn = o.resonance_frequency(sup, ap.equivalent_mass())
    f = fn * np.linspace(0.6, 1.4, 15)
    red = o.reduce_resonance_curve(f, o.apparatus_response(f, sup, ap).amplitude_in, ap)
    got = numbers(ex)
    assert got["natural frequency fₙ (c/s)"] == f"{fn:.2f}"
    assert got["model k at fₙ (lbf/in)"] == f"{float(sup.stiffness(np.asarray(fn))):.0f}"
    assert got["k by eq. 5.1.3 (lbf/in)"] == f"{red.stiffness_lbf_in:.0f}"
    assert got["c by bandwidth, eq. 5.1.1 (lbf s/in)"] == f"{red.damping_bandwidth_lbf_s_in:.3f}"
    assert got["c by energy, eq. 5.1.2 (lbf s/in)"] == f"{red.damping_energy_lbf_s_in:.3f}"

    check_moves(ex, "loading_weight_lbf", 4.0)
    fn4 = o.resonance_frequency(sup, o.THESIS_APPARATUS.with_weight(4.0).equivalent_mass())
    assert numbers(ex)["natural frequency fₙ (c/s)"] == f"{fn4:.2f}"
    assert fn4 > fn                       # a lighter weight resonates higher


def test_oring_explorer_noise_and_reading_sets():
    ex = oring_explorer(noise=0.0)
    clean = numbers(ex)["c by bandwidth, eq. 5.1.1 (lbf s/in)"]
    check_moves(ex, "noise", 0.1)
    noisy = numbers(ex)["c by bandwidth, eq. 5.1.1 (lbf s/in)"]
    check_moves(ex, "seed", 3)
    assert noisy != clean and numbers(ex)["c by bandwidth, eq. 5.1.1 (lbf s/in)"] != noisy
    # the model's values at f_n do not depend on the readings
    assert numbers(ex)["model c at fₙ (lbf s/in)"] == f"{float(o.support_at('nitrile 60').damping(np.asarray(o.resonance_frequency(o.support_at('nitrile 60'), o.THESIS_APPARATUS.equivalent_mass())))):.3f}"


def test_oring_explorer_viton_has_no_clear_peak_message():
    """Viton's curve does not fall to half power below its peak (the thesis saw the same): a message, no numbers."""
    ex = oring_explorer()
    ex.controls["material"].value = "viton 60"
    assert "no clear peak" in ex.message
    assert numbers(ex)["c by energy, eq. 5.1.2 (lbf s/in)"] == "not reduced"
    with pytest.raises(o.ResonanceCurveError):
        v = ex.current
        o.reduce_resonance_curve(v.frequency_hz, v.readings_in, o.THESIS_APPARATUS)


# --------------------------------------------------------------------------- rig (chapter 6)

def test_rig_explorer_threshold_equals_gbcore_rig():
    ex = rig_explorer()
    t = rig.threshold_at(rig.support("nitrile 60"), 60.0)
    assert numbers(ex)["threshold speed at 60 psig (rpm)"] == f"{t.speed_rpm:.0f}"
    check_moves(ex, "gauge_psi", 40.0)
    t = rig.threshold_at(rig.support("nitrile 60"), 40.0)
    assert numbers(ex)["threshold speed at 40 psig (rpm)"] == f"{t.speed_rpm:.0f}"
    check_moves(ex, "material", "viton 60")
    t = rig.threshold_at(rig.support("viton 60"), 40.0)
    assert numbers(ex)["threshold speed at 40 psig (rpm)"] == f"{t.speed_rpm:.0f}"
    check_moves(ex, "values", "computed")
    t = rig.threshold_at(rig.support("viton 60", "computed"), 40.0)
    assert numbers(ex)["whirl frequency at 40 psig (Hz)"] == f"{t.whirl_frequency_hz:.1f}"


# --------------------------------------------------------------------------- Appendix II

def test_zones_explorer_zone_ends_equal_gbcore_ausman():
    ex = zones_explorer()
    base = a2.fig4_system()
    lower, upper = a.classify_zones(a.whirl_zones(base))
    got = numbers(ex)
    assert got["lower (rotor-mode) zone onset H"] == f"{lower.onset:.4f}"
    assert got["upper (bearing-mode) zone cessation H"] == f"{upper.cessation:.4f}"
    for name, value in (("stiffness", 0.3), ("damping", 0.01), ("inertia_ratio", 0.05)):
        check_moves(ex, name, value)
    v = ex.values()
    lower, upper = a.classify_zones(a.whirl_zones(base.with_(stiffness=v["stiffness"], damping=v["damping"],
                                                             mass_ratio=v["inertia_ratio"])))
    got = numbers(ex)
    for z, key in ((lower, "lower (rotor-mode) zone onset H"), (upper, "upper (bearing-mode) zone onset H")):
        assert got[key] == ("no zone" if z is None else "below 0.2" if z.onset is None else f"{z.onset:.4f}")


# --------------------------------------------------------------------------- behaviour common to all

ALL = (film_explorer, stability_explorer, oring_explorer, rig_explorer, zones_explorer)


@pytest.mark.parametrize("make", ALL, ids=lambda f: f.__name__)
def test_costly_sliders_update_on_release_only(make):
    ex = make()
    assert sliders(ex), "an explorer without a slider"
    for s in sliders(ex):
        assert s.continuous_update is False, s.description
    assert "gbcore-explorer" in ex._dom_classes


def test_busy_indicator_during_every_recomputation():
    """The status holds the busy marker while the view computes, made visible by CSS after BUSY_AFTER_S."""
    seen = []
    view = explore.oring_test_view

    def spying_view(**kw):
        seen.append(ex.status.value)
        return view(**kw)

    ex = oring_explorer()
    ex._view = spying_view
    ex.controls["noise"].value = 0.05
    assert len(seen) == 1 and "data-state='busy'" in seen[0]
    assert f"{BUSY_AFTER_S:g}s forwards" in seen[0] and "visibility: hidden" in seen[0]
    assert ex.status.value == ""          # cleared when done


def test_unexpected_error_is_a_message_not_a_traceback():
    ex = film_explorer()

    def broken(**kw):
        raise RuntimeError("boom")

    ex._view = broken
    ex.controls["eccentricity"].value = 0.2
    assert "Unexpected error" in ex.message and "RuntimeError: boom" in ex.message
    assert ex.current is None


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


# --------------------------------------------------------------------------- the precomputed (static) form

from gbcore.views import widgets as wmod  # noqa: E402
from gbcore.views.plotting import film as film_plot  # noqa: E402
from gbcore.views.widgets import Axis, StaticExplorer, live_kernel  # noqa: E402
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


def test_live_kernel_reads_the_environment(no_reader):
    assert live_kernel() is False
    no_reader.setenv("VOILA_SERVER_URL", "/")
    assert live_kernel() is True
    no_reader.delenv("VOILA_SERVER_URL")
    no_reader.setenv("JPY_SESSION_NAME", "/work/notebooks/ch3a_gas_film.ipynb")
    assert live_kernel() is True
    # jupyter nbconvert --execute sets JPY_SESSION_NAME too: a kernel it launched executes a page
    nbconvert = subprocess.Popen([sys.executable, "-c", "import time; time.sleep(60)  # jupyter-nbconvert"])
    try:
        no_reader.setenv("JPY_PARENT_PID", str(nbconvert.pid))
        for _ in range(200):                    # until the child has exec'd (its cmdline is then its own)
            if b"nbconvert" in open(f"/proc/{nbconvert.pid}/cmdline", "rb").read():
                break
            time.sleep(0.01)
        assert live_kernel() is False
    finally:
        nbconvert.kill()
        nbconvert.wait()
    no_reader.setenv("JPY_PARENT_PID", str(os.getpid()))          # a server's process
    assert live_kernel() is True
    no_reader.setenv("GBCORE_EXPLORERS", "static")
    assert live_kernel() is False
    no_reader.delenv("JPY_SESSION_NAME")
    no_reader.setenv("GBCORE_EXPLORERS", "live")
    assert live_kernel() is True


SMALL_FILM = (Axis("supply_pressure", "supply pressure P̄s", (2.0, 5.0), ".1f"),
              Axis("eccentricity", "eccentricity ε0", (0.1, 0.3, 0.5), ".2f"))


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


@pytest.mark.parametrize("module,name", [(w_film, "film_explorer"), (w_stability, "stability_explorer"),
                                         (w_orings, "oring_explorer"), (w_rig, "rig_explorer"),
                                         (w_ausman, "zones_explorer")])
def test_for_page_picks_the_form_of_the_kernel(no_reader, module, name):
    calls = []
    no_reader.setattr(module, name, lambda **kw: calls.append("live") or "live")
    no_reader.setattr(module, f"{name}_static", lambda **kw: calls.append("static") or "static")
    page = getattr(module, f"{name}_for_page")
    assert page() == "static"
    no_reader.setenv("VOILA_SERVER_URL", "/")
    assert page() == "live" and calls == ["static", "live"]


def test_live_explorer_says_it_is_live():
    ex = film_explorer()
    assert ex.note.value == wmod.LIVE_NOTE and "any value" in ex.note.value
    assert "gbcore-mode" in ex.note._dom_classes


def test_state_png_is_the_figure_savefig_draws(no_reader):
    """quantised_png draws a figure once on an Agg canvas: the palette PNG of exactly the pixels of ``savefig``."""
    import io

    from PIL import Image

    from gbcore.views.widgets import STATIC_DPI, figure_png, palette_png, quantised_png

    view = explore.film_view(supply_pressure=2.0, eccentricity=0.3)
    png = quantised_png(film_plot.plot_film_explorer(view))
    reference = Image.open(io.BytesIO(figure_png(film_plot.plot_film_explorer(view), dpi=STATIC_DPI))).convert("RGB")
    got = Image.open(io.BytesIO(png))
    assert got.mode == "P" and got.size == reference.size
    assert png == palette_png(reference), "not the pixels savefig draws"
    assert not matplotlib.pyplot.get_fignums(), "a figure was left open"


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
