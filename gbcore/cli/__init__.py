"""Command line: ``python -m gbcore SUBCOMMAND ... [--json]``.

Each subcommand lives in its own module of this package and provides
``register(subparsers)``, which adds its parser and sets ``func`` to a callable
``func(args) -> object``.  The returned object is printed as JSON with
``--json`` and through the subcommand's own ``format(result)`` otherwise.

Bad input is a :class:`ValueError` inside gbcore; here it becomes one line on
stderr (``gbcore SUB: error: ...``) and exit status 2, never a traceback.
"""
from __future__ import annotations

import argparse
import importlib
import json
import sys

#: subcommand modules, in the order ``--help`` lists them
SUBCOMMANDS = ["ledger", "groups"]
#: modules later chapters add; listed here so --help stays in book order once they exist
OPTIONAL_SUBCOMMANDS = ["film", "threshold", "map", "reynolds", "oring", "ausman", "rig", "design"]


class CliError(ValueError):
    """A usage error found after parsing (reported with exit status 2)."""


def build_parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(
        prog="python -m gbcore",
        description="gbcore: Boffey's gas-bearing stability thesis, rebuilt. "
                    "Every subcommand takes --json for machine-readable output.")
    sub = parser.add_subparsers(dest="command", metavar="SUBCOMMAND", required=True)
    for name in SUBCOMMANDS + OPTIONAL_SUBCOMMANDS:
        try:
            module = importlib.import_module(f"gbcore.cli.{name}")
        except ModuleNotFoundError as exc:
            if exc.name == f"gbcore.cli.{name}":
                continue
            raise
        module.register(sub)
    return parser


def add_json_flag(p: argparse.ArgumentParser) -> None:
    """Add the common ``--json`` flag to a subcommand parser."""
    p.add_argument("--json", action="store_true", help="print machine-readable JSON")


def main(argv: list[str] | None = None) -> int:
    parser = build_parser()
    args = parser.parse_args(argv)
    try:
        result = args.func(args)
    except ValueError as exc:  # bad input or a solver that says it could not converge
        print(f"gbcore {args.command}: error: {exc}", file=sys.stderr)
        return 2
    if getattr(args, "json", False):
        print(json.dumps(result, indent=2, ensure_ascii=False))
    else:
        print(args.format(result))
    return 0
