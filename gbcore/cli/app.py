"""The command line's entry point: :func:`~gbcore.cli.main` parses, runs the subcommand asked for and prints its result
(see :mod:`gbcore.cli`).

Examples
--------
>>> from gbcore.cli.app import build_parser
>>> # the parser of one subcommand, the others not imported
>>> p = build_parser("rig")
>>> p.parse_args(["rig", "table"]).command
'rig'
"""
from __future__ import annotations

import argparse
import json
import os
import sys

from . import SUBCOMMANDS
from .helpers import _not_finite, _Parser, add_subcommand, name_option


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
    elif name == "sweep":
        from . import sweep as module
    elif name == "validity":
        from . import validity as module
    elif name == "tolerance":
        from . import tolerance as module
    else:
        raise KeyError(name)
    return module


def build_parser(only: str | None = None) -> argparse.ArgumentParser:
    """The argument parser; with ``only``, the full parser of that subcommand alone is built.

    Examples
    --------
    >>> from gbcore.cli.app import build_parser
    >>> args = build_parser("design").parse_args(["design", "examples/rig.toml", "--speed", "30000"])
    >>> args.speed
    30000.0
    """
    parser = _Parser(
        prog="python -m gbcore",
        description="gbcore: Boffey's gas-bearing stability thesis, rebuilt. "
                    "Every subcommand takes --json for machine-readable output.")
    sub = parser.add_subparsers(dest="command", metavar="SUBCOMMAND", required=True, parser_class=_Parser)
    for name in SUBCOMMANDS:
        if only is None or name == only:
            _module(name).register(sub)
        else:
            add_subcommand(sub, name)
    return parser


def _chosen(argv: list[str]) -> str | None:
    """The subcommand named on the command line (the first word that is one), or None."""
    return next((a for a in argv if a in SUBCOMMANDS), None)


def main(argv: list[str] | None = None) -> int:
    """``python -m gbcore SUBCOMMAND ...``: parse ``argv``, run the subcommand asked for and print its result.

    Parameters
    ----------
    argv : list of str, optional
        The arguments after ``python -m gbcore`` (default: ``sys.argv[1:]``).

    Returns
    -------
    int
        The exit status: 0, or 2 after bad input (one line on stderr naming the option, its value and the valid
        range).

    Examples
    --------
    >>> from gbcore.cli.app import main
    >>> main(["groups", "--rotor-weight", "2.85"])          # the design bearing's groups, another rotor weight
                    load = 0.193878
                       Q = 505.851
              mass_ratio = 0.10386
      length_to_diameter = 1
    0
    >>> main(["groups", "--clearance", "-1"])               # bad input: one line on stderr, exit status 2
    2
    """
    argv = sys.argv[1:] if argv is None else list(argv)
    chosen = _chosen(argv)
    parser = build_parser(only=chosen) if chosen is not None else build_parser(only="")
    args = parser.parse_args(argv)
    options = getattr(_module(args.command), "OPTIONS", {})
    import numpy as np

    try:
        with np.errstate(over="raise", invalid="raise", divide="raise"):
            result = args.func(args)
        bad = _not_finite(result)
        if bad is not None:
            raise ValueError(f"the result {bad} is not a finite number: an input lies outside the range the "
                             "theory can compute")
        text = (json.dumps(result, indent=2, ensure_ascii=False, allow_nan=False) if getattr(args, "json", False)
                else args.format(result))
    except FloatingPointError as exc:
        print(f"gbcore {args.command}: error: the computation {exc} (numpy): an input lies outside the range "
              "the theory can compute", file=sys.stderr)
        return 2
    except (ValueError, OverflowError, ZeroDivisionError) as exc:  # bad input, or a solver that could not resolve
        message = " ".join(str(exc).split())
        print(f"gbcore {args.command}: error: {name_option(message, options)}", file=sys.stderr)
        return 2
    except Exception as exc:  # a defect of gbcore, not of the input: one line, and a distinct exit status
        print(f"gbcore {args.command}: internal error ({type(exc).__name__}): {' '.join(str(exc).split())}; "
              "this is a bug of gbcore", file=sys.stderr)
        return 1
    try:
        print(text)
        sys.stdout.flush()
    except BrokenPipeError:  # the reader stopped early (``| head``): not an error of the command
        os.dup2(os.open(os.devnull, os.O_WRONLY), sys.stdout.fileno())
    return 0
