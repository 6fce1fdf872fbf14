"""The reproducibility ledger: one entry per number the thesis states.

Each entry pairs a number (or range, or qualitative claim) printed in the
thesis with the value the book computes **now**, live, from :mod:`gbcore`.
An entry is declared with :func:`claim` in one of the modules of
:mod:`gbcore.ledger.claims`; its book value is the return value of the decorated
function.  Nothing here is typed in: the decorated function computes it.

The verdict is not typed in either.  Each claim *declares* what the book says
about it (``expect="agrees"`` or ``expect="differs"`` with a note that explains
the gap), and the live comparison computes the status from the tolerance.  The
test suite checks that the two coincide, so a change in gbcore that moves a
number across its tolerance fails the tests in both directions.

Comparison rules
----------------
* number against number: ``|book - thesis| <= tol`` (absolute) or
  ``<= tol * |thesis|`` (relative);
* ``[low, high]`` thesis range against a number: ``low - t <= book <= high + t``
  with ``t`` the tolerance (relative tolerances scale with the range's ends);
* range against range: each end compared as a number;
* a qualitative claim (a string): the function returns ``(text, holds)``
  and the entry agrees when ``holds`` is true.
"""
from __future__ import annotations

import math
from dataclasses import dataclass, field
from typing import Any, Callable

from ..theory.cache import disk_cached

#: chapters in book order, with the modules that declare their claims
CHAPTERS: dict[str, str] = {
    "design": "Design bearing and support groups (sections 3.4, 4.1, 6.1)",
    "film": "Chapter 3, part 1: the gas film of a hybrid bearing (Figs 3.3.2, 3.4.1-3.4.5)",
    "reynolds": "Chapter 2: linearized ph against the full Reynolds equation",
    "stability": "Chapter 3: stability of translatory whirl (Figs 3.3.1, 3.3.3, 3.4.6-3.4.16)",
    "orings": "Chapter 5: O-ring dynamic tests",
    "rig": "Chapters 4 and 6: the test rig",
    "ausman": "Appendix II: the 1969 paper",
    "ross": "Cross-check with ROSS",
}

_STATUSES = ("agrees", "differs")


@dataclass(frozen=True)
class Claim:
    """A declared ledger entry, before its book value is computed."""

    id: str
    chapter: str
    source: str
    thesis: Any
    unit: str
    tolerance: float | None
    tolerance_kind: str
    why: str
    expect: str
    note: str
    compute: Callable[[], Any] = field(compare=False, repr=False)


@dataclass(frozen=True)
class Entry:
    """A ledger entry with its live book value and computed status."""

    id: str
    chapter: str
    source: str
    thesis: Any
    book: Any
    unit: str
    tolerance: float | None
    tolerance_kind: str
    why: str
    status: str
    expect: str
    note: str

    def as_dict(self) -> dict:
        """JSON-ready form with the keys of ``python -m gbcore ledger --json``."""
        return {
            "id": self.id, "chapter": self.chapter, "source": self.source,
            "thesis": _jsonable(self.thesis), "book": _jsonable(self.book), "unit": self.unit,
            "tolerance": self.tolerance, "tolerance_kind": self.tolerance_kind,
            "tolerance_why": self.why, "status": self.status, "expected_status": self.expect,
            "note": self.note,
        }


_REGISTRY: dict[str, Claim] = {}


def claim(id: str, *, chapter: str, source: str, thesis: Any, unit: str = "",
          tolerance: float | None = None, tolerance_kind: str = "relative", why: str = "",
          expect: str = "agrees", note: str = "") -> Callable:
    """Declare a ledger entry; the decorated zero-argument function computes the book value.

    Parameters
    ----------
    id : str
        Unique, stable identifier (e.g. ``"design.Q"``).
    chapter : str
        A key of :data:`CHAPTERS`.
    source : str
        Where the thesis states the value, e.g. ``"section 3.4"`` or ``"Fig. 3.3.1"``.
    thesis : float, [low, high] or str
        The thesis' value as printed (a range where it gives one; a short
        sentence for a qualitative claim).
    unit : str
        Unit of the value ("" for dimensionless).
    tolerance : float or None
        Allowed gap (``None`` for qualitative claims).
    tolerance_kind : {"relative", "absolute"}
    why : str
        Why this tolerance (the precision the thesis prints it to, a graph reading, ...).
    expect : {"agrees", "differs"}
        What the book states about this number.  A ``"differs"`` claim must carry a note.
    note : str
        One line: what the entry shows, and for a gap, its explanation.
    """
    if chapter not in CHAPTERS:
        raise ValueError(f"chapter must be one of {list(CHAPTERS)}; got {chapter!r}")
    if expect not in _STATUSES:
        raise ValueError(f"expect must be one of {_STATUSES}; got {expect!r}")
    if tolerance_kind not in ("relative", "absolute"):
        raise ValueError(f"tolerance_kind must be 'relative' or 'absolute'; got {tolerance_kind!r}")
    if not isinstance(thesis, str) and tolerance is None:
        raise ValueError(f"claim {id!r}: a numeric thesis value needs a tolerance")

    def register(fn: Callable[[], Any]) -> Callable[[], Any]:
        if id in _REGISTRY:
            raise ValueError(f"duplicate ledger id {id!r}")
        _REGISTRY[id] = Claim(id, chapter, source, thesis, unit, tolerance, tolerance_kind,
                              why, expect, note, fn)
        return fn

    return register


def _load_claims() -> None:
    """Import :mod:`gbcore.ledger.claims`, which lists every claim module, so that their claims register."""
    from .claims import MODULES  # noqa: F401  (importing the package registers every claim)


def _within(book: float, thesis: float, tol: float, kind: str) -> bool:
    allowed = tol * abs(thesis) if kind == "relative" else tol
    return abs(float(book) - float(thesis)) <= allowed * (1.0 + 1e-12)


def compare(thesis: Any, book: Any, tolerance: float | None, kind: str) -> bool:
    """Whether ``book`` agrees with ``thesis`` under the rules of this module."""
    if isinstance(thesis, str):
        if not (isinstance(book, tuple) and len(book) == 2):
            raise TypeError("a qualitative claim's function must return (text, holds)")
        return bool(book[1])
    if isinstance(book, (list, tuple)) and not isinstance(thesis, (list, tuple)):
        raise TypeError("a numeric claim's function must return a number")
    values = book if isinstance(book, (list, tuple)) else [book]
    if any(v is None or not math.isfinite(float(v)) for v in values):
        return False
    if isinstance(thesis, (list, tuple)):
        lo, hi = thesis
        if isinstance(book, (list, tuple)):
            return _within(book[0], lo, tolerance, kind) and _within(book[1], hi, tolerance, kind)
        t_lo = tolerance * abs(lo) if kind == "relative" else tolerance
        t_hi = tolerance * abs(hi) if kind == "relative" else tolerance
        return lo - t_lo <= float(book) <= hi + t_hi
    return _within(book, thesis, tolerance, kind)


@disk_cached("ledger-claim")
def _book_value(claim_id: str):
    """The book value of a declared claim, computed once per code version (:mod:`gbcore.theory.cache`)."""
    return _REGISTRY[claim_id].compute()


def evaluate(c: Claim) -> Entry:
    """Compute one declared claim now: its live book value and status (a failed computation is reported).

    The value is computed by the claim's own function, once per version of
    gbcore's source (the disk cache of :mod:`gbcore.theory.cache`; a failure is
    never cached).
    """
    try:
        book = _book_value(c.id) if _REGISTRY.get(c.id) is c else c.compute()
        status = "agrees" if compare(c.thesis, book, c.tolerance, c.tolerance_kind) else "differs"
        note = c.note
    except Exception as exc:  # a failed computation is reported, never hidden
        book = None
        status = "differs"
        note = f"computation failed: {type(exc).__name__}: {exc}"
    if isinstance(book, tuple) and isinstance(c.thesis, str):
        book = book[0]
    return Entry(c.id, c.chapter, c.source, c.thesis, book, c.unit, c.tolerance, c.tolerance_kind,
                 c.why, status, c.expect, note)


def declared(chapter: str | None = None) -> list[Claim]:
    """All declared claims (optionally of one chapter), in declaration order."""
    _load_claims()
    return [c for c in _REGISTRY.values() if chapter is None or c.chapter == chapter]


def ledger(chapter: str | None = None) -> list[Entry]:
    """Compute the ledger now: every claim's live book value and status."""
    return [evaluate(c) for c in declared(chapter)]


def entry(id: str) -> Entry:
    """Compute one ledger entry by id."""
    _load_claims()
    if id not in _REGISTRY:
        raise ValueError(f"no ledger entry {id!r}; known ids: {sorted(_REGISTRY)}")
    return evaluate(_REGISTRY[id])


def _jsonable(v: Any) -> Any:
    if isinstance(v, tuple):
        return [_jsonable(x) for x in v]
    if isinstance(v, list):
        return [_jsonable(x) for x in v]
    if isinstance(v, float):
        return v if math.isfinite(v) else None
    if hasattr(v, "item"):  # numpy scalar
        return _jsonable(v.item())
    return v


def format_value(v: Any, digits: int = 4) -> str:
    """Short text form of a thesis or book value for tables."""
    if v is None:
        return "—"
    if isinstance(v, str):
        return v
    if isinstance(v, (list, tuple)):
        return "[" + ", ".join(format_value(x, digits) for x in v) + "]"
    return f"{float(v):.{digits}g}"


def format_table(entries: list[Entry]) -> str:
    """Plain-text table of ledger entries, grouped by chapter."""
    lines = []
    for chap, title in CHAPTERS.items():
        rows = [e for e in entries if e.chapter == chap]
        if not rows:
            continue
        lines.append(f"== {title}")
        w = max(len(e.id) for e in rows)
        for e in rows:
            tol = "" if e.tolerance is None else (
                f"±{e.tolerance:g}{'' if e.tolerance_kind == 'absolute' else ' rel'}")
            lines.append(f"  {e.id:<{w}}  {e.status:<7}  thesis {format_value(e.thesis):<12} "
                         f"book {format_value(e.book):<12} {e.unit:<8} {tol:<10} {e.source}")
            if e.note:
                lines.append(f"  {'':<{w}}           {e.note}")
    return "\n".join(lines)


def html_table(entries: list[Entry]) -> str:
    """HTML tables of ledger entries, one per chapter, for the book's ledger page.

    Each entry is one row (id, source, thesis, book, tolerance, status) and a
    second, full-width row with its note; hovering over a tolerance shows why.
    """
    import html

    def esc(v: Any) -> str:
        return html.escape(format_value(v))

    style = ("<style>table.ledger{font-size:0.78em;border-collapse:collapse;width:100%}"
             "table.ledger td,table.ledger th{padding:2px 6px;vertical-align:top}"
             "table.ledger tr.note td{color:#555;border-bottom:1px solid #ddd;padding-bottom:6px}"
             "table.ledger code{font-size:0.95em}</style>")
    parts = [style]
    for chap, title in CHAPTERS.items():
        rows = [e for e in entries if e.chapter == chap]
        if not rows:
            continue
        n_ok = sum(e.status == "agrees" for e in rows)
        parts.append(f"<h3>{html.escape(title)}</h3><p>{len(rows)} entries: {n_ok} agree, "
                     f"{len(rows) - n_ok} differ.</p>")
        parts.append("<table class='ledger'><thead><tr><th>id</th><th>source</th><th>thesis</th>"
                     "<th>book</th><th>tolerance</th><th>status</th></tr></thead><tbody>")
        for e in rows:
            tol = "" if e.tolerance is None else (
                f"±{e.tolerance:g}" + ("" if e.tolerance_kind == "absolute" else " rel."))
            unit = f" {html.escape(e.unit)}" if e.unit else ""
            colour = "#1a7f37" if e.status == "agrees" else "#b35900"
            parts.append(
                f"<tr><td><code>{html.escape(e.id)}</code></td><td>{html.escape(e.source)}</td>"
                f"<td>{esc(e.thesis)}{unit}</td><td>{esc(e.book)}{unit}</td>"
                f"<td title='{html.escape(e.why)}'>{tol}</td>"
                f"<td style='color:{colour};font-weight:bold'>{e.status}</td></tr>"
                f"<tr class='note'><td colspan='6'>{html.escape(e.note)}"
                f"{' — tolerance: ' + html.escape(e.why) if e.why else ''}</td></tr>")
        parts.append("</tbody></table>")
    return "\n".join(parts)
