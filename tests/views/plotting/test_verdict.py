"""The chapter verdict line (gbcore.views.plotting.verdict): computed from the ledger, never typed in."""
import re

import pytest

from gbcore.ledger import compute, counts
from gbcore.ledger.registry import CHAPTERS
from gbcore.views.plotting.verdict import KEY_FIGURES, chapter_verdict_markdown
from tests.helpers import cold_ledger


def ledger(chapter=None):
    """The ledger's rows (of one chapter), as the run's one cold computation of it gave them."""
    return [e for e in cold_ledger() if chapter is None or e.chapter == chapter]


@pytest.fixture(autouse=True)
def _the_runs_ledger(monkeypatch):
    """The verdict line reads the rows this run computed once (the same rows a fresh ``ledger()`` gives), so
    that the counts are checked against the whole live ledger without computing it a second time."""
    monkeypatch.setattr(compute, "ledger", ledger)


@pytest.mark.parametrize("chapter", ["design", "reynolds", "stability", "rig"])
def test_the_counts_are_the_ledgers(chapter):
    text = chapter_verdict_markdown(chapter).data
    assert text.startswith('<div class="chapter-verdict">') and text.rstrip().endswith("</div>")
    rows = ledger(chapter)
    preds = [e for e in rows if e.kind == "prediction"]
    word = counts.chapter_verdict(rows)
    if not preds:
        assert word == "makes no prediction"
        assert "nothing of the thesis' theory to test" in text
        assert ("which is not evidence" if len(rows) == 1 else "none of them evidence") in text
        return
    assert f"**Verdict:** {word} — " in text
    m = len(preds)
    n = sum(e.status == "agrees" for e in preds)
    lost = sum(e.status == "not checkable" for e in preds)
    differ = m - n - lost
    if n == m:
        assert f"all {m} of its predictions reproduce" in text or (m == 1 and "its one prediction" in text)
    elif n == 0:
        assert f"none of its {m} predictions reproduces" in text
    else:
        assert f"{n} of its {m} predictions reproduce" in text
        big = sum(e.form == "quantitative" for e in preds)
        q = sum(e.status == "agrees" and e.form == "quantitative" for e in preds)
        if big > 1:
            assert f"{q} of the {big} quantitative" in text
    if differ and n < m:
        assert f"{differ} {'differs' if differ == 1 else 'differ'}" in text
    if lost:
        assert f"{lost} cannot be checked" in text
    assert re.search(r"<a href=\"[a-z0-9_]+\.html#fig-[a-z0-9-]+\">", text)


def test_the_sentence_counts_each_outcome():
    """The verdict's sentence for made-up counts: every outcome named once, in words a reader parses."""
    from gbcore.views.plotting.verdict import _reproduced

    def head(q, k, rq, rk, lost):
        return {"predictions": {"quantitative": q, "qualitative": k, "total": q + k},
                "clean theory": {"quantitative": rq, "qualitative": rk, "total": rq + rk},
                "not checkable": {"total": lost}}

    assert _reproduced(head(3, 9, 2, 6, 2)) == ("8 of its 12 predictions reproduce (2 of the 3 quantitative, 6 of the 9 "
                                                "qualitative), 2 differ and 2 cannot be checked, as the thesis' data "
                                                "are lost")
    assert _reproduced(head(1, 4, 0, 0, 3)) == ("none of its 5 predictions reproduces: 2 differ and 3 cannot be "
                                                "checked, as the thesis' data are lost")
    assert _reproduced(head(11, 7, 1, 6, 0)) == ("7 of its 18 predictions reproduce (1 of the 11 quantitative, 6 of "
                                                 "the 7 qualitative) and 11 differ")
    assert _reproduced(head(2, 0, 2, 0, 0)) == "all 2 of its predictions reproduce"


def test_the_full_film_verdict_counts_the_third_judge():
    text = chapter_verdict_markdown("full film").data
    ff = counts.full_film_verdicts(ledger())
    assert f"{ff['same']} of the {ff['judged']} predictions" in text


def test_the_plain_text_is_the_verdict_itself():
    assert repr(chapter_verdict_markdown("design")).startswith('<div class="chapter-verdict">')


def test_every_chapter_has_a_key_figure():
    assert set(CHAPTERS) <= set(KEY_FIGURES)
