"""Plain-text forms of ledger values and tables.

Examples
--------
>>> from gbcore.ledger.text import format_value
>>> format_value(525.3750961930092), format_value(8.912e-5), format_value([0.95, 3.06, 2.8])
('525.4', '8.912 × 10⁻⁵', '0.95, 3.06, 2.8')
"""
from __future__ import annotations

import math
from typing import Any

from .registry import CHAPTERS, JUDGES, Entry

_SUPERSCRIPTS = str.maketrans("-0123456789", "⁻⁰¹²³⁴⁵⁶⁷⁸⁹")


def format_number(x: float, digits: int = 4) -> str:
    """A number as a reader reads it: ``digits`` significant digits, never in e-notation.

    A number of 1,000 or more up to a billion is written whole with thousands separators (a speed of
    36,658 rpm, not ``3.666e+04`` rpm: rounding it to ``digits`` would only hide digits); a very small or very
    large one as a power of ten.

    Examples
    --------
    >>> [format_number(v) for v in (0.3083, 40000.0, 36658.4, 1920.0, 8.91e-05, -2.5e-13, 0.0, 2.6e10)]
    ['0.3083', '40,000', '36,658', '1,920', '8.91 × 10⁻⁵', '−2.5 × 10⁻¹³', '0', '2.6 × 10¹⁰']
    """
    if not math.isfinite(x):
        return str(x)
    if x == 0:
        return "0"
    if 1e3 <= abs(x) < 1e9:
        return f"{round(x):,}".replace("-", "−")
    if 1e-3 <= abs(x) < 1e3:
        return f"{x:.{digits}g}".replace("-", "−")
    mantissa, exponent = f"{x:.{digits}e}".split("e")
    mantissa = mantissa.rstrip("0").rstrip(".")
    return f"{mantissa} × 10{str(int(exponent)).translate(_SUPERSCRIPTS)}".replace("-", "−", 1)


def format_complex(z: complex, decimals: int = 8) -> str:
    """A complex number as a reader writes it: ``a + bi`` with ``decimals`` decimals and a true minus sign (not
    Python's ``(-0.0033+0.1765j)``).

    Examples
    --------
    An eigenvalue s/ω of the whirl system (a slowly decaying forward whirl):

    >>> format_complex(-0.00334889 + 0.17651697j)
    '−0.00334889 + 0.17651697i'
    >>> format_complex(complex(0.5, -2.0), decimals=2)
    '0.50 − 2.00i'
    """
    z = complex(z)
    real = f"{z.real:.{decimals}f}".replace("-", "−")
    sign = "−" if z.imag < 0 else "+"
    return f"{real} {sign} {abs(z.imag):.{decimals}f}i"


def format_value(v: Any, digits: int = 4) -> str:
    """Short text form of a thesis or book value for tables and sentences: a number by ``format_number``,
    a two-value range as "lo to hi", a short column comma-separated.

    Examples
    --------
    >>> format_value([0.45, 0.5]), format_value(40000), format_value([0.3083, 0.5, 0.3949]), format_value(None)
    ('0.45 to 0.5', '40,000', '0.3083, 0.5, 0.3949', '—')
    """
    if v is None:
        return "—"
    if isinstance(v, str):
        return v
    if isinstance(v, (list, tuple)):
        if len(v) == 2:
            return f"{format_value(v[0], digits)} to {format_value(v[1], digits)}"
        if len(v) > 6:
            return ", ".join(format_value(x, 3) for x in v[:3]) + f", … ({len(v)} values)"
        return ", ".join(format_value(x, digits) for x in v)
    try:
        return format_number(float(v), digits)
    except (TypeError, ValueError):
        return str(v)


def _tol_text(e: Entry) -> str:
    if e.tolerance is None:
        return ""
    return f"±{e.tolerance:g}" + ("" if e.tolerance_kind == "absolute" else " rel")


def format_table(entries: list[Entry], models=None) -> str:
    """Plain-text table of ledger entries, grouped by chapter, one status column per model.

    Examples
    --------
    A row built by hand (:func:`gbcore.ledger.entry` computes real ones), with the clean theory's
    column only: the chapter's title, then the row (id, kind, status, thesis and book values, tolerance,
    source) and its note.

    >>> from gbcore.ledger.registry import Ruling
    >>> e = Entry(id="design.Q", chapter="design", source="section 3.4", thesis=524.9, book=525.375, unit="",
    ...           tolerance=0.005, tolerance_kind="relative", why="", status="agrees", expect="agrees",
    ...           note="Q recomputed from the groups", kind="arithmetic",
    ...           verdicts={"reference": Ruling("reference", 525.375, "agrees", "agrees", "")})
    >>> lines = format_table([e], models=["reference"]).splitlines()
    >>> lines[0]
    '== Design bearing and support groups (sections 3.4, 4.1)'
    >>> lines[1].split()
    ['design.Q', 'arithmetic', 'ref:agrees', 'thesis', '524.9', 'book', '525.4', '±0.005', 'rel', 'section', '3.4']
    >>> lines[2].strip()
    'Q recomputed from the groups'
    """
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
