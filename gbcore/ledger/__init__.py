"""The reproducibility ledger: one row per claim of the thesis, judged live by each model that can judge it.

:mod:`.registry` declares claims and :mod:`.judging` judges them; :mod:`.compute` computes the whole ledger; :mod:`.counts`
counts it (the headline); :mod:`.text` and :mod:`.html` print it; :mod:`.claims` lists the claim modules,
one per chapter.

Examples
--------
>>> from gbcore.ledger import entry
>>> # the rotor mass group Q of section 3.4
>>> e = entry("design.Q")
>>> e.thesis, round(e.book, 1), e.status
(524.9, 525.4, 'agrees')
"""
from .compute import ledger
from .counts import chapter_verdict, duplicated_data, format_headline, format_summary, headline, summary
from .html import chapter_anchor, html_contents, html_table
from .judging import evaluate
from .registry import (ALIASES, CHAPTERS, FORMS, JUDGE_FITTED, JUDGES, KIND_TEXT, KINDS, STATUSES, Claim, Entry,
                       Judge, Row, Ruling, claim, declare, declared, entry, id_pattern, known_ids, row, same)
from .text import format_table, format_value
from .values import compare, figures_in

__all__ = ["ALIASES", "CHAPTERS", "FORMS", "JUDGE_FITTED", "JUDGES", "KIND_TEXT", "KINDS", "STATUSES", "Claim",
           "Entry", "Judge", "Row", "Ruling", "chapter_anchor", "chapter_verdict", "claim", "compare", "declare", "declared",
           "duplicated_data", "entry", "evaluate", "figures_in", "format_headline", "format_summary", "format_table",
           "format_value", "headline", "html_contents", "html_table", "id_pattern", "known_ids", "ledger", "row",
           "same", "summary"]
