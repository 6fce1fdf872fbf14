"""``python -m gbcore design FILE.toml [--speed RPM] [--json]``: whirl thresholds of a bearing in physical units.

The file describes one bearing of a symmetric two-bearing rotor in inch-lbf or
SI units (see :mod:`gbcore.model.bearing_file` for the format; ``examples/rig.toml`` and
``examples/turbocharger.toml`` are worked examples).  The output gives every
threshold speed in rpm with its whirl frequency in Hz, the synchronous whirl
speeds and, for an operating speed, whether the bearing is stable there and
the margin to the nearest threshold.  A missing or negative value, an unknown
unit, material or key is one error line naming the field, exit status 2.

Examples
--------
>>> from gbcore.cli.app import build_parser
>>> from gbcore.cli.design import run
>>> out = run(build_parser("design").parse_args(["design", "examples/rig.toml",
...     "--speed", "30000"]))
>>> round(out["first_onset_rpm"]), out["operating"]["stable"]
(35399, True)
"""
from __future__ import annotations

import math

from . import add_json_flag, add_subcommand

#: which option sets which parameter (the file's own fields are named by the file's messages)
OPTIONS = {"speed_rpm": "--speed", "film": "--film"}


def register(sub) -> None:
    p = add_subcommand(sub, "design", description="Read a bearing from FILE.toml (see gbcore.model.bearing_file for the format) and report "
                                   "its thresholds of translatory whirl, synchronous whirl speeds and, for an "
                                   "operating speed, stability with the margin.")
    p.add_argument("file", metavar="FILE.toml", help="the design file (examples/rig.toml, examples/turbocharger.toml)")
    p.add_argument("--speed", type=float, help="operating speed, rpm (> 0); overrides [operation] speed")
    p.add_argument("--film", choices=("linearized", "full"), default="linearized",
                   help="the film: Lund's linearized ph (default) or each threshold polished on the full Reynolds "
                        "equation (reference model; about a second per threshold)")
    add_json_flag(p)
    p.set_defaults(func=run, format=fmt)


def run(args) -> dict:
    from ..model.analysis import analyse
    from ..model.bearing import Bearing

    from ..theory.film import MAX_COMPRESSIBILITY

    if args.speed is not None and (not math.isfinite(args.speed) or args.speed <= 0):
        raise ValueError(f"--speed must be a positive speed in rpm; got {args.speed!r}")
    bearing = Bearing.from_toml(args.file)
    # the top of the search is the file's max_speed, else twice the operating speed: beyond Λ = 10⁴ the film
    # is not resolved, and the message names the speed that put it there
    top = bearing.groups().speed_rpm_at(MAX_COMPRESSIBILITY)
    speed = args.speed if args.speed is not None else bearing.speed_rpm
    # (what sets that speed, named by the file's keys: Λ = 6μω/p_a (R/C)²)
    scale = (f"Λ = {MAX_COMPRESSIBILITY:g} at {top:.6g} rpm, set by bearing.diameter, bearing.clearance, gas.viscosity "
             "and gas.ambient_pressure")
    if bearing.max_speed_rpm is not None and bearing.max_speed_rpm > top:
        raise ValueError(f"{args.file}: operation.max_speed = {bearing.max_speed_rpm:g} rpm is beyond what this "
                         f"bearing's film resolves ({scale}); valid: 0 < max_speed <= {top:.6g} rpm")
    if bearing.max_speed_rpm is None and speed is not None and 2.0 * speed > top:
        where = "--speed" if args.speed is not None else f"{args.file}: operation.speed"
        raise ValueError(f"{where} = {speed:g} rpm: the search up to twice it is beyond what this bearing's film "
                         f"resolves ({scale}); valid: 0 < speed <= {top / 2.0:.6g} rpm (or give operation.max_speed)")
    return analyse(bearing, speed_rpm=args.speed, film=args.film).as_dict()


def fmt(out: dict) -> str:
    from ..model.analysis import format_report

    return format_report(out)
