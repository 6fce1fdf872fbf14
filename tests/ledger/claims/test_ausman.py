"""The Appendix II claims of the ledger: every live status is the declared one."""
from __future__ import annotations


# --------------------------------------------------------------------------- ledger

def test_ledger_statuses_are_the_declared_ones():
    from gbcore import ledger
    entries = ledger.ledger("ausman")
    assert len(entries) >= 20
    for e in entries:
        assert e.status == e.expect, (e.id, e.book, e.note)
        if e.status == "differs":
            assert e.note
