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
    assert f"**Verdict:** {word}" in text or f"the chapter {word}" in text
    if not preds:
        assert word == "makes no prediction" and "none of them evidence" in text
        return
    n = sum(e.status == "agrees" for e in preds)
    q = sum(e.status == "agrees" and e.form == "quantitative" for e in preds)
    assert f"{n} of {len(preds)} predictions reproduce ({q} quantitative, {n - q} qualitative" in text
    assert re.search(r"<a href=\"[a-z0-9_]+\.html#fig-[a-z0-9-]+\">", text)


def test_the_full_film_verdict_counts_the_third_judge():
    text = chapter_verdict_markdown("full film").data
    ff = counts.full_film_verdicts(ledger())
    assert f"{ff['same']} of the {ff['judged']} predictions" in text


def test_the_plain_text_is_the_verdict_itself():
    assert repr(chapter_verdict_markdown("design")).startswith('<div class="chapter-verdict">')


def test_every_chapter_has_a_key_figure():
    assert set(CHAPTERS) <= set(KEY_FIGURES)
