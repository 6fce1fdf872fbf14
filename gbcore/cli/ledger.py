"""``python -m gbcore ledger``: the reproducibility ledger, computed now."""
from __future__ import annotations

from .. import ledger as _ledger
from . import add_json_flag, add_subcommand


def register(sub) -> None:
    p = add_subcommand(sub, "ledger")
    p.add_argument("--chapter", choices=list(_ledger.CHAPTERS), help="only this chapter's entries")
    p.add_argument("--id", help="only this entry")
    add_json_flag(p)
    p.set_defaults(func=run, format=fmt)


def run(args) -> list[dict]:
    if args.id:
        return [_ledger.entry(args.id).as_dict()]
    return [e.as_dict() for e in _ledger.ledger(args.chapter)]


def fmt(rows: list[dict]) -> str:
    entries = [_ledger.Entry(**{
        "id": r["id"], "chapter": r["chapter"], "source": r["source"], "thesis": r["thesis"],
        "book": r["book"], "unit": r["unit"], "tolerance": r["tolerance"],
        "tolerance_kind": r["tolerance_kind"], "why": r["tolerance_why"], "status": r["status"],
        "expect": r["expected_status"], "note": r["note"]}) for r in rows]
    n_agree = sum(e.status == "agrees" for e in entries)
    return _ledger.format_table(entries) + f"\n\n{len(entries)} entries: {n_agree} agree, " \
        f"{len(entries) - n_agree} differ"
