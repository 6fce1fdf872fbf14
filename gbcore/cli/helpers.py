"""The command line's shared helpers: the parser, the common flags and the checks of sizes, paths and
results (see :mod:`gbcore.cli`).

Examples
--------
>>> from gbcore.cli.helpers import check_size
>>> check_size("--points", 240, cap=5000, low=20)
240
>>> check_size("--points", 10, cap=5000, low=20)
Traceback (most recent call last):
    ...
ValueError: --points must be a whole number in [20, 5000] (the cap keeps the command to a reasonable time and memory); got 10
"""
from __future__ import annotations

import argparse
import math
import os

from . import SUBCOMMANDS


class CliError(ValueError):
    """A usage error found after parsing (reported with exit status 2).

    Examples
    --------
    It is a ValueError, so :func:`gbcore.cli.main` reports it as one line on stderr, like any bad input:

    >>> try:
    ...     raise CliError("--cp takes 1 to 20 values; got 25")
    ... except ValueError as exc:
    ...     print(type(exc).__name__, "-", exc)
    CliError - --cp takes 1 to 20 values; got 25
    """


class _Parser(argparse.ArgumentParser):
    """argparse, with a usage error as one line (``gbcore SUB: error: ...``, exit status 2) and no usage dump."""

    def error(self, message):
        prog = self.prog.replace("python -m ", "")
        self.exit(2, f"{prog}: error: {' '.join(message.split())} (see {self.prog} --help)\n")


def add_subcommand(sub, name: str, **kwargs) -> argparse.ArgumentParser:
    """The parser of subcommand ``name``, with its description from :data:`SUBCOMMANDS`.

    Examples
    --------
    >>> import argparse
    >>> parser = argparse.ArgumentParser(prog="gbcore")
    >>> sub = parser.add_subparsers(dest="command")
    >>> film = add_subcommand(sub, "film")
    >>> film.prog, "gas-film load, attitude angle" in parser.format_help()
    ('gbcore film', True)
    """
    return sub.add_parser(name, help=SUBCOMMANDS[name], **kwargs)


def add_json_flag(p: argparse.ArgumentParser) -> None:
    """Add the common ``--json`` flag to a subcommand parser.

    Examples
    --------
    >>> import argparse
    >>> p = argparse.ArgumentParser()
    >>> add_json_flag(p)
    >>> p.parse_args(["--json"]).json, p.parse_args([]).json
    (True, False)
    """
    p.add_argument("--json", action="store_true", help="print machine-readable JSON")


def name_option(message: str, options: dict) -> str:
    """``message`` prefixed by the option that sets the parameter it begins with (``options``: name -> flag).

    Examples
    --------
    The longest parameter name that begins the message wins; a message about no known parameter is unchanged:

    >>> options = {"supply_pressure": "--ps", "load": "--load", "load_angle": "--angle"}
    >>> name_option("supply_pressure P̄s must be a number >= 1; got 0.5", options)
    '--ps: supply_pressure P̄s must be a number >= 1; got 0.5'
    >>> name_option("load_angle must be finite; got nan", options)
    '--angle: load_angle must be finite; got nan'
    >>> name_option("the film cannot carry the load", options)
    'the film cannot carry the load'
    """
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
    """Refuse, before anything is computed, an output file that cannot be written.

    Examples
    --------
    A new file in an existing directory passes silently; a directory, or a file in a missing one, does not:

    >>> import os, tempfile
    >>> folder = tempfile.mkdtemp()
    >>> check_output_path("--out", os.path.join(folder, "points.csv"))
    >>> check_output_path("--out", folder)  # doctest: +ELLIPSIS
    Traceback (most recent call last):
    ...
    ValueError: --out must be a file path; got the directory '...'
    >>> check_output_path("--out", os.path.join(folder, "missing", "points.csv"))  # doctest: +ELLIPSIS
    Traceback (most recent call last):
    ...
    ValueError: --out: the directory '...missing' of '...points.csv' does not exist
    """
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
    """A size option (grid points, increments, ...) within [low, cap]: the cap keeps a command from hanging.

    Examples
    --------
    >>> check_size("--kp-count", 12, cap=64, low=2)
    12
    >>> check_size("--kp-count", 100, cap=64, low=2)
    Traceback (most recent call last):
    ...
    ValueError: --kp-count must be a whole number in [2, 64] (the cap keeps the command to a reasonable time and memory); got 100
    """
    if isinstance(value, bool) or not isinstance(value, int) or not low <= value <= cap:
        raise ValueError(f"{option} must be a whole number in [{low}, {cap}] (the cap keeps the command to a "
                         f"reasonable time and memory); got {value!r}")
    return value
