"""The captions' verdicts (gbcore.views.plotting.tables.verdict): only predictions are judged against the thesis."""
from __future__ import annotations

from types import SimpleNamespace

from gbcore.views.plotting.tables import verdict


def row(label, status, kind="prediction"):
    return label, SimpleNamespace(status=status, kind=kind)


def test_only_predictions_are_judged_against_the_thesis():
    text = verdict([row("onset", "agrees"), row("the fitted cessation", "agrees", "calibration"),
                    row("load W̄", "agrees", "input"), row("cessation", "differs"),
                    row("a ROSS threshold", "agrees", "identity"), row("a lost datum", "not checkable")])
    judged, rest = text.split(" Not counted as evidence: ")
    assert judged == ("Against the thesis (3 predictions): agrees on onset; differs on cessation; "
                      "cannot judge a lost datum.")
    assert rest == ("the fitted cessation (a calibration, agrees); load W̄ (an input, agrees); "
                    "a ROSS threshold (a check of the book's solvers, agrees).")


def test_rows_of_one_kind_and_status_are_named_together():
    text = verdict([row("onset", "agrees", "calibration"), row("cessation", "agrees", "calibration"),
                    row("overlap", "agrees", "calibration"), row("ERROR column", "differs", "calibration")])
    assert text == ("No prediction of the thesis is judged here. Not counted as evidence: onset, cessation and "
                    "overlap (calibrations, all agree); ERROR column (a calibration, differs).")


def test_a_caption_of_predictions_alone_has_one_sentence():
    assert verdict([row("Onset", "agrees")]) == "Against the thesis (1 prediction): agrees on onset."


def test_a_check_of_the_books_solvers_shows_no_thesis_value():
    from gbcore.views.plotting.tables import comparison

    e = SimpleNamespace(status="agrees", kind="identity", thesis=None, book=2.6e-11, unit="", note="", id="ross.x")
    p = SimpleNamespace(status="agrees", kind="prediction", thesis=0.53, book=0.5319, unit="", note="", id="a.y")
    text = comparison([("ROSS gap", e), ("onset", p)])
    assert "- **ROSS gap.** The book's check: 2.6e-11 — **agrees**." in text
    assert "- **onset.** Thesis: 0.53; this book: 0.5319 — **agrees**." in text
