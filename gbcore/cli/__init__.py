"""Command line: ``python -m gbcore SUBCOMMAND ... [--json]``.

The subcommands are listed here, in code, in book order (:data:`SUBCOMMANDS`);
each lives in its own module of this package, which provides
``register(subparsers)``: it adds its parser (:func:`add_subcommand`) and sets
``func`` to a callable ``func(args) -> object``.  Only the module of the
subcommand asked for is imported, so that a command starts at once.  The
returned object is printed as JSON with ``--json`` and through the
subcommand's own ``format(result)`` otherwise.

Bad input is a :class:`ValueError` inside gbcore; here it becomes one line on
stderr (``gbcore SUB: error: ...``) and exit status 2, never a traceback.
"""
from __future__ import annotations

import argparse
import json
import sys

#: every subcommand with its one-line description, in the order ``--help`` lists them
SUBCOMMANDS: dict[str, str] = {
    "ledger": "every number the thesis states, against the book's live value",
    "groups": "the thesis' dimensionless groups from a bearing's data (in, lbf, psi, reyn, rpm); defaults: "
              "design bearing, section 3.4",
    "film": "gas-film load, attitude angle and stiffness/damping matrices (dimensionless; defaults: design "
            "bearing, section 3.4)",
    "threshold": "every whirl threshold (Λ, γ, mode) of a flexibly supported rotor in a range of Λ "
                 "(dimensionless; chapter 3)",
    "map": "stability boundaries at fixed C̄p, traced through folds (dimensionless; writes a CSV with --out)",
    "reynolds": "steady load and attitude from the full nonlinear Reynolds equation (central line feed; "
                "dimensionless thesis groups), optionally against the linearized ph theory",
    "oring": "O-ring properties (sections 6.1, 6.3) or 'reduce' a resonance curve (section 5.1)",
    "ausman": "Appendix II (1969 paper): long self-acting bearing on a flexible damped support "
              "(dimensionless groups)",
    "rig": "the chapter-4 test rig: Table I, its groups, threshold speeds against supply pressure "
           "(Fig. 6.3.1), the turbine estimate (inch-lbf, rpm)",
    "design": "threshold speeds (rpm), whirl frequencies (Hz) and stability margin of a bearing described in "
              "a TOML file (inch-lbf or SI)",
    "orbit": "a whirl orbit integrated in time on the full, transient Reynolds film: growth per period, whirl "
             "ratio, amplitude or contact (dimensionless; beyond the thesis)",
}


class CliError(ValueError):
    """A usage error found after parsing (reported with exit status 2)."""


def _module(name: str):
    """The module of subcommand ``name``, imported now (and only now)."""
    if name == "ledger":
        from . import ledger as module
    elif name == "groups":
        from . import groups as module
    elif name == "film":
        from . import film as module
    elif name == "threshold":
        from . import threshold as module
    elif name == "map":
        from . import map as module
    elif name == "reynolds":
        from . import reynolds as module
    elif name == "oring":
        from . import oring as module
    elif name == "ausman":
        from . import ausman as module
    elif name == "rig":
        from . import rig as module
    elif name == "design":
        from . import design as module
    elif name == "orbit":
        from . import orbit as module
    else:
        raise KeyError(name)
    return module


def add_subcommand(sub, name: str, **kwargs) -> argparse.ArgumentParser:
    """The parser of subcommand ``name``, with its description from :data:`SUBCOMMANDS`."""
    return sub.add_parser(name, help=SUBCOMMANDS[name], **kwargs)


def build_parser(only: str | None = None) -> argparse.ArgumentParser:
    """The argument parser; with ``only``, the full parser of that subcommand alone is built."""
    parser = argparse.ArgumentParser(
        prog="python -m gbcore",
        description="gbcore: Boffey's gas-bearing stability thesis, rebuilt. "
                    "Every subcommand takes --json for machine-readable output.")
    sub = parser.add_subparsers(dest="command", metavar="SUBCOMMAND", required=True)
    for name in SUBCOMMANDS:
        if only is None or name == only:
            _module(name).register(sub)
        else:
            add_subcommand(sub, name)
    return parser


def add_json_flag(p: argparse.ArgumentParser) -> None:
    """Add the common ``--json`` flag to a subcommand parser."""
    p.add_argument("--json", action="store_true", help="print machine-readable JSON")


def _chosen(argv: list[str]) -> str | None:
    """The subcommand named on the command line (the first word that is one), or None."""
    return next((a for a in argv if a in SUBCOMMANDS), None)


def main(argv: list[str] | None = None) -> int:
    argv = sys.argv[1:] if argv is None else list(argv)
    chosen = _chosen(argv)
    parser = build_parser(only=chosen) if chosen is not None else build_parser(only="")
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
