"""The ledger page's short tables: one per chapter, one line per claim, that fit the text column.

Each line holds the claim's number (as in the heat map), what the thesis says (its words shortened; the full
words, the source and every model's note in the tooltip), the thesis' value, the clean theory's, and one
verdict per model; the ledger id is the last column, small.  Built from :class:`gbcore.ledger.registry.Entry`
objects alone.

Examples
--------
>>> from gbcore.ledger.registry import entry
>>> from gbcore.views.plotting.ledger_tables import chapter_tables
>>> html = chapter_tables([entry("design.Q"), entry("film.below_lund")])
>>> html.count("<table")
2
"""
from __future__ import annotations

import html

from .tables import KIND_PHRASES

__all__ = ["chapter_tables", "CLAIM_CHARS"]

#: a claim's words are cut to this many characters in the table (the whole in its tooltip)
CLAIM_CHARS = 80
_WORDS = {"agrees": "agrees", "differs": "differs", "not checkable": "no data"}
_COLOURS = {"agrees": "#1a7f37", "differs": "#b35900", "not checkable": "#6e7781"}
_HEADERS = {"reference": "clean theory", "thesis program": "program", "printout fit": "fit"}
_STYLE = ("<style>table.ledger-short{font-size:0.78em;line-height:1.3;border-collapse:collapse;width:100%;"
          "margin-bottom:1em;table-layout:fixed}"
          "table.ledger-short col.n{width:4%}table.ledger-short col.claim{width:52%}"
          "table.ledger-short col.val{width:12.5%}table.ledger-short col.v{width:6%}"
          "table.ledger-short th{white-space:nowrap;text-align:left;padding:2px 5px;border-bottom:1.5px solid #444;"
          "word-break:keep-all;hyphens:none}"
          "table.ledger-short td{padding:2px 4px;vertical-align:top;border-bottom:1px solid #e4e4e4;"
          "overflow-wrap:break-word}"
          "table.ledger-short td.v{white-space:nowrap;font-weight:600}"
          "table.ledger-short td.n{color:#666}</style>")


def _short(text: str, n: int = CLAIM_CHARS) -> str:
    text = " ".join(text.split())
    return text if len(text) <= n else text[: n - 1].rsplit(" ", 1)[0] + " …"


def _value(v, unit: str) -> str:
    from ...ledger import format_value

    s = format_value(v, 3)
    if isinstance(v, str):
        return _short(s, 40)
    return f"{s} {unit}".strip() if v is not None and unit else s


def _line(e, number, models) -> str:
    esc = html.escape
    tip = [e.source, e.quote] + [f"{m}: {v.note}" for m, v in e.verdicts.items() if v.note]
    claim = e.quote or (e.thesis if isinstance(e.thesis, str) else e.source)
    # (the row's ledger id in the number's tooltip: a column of ids broke them mid-word in a narrow column)
    cells = [f"<td class='n' title=\"ledger row {esc(e.id, quote=True)}\">{number}</td>",
             f"<td title=\"{esc(' — '.join(t for t in tip if t), quote=True)}\">{esc(_short(claim))}"
             + (f" <i>({esc(e.kind)})</i>" if e.kind != "prediction" else "") + "</td>",
             f"<td>{esc(_value(e.thesis, e.unit))}</td>", f"<td>{esc(_value(e.book, e.unit))}</td>"]
    for m in models:
        v = e.verdicts.get(m)
        if v is None:
            cells.append("<td class='v'>—</td>")
        else:
            word = "evidence" if v.sample == "in" else _WORDS[v.status]
            cells.append(f"<td class='v' style='color:{_COLOURS[v.status]}'>{word}</td>")
    return "<tr>" + "".join(cells) + "</tr>"


def chapter_tables(entries, numbers: dict | None = None) -> str:
    """HTML: for each chapter of the ledger, a heading (the anchor the chapters link to), a count and a short table.

    Parameters
    ----------
    entries : list of gbcore.ledger.registry.Entry
        The ledger's rows (``gbcore.ledger.registry.ledger``).
    numbers : dict, optional
        Each row's number in the heat map, by id (default: its place in ``entries``, from 1).

    Examples
    --------
    >>> import re
    >>> from gbcore.ledger.registry import entry
    >>> page = chapter_tables([entry("design.Q"), entry("film.below_lund")])
    >>> re.findall(r"<h3 id='([^']+)'>", page)
    ['ledger-design', 'ledger-film']
    >>> re.findall(r"<p>(.*?)</p>", page)[1]
    'The clean theory reproduces 0 of its 1 prediction.'
    """
    from ...ledger import CHAPTERS, JUDGES, chapter_anchor

    numbers = numbers or {e.id: i + 1 for i, e in enumerate(entries)}
    cols = ("<colgroup><col class='n'><col class='claim'><col class='val'><col class='val'>"
            + "<col class='v'>" * len(JUDGES) + "</colgroup>")
    head = ("<tr><th>#</th><th>the thesis says</th><th>thesis</th><th>book</th>"
            + "".join(f"<th>{_HEADERS.get(m, m)}</th>" for m in JUDGES) + "</tr>")
    parts = [_STYLE]
    for chap, title in CHAPTERS.items():
        rows = [e for e in entries if e.chapter == chap]
        if not rows:
            continue
        preds = [e for e in rows if e.kind == "prediction"]
        others = [e for e in rows if e.kind != "prediction"]
        n = sum(e.status == "agrees" for e in preds)
        count = (f"The clean theory reproduces {n} of its {len(preds)} "
                 f"{'prediction' if len(preds) == 1 else 'predictions'}"
                 if preds else "No prediction of the thesis")
        kinds = sorted({e.kind for e in others}, key=[e.kind for e in rows].index)
        # (each kind named as a reader reads it: "calculations on the thesis' own inputs", not "arithmetic")
        named = ", ".join(KIND_PHRASES.get(k, (k, k + "s"))[0 if sum(e.kind == k for e in others) == 1 else 1]
                          for k in kinds)
        count += (f"; {len(others)} other {'row' if len(others) == 1 else 'rows'} ({named}) "
                  f"{'is' if len(others) == 1 else 'are'} not evidence, in the fold below the table." if others
                  else ".")

        def table(items):
            return (f"<div style='overflow-x:auto;max-width:100%'><table class='ledger-short'>{cols}<thead>{head}"
                    "</thead><tbody>" + "".join(_line(e, numbers.get(e.id, ""), JUDGES) for e in items)
                    + "</tbody></table></div>")

        parts.append(f"<h3 id='{chapter_anchor(chap)}'>{html.escape(title)}</h3><p>{count}</p>"
                     + (table(preds) if preds else "")
                     + (f"<details><summary>The {len(others)} {'row' if len(others) == 1 else 'rows'} that "
                        f"{'is' if len(others) == 1 else 'are'} not evidence ({named})</summary>"
                        + table(others) + "</details>" if others else ""))
    return "\n".join(parts)
