"""The ledger's HTML tables, for the book's ledger page.

Examples
--------
>>> from gbcore.ledger.compute import ledger
>>> from gbcore.ledger.html import chapter_anchor, html_table
>>> chapter_anchor("design"), html_table(ledger("design")).startswith("<")
('ledger-design', True)
"""
from __future__ import annotations

from typing import Any

from .registry import CHAPTERS, JUDGES, KINDS, SAME_NOTE, Entry
from .text import _tol_text, format_value

_COLOURS = {"agrees": "#1a7f37", "differs": "#b35900", "not checkable": "#6e7781"}
_HEADERS = {"reference": "clean theory", "thesis program": "program", "printout fit": "printout fit",
            "full film": "full film"}


def chapter_anchor(chapter: str) -> str:
    """The HTML id of a chapter's group on the ledger page.

    Examples
    --------
    >>> chapter_anchor("rig"), f"<a href='#{chapter_anchor('rig')}'>"
    ('ledger-rig', "<a href='#ledger-rig'>")
    """
    return f"ledger-{chapter}"


def html_contents(entries: list[Entry]) -> str:
    """An HTML list of links to each chapter's group of :func:`html_table`, with its counts.

    Examples
    --------
    >>> from gbcore.ledger.registry import entry
    >>> print(html_contents([entry("design.load"), entry("design.Q")]))
    <ul class='ledger-contents'><li><a href='#ledger-design'>Design bearing and support groups (sections 3.4, 4.1)</a> — 2 rows, 0 predictions (0 reproduced by the clean theory)</li></ul>
    """
    import html

    items = []
    for chap, title in CHAPTERS.items():
        rows = [e for e in entries if e.chapter == chap]
        if rows:
            p = [e for e in rows if e.kind == "prediction"]
            n = sum(e.status == "agrees" for e in p)
            items.append(f"<li><a href='#{chapter_anchor(chap)}'>{html.escape(title)}</a> — "
                         f"{len(rows)} {'row' if len(rows) == 1 else 'rows'}, {len(p)} "
                         f"{'prediction' if len(p) == 1 else 'predictions'} ({n} reproduced by the clean theory)</li>")
    return "<ul class='ledger-contents'>" + "".join(items) + "</ul>"


def html_table(entries: list[Entry], numbers: dict | None = None) -> str:
    """HTML tables of ledger entries, one per chapter, for the book's ledger page.

    Each entry is one row (number, id, one status cell per model, kind, thesis, book, tolerance)
    and a second, full-width row with the source, the thesis' words and the notes.  The status cells
    come right after the id, so they stay in view on a narrow page.  ``numbers`` maps ids to the
    numbers of the overview figure.

    Examples
    --------
    Two rows of the design chapter, the first numbered 1 as in the overview figure: one table under its
    chapter's heading, and two table rows per entry.

    >>> import re
    >>> from gbcore.ledger.registry import entry
    >>> page = html_table([entry("design.load"), entry("design.Q")], numbers={"design.load": 1})
    >>> re.findall("<h3 id='(.*?)'>", page), page.count("<table"), page.count("<tr><td>"), page.count("<tr class='note'>")
    (['ledger-design'], 1, 2, 2)
    >>> "<tr><td>1</td><td><code>design.load</code></td>" in page
    True
    """
    import html

    def esc(v: Any) -> str:
        return html.escape(format_value(v))

    style = ("<style>table.ledger{font-size:0.78em;border-collapse:collapse;width:100% !important;"
             "table-layout:fixed !important}"
             "table.ledger td,table.ledger th{padding:2px 4px;vertical-align:top;overflow-wrap:anywhere}"
             "table.ledger col.n{width:4%}table.ledger col.id{width:21%}table.ledger col.st{width:9%}"
             "table.ledger col.kind{width:8%}table.ledger col.tol{width:8%}table.ledger col.val{width:16%}"
             "table.ledger tr.note td{color:#444;border-bottom:1px solid #ddd;padding-bottom:6px}"
             "table.ledger code{font-size:0.95em}table.ledger .in{font-style:italic}</style>")
    parts = [style]
    for chap, title in CHAPTERS.items():
        rows = [e for e in entries if e.chapter == chap]
        if not rows:
            continue
        preds = [e for e in rows if e.kind == "prediction"]
        kinds = {k: sum(e.kind == k for e in rows) for k in KINDS}
        parts.append(f"<h3 id='{chapter_anchor(chap)}'>{html.escape(title)}</h3><p>{len(rows)} {'row' if len(rows) == 1 else 'rows'}: "
                     + ", ".join(f"{n} {k}{'s' if n != 1 else ''}" for k, n in kinds.items() if n)
                     + (f". Of the {len(preds)} {'prediction' if len(preds) == 1 else 'predictions'} the clean "
                        f"theory reproduces {sum(e.status == 'agrees' for e in preds)}.</p>" if preds
                        else ". No prediction of the thesis.</p>"))
        parts.append("<table class='ledger'><colgroup><col class='n'><col class='id'>"
                     + "<col class='st'>" * len(JUDGES)
                     + "<col class='kind'><col class='val'><col class='val'><col class='tol'></colgroup><thead><tr><th>#</th><th>id</th>"
                     + "".join(f"<th>{_HEADERS.get(m, m)}</th>" for m in JUDGES)
                     + "<th>kind</th><th>thesis</th><th>book (clean theory)</th><th>tolerance</th>"
                       "</tr></thead><tbody>")
        for e in rows:
            unit = f" {html.escape(e.unit)}" if e.unit else ""
            cells = []
            for m in JUDGES:
                v = e.verdicts.get(m)
                if v is None:
                    cells.append("<td>—</td>")
                    continue
                label = {"agrees": "agrees", "differs": "differs", "not checkable": "no data"}[v.status]
                cls = " class='in'" if v.sample == "in" else ""
                tip = html.escape(f"{m}: {format_value(v.book)} — {v.note}", quote=True)
                cells.append(f"<td{cls} title=\"{tip}\" style='color:{_COLOURS[v.status]};font-weight:bold'>"
                             f"{label}{' (evidence)' if v.sample == 'in' else ''}</td>")
            ocr = " <em>(OCR reconstructed)</em>" if e.ocr == "reconstructed" else (
                " <em>(lost in the OCR)</em>" if e.ocr == "lost" else "")
            num = "" if numbers is None or e.id not in numbers else str(numbers[e.id])
            parts.append(
                f"<tr><td>{num}</td><td><code>{html.escape(e.id)}</code></td>{''.join(cells)}"
                f"<td>{e.kind}</td><td>{esc(e.thesis)}{unit if e.thesis is not None else ''}{ocr}</td>"
                f"<td>{esc(e.book)}{unit}</td><td title=\"{html.escape(e.why, quote=True)}\">{_tol_text(e)}</td>"
                "</tr>")
            notes = [f"<b>{html.escape(e.source)}</b>"]
            if e.quote:
                notes.append(f"<em>“{html.escape(e.quote)}”</em>")
            for m in JUDGES:
                v = e.verdicts.get(m)
                if v is not None and (m == "reference" or v.note != SAME_NOTE):
                    fit = "" if not v.fitted else " [fitted: " + ", ".join(
                        f"{html.escape(k)} = {format_value(x)}" for k, x in v.fitted.items()) + "]"
                    notes.append(f"<b>{html.escape(m)}</b>: {html.escape(v.note)}{fit}"
                                 + ("" if m == "reference" else f" ({esc(v.book)}{unit})"))
            if e.ocr_note:
                notes.append(f"<b>OCR</b>: {html.escape(e.ocr_note)}")
            if e.why:
                notes.append(f"<b>tolerance</b>: {html.escape(e.why)}")
            parts.append(f"<tr class='note'><td></td><td colspan='{len(JUDGES) + 5}'>{' — '.join(notes)}</td></tr>")
        parts.append("</tbody></table>")
    return "\n".join(parts)
