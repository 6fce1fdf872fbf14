"""The reproducibility ledger: one row per claim of the thesis, judged live by each model that can judge it.

:mod:`.registry` holds the machinery (declaring a claim, comparing it, counting, tables);
:mod:`.claims` lists the claim modules, one per chapter.
"""
from .registry import (ALIASES, CHAPTERS, KINDS, MODELS, STATUSES, Claim, Entry, Judge, Verdict, chapter_anchor,
                       claim, compare, declared, duplicated_data, entry, evaluate, figures_in, format_summary, format_table,
                       format_value, html_contents, html_table, id_pattern, known_ids, ledger, same, summary)

__all__ = ["ALIASES", "CHAPTERS", "KINDS", "MODELS", "STATUSES", "Claim", "Entry", "Judge", "Verdict",
           "chapter_anchor", "claim", "compare", "declared", "duplicated_data", "entry", "evaluate", "figures_in", "format_summary",
           "format_table", "format_value", "html_contents", "html_table", "id_pattern", "known_ids", "ledger", "same",
           "summary"]
