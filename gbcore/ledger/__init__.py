"""The reproducibility ledger: one entry per number the thesis states, computed live.

:mod:`.registry` holds the machinery (declaring a claim, comparing it, tables);
:mod:`.claims` lists the claim modules, one per chapter.
"""
from .registry import (CHAPTERS, Claim, Entry, claim, compare, declared, entry, evaluate, format_table, format_value,
                       html_table, ledger)

__all__ = ["CHAPTERS", "Claim", "Entry", "claim", "compare", "declared", "entry", "evaluate", "format_table", "format_value",
           "html_table", "ledger"]
