"""A declared claim judged now: each judge's live book value, its status against the thesis, and the row.

A book value is computed once per version of gbcore's source through the disk cache of
:mod:`gbcore.theory.cache`; a failed computation is reported in the row (status ``differs``, the
error in its note), never cached and never hidden.

Examples
--------
>>> from gbcore.ledger.judging import evaluate
>>> from gbcore.ledger.registry import declared
>>> e = evaluate(declared("design")[1])
>>> e.id, e.thesis, e.status
('design.Q', 524.9, 'agrees')
"""
from __future__ import annotations

from ..theory.cache import disk_cached
from .registry import _REGISTRY, JUDGES, Claim, Entry, Ruling
from .values import _status, compare


@disk_cached("ledger-claim")
def _book_value(claim_id: str, model: str):
    """The book value of a declared claim for one model, computed once per code version (:mod:`gbcore.theory.cache`)."""
    return _REGISTRY[claim_id].compute(model)


@disk_cached("ledger-fitted")
def _fitted_value(claim_id: str, model: str):
    """The fitted parameters of a calibration row for one model, computed once per code version."""
    return _REGISTRY[claim_id].fitted(model)


def _value(c: Claim, model: str):
    return _book_value(c.id, model) if _REGISTRY.get(c.id) is c else c.compute(model)


def _fitted(c: Claim, model: str):
    if c.fitted is None:
        return None
    return _fitted_value(c.id, model) if _REGISTRY.get(c.id) is c else c.fitted(model)


def _ruling(c: Claim, model: str, values: dict) -> Ruling:
    j = c.judges[model]
    try:
        src = j.same_as or model
        if src not in values:
            values[src] = _value(c, src)
        book = values[src]
        status = _status(compare(c.thesis, book, c.tolerance, c.tolerance_kind, c.within))
        if c.kind == "simulation":      # what the book's own synthetic data show is never the thesis reproduced
            status = "not checkable"
        note = j.note
        fitted = _fitted(c, src)
    except Exception as exc:  # a failed computation is reported, never hidden
        book, status, fitted = None, "differs", None
        note = f"computation failed: {type(exc).__name__}: {' '.join(str(exc).split())}"
    if isinstance(book, tuple) and isinstance(c.thesis, str):
        book = book[0]
    return Ruling(model, book, status, j.expect, note, j.sample, fitted)


def evaluate(c: Claim) -> Entry:
    """Compute one declared claim now: every model's live book value and status (a failure is reported).

    Examples
    --------
    >>> from dataclasses import replace
    >>> from gbcore.ledger.registry import declared
    >>> q = declared("design")[1]
    >>> e = evaluate(q)
    >>> e.id, e.status, list(e.verdicts), round(e.verdicts["thesis program"].book, 1)
    ('design.Q', 'agrees', ['reference', 'thesis program'], 525.4)

    A computation that fails is reported in the row, not raised:

    >>> e = evaluate(replace(q, compute=lambda model: 1 / 0))
    >>> e.status, e.note
    ('differs', 'computation failed: ZeroDivisionError: division by zero')
    """
    values: dict = {}
    verdicts = {m: _ruling(c, m, values) for m in JUDGES if m in c.judges}
    r = verdicts["reference"]
    return Entry(c.id, c.chapter, c.source, c.thesis, r.book, c.unit, c.tolerance, c.tolerance_kind, c.why,
                 r.status, r.expect, r.note, c.kind, c.quote, c.ocr, c.ocr_note, c.datum, c.figures, verdicts,
                 c.form, c.measured, c.calibrated_by)
