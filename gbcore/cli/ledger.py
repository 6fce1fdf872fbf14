"""``python -m gbcore ledger``: the reproducibility ledger, computed now.

``--json`` prints one object per row (the clean theory's verdict at the top level, every
judge's under ``verdicts``); ``--summary`` prints the headline (the predictions by outcome,
each count split into quantitative and qualitative), the counts per chapter × judge × status,
and the rows of every other kind counted apart (``--summary --json``: the same as an object,
keys ``headline``, ``by_model``, ``kinds``, ``models`` with each judge's fitted parameters and
``chapters``).  ``--chapter``, ``--kind``, ``--model`` and ``--id`` filter.

Examples
--------
>>> from gbcore.cli.app import build_parser
>>> from gbcore.cli.ledger import run
>>> rows = run(build_parser("ledger").parse_args(["ledger", "--chapter",
...     "design"]))
>>> [(r["id"], r["status"]) for r in rows][:2]
[('design.load', 'agrees'), ('design.Q', 'agrees')]
"""
from __future__ import annotations

from .. import ledger as _ledger
from . import add_json_flag, add_subcommand

#: option that sets each parameter (for the one-line error message)
OPTIONS = {"no ledger entry": "--id", "a ledger id": "--id"}


def register(sub) -> None:
    p = add_subcommand(sub, "ledger")
    p.add_argument("--chapter", choices=list(_ledger.CHAPTERS) + ["ross"], help="only this chapter's rows")
    p.add_argument("--kind", choices=list(_ledger.KINDS), help="only rows of this kind")
    p.add_argument("--model", metavar="JUDGE",
                   help="only rows this judge of the ledger judges (" + ", ".join(_ledger.JUDGES)
                   + "), with its verdict alone under 'verdicts'")
    p.add_argument("--id", help="only this row (an id such as design.Q)")
    p.add_argument("--summary", action="store_true",
                   help="the headline and the counts of the predictions per chapter × judge × status instead of the rows")
    add_json_flag(p)
    p.set_defaults(func=run, format=fmt)


def _rows(args) -> list:
    import numpy as np

    from ..model.film_models import unknown_judge

    if args.model is not None and args.model not in _ledger.JUDGES:
        raise ValueError(unknown_judge(args.model, "--model"))

    with np.errstate(all="ignore"):      # the claims handle non-finite values themselves
        if args.id is not None:
            return [_ledger.entry(args.id)]
        entries = _ledger.ledger(args.chapter)
    if args.kind:
        entries = [e for e in entries if e.kind == args.kind]
    if args.model:
        entries = [e for e in entries if args.model in e.verdicts]
    return entries


def run(args):
    entries = _rows(args)
    models = None if not args.model else (args.model,)
    if args.summary:
        s = _ledger.summary(entries)
        if models:
            s["by_model"] = {m: v for m, v in s["by_model"].items() if m in models}
        return s
    return [e.as_dict(models) for e in entries]


def _entry(r: dict) -> _ledger.Entry:
    verdicts = {m: _ledger.Ruling(m, v["book"], v["status"], v["expected_status"], v["note"], v["sample"])
                for m, v in r["verdicts"].items()}
    return _ledger.Entry(r["id"], r["chapter"], r["source"], r["thesis"], r["book"], r["unit"], r["tolerance"],
                         r["tolerance_kind"], r["tolerance_why"], r["status"], r["expected_status"], r["note"],
                         r["kind"], r["quote"], r["ocr"], r["ocr_note"], r["datum"], tuple(r["figures"]), verdicts,
                         r["form"], r["measured"], r["calibrated_by"] or "")


def fmt(result) -> str:
    if isinstance(result, dict):
        return _ledger.format_summary(result)
    entries = [_entry(r) for r in result]
    models = sorted({m for e in entries for m in e.verdicts}, key=list(_ledger.JUDGES).index)
    return (_ledger.format_table(entries, models) + f"\n\n{len(entries)} entries; "
            + _ledger.format_headline(_ledger.headline(entries))
            + "\n'*' marks a verdict on the evidence a model was built on")
