"""How a ledger row's book value is compared with the thesis, how its figures are read from its source, and its
JSON form.

The comparison rules:

* number against number: ``|book - thesis| <= tol`` (absolute) or ``<= tol * |thesis|`` (relative);
  a number against a ``[min, max]`` book range with ``within=True`` (a statement that values lie
  near one number over a stretch): every value within the tolerance of it;
* ``[low, high]`` thesis range against a number: ``low - t <= book <= high + t``
  (relative tolerances scale with the range's ends); range against range: each end as a number,
  or, for a statement that values lie in a range (``within=True``), both ends inside it;
* a column (a list of more than two values) against a column of the same length: every
  element as a number;
* an identity (thesis ``None``): the gap ``0 <= book <= tol``;
* a qualitative claim (a string): the function returns ``(text, holds)``; ``holds`` True
  agrees, False differs, None means the data to check it did not survive ("not checkable").

Examples
--------
>>> from gbcore.ledger.values import compare
>>> # within 0.5 %, 2 %
>>> compare(524.9, 525.375, 0.005, "relative"), compare(0.82, 0.780, 0.02,
...     "relative")
(True, False)
"""
from __future__ import annotations

import math
import re
from typing import Any


_FIG = re.compile(r"(?:(II),? )?Figs?\.? ?((?:\d+\.)*\d+)(?:\s*(?:-|–|to|and)\s*((?:\d+\.)*\d+))?")


def figures_in(source: str) -> tuple:
    """The thesis figures a source string names ("Fig. 3.3.1", "Figs 3.4.7-3.4.9"; Appendix II's as "II-4").

    Examples
    --------
    >>> figures_in("section 3.3, Fig. 3.3.2"), figures_in("Figs 3.4.7-3.4.9")
    (('3.3.2',), ('3.4.7', '3.4.8', '3.4.9'))
    >>> figures_in("Appendix II, Figs 9 and 10"), figures_in("section 4.1")
    (('II-9', 'II-10'), ())
    """
    appendix = "Appendix II" in source
    out = []
    for m in _FIG.finditer(source):
        a, b = m.group(2), m.group(3)
        pre = "II-" if (appendix or m.group(1)) and "." not in a else ""
        if b is None:
            out.append(pre + a)
            continue
        ha, hb = a.rsplit(".", 1) if "." in a else ("", a), b.rsplit(".", 1) if "." in b else ("", b)
        stem = ha[0] + "." if ha[0] else ""
        for n in range(int(ha[1]), int(hb[1]) + 1):
            out.append(pre + stem + str(n))
    seen = []
    for f in out:
        if f not in seen:
            seen.append(f)
    return tuple(seen)


def _within(book: float, thesis: float, tol: float, kind: str) -> bool:
    allowed = tol * abs(thesis) if kind == "relative" else tol
    return abs(float(book) - float(thesis)) <= allowed * (1.0 + 1e-12)


def compare(thesis: Any, book: Any, tolerance: float | None, kind: str, within: bool = False):
    """Whether ``book`` agrees with ``thesis`` under the rules of this module (None: not checkable).

    Examples
    --------
    A number within an absolute tolerance, a number inside a range, an identity's gap, and a
    qualitative claim whose data are lost:

    >>> compare(0.10, 0.12, 0.03, "absolute"), compare([0.45, 0.5], 0.52, 0.05, "relative")
    (True, True)
    >>> compare(None, 1e-9, 1e-6, "absolute"), compare("it rises", ("no data", None), None, "relative")
    (True, None)

    With ``within=True`` both ends of a book range must lie inside the thesis' range:

    >>> compare([0.134, 0.134], [0.121, 0.122], 0.0015, "absolute", within=True)
    False
    """
    if isinstance(thesis, str):
        if not (isinstance(book, tuple) and len(book) == 2):
            raise TypeError("a qualitative claim's function must return (text, holds)")
        return None if book[1] is None else bool(book[1])
    if isinstance(book, (list, tuple)) and not isinstance(thesis, (list, tuple)):
        if not within:
            raise TypeError("a numeric claim's function must return a number (or a [min, max] range with within=True)")
        return all(math.isfinite(float(b)) and _within(b, thesis, tolerance, kind) for b in book)
    values = book if isinstance(book, (list, tuple)) else [book]
    if any(v is None or not math.isfinite(float(v)) for v in values):
        return False
    if thesis is None:                                     # an identity: the gap itself
        return 0.0 <= float(book) <= tolerance * (1.0 + 1e-12)
    if isinstance(thesis, (list, tuple)):
        if len(thesis) != 2:
            if not isinstance(book, (list, tuple)) or len(book) != len(thesis):
                raise TypeError("a column claim's function must return a column of the same length")
            return all(_within(b, t, tolerance, kind) for b, t in zip(book, thesis))
        lo, hi = thesis
        t_lo = tolerance * abs(lo) if kind == "relative" else tolerance
        t_hi = tolerance * abs(hi) if kind == "relative" else tolerance
        if isinstance(book, (list, tuple)):
            if within:
                return all(lo - t_lo * (1 + 1e-12) <= float(b) <= hi + t_hi * (1 + 1e-12) for b in book)
            return _within(book[0], lo, tolerance, kind) and _within(book[1], hi, tolerance, kind)
        return lo - t_lo <= float(book) <= hi + t_hi
    return _within(book, thesis, tolerance, kind)


def _status(holds) -> str:
    return "not checkable" if holds is None else ("agrees" if holds else "differs")


def _jsonable(v: Any) -> Any:
    if isinstance(v, tuple):
        return [_jsonable(x) for x in v]
    if isinstance(v, list):
        return [_jsonable(x) for x in v]
    if isinstance(v, dict):
        return {str(k): _jsonable(x) for k, x in v.items()}
    if isinstance(v, bool) or v is None or isinstance(v, (int, str)):
        return v
    if isinstance(v, float):
        return v if math.isfinite(v) else None
    if hasattr(v, "item"):  # numpy scalar
        return _jsonable(v.item())
    return v
