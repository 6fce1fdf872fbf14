"""The captions' verdicts (gbcore.views.plotting.tables.verdict): sentences, and only predictions are judged."""
from __future__ import annotations

import re
from types import SimpleNamespace

from gbcore.views.plotting.tables import verdict


def row(label, status, kind="prediction", thesis=None, book=None, unit=""):
    return label, SimpleNamespace(status=status, kind=kind, thesis=thesis, book=book, unit=unit)


def test_each_prediction_is_a_sentence_with_the_thesis_value_and_the_books():
    text = verdict([row("onset speed", "agrees", thesis=0.53, book=0.5319),
                    row("cessation speed", "differs", thesis=1.2, book=1.5, unit="krpm"),
                    row("the viton curve", "differs", thesis="it flattens above 40 psig", book="")])
    assert text == ("Onset speed: the thesis gives 0.53, the book 0.5319; they agree. "
                    "Cessation speed: the thesis gives 1.2 krpm, the book 1.5 krpm; they do not agree. "
                    "The thesis says that it flattens above 40 psig; the book does not agree.")


def test_only_predictions_are_judged_and_the_others_are_named_as_not_evidence():
    text = verdict([row("onset", "agrees", thesis="x"), row("the fitted cessation", "agrees", "calibration"),
                    row("load W̄", "agrees", "input"), row("lost datum", "not checkable", thesis=1.0),
                    row("ROSS threshold", "agrees", "identity")])
    assert text == ("The thesis says that x; the book agrees. Lost datum: the thesis gives 1, which cannot be "
                    "checked, as the data to check it did not survive. The fitted cessation is a calibration, shown but "
                    "not counted as evidence. The load W̄ is an input, shown but not counted as evidence. The ROSS "
                    "threshold is a check of the book's own solvers, shown but not counted as evidence.")


def test_many_predictions_are_summarised_naming_the_ones_that_do_not_agree():
    rows = [row(f"point {i}", "agrees", thesis=1.0, book=1.0) for i in range(4)]
    rows += [row("kerr's speed", "differs", thesis=2.0, book=3.0), row("marsh's orbit", "not checkable")]
    assert verdict(rows) == ("Of the 6 predictions of the thesis this figure tests, the book reproduces 4 and 1 "
                             "cannot be checked; the comparison with the thesis sets out each one.")


def test_plain_text_symbols_become_maths_and_proper_nouns_capitals():
    text = verdict([row("the c_D = 0.6 fit of the viton rings", "agrees", thesis=0.6, book=0.61)])
    assert text.startswith("$C_D$ = 0.6 fit of the Viton rings: the thesis gives 0.6")


def test_a_figure_without_predictions_says_so():
    text = verdict([row("onset", "agrees", "calibration"), row("cessation", "agrees", "calibration")])
    assert text == ("This figure tests no prediction of the thesis. The onset and the cessation are calibrations, "
                    "shown but not counted as evidence.")


def test_no_caption_reads_as_a_list_of_ledger_labels():
    text = verdict([row("onset", "agrees", thesis=1.0, book=1.0), row("cessation", "differs", thesis=1.0, book=2.0),
                    row("fit", "agrees", "calibration")])
    assert not re.search(r"agrees on|differs on|cannot judge|Not counted as evidence|\(a calibration, agrees\)", text)
    assert all(s[:1].isupper() for s in re.split(r"(?<=\.) ", text))


def test_a_check_of_the_books_solvers_shows_no_thesis_value():
    from gbcore.views.plotting.tables import comparison

    e = SimpleNamespace(status="agrees", kind="identity", thesis=None, book=2.6e-11, unit="", note="", id="ross.x")
    p = SimpleNamespace(status="agrees", kind="prediction", thesis=0.53, book=0.5319, unit="", note="", id="a.y")
    text = comparison([("ROSS gap", e), ("onset", p)])
    assert "- <span title=\"ledger row ross.x\">**ROSS gap.**</span> The book's check: 2.6 × 10⁻¹¹ — **agrees**." in text
    assert "- <span title=\"ledger row a.y\">**Onset.**</span> Thesis: 0.53; this book: 0.5319 — **agrees**." in text
    assert "ross.x" not in text.replace('title="ledger row ross.x"', "")
