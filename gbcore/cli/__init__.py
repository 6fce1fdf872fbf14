"""Command line: ``python -m gbcore SUBCOMMAND ... [--json]``.

The subcommands are listed here, in code, in book order (:data:`SUBCOMMANDS`);
each lives in its own module of this package, which provides
``register(subparsers)``: it adds its parser (:func:`add_subcommand`) and sets
``func`` to a callable ``func(args) -> object``.  Only the module of the
subcommand asked for is imported, so that a command starts at once.  The
returned object is printed as JSON with ``--json`` and through the
subcommand's own ``format(result)`` otherwise.

Bad input is a :class:`ValueError` inside gbcore, whose message names the
parameter, its value and the valid range; here it becomes one line on stderr
(``gbcore SUB: error: --option: ...``) and exit status 2, never a traceback.
Each subcommand module lists in ``OPTIONS`` which option sets which parameter,
so that the line names the option.  The solvers run under numpy's error state
(an overflow or an invalid value is an error, never a silent NaN), and the
output is strict: a result that is not finite is an error, and the JSON holds
no ``NaN`` or ``Infinity``.
"""
from __future__ import annotations

import argparse
import json
import math
import os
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
    "validity": "where the thesis' linearized theory decides the answer: full-film against linearized first onsets "
                "over P̄s, W̄ and the supports of section 3.4, and the orbit cross-check (dimensionless; beyond the "
                "thesis)",
    "sweep": "a bearing of a TOML file analysed at each value of one quantity: first onset (rpm), stability and "
             "margin per value (SI)",
    "tolerance": "a design file's [tolerances]: unstable fraction, onset quantiles and Sobol indices (rpm; on Dask)",
}


class CliError(ValueError):
    """A usage error found after parsing (reported with exit status 2)."""


class _Parser(argparse.ArgumentParser):
    """argparse, with a usage error as one line (``gbcore SUB: error: ...``, exit status 2) and no usage dump."""

    def error(self, message):
        prog = self.prog.replace("python -m ", "")
        self.exit(2, f"{prog}: error: {' '.join(message.split())} (see {self.prog} --help)\n")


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
    elif name == "validity":
        from . import validity as module
    elif name == "sweep":
        from . import sweep as module
    elif name == "tolerance":
        from . import tolerance as module
    else:
        raise KeyError(name)
    return module


def add_subcommand(sub, name: str, **kwargs) -> argparse.ArgumentParser:
    """The parser of subcommand ``name``, with its description from :data:`SUBCOMMANDS`."""
    return sub.add_parser(name, help=SUBCOMMANDS[name], **kwargs)


def build_parser(only: str | None = None) -> argparse.ArgumentParser:
    """The argument parser; with ``only``, the full parser of that subcommand alone is built."""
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


def add_json_flag(p: argparse.ArgumentParser) -> None:
    """Add the common ``--json`` flag to a subcommand parser."""
    p.add_argument("--json", action="store_true", help="print machine-readable JSON")


def _chosen(argv: list[str]) -> str | None:
    """The subcommand named on the command line (the first word that is one), or None."""
    return next((a for a in argv if a in SUBCOMMANDS), None)


def name_option(message: str, options: dict) -> str:
    """``message`` prefixed by the option that sets the parameter it begins with (``options``: name -> flag)."""
    best = max((name for name in options if message.startswith(name)), key=len, default=None)
    return message if best is None else f"{options[best]}: {message}"


def _not_finite(value, path: str = "result"):
    """The path of the first value in a result that is not a finite number (None if all are)."""
    if isinstance(value, float):
        return None if math.isfinite(value) else path
    if isinstance(value, dict):
        for k, v in value.items():
            bad = _not_finite(v, k if path == "result" else f"{path}.{k}")
            if bad:
                return bad
    elif isinstance(value, (list, tuple)):
        for i, v in enumerate(value):
            bad = _not_finite(v, f"{path}[{i}]")
            if bad:
                return bad
    return None


def check_output_path(option: str, path: str | None) -> None:
    """Refuse, before anything is computed, an output file that cannot be written."""
    if path is None:
        return
    from pathlib import Path

    p = Path(path)
    if p.is_dir():
        raise ValueError(f"{option} must be a file path; got the directory {path!r}")
    parent = p.parent if str(p.parent) else Path(".")
    if not parent.is_dir():
        raise ValueError(f"{option}: the directory {str(parent)!r} of {path!r} does not exist")
    if not os.access(parent, os.W_OK) or (p.exists() and not os.access(p, os.W_OK)):
        raise ValueError(f"{option}: {path!r} cannot be written")


def check_size(option: str, value: int, cap: int, low: int = 1) -> int:
    """A size option (grid points, increments, ...) within [low, cap]: the cap keeps a command from hanging."""
    if isinstance(value, bool) or not isinstance(value, int) or not low <= value <= cap:
        raise ValueError(f"{option} must be a whole number in [{low}, {cap}] (the cap keeps the command to a "
                         f"reasonable time and memory); got {value!r}")
    return value


def main(argv: list[str] | None = None) -> int:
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
