"""The built static book in a real browser, as a reader sees it at 1280 px.

Every page of the table of contents loads from the local server alone, its maths is typeset and no
raw TeX is left in its prose, every figure has a caption and every image a real alternative text, no
table or display equation is wider than its column unless it scrolls with every column reachable,
each chapter's explorer is visible from its saved widget state, MathJax reports no error, no caption is
a list of ledger labels or carries a book-wide figure number, every chapter's Overview ends with its
verdict, every entry of the API reference shows its own example, no page scrolls sideways and no page is taller
than its limit at 1280 px.  Under ``make screenshots``
(``GBCORE_SCREENSHOTS=1``) a screenshot of each whole page is saved under _build/screenshots/ with the
theme's sticky header released (so that it is not pasted over the page where the test scrolled to).
"""
from __future__ import annotations

import json
import re
from urllib.parse import urlparse

import pytest
import yaml

from .conftest import FULL_PAGE_SCREENSHOTS, ROOT, SCREENSHOTS

EXPLORER_HEADING = "## Explore it yourself"
VIEWPORT = {"width": 1280, "height": 900}
#: a full-page screenshot taller than this is clipped to its top (a guard: no page should be as tall)
MAX_SCREENSHOT_PX = 60_000

#: JavaScript errors of the theme that break nothing the book uses, allowed by exact text:
#: Jupyter Book 1 and sphinx-thebe both write the (unused: launch buttons are off) thebe settings
#: into every page, so the second `const THEBE_JS_URL` is a redeclaration.
KNOWN_THEME_ERRORS = {"Identifier 'THEBE_JS_URL' has already been declared"}

#: the tallest a page may be at 1280 px (a reader scrolls it): the ledger page, and every other page (the API
#: reference's pages included: one per module of the package)
LEDGER_PAGE = "notebooks/ledger"
MAX_LEDGER_PX = 15_000
MAX_PAGE_PX = 20_000
#: the part of the table of contents whose chapters each open with an Overview ending in the verdict line
CHAPTERS_PART = "The thesis, chapter by chapter"
#: the pages of the API reference (one per module and per layer), each of whose entries shows its example
API_PAGES = "book/api/"

#: MathJax 3's error nodes (e.g. "\\tag not allowed in split environment"), with their messages
MATHJAX_ERRORS_JS = """() => [...document.querySelectorAll('mjx-merror, [data-mjx-error]')]
  .map(e => e.getAttribute('data-mjx-error') || e.getAttribute('title') || e.textContent.trim()).slice(0, 5)"""

#: the figure captions' text as a reader reads it (maths included, as its TeX source)
CAPTIONS_JS = """() => [...document.querySelectorAll('article.bd-article figcaption')].map(c => {
  const copy = c.cloneNode(true);
  copy.querySelectorAll('mjx-container').forEach(m => m.replaceWith(' '));
  return copy.textContent.replace(/\\s+/g, ' ').trim();
})"""

#: what a caption built by listing ledger labels reads like: the phrases of that list, or a ledger id
LEDGER_LABEL_CAPTION = (r"\b(agrees|differs) on\b|\bcannot judge\b|Against the thesis \(\d+ predictions?\)"
                        r"|Not counted as evidence|\((an? [a-z' ]+|[a-z' ]+s), (agrees|differs|both agree|all agree)\)"
                        r"|\b(design|film|reynolds|stability|orings|rig|ausman|verify)\.[a-z0-9_]+(\.[a-z0-9_]+)*\b")

#: whether the first section of the page (its Overview) holds the verdict line (.chapter-verdict)
VERDICT_JS = """() => {
  const top = document.querySelector('article.bd-article section');
  const first = top && top.querySelector(':scope > section');
  if (!first) return 'the page has no section under its title';
  const h = first.querySelector('h2');
  if (!h || !/^Overview/.test(h.textContent.trim())) return `its first section is not an Overview: ${h && h.textContent}`;
  const v = first.querySelector('.chapter-verdict');
  if (!v) return 'its Overview has no verdict line (.chapter-verdict)';
  const last = [...first.children].filter(e => e.textContent.trim()).pop();
  if (!last.contains(v)) return `its Overview does not end with the verdict line: ${last.textContent.trim().slice(0, 80)}`;
  if (!/Verdict:/.test(v.textContent)) return `its verdict line says no verdict: ${v.textContent.trim().slice(0, 80)}`;
  return '';
}"""

#: the numbers Sphinx writes in front of a caption ("Fig. 15"): a book-wide numbering beside the caption's own
SPHINX_NUMBERS_JS = """() => [...document.querySelectorAll('article.bd-article .caption-number')]
  .map(e => e.textContent.trim()).slice(0, 5)"""

#: the API reference's entries (classes, functions, exceptions; their methods apart) that show no example of their
#: own: an Examples rubric of the entry itself followed by a doctest block
ENTRIES_WITHOUT_EXAMPLE_JS = """() => {
  const article = document.querySelector('article.bd-article');
  return [...article.querySelectorAll('dl.py.class, dl.py.function, dl.py.exception')].filter(dl => {
    const own = [...dl.querySelectorAll(':scope > dd p.rubric, :scope > dd div.doctest')]
      .filter(e => e.closest('dl') === dl);
    const at = own.findIndex(e => e.matches('p.rubric') && e.textContent.trim() === 'Examples');
    return at < 0 || !own.slice(at + 1).some(e => e.matches('div.doctest'));
  }).map(dl => { const dt = dl.querySelector(':scope > dt'); return (dt.id || dt.textContent.trim()).slice(0, 80); });
}"""

#: the page's height as a reader scrolls it
HEIGHT_JS = "() => document.documentElement.scrollHeight"
#: how far the page scrolls sideways at 1280 px (a signature or a table wider than the page shifts every column,
#: the navigation too; what is wider than its column must scroll in its own box)
WIDTH_JS = "() => document.documentElement.scrollWidth - document.documentElement.clientWidth"

#: TeX that means maths was not typeset: a dollar sign or a TeX command, in text a reader sees
RAW_TEX = r"\$|\\(frac|pi|bar|mathrm|varepsilon|Lambda|gamma|partial|left|right|begin|end|sqrt|qquad|cdot)\b"

#: the text a reader sees: the article without code, typeset maths and the page's scripts
PROSE_TEXT_JS = """() => {
  const root = document.querySelector('article.bd-article');
  const skip = 'pre, code, script, style, mjx-container, .math, .highlight, .cell_input, kbd, samp, '
             + 'textarea, input, .widget-readout, .gbcore-numbers';
  const walker = document.createTreeWalker(root, NodeFilter.SHOW_TEXT);
  const out = [];
  for (let n = walker.nextNode(); n; n = walker.nextNode()) {
    if (n.parentElement.closest(skip)) continue;
    const t = n.textContent.trim();
    if (t) out.push(t);
  }
  return out;
}"""

#: plain text where a reader should meet a symbol, a number or a word of the book, in the prose of a chapter (code
#: and typeset maths are not prose): a one-letter symbol with a typed subscript (C_D, f_n, I_P, Λ_lin), a Greek
#: symbol with a typed digit (ε0), a number in e-notation above one ("4e+04 rpm"), a ledger row's id
#: ("rig.viton_threshold_45psig") and the trade name Viton in lower case
RAW_SYMBOL = (r"(?<![\w.\\])[A-Za-zΑ-Ωα-ω]_[A-Za-z0-9]+|(?<![\w.\\])[α-ω]\d\b|\b\d(?:\.\d+)?e\+\d+\b"
              r"|\b(?:design|film|reynolds|stability|orings|rig|ausman|verify|ross)\.[a-z0-9]+_[a-z0-9_.]+"
              r"|\bviton\b")

#: tables and display equations wider than the column, with no scrolling box round them that shows them whole
OVERFLOW_JS = """() => {
  const article = document.querySelector('article.bd-article');
  const right = article.getBoundingClientRect().right - parseFloat(getComputedStyle(article).paddingRight) + 1;
  const scroller = el => {
    for (let p = el.parentElement; p && p !== article; p = p.parentElement) {
      const ox = getComputedStyle(p).overflowX;
      if ((ox === 'auto' || ox === 'scroll') && p.getBoundingClientRect().right <= right) return p;
    }
    return null;
  };
  const bad = [];
  for (const el of article.querySelectorAll('table, mjx-container[display="true"]')) {
    if (el.closest('.cell_input, .highlight, .gbcore-explorer')) continue;
    const r = el.getBoundingClientRect();
    // (MathJax lets a display equation scroll inside its own box: its content is wider than the box)
    const maths = el.tagName.toLowerCase() === 'mjx-container';
    const wide = r.right > right || el.scrollWidth > el.clientWidth + 1
                 && (maths || getComputedStyle(el).overflowX === 'visible');
    if (!wide) continue;
    const box = scroller(el);
    // inside a scrolling box every column of a table can be reached by scrolling it: the box must span the whole
    // table; a display equation must fit the column (a reader should not scroll sideways through maths)
    if (el.tagName.toLowerCase() === 'table' && box && box.scrollWidth >= el.scrollWidth - 1) continue;
    bad.push(`${el.tagName.toLowerCase()} ${Math.round(r.width)} px wide, column ends at ${Math.round(right - r.left)} px: `
             + (el.textContent || '').trim().slice(0, 60));
  }
  return bad;
}"""

#: figures without a caption, and images whose alternative text is missing or only a file name
FIGURES_JS = """() => {
  const article = document.querySelector('article.bd-article');
  const out = {uncaptioned: [], bad_alt: [], n_figures: 0};
  for (const f of article.querySelectorAll('figure')) {
    out.n_figures += 1;
    const cap = f.querySelector('figcaption');
    if (!cap || !cap.textContent.trim()) out.uncaptioned.push((f.querySelector('img') || f).outerHTML.slice(0, 120));
  }
  for (const img of article.querySelectorAll('img')) {
    if (img.closest('.gbcore-explorer, .widget-image')) continue;   // the explorers draw their own figure
    if (!img.closest('figure')) out.uncaptioned.push(img.getAttribute('src'));
    const alt = (img.getAttribute('alt') || '').trim();
    if (!alt || /\\.(png|svg|jpe?g)$/i.test(alt) || alt.includes('_images/')) out.bad_alt.push(img.getAttribute('src'));
  }
  return out;
}"""

#: the theme's sticky article header, released before a screenshot so that it stays at the top of the page
RELEASE_STICKY_CSS = (".bd-header-article, header.bd-header, .bd-header { position: static !important; "
                      "top: auto !important; }")


def toc_pages() -> list[str]:
    """Every page of the table of contents, sections of sections included (the API reference's module pages)."""
    toc = yaml.safe_load((ROOT / "_toc.yml").read_text())
    pages = [toc["root"]]

    def walk(entries):
        for e in entries:
            pages.append(e["file"])
            walk(e.get("sections", []))

    for part in toc.get("parts", []):
        walk(part.get("chapters", []))
    return pages


def chapter_pages() -> list[str]:
    """The chapters (not their sections) of the part :data:`CHAPTERS_PART` of the table of contents."""
    toc = yaml.safe_load((ROOT / "_toc.yml").read_text())
    return [ch["file"] for part in toc.get("parts", []) if part.get("caption") == CHAPTERS_PART
            for ch in part.get("chapters", [])]


def height_limit(page: str) -> int:
    return MAX_LEDGER_PX if page == LEDGER_PAGE else MAX_PAGE_PX


def ledger_label_captions(captions: list[str]) -> list[str]:
    return [c[:160] for c in captions if re.search(LEDGER_LABEL_CAPTION, c)]


def source_of(page: str) -> str:
    """The page's prose: a markdown file, or the markdown cells of a notebook."""
    if (ROOT / (page + ".md")).exists():
        return (ROOT / (page + ".md")).read_text()
    nb = json.loads((ROOT / (page + ".ipynb")).read_text())
    return "\n".join("".join(c["source"]) for c in nb["cells"] if c["cell_type"] == "markdown")


def raw_symbols(texts: list[str]) -> list[str]:
    """The pieces of prose (with a little context) that :data:`RAW_SYMBOL` finds."""
    return [t[max(0, m.start() - 30):m.end() + 20] for t in texts for m in re.finditer(RAW_SYMBOL, t)]


PAGES = toc_pages()
CHAPTERS = chapter_pages()
#: the chapters and their sections (the thesis read chapter by chapter)
CHAPTER_PAGES = [s for part in yaml.safe_load((ROOT / "_toc.yml").read_text()).get("parts", [])
                 if part.get("caption") == CHAPTERS_PART for ch in part.get("chapters", [])
                 for s in [ch["file"]] + [x["file"] for x in ch.get("sections", [])]]


def screenshot(pg, page: str) -> None:
    """A screenshot of the whole page from its top, the sticky header released (JPEG: a 20,000-px page
    encodes as PNG in seconds, as JPEG in a fraction of one)."""
    pg.add_style_tag(content=RELEASE_STICKY_CSS)
    pg.evaluate("() => window.scrollTo(0, 0)")
    pg.wait_for_timeout(200)
    height = pg.evaluate("() => document.documentElement.scrollHeight")
    SCREENSHOTS.mkdir(parents=True, exist_ok=True)
    path = str(SCREENSHOTS / (page.replace("/", "__") + ".jpg"))
    if height > MAX_SCREENSHOT_PX:
        pg.screenshot(path=path, full_page=True, type="jpeg", quality=85,
                      clip={"x": 0, "y": 0, "width": VIEWPORT["width"], "height": MAX_SCREENSHOT_PX})
    else:
        pg.screenshot(path=path, full_page=True, type="jpeg", quality=85)


@pytest.mark.parametrize("page", PAGES)
def test_page_as_a_reader_sees_it(browser, book_url, page):
    """One visit of each page, as a reader makes it, checks everything a reader relies on.

    It loads from the local server alone without a JavaScript error; its maths is typeset and no raw TeX
    is left in its prose; every figure has a caption and every image a real alternative text; nothing is
    wider than the column unless it scrolls; a chapter's explorer shows its figure, controls and numbers
    from the saved widget state; under ``make screenshots`` a screenshot of the whole page is saved.
    """
    src = source_of(page)
    has_explorer = EXPLORER_HEADING in src
    has_maths = bool(re.search(r"\$[^$\n]+\$", src))
    host = urlparse(book_url).netloc
    ctx = browser.new_context(viewport=VIEWPORT)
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
            # the saved widget shows the numbers the cell before it printed on the same build (that cell's
            # output is folded away: its text is read whether or not it is open)
            outputs = pg.eval_on_selector_all(".cell_output", "els => els.map(e => e.textContent)")
            first = nums.splitlines()[0]
            assert any(first in o for o in outputs), f"{first!r} is not among the printed cell outputs"
        if has_maths:
            merrors = pg.evaluate(MATHJAX_ERRORS_JS)
            assert not merrors, f"MathJax errors: {merrors}"
        if page in CHAPTERS:
            missing = pg.evaluate(VERDICT_JS)
            assert not missing, f"the chapter's Overview has no verdict: {missing}"
        numbered = pg.evaluate(SPHINX_NUMBERS_JS)
        assert not numbered, f"captions with a book-wide number in front of their own: {numbered}"
        listed = ledger_label_captions(pg.evaluate(CAPTIONS_JS))
        assert not listed, f"captions that list ledger labels instead of saying what they show: {listed[:3]}"
        raw = [t for t in pg.evaluate(PROSE_TEXT_JS) if re.search(RAW_TEX, t)]
        assert not raw, f"raw TeX left in the prose: {raw[:5]}"
        figures = pg.evaluate(FIGURES_JS)
        assert not figures["uncaptioned"], f"figures without a caption: {figures['uncaptioned'][:5]}"
        assert not figures["bad_alt"], f"images whose alternative text is a file name or empty: {figures['bad_alt'][:5]}"
        if page.startswith(API_PAGES):
            bare = pg.evaluate(ENTRIES_WITHOUT_EXAMPLE_JS)
            assert not bare, f"{len(bare)} API entries show no example of their own: {bare[:5]}"
        too_wide = pg.evaluate(OVERFLOW_JS)
        assert not too_wide, f"wider than the column and not scrollable to every column: {too_wide[:5]}"
        sideways = pg.evaluate(WIDTH_JS)
        assert sideways <= 0, f"the page scrolls {sideways} px sideways at 1280 px"
        if FULL_PAGE_SCREENSHOTS:
            screenshot(pg, page)
        height, limit = pg.evaluate(HEIGHT_JS), height_limit(page)
        assert height <= limit, f"the page is {height:,} px tall at 1280 px, over {limit:,}"
    finally:
        ctx.close()
    assert not foreign, f"requests to another host: {foreign}"
    assert not failed, f"failed requests: {failed}"
    assert not errors, f"JavaScript errors: {errors}"


@pytest.mark.parametrize("page", CHAPTER_PAGES)
def test_chapter_prose_has_no_typed_symbols(browser, book_url, page):
    """A chapter's prose (code and maths apart) shows symbols as symbols, numbers without e-notation above one,
    no ledger id and the trade name Viton capitalised (:data:`RAW_SYMBOL`)."""
    ctx = browser.new_context(viewport=VIEWPORT)
    pg = ctx.new_page()
    try:
        pg.goto(f"{book_url}/{page}.html", wait_until="load", timeout=60_000)
        typed = raw_symbols(pg.evaluate(PROSE_TEXT_JS))
    finally:
        ctx.close()
    assert not typed, f"typed symbols, e-notation or ledger ids in the prose: {typed[:6]}"


def test_the_checks_catch_what_they_must(browser, book_url):
    """The checks above fail on a page with raw TeX, an uncaptioned figure, a table or a display equation cut off
    by the column, a MathJax error, a caption that lists ledger labels, a chapter without its verdict, a page
    taller than its limit or wider than the window, typed symbols or ledger ids in the prose and an API entry without
    its example."""
    ctx = browser.new_context(viewport=VIEWPORT)
    pg = ctx.new_page()
    try:
        pg.goto(f"{book_url}/{PAGES[0]}.html", wait_until="load", timeout=60_000)
        pg.evaluate("""() => {
          const a = document.querySelector('article.bd-article');
          a.insertAdjacentHTML('beforeend', '<p>area $\\\\pi DL$ and \\\\eta = 1$</p>'
            + '<div class="cell_output"><img src="x.png" alt="x.png"></div>'
            + '<div style="overflow:hidden"><table><tr>' + '<td>column column column</td>'.repeat(20)
            + '</tr></table></div>');
        }""")
        assert [t for t in pg.evaluate(PROSE_TEXT_JS) if re.search(RAW_TEX, t)], "raw TeX not caught"
        typed = ("Thesis: 4e+04 rpm; this book: 3.666e+04 rpm. With C_D = 0.6, I_P/I_R = 0.2 and ε0 = 0.3 the "
                 "viton 60 is already scored with rig.viton_threshold_45psig.")
        found = raw_symbols([typed])
        assert len(found) == 8, f"typed symbols not all caught: {found}"
        assert not raw_symbols(["Thesis: 40,000 rpm; this book: 36,658 rpm, ε₀ = 0.3 and Viton 60 (Fig. 3.4.8), "
                                "8.91 × 10⁻⁵ s, version 2.3.0, a ps2 case"]), "a reader's text taken for typed symbols"

        figures = pg.evaluate(FIGURES_JS)
        assert figures["uncaptioned"] and figures["bad_alt"], "an uncaptioned image not caught"
        assert pg.evaluate(OVERFLOW_JS), "a table cut off by the column not caught"
        # the introduction has no Overview and so no verdict: the check says so
        assert pg.evaluate(VERDICT_JS), "a page without an Overview's verdict not caught"
        pg.evaluate("""() => {
          const a = document.querySelector('article.bd-article');
          a.querySelectorAll('div[style="overflow:hidden"]').forEach(d => d.remove());
          a.insertAdjacentHTML('beforeend', '<mjx-container display="true" style="display:block;width:3000px">'
            + '<mjx-merror data-mjx-error="\\\\tag not allowed in split environment">x</mjx-merror></mjx-container>'
            + '<figure><img src="y.png" alt="a figure"><figcaption><span class="caption-number">Fig. 15 </span>'
            + 'Against the thesis (2 predictions): agrees on '
            + 'viton threshold at 45 psig; cannot judge experiment within 10 per cent.</figcaption></figure>'
            + '<div style="height:25000px"></div>');
        }""")
        assert pg.evaluate(MATHJAX_ERRORS_JS), "a MathJax error not caught"
        assert any("mjx-container" in w for w in pg.evaluate(OVERFLOW_JS)), "a display equation too wide not caught"
        pg.evaluate("""() => document.querySelectorAll('mjx-merror').forEach(e => e.parentElement.remove())""")
        pg.evaluate("""() => document.querySelector('article.bd-article').insertAdjacentHTML('beforeend',
          '<mjx-container display="true" style="display:block;overflow-x:auto;max-width:100%">'
          + '<span style="display:inline-block;width:2500px">x</span></mjx-container>')""")
        assert any("mjx-container" in w for w in pg.evaluate(OVERFLOW_JS)), "an equation scrolling in its box not caught"
        assert ledger_label_captions(pg.evaluate(CAPTIONS_JS)), "a caption listing ledger labels not caught"
        assert pg.evaluate(SPHINX_NUMBERS_JS) == ["Fig. 15"], "a book-wide figure number not caught"
        assert pg.evaluate(HEIGHT_JS) > height_limit(PAGES[0]), "a page taller than its limit not caught"
        assert pg.evaluate(WIDTH_JS) <= 0, "the introduction scrolls sideways before anything is added"
        pg.evaluate("""() => document.querySelector('article.bd-article').insertAdjacentHTML('beforeend',
          '<div style="width:1600px">a signature wider than the page</div>')""")
        assert pg.evaluate(WIDTH_JS) > 0, "a page that scrolls sideways not caught"
        # a sentence caption passes, and so does a verdict line in an Overview
        assert not ledger_label_captions(["Fig. 3.4.8 rebuilt: the thesis' threshold speeds, which the book's "
                                          "reproduce within 5 per cent."])
        pg.evaluate("""() => {
          const top = document.querySelector('article.bd-article section');
          top.insertAdjacentHTML('afterbegin', '<h1>t</h1><section><h2>Overview</h2>'
            + '<div class="chapter-verdict"><p>Verdict: reproduces</p></div></section>');
        }""")
        assert not pg.evaluate(VERDICT_JS), f"a verdict in the Overview not found: {pg.evaluate(VERDICT_JS)}"
        # an API entry whose only example is its method's, or whose Examples rubric has no doctest, is bare; an
        # entry with its own Examples and doctest is not
        pg.evaluate("""() => document.querySelector('article.bd-article').insertAdjacentHTML('beforeend',
          '<dl class="py class"><dt id="m.Bare">Bare</dt><dd><p>A class.</p>'
          + '<dl class="py method"><dt id="m.Bare.f">f</dt><dd><p class="rubric">Examples</p>'
          + '<div class="doctest"><pre>&gt;&gt;&gt; 1</pre></div></dd></dl></dd></dl>'
          + '<dl class="py function"><dt id="m.prose">prose</dt><dd><p class="rubric">Examples</p><p>Text.</p></dd></dl>'
          + '<dl class="py exception"><dt id="m.Shown">Shown</dt><dd><p class="rubric">Examples</p>'
          + '<div class="doctest"><pre>&gt;&gt;&gt; 1</pre></div></dd></dl>')""")
        assert pg.evaluate(ENTRIES_WITHOUT_EXAMPLE_JS) == ["m.Bare", "m.prose"], "entries without an example not caught"
    finally:
        ctx.close()
