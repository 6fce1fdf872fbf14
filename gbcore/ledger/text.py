"""Plain-text forms of ledger values and tables.

Examples
--------
>>> from gbcore.ledger.text import format_value
>>> format_value(525.3750961930092), format_value([0.000557, 0.000156])
('525.4', '[0.000557, 0.000156]')
"""
from __future__ import annotations

from typing import Any

from .registry import CHAPTERS, JUDGES, Entry

def format_value(v: Any, digits: int = 4) -> str:
    """Short text form of a thesis or book value for tables."""
    if v is None:
        return "—"
    if isinstance(v, str):
        return v
    if isinstance(v, (list, tuple)):
        if len(v) > 6:
            return "[" + ", ".join(format_value(x, 3) for x in v[:3]) + f", … ({len(v)} values)]"
        return "[" + ", ".join(format_value(x, digits) for x in v) + "]"
    try:
        return f"{float(v):.{digits}g}"
    except (TypeError, ValueError):
        return str(v)


def _tol_text(e: Entry) -> str:
    if e.tolerance is None:
        return ""
    return f"±{e.tolerance:g}" + ("" if e.tolerance_kind == "absolute" else " rel")


def format_table(entries: list[Entry], models=None) -> str:
    """Plain-text table of ledger entries, grouped by chapter, one status column per model."""
    ms = [m for m in JUDGES if models is None or m in models]
    short = {"reference": "ref", "thesis program": "prog", "printout fit": "fit", "full film": "full"}
    lines = []
    for chap, title in CHAPTERS.items():
        rows = [e for e in entries if e.chapter == chap]
        if not rows:
            continue
        lines.append(f"== {title}")
        w = max(len(e.id) for e in rows)
        for e in rows:
            st = "  ".join(f"{short[m]}:{_short_status(e, m):<8}" for m in ms)
            lines.append(f"  {e.id:<{w}}  {e.kind:<11}  {st}  thesis {format_value(e.thesis):<12} "
                         f"book {format_value(e.book):<12} {e.unit:<6} {_tol_text(e):<10} {e.source}")
            if e.note:
                lines.append(f"  {'':<{w}}  {e.note}")
    return "\n".join(lines)


def _short_status(e: Entry, m: str) -> str:
    v = e.verdicts.get(m)
    if v is None:
        return "—"
    s = {"agrees": "agrees", "differs": "differs", "not checkable": "no data"}[v.status]
    return s + ("*" if v.sample == "in" else "")
