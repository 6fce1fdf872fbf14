"""The explorers of the static book answer with no kernel: move a control on the built page, and the figure and
the printed numbers must become what gbcore computes, in this test's own process, for the new setting.

Each page is served from _build/html on 127.0.0.1 (no Python behind it).  For each of the five explorers the test
moves its two controls one step each (a slider with the keyboard, as a reader can; an O-ring or support from its
drop-down list), reads the setting back from the control's readout, and compares

* the printed numbers, whole, with ``summary()`` of the view function called here for that setting, and one
  number of each with the gbcore function that owns it (not through gbcore.views.explore);
* the figure's pixels with the figure drawn here from that view (same plotting function, same PNG palette).

It also checks what the page promises: the count of states it holds, the wording of the static form, no request
to another host, at most 8 MB loaded, and a first paint recorded (how soon it comes is a benchmark:
``benchmarks/bench_first_paint.py``; a duration is never asserted here).
"""
from __future__ import annotations

import io
import time
from math import prod
from urllib.parse import urlparse

import numpy as np
import pytest

from gbcore.theory import ausman as a
from gbcore.theory import film
from gbcore.theory import stability as st
from gbcore.thesis import appendix2 as a2
from gbcore.thesis import maps as ds
from gbcore.thesis import oring_tests as o
from gbcore.thesis import rig
from gbcore.thesis.cases import design_groups
from gbcore.views import explore
from gbcore.views.explore import parse_summary

from .conftest import SCREENSHOTS

VIEWPORT = {"width": 1280, "height": 1000}
MAX_PAGE_BYTES = 8 * 1024 * 1024
KNOWN_THEME_ERRORS = {"Identifier 'THEBE_JS_URL' has already been declared"}


# --------------------------------------------------------------------------- what gbcore says, computed here

def film_owner(s, got):
    p = film.FilmParameters(s["supply_pressure"], s["length_to_diameter"], s["feeding_parameter"], "orifice", 1.5,
                            1.0, increments=10)
    k, _ = film.dynamic_coefficients(p, s["compressibility"], s["eccentricity"], 1.0)
    lam = f"{s['compressibility']:.2f}"
    assert got[f"Kxx at Λ = {lam}, γ = 1"] == f"{float(np.asarray(k)[0, 0]):.4f}"


def stability_owner(s, got):
    lf = design_groups(s["supply_pressure"]).loaded_film()
    found = st.thresholds(lf, st.SupportedRotor(s["rotor_mass"], s["mass_ratio"], s["support_stiffness"],
                                                s["support_damping"]),
                          ds.lambda_window(s["supply_pressure"]), ds.GAMMA_RANGE)
    onset = next((t for t in found if t.kind == "onset"), None)
    key = f"threshold Λ at K̄p = {s['support_stiffness']:.4g}"
    if onset is None:
        assert got[key].startswith("none")
    else:
        assert got[key] == f"{onset.compressibility:.4f}"


def oring_owner(s, got):
    sup = o.support_at(s["material"])
    fn = o.resonance_frequency(sup, o.THESIS_APPARATUS.with_weight(s["loading_weight_lbf"]).equivalent_mass())
    assert got["natural frequency fₙ (c/s)"] == f"{fn:.2f}"


def rig_owner(s, got):
    t = rig.threshold_at(rig.support(s["material"], s["values"]), s["gauge_psi"])
    key = f"threshold speed at {s['gauge_psi']:.0f} psig (rpm)"
    if t.speed_rpm is None:
        assert got[key].startswith("none")
    else:
        assert got[key] == f"{t.speed_rpm:.0f}"


def zones_owner(s, got):
    system = a2.fig4_system().with_(stiffness=s["stiffness"], damping=s["damping"], mass_ratio=s["inertia_ratio"])
    lower, _ = a.classify_zones(a.whirl_zones(system))
    expect = "no zone" if lower is None else "below 0.2" if lower.onset is None else f"{lower.onset:.4f}"
    assert got["lower (rotor-mode) zone onset H"] == expect


def pages():
    from gbcore.views.plotting import ausman as pa, film as pf, orings as po, rig as pr, stability as ps
    from gbcore.views.widgets import ausman as wa, film as wf, orings as wo, rig as wr, stability as ws

    fit = a2.fig4_system()
    return {
        "ch3a_gas_film": dict(axes=wf.STATIC_AXES, view=explore.film_view, draw=pf.plot_film_explorer,
                              owner=film_owner, setting=dict(supply_pressure=5.0, eccentricity=0.1,
                                                             length_to_diameter=1.0, feeding_parameter=1.0,
                                                             compressibility=1.0)),
        "ch3b_stability": dict(axes=ws.STATIC_AXES, view=explore.stability_view, draw=ps.plot_stability_explorer,
                               owner=stability_owner, setting=dict(support_damping=1.0, support_stiffness=1.0,
                                                                   supply_pressure=5.0, mass_ratio=0.1,
                                                                   rotor_mass=524.9, compressibility=2.0)),
        "ch5_orings": dict(axes=wo.STATIC_AXES, view=explore.oring_test_view, draw=po.plot_oring_test,
                           owner=oring_owner, setting=dict(material="nitrile 60", loading_weight_lbf=10.0,
                                                           noise=0.03, seed=0)),
        "ch6_rig": dict(axes=wr.static_axes(), view=explore.rig_view, draw=pr.plot_rig_explorer, owner=rig_owner,
                        setting=dict(material="nitrile 60", gauge_psi=60.0, values="thesis")),
        "appendix2_ausman": dict(axes=wa.static_axes(), view=explore.zones_view, draw=pa.plot_zones_explorer,
                                 owner=zones_owner, setting=dict(stiffness=fit.stiffness, damping=fit.damping,
                                                                 inertia_ratio=0.1)),
    }


PAGES = pages()


def expected(page: dict, setting: dict):
    """The numbers (summary text) and the figure (RGB pixels) that gbcore gives for ``setting``, computed here."""
    import matplotlib

    matplotlib.use("Agg")
    from PIL import Image

    from gbcore.views.widgets import quantised_png

    v = page["view"](**setting)
    png = quantised_png(page["draw"](v))
    return v.summary(), np.asarray(Image.open(io.BytesIO(png)).convert("RGB"))


# --------------------------------------------------------------------------- the page, as a reader drives it

def numbers_text(ex) -> str:
    return ex.locator("div.gbcore-numbers").first.inner_text().strip()


def figure_pixels(ex) -> np.ndarray:
    """The pixels of the figure the page shows (the image's own bytes, fetched from its blob URL)."""
    from PIL import Image

    data = ex.locator("img").first.evaluate(
        "async img => Array.from(new Uint8Array(await (await fetch(img.src)).arrayBuffer()))")
    return np.asarray(Image.open(io.BytesIO(bytes(data))).convert("RGB"))


def control_of(ex, axis):
    if axis.kind == "dropdown":
        c = ex.locator(".widget-dropdown", has=ex.page.locator("label", has_text=axis.description))
    else:
        c = ex.locator(".widget-slider", has=ex.page.locator("label", has_text=axis.description))
    assert c.count() == 1, f"no single control labelled {axis.description!r}"
    return c


def move_one_step(ex, axis):
    """Move the control one step (right, or left at its end; the next option of a list); returns the new value."""
    c = control_of(ex, axis)
    labels = axis.readouts()
    if axis.kind == "dropdown":
        select = c.locator("select")
        i = labels.index(select.input_value())           # the option's value is its label (its text has &nbsp;)
        j = i + 1 if i + 1 < len(labels) else i - 1
        select.select_option(value=labels[j])
        return axis.values[j]
    readout = c.locator(".widget-readout")
    before = readout.inner_text().strip()
    i = labels.index(before)
    handle = c.locator(".noUi-handle").first
    handle.focus()
    handle.press("ArrowRight" if i + 1 < len(labels) else "ArrowLeft")
    ex.page.wait_for_function("([el, b]) => el.innerText.trim() !== b", arg=[readout.element_handle(), before],
                              timeout=10_000)
    return axis.values[labels.index(readout.inner_text().strip())]


def wait_for_change(ex, before: str) -> None:
    ex.page.wait_for_function("([ex, b]) => { const n = ex.querySelector('div.gbcore-numbers');"
                              " return n && n.innerText.trim() !== b; }",
                              arg=[ex.element_handle(), before], timeout=10_000)
    ex.page.wait_for_function("ex => { const i = ex.querySelector('img'); return i && i.complete && "
                              "i.naturalWidth > 100; }", arg=ex.element_handle(), timeout=10_000)


@pytest.mark.parametrize("notebook", list(PAGES))
def test_static_explorer_answers_with_gbcore_values(browser, book_url, notebook):
    page = PAGES[notebook]
    setting = dict(page["setting"])
    host = urlparse(book_url).netloc
    ctx = browser.new_context(viewport=VIEWPORT)
    pg = ctx.new_page()
    foreign, errors = [], []
    pg.on("request", lambda r: None if urlparse(r.url).scheme in ("data", "blob", "about")
          or urlparse(r.url).netloc == host else foreign.append(r.url))
    pg.on("pageerror", lambda e: None if str(e) in KNOWN_THEME_ERRORS else errors.append(str(e)))
    try:
        t0 = time.perf_counter()
        pg.goto(f"{book_url}/notebooks/{notebook}.html", wait_until="load", timeout=60_000)
        ex = pg.locator(".gbcore-explorer").first
        ex.wait_for(state="visible", timeout=30_000)
        ex.locator("img").first.wait_for(state="visible", timeout=15_000)
        ready_s = time.perf_counter() - t0
        first_paint = pg.evaluate("() => (performance.getEntriesByName('first-contentful-paint')[0] || {}).startTime")
        assert first_paint is not None, "the page never painted its content"
        assert "gbcore-static" in (ex.get_attribute("class") or ""), "the page shows the live form, not the static"

        # the page says how many states it holds, and where any value is to be had
        n_states = prod(len(ax.values) for ax in page["axes"])
        note = ex.locator(".gbcore-mode").inner_text()
        assert f"This page holds {n_states} precomputed states" in note, note
        assert "make live" in note and "Jupyter" in note and "any value" in note

        ex.scroll_into_view_if_needed()
        summary, pixels = expected(page, setting)
        assert numbers_text(ex) == summary, "the page does not open on gbcore's numbers for its opening setting"
        assert np.array_equal(figure_pixels(ex), pixels), "the opening figure is not gbcore's"

        for axis in page["axes"][:2]:
            before_text, before_pixels = numbers_text(ex), figure_pixels(ex)
            setting[axis.keyword] = move_one_step(ex, axis)
            wait_for_change(ex, before_text)
            summary, pixels = expected(page, setting)
            shown = numbers_text(ex)
            assert shown == summary, f"after {axis.keyword} -> {setting[axis.keyword]!r}:\n{shown}\n!=\n{summary}"
            page["owner"](setting, parse_summary(shown))
            now = figure_pixels(ex)
            assert not np.array_equal(now, before_pixels), f"the figure did not change with {axis.keyword}"
            assert np.array_equal(now, pixels), f"the figure is not gbcore's for {setting}"

        SCREENSHOTS.mkdir(parents=True, exist_ok=True)
        ex.screenshot(path=str(SCREENSHOTS / f"static-explorer__{notebook}.png"))
        sizes = pg.evaluate("""() => performance.getEntriesByType('navigation').concat(
                                 performance.getEntriesByType('resource'))
                                 .map(e => [e.name.split('?')[0].split('/').slice(-2).join('/'), e.encodedBodySize || 0])""")
        loaded = sum(n for _, n in sizes)
        print(f"{notebook}: {n_states} states, {loaded / 2**20:.2f} MB loaded (the page itself "
              f"{sizes[0][1] / 2**20:.2f} MB), first paint {first_paint:.0f} ms, explorer shown after {ready_s:.2f} s")
        biggest = ", ".join(f"{name} {n / 2**20:.2f} MB" for name, n in sorted(sizes, key=lambda x: -x[1])[:5])
        assert 0 < loaded <= MAX_PAGE_BYTES, f"the page loaded {loaded / 2**20:.2f} MB; the largest: {biggest}"
    finally:
        ctx.close()
    assert not foreign, f"requests to another host: {foreign}"
    assert not errors, f"JavaScript errors: {errors}"
