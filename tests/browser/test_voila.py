"""Live explorers under Voila, as a reader uses them: move a slider with the keyboard, and the figure and
the printed key number must change — the number to the value gbcore itself computes for the new setting.

Voila executes the whole chapter notebook, so the two explorers tested are those of the two chapters that
execute fastest (the gas film, chapter 3; the O-ring test, chapter 5; about 10 s each).
"""
from __future__ import annotations

import re

import numpy as np
import pytest

from gbcore.theory import film
from gbcore.thesis import oring_tests as o
from gbcore.views.explore import parse_summary

from .conftest import SCREENSHOTS

LOAD_S = 180_000     # Voila starts a kernel and executes the chapter before the widgets appear


def open_explorer(browser, url):
    ctx = browser.new_context(viewport={"width": 1280, "height": 1000})
    page = ctx.new_page()
    page.goto(url, wait_until="domcontentloaded", timeout=LOAD_S)
    ex = page.locator(".gbcore-explorer").first
    ex.wait_for(state="visible", timeout=LOAD_S)
    ex.locator("div.gbcore-numbers").wait_for(state="visible", timeout=LOAD_S)
    ex.scroll_into_view_if_needed()
    return ctx, page, ex


def slider_of(ex, label: str):
    s = ex.locator(".widget-slider", has=ex.page.locator("label", has_text=label))
    assert s.count() == 1, f"no single slider labelled {label!r}"
    return s


def move_right(ex, label: str, presses: int = 1) -> float:
    """Move a slider ``presses`` steps right with the keyboard (as a reader can); returns the new readout."""
    s = slider_of(ex, label)
    before = s.locator(".widget-readout").inner_text()
    handle = s.locator(".noUi-handle").first
    handle.focus()
    for _ in range(presses):
        handle.press("ArrowRight")
    # the value is sent to the kernel on release (continuous_update=False): the readout moves at once
    ex.page.wait_for_function("([el, b]) => el.innerText.trim() !== b.trim()",
                              arg=[s.locator(".widget-readout").element_handle(), before], timeout=10_000)
    return float(s.locator(".widget-readout").inner_text().strip())


def figure_and_numbers(ex):
    img = ex.locator("img").first
    return img.get_attribute("src"), img.screenshot(), ex.locator("div.gbcore-numbers").inner_text()


def wait_for_number(ex, label: str, expected: str, timeout_ms: int = 60_000) -> dict:
    """Wait until the explorer prints ``label: expected``; returns the parsed numbers."""
    numbers = ex.locator("div.gbcore-numbers")
    pattern = re.escape(f"{label}: {expected}")
    try:
        ex.page.wait_for_function("([el, p]) => new RegExp(p).test(el.innerText)",
                                  arg=[numbers.element_handle(), pattern], timeout=timeout_ms)
    except Exception:
        pytest.fail(f"the explorer never printed {label}: {expected}; it shows:\n{numbers.inner_text()}")
    return parse_summary(numbers.inner_text())


def assert_figure_changed(ex, src0, png0):
    ex.page.wait_for_function("([img, s]) => img.getAttribute('src') !== s",
                              arg=[ex.locator("img").first.element_handle(), src0], timeout=60_000)
    ex.page.wait_for_timeout(300)        # let the new image decode before comparing pixels
    assert ex.locator("img").first.screenshot() != png0, "the figure's pixels did not change"


def test_gas_film_explorer_live(browser, voila):
    url = voila("notebooks/ch3a_gas_film.ipynb")
    ctx, page, ex = open_explorer(browser, url)
    try:
        src0, png0, text0 = figure_and_numbers(ex)
        assert parse_summary(text0)["Kxx at Λ = 1.00, γ = 1"]
        ps = move_right(ex, "supply pressure", presses=1)
        assert ps == pytest.approx(5.5)
        p = film.FilmParameters(ps, 1.0, 1.0, "orifice", 1.5, 1.0, increments=10)
        k, c = film.dynamic_coefficients(p, 1.0, 0.1, 1.0)
        expected = f"{float(np.asarray(k)[0, 0]):.4f}"
        got = wait_for_number(ex, "Kxx at Λ = 1.00, γ = 1", expected)
        assert got["Kxx at Λ = 1.00, γ = 1"] != parse_summary(text0)["Kxx at Λ = 1.00, γ = 1"]
        assert got["hydrostatic stiffness K(Λ = 0, ε0 → 0)"] == f"{film.hydrostatic_stiffness(p):.4f}"
        assert_figure_changed(ex, src0, png0)
        SCREENSHOTS.mkdir(parents=True, exist_ok=True)
        page.screenshot(path=str(SCREENSHOTS / "voila__ch3a_gas_film.png"))
    finally:
        ctx.close()


def test_oring_explorer_live(browser, voila):
    url = voila("notebooks/ch5_orings.ipynb")
    ctx, page, ex = open_explorer(browser, url)
    try:
        src0, png0, text0 = figure_and_numbers(ex)
        weight = move_right(ex, "loading weight", presses=2)
        assert weight == pytest.approx(11.0)
        support = o.support_at("nitrile 60")
        fn = o.resonance_frequency(support, o.THESIS_APPARATUS.with_weight(weight).equivalent_mass())
        got = wait_for_number(ex, "natural frequency fₙ (c/s)", f"{fn:.2f}")
        assert got["natural frequency fₙ (c/s)"] != parse_summary(text0)["natural frequency fₙ (c/s)"]
        assert got["model k at fₙ (lbf/in)"] == f"{float(support.stiffness(np.asarray(fn))):.0f}"
        assert_figure_changed(ex, src0, png0)
        SCREENSHOTS.mkdir(parents=True, exist_ok=True)
        page.screenshot(path=str(SCREENSHOTS / "voila__ch5_orings.png"))
    finally:
        ctx.close()
