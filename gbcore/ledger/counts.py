"""Counting the ledger: each datum scored once, and the headline of the predictions by form and outcome.

Examples
--------
>>> from gbcore.ledger.counts import chapter_verdict, headline
>>> from gbcore.ledger.registry import entry
>>> # a prediction (differs) and an arithmetic check
>>> rows = [entry("film.below_lund"), entry("design.Q")]
>>> headline(rows)["predictions"]["total"], chapter_verdict(rows)
(1, 'does not reproduce')
"""
from __future__ import annotations

import math
from typing import Any

from .registry import CHAPTERS, FORMS, JUDGE_FITTED, JUDGES, KINDS, Entry
from .text import format_value

# --------------------------------------------------------------------------- each datum once


def _fingerprint(book: Any):
    if book is None:
        return None
    if isinstance(book, str):
        return ("text", book)
    if isinstance(book, (list, tuple)):
        parts = [_fingerprint(b) for b in book]
        return None if any(p is None for p in parts) else ("list", tuple(parts))
    try:
        v = float(book)
    except (TypeError, ValueError):
        return None
    return ("number", float(f"{v:.12g}")) if math.isfinite(v) else None


def duplicated_data(entries: list[Entry]) -> list[tuple[str, str, str]]:
    """Pairs of predictions that score one datum twice: ``(id, id, why)``.

    Two predictions score the same datum when they declare the same ``datum``, or when
    their clean-theory book values coincide (to 12 significant figures, or the same
    text): one number of the book judged against two statements of the thesis.  One
    book value may be judged once against a number the thesis computed and once against
    its measurement (``measured=True``): those are two data.

    Examples
    --------
    A prediction and a copy of it under another id score the same datum, with the same book value:

    >>> from dataclasses import replace
    >>> from gbcore.ledger.registry import entry
    >>> e = entry("film.below_lund")
    >>> for pair in duplicated_data([e, replace(e, id="film.below_lund_again")]):
    ...     print(pair)
    ('film.below_lund', 'film.below_lund_again', "the same datum 'film.below_lund'")
    ('film.below_lund', 'film.below_lund_again', 'the same book value 0')
    >>> duplicated_data([e, entry("film.hydrostatic_stiffness_ps5")])
    []
    """
    preds = [e for e in entries if e.kind == "prediction"]
    out, by_datum, by_value = [], {}, {}
    for e in preds:
        if e.datum in by_datum:
            out.append((by_datum[e.datum], e.id, f"the same datum {e.datum!r}"))
        by_datum.setdefault(e.datum, e.id)
        fp = _fingerprint(e.book)
        if fp is not None and e.status != "not checkable":
            fp = (e.measured, fp)
            if fp in by_value:
                out.append((by_value[fp], e.id, f"the same book value {format_value(e.book)}"))
            by_value.setdefault(fp, e.id)
    return out


# --------------------------------------------------------------------------- counts

#: the outcomes of a prediction in the headline, each prediction in exactly one
OUTCOMES = ("clean theory", "reconstructed program", "only by the hypothesis built on it", "not reproduced",
            "not checkable")
#: what each outcome means, for the book
OUTCOME_TEXT = {
    "clean theory": "reproduced by the clean theory",
    "reconstructed program": "reproduced, out of sample, only by the reconstructed program",
    "only by the hypothesis built on it": "matched only by a hypothesis built on the claim itself",
    "not reproduced": "not reproduced",
    "not checkable": "not checkable (the data are lost)",
}
_BUCKETS = ("agrees", "differs", "not checkable", "evidence", "not judged")


def bucket(e: Entry, model: str) -> str:
    """Where a judge's ruling on a row counts: its status, ``"evidence"`` (the judge was built on the row) or
    ``"not judged"``.

    Examples
    --------
    The hydrostatic stiffness 1.43: the clean theory differs, the reconstructed program was built on it,
    and the full film does not judge it.

    >>> from gbcore.ledger.registry import entry
    >>> e = entry("film.hydrostatic_stiffness_ps5")
    >>> bucket(e, "reference"), bucket(e, "thesis program"), bucket(e, "full film")
    ('differs', 'evidence', 'not judged')
    """
    v = e.verdicts.get(model)
    if v is None:
        return "not judged"
    if v.sample == "in":
        return "evidence"
    return v.status


def outcome(e: Entry) -> str:
    """The headline outcome of one prediction (one of :data:`OUTCOMES`).

    Examples
    --------
    The 10 % load shortfall is reproduced by neither judge; the hydrostatic stiffness 1.43 only by the
    reconstructed program, which was built on it:

    >>> from gbcore.ledger.registry import entry
    >>> outcome(entry("film.below_lund")), outcome(entry("film.hydrostatic_stiffness_ps5"))
    ('not reproduced', 'only by the hypothesis built on it')
    """
    ref = e.verdicts["reference"]
    prog = e.verdicts.get("thesis program")
    if ref.status == "not checkable":
        return "not checkable"
    if ref.status == "agrees":
        return "clean theory"
    if prog is not None and prog.status == "agrees":
        return "reconstructed program" if prog.sample == "out" else "only by the hypothesis built on it"
    return "not reproduced"


def _split(rows: list[Entry]) -> dict:
    d = {f: sum(e.form == f for e in rows) for f in FORMS}
    d["total"] = len(rows)
    return d


def headline(entries: list[Entry]) -> dict:
    """The predictions counted once each by outcome, each count split by form.

    ``{"predictions": {"quantitative", "qualitative", "total"}, outcome: {...}, ...}`` over
    ``OUTCOMES``; only rows of kind ``"prediction"`` enter.

    Examples
    --------
    Two predictions and an arithmetic check (which does not enter):

    >>> from gbcore.ledger.registry import entry
    >>> h = headline([entry("film.below_lund"), entry("film.hydrostatic_stiffness_ps5"), entry("design.Q")])
    >>> h["predictions"]
    {'quantitative': 2, 'qualitative': 0, 'total': 2}
    >>> h["not reproduced"]["total"], h["only by the hypothesis built on it"]["total"], h["clean theory"]["total"]
    (1, 1, 0)
    """
    preds = [e for e in entries if e.kind == "prediction"]
    head = {"predictions": _split(preds)}
    for k in OUTCOMES:
        head[k] = _split([e for e in preds if outcome(e) == k])
    return head


def chapter_verdict(entries: list[Entry]) -> str:
    """One word for a set of rows (a chapter): ``"reproduces"``, ``"partly reproduces"``,
    ``"does not reproduce"``, ``"cannot be checked"`` (every prediction rests on lost data) or
    ``"makes no prediction"`` (its rows are arithmetic, checks, inputs or calibrations), from its
    predictions' clean-theory outcomes.

    Examples
    --------
    >>> chapter_verdict([])
    'makes no prediction'
    """
    h = headline(entries)
    if h["predictions"]["total"] == 0:
        return "makes no prediction"
    judged = h["predictions"]["total"] - h["not checkable"]["total"]
    if judged == 0:
        return "cannot be checked"
    if h["clean theory"]["total"] == judged:
        return "reproduces"
    if h["clean theory"]["total"] == 0:
        return "does not reproduce"
    return "partly reproduces"


def full_film_verdicts(entries: list[Entry]) -> dict:
    """How many of the predictions the full film judges keep the clean theory's verdict under it.

    ``{"judged": n, "same": k, "changed": [ids]}``: the predictions with a ``full film`` ruling, those
    whose status is the clean theory's, and the ids of the others.

    Examples
    --------
    A prediction with a full-film ruling added by hand (the full film's own rulings take a minute to
    compute) that agrees where the clean theory differs, beside one the full film does not judge:

    >>> from dataclasses import replace
    >>> from gbcore.ledger.registry import Ruling, entry
    >>> e = entry("film.below_lund")
    >>> full = Ruling("full film", 0.1, "agrees", "agrees", "")
    >>> judged = replace(e, id="film.below_lund_full", verdicts={**e.verdicts, "full film": full})
    >>> full_film_verdicts([e, judged])
    {'judged': 1, 'same': 0, 'changed': ['film.below_lund_full']}
    """
    rows = [e for e in entries if e.kind == "prediction" and "full film" in e.verdicts]
    changed = [e.id for e in rows if e.verdicts["full film"].status != e.verdicts["reference"].status]
    return {"judged": len(rows), "same": len(rows) - len(changed), "changed": changed}


def summary(entries: list[Entry]) -> dict:
    """The headline, the counts per judge × chapter × status, the other kinds apart, and the judges.

    ``headline`` (:func:`headline`) partitions the predictions once by outcome, split by form;
    ``headline_ids`` lists each outcome's ids.  ``by_model[judge][chapter]`` counts ``agrees``,
    ``differs`` and ``not checkable`` (out-of-sample verdicts), ``evidence`` (the judge was built
    on the claim) and ``not judged``; ``by_model[judge]["total"]`` sums the chapters.  ``kinds``
    counts the rows of every other kind (never evidence).  ``models`` describes each judge and
    lists the parameters it fitted (empty: judged at the thesis' own inputs).

    Examples
    --------
    >>> from gbcore.ledger.compute import ledger
    >>> from gbcore.ledger.counts import summary
    >>> s = summary(ledger("design"))
    >>> sorted(s)[:4]
    ['by_model', 'chapters', 'full_film', 'headline']
    """
    preds = [e for e in entries if e.kind == "prediction"]
    by_model = {}
    for m in JUDGES:
        per = {}
        for chap in CHAPTERS:
            rows = [e for e in preds if e.chapter == chap]
            if rows:
                per[chap] = {b: sum(bucket(e, m) == b for e in rows) for b in _BUCKETS}
        per["total"] = {b: sum(d[b] for d in per.values()) for b in _BUCKETS}
        by_model[m] = per
    kinds = {}
    for kind in KINDS[1:]:
        rows = [e for e in entries if e.kind == kind]
        kinds[kind] = {"n": len(rows), "agrees": sum(e.status == "agrees" for e in rows),
                       "differs": sum(e.status == "differs" for e in rows), "ids": [e.id for e in rows]}
    chapters = {}
    for chap, title in CHAPTERS.items():
        rows = [e for e in entries if e.chapter == chap]
        if rows:
            chapters[chap] = {"title": title, "verdict": chapter_verdict(rows), "headline": headline(rows)}
    return {"headline": headline(entries),
            "headline_ids": {k: [e.id for e in preds if outcome(e) == k] for k in OUTCOMES},
            "full_film": full_film_verdicts(entries),
            "by_model": by_model, "kinds": kinds,
            "models": {m: {"description": d, "fitted": list(JUDGE_FITTED[m])} for m, d in JUDGES.items()},
            "chapters": chapters}


def _counts(d: dict) -> str:
    return f"{d['total']} ({d['quantitative']} quantitative, {d['qualitative']} qualitative)"


def format_headline(h: dict) -> str:
    """The headline as one sentence.

    Examples
    --------
    >>> format_headline(headline([]))[:46]
    '0 (0 quantitative, 0 qualitative) predictions:'
    """
    return (f"{_counts(h['predictions'])} predictions: "
            + "; ".join(f"{_counts(h[k])} {OUTCOME_TEXT[k]}" for k in OUTCOMES))


def format_summary(s: dict) -> str:
    """Plain-text form of :func:`summary`.

    Examples
    --------
    The summary of two predictions and an arithmetic check: the headline sentence, then a table per judge,
    then the other kinds of row.

    >>> from gbcore.ledger.registry import entry
    >>> rows = [entry("film.below_lund"), entry("film.hydrostatic_stiffness_ps5"), entry("design.Q")]
    >>> lines = format_summary(summary(rows)).splitlines()
    >>> lines[0][:47]
    '2 (2 quantitative, 0 qualitative) predictions: '
    >>> for line in lines[8:12] + lines[-2:]:
    ...     print(line)
    thesis program (fitted: nothing):
      chapter           agrees       differs not checkable      evidence    not judged
      film                   0             1             0             1             0
      total                  0             1             0             1             0
    not evidence, listed apart:
      arithmetic: 1 (1 agree, 0 differ)
    """
    ff = s["full_film"]
    lines = [format_headline(s["headline"]),
             f"Under the full film {ff['same']} of the {ff['judged']} predictions it judges keep the clean theory's "
             f"verdict" + (f"; changed: {', '.join(ff['changed'])}" if ff["changed"] else "")]
    for m, per in s["by_model"].items():
        fitted = s["models"][m]["fitted"]
        lines.append(f"\n{m} (fitted: {', '.join(fitted) if fitted else 'nothing'}):")
        lines.append(f"  {'chapter':<10} " + " ".join(f"{c:>13}" for c in _BUCKETS))
        for chap, d in per.items():
            lines.append(f"  {chap:<10} " + " ".join(f"{d[c]:>13}" for c in _BUCKETS))
    lines.append("\nnot evidence, listed apart:")
    for k, d in s["kinds"].items():
        if d["n"]:
            lines.append(f"  {k}: {d['n']} ({d['agrees']} agree, {d['differs']} differ)")
    return "\n".join(lines)
