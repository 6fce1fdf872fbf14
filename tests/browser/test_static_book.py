"""The built static book in a real browser: every page of the table of contents loads from the local
server alone, its maths is typeset, each chapter's explorer is visible from its saved widget state,
and a screenshot of each page is saved under _build/screenshots/."""
from __future__ import annotations

import json
import re
from urllib.parse import urlparse

import pytest
import yaml

from .conftest import ROOT, SCREENSHOTS

EXPLORER_HEADING = "## Explore it yourself"

#: JavaScript errors of the theme that break nothing the book uses, allowed by exact text:
#: Jupyter Book 1 and sphinx-thebe both write the (unused: launch buttons are off) thebe settings
#: into every page, so the second `const THEBE_JS_URL` is a redeclaration.
KNOWN_THEME_ERRORS = {"Identifier 'THEBE_JS_URL' has already been declared"}


def toc_pages() -> list[str]:
    toc = yaml.safe_load((ROOT / "_toc.yml").read_text())
    pages = [toc["root"]]
    for part in toc.get("parts", []):
        for ch in part.get("chapters", []):
            pages.append(ch["file"])
            pages += [s["file"] for s in ch.get("sections", [])]
    return pages


def source_of(page: str) -> str:
    """The page's prose: a markdown file, or the markdown cells of a notebook."""
    if (ROOT / (page + ".md")).exists():
        return (ROOT / (page + ".md")).read_text()
    nb = json.loads((ROOT / (page + ".ipynb")).read_text())
    return "\n".join("".join(c["source"]) for c in nb["cells"] if c["cell_type"] == "markdown")


PAGES = toc_pages()


@pytest.mark.parametrize("page", PAGES)
def test_page_loads_offline_with_maths_and_explorer(browser, book_url, page):
    src = source_of(page)
    has_explorer = EXPLORER_HEADING in src
    has_maths = bool(re.search(r"\$[^$\n]+\$", src))
    host = urlparse(book_url).netloc
    ctx = browser.new_context(viewport={"width": 1280, "height": 900})
    pg = ctx.new_page()
    foreign, failed, errors = [], [], []
    pg.on("request", lambda r: None if urlparse(r.url).scheme in ("data", "blob", "about")
          or urlparse(r.url).netloc == host else foreign.append(r.url))
    pg.on("requestfailed", lambda r: failed.append(f"{r.url}: {r.failure}"))
    pg.on("response", lambda r: failed.append(f"{r.url}: HTTP {r.status}") if r.status >= 400 else None)
    pg.on("pageerror", lambda e: None if str(e) in KNOWN_THEME_ERRORS else errors.append(str(e)))
    try:
        pg.goto(f"{book_url}/{page}.html", wait_until="load", timeout=60_000)
        assert pg.title(), "page without a title"
        if has_maths:
            pg.wait_for_selector("mjx-container", state="attached", timeout=30_000)
            pg.evaluate("() => window.MathJax.startup.promise.then(() => true)")
            untyped = pg.evaluate("""() => [...document.querySelectorAll('span.math, div.math')]
                                     .filter(e => !e.querySelector('mjx-container')).length""")
            assert untyped == 0, f"{untyped} maths elements left as raw TeX"
        if has_explorer:
            ex = pg.locator(".gbcore-explorer").first
            ex.wait_for(state="visible", timeout=30_000)
            ex.scroll_into_view_if_needed()
            img = ex.locator("img").first
            img.wait_for(state="visible", timeout=15_000)
            assert img.evaluate("i => i.complete && i.naturalWidth > 100"), "the explorer's figure did not load"
            assert ex.locator(".widget-slider, .widget-dropdown").count() >= 2, "the explorer has no controls"
            nums = ex.locator("div.gbcore-numbers").inner_text().strip()
            assert nums, "the explorer shows no key numbers"
            # the saved widget shows the numbers the plain cell above it printed on the same build
            outputs = pg.locator(".cell_output").all_inner_texts()
            first = nums.splitlines()[0]
            assert any(first in o for o in outputs), f"{first!r} is not among the printed cell outputs"
        SCREENSHOTS.mkdir(parents=True, exist_ok=True)
        pg.screenshot(path=str(SCREENSHOTS / (page.replace("/", "__") + ".png")), full_page=True)
    finally:
        ctx.close()
    assert not foreign, f"requests to another host: {foreign}"
    assert not failed, f"failed requests: {failed}"
    assert not errors, f"JavaScript errors: {errors}"

