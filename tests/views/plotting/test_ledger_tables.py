"""The ledger page's short per-chapter tables (gbcore.views.plotting.ledger_tables)."""
import html
import re

from gbcore.ledger import chapter_anchor, ledger
from gbcore.views.plotting.ledger_tables import CLAIM_CHARS, chapter_tables


def test_one_table_per_chapter_one_line_per_claim_the_id_in_the_numbers_tooltip():
    """Each row's ledger id is the tooltip of its number (a column of ids broke them mid-word), not a column."""
    entries = ledger("design") + ledger("reynolds")
    page = chapter_tables(entries)
    assert page.count("<table class='ledger-short'><colgroup>") == 2
    assert f"id='{chapter_anchor('design')}'" in page and f"id='{chapter_anchor('reynolds')}'" in page
    lines = re.findall(r"<tr><td class='n'.*?</tr>", page)
    assert len(lines) == len(entries)
    for e, line in zip(entries, lines):
        assert line.startswith(f"<tr><td class='n' title=\"ledger row {e.id}\">")
        assert "class='id'" not in line and f">{e.id}<" not in line


def test_headers_never_wrap_and_long_claims_are_cut_with_the_whole_in_the_tooltip():
    page = chapter_tables(ledger("rig"))
    assert "table.ledger-short th{white-space:nowrap" in page
    cells = re.findall(r"<td title=\"[^\"]*\">([^<]*)", page)
    assert cells and all(len(html.unescape(c)) <= CLAIM_CHARS + 2 for c in cells)
