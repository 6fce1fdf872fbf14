"""The chapter verdict line (gbcore.views.plotting.verdict): computed from the ledger, never typed in."""
import re

import pytest

from gbcore.ledger.registry import CHAPTERS, ledger
from gbcore.views.plotting.verdict import KEY_FIGURES, chapter_verdict_markdown, verdict_word


@pytest.mark.parametrize("chapter", ["design", "reynolds", "ross"])
def test_the_counts_are_the_ledgers(chapter):
    text = chapter_verdict_markdown(chapter).data
    assert text.startswith('<div class="chapter-verdict">') and text.rstrip().endswith("</div>")
    preds = [e for e in ledger(chapter) if e.kind == "prediction"]
    if not preds:
        assert "no prediction of the thesis is judged here" in text
        return
    n = sum(e.status == "agrees" for e in preds)
    k = sum(e.status == "agrees" and isinstance(e.thesis, str) for e in preds)
    assert f"{n} of {len(preds)} predictions reproduce ({n - k} quantitative, {k} qualitative)" in text
    assert re.search(r"<a href=\"[a-z0-9_]+\.html#fig-[a-z0-9-]+\">", text)


def test_the_plain_text_is_the_verdict_itself():
    assert repr(chapter_verdict_markdown("design")).startswith('<div class="chapter-verdict">')


def test_the_word_follows_the_counts():
    assert verdict_word(2, 2, 2) == "reproduces"
    assert verdict_word(1, 2, 3) == "partly reproduces"
    assert verdict_word(0, 3, 3) == "does not reproduce"
    assert verdict_word(0, 0, 3) == "cannot be checked"


def test_every_chapter_has_a_key_figure():
    assert set(CHAPTERS) <= set(KEY_FIGURES)
