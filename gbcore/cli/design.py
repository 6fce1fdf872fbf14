"""``python -m gbcore design FILE.toml [--speed RPM] [--json]``: whirl thresholds of a bearing in physical units.

The file describes one bearing of a symmetric two-bearing rotor in inch-lbf or
SI units (see :mod:`gbcore.model.bearing_file` for the format; ``examples/rig.toml`` and
``examples/turbocharger.toml`` are worked examples).  The output gives every
threshold speed in rpm with its whirl frequency in Hz, the synchronous whirl
speeds and, for an operating speed, whether the bearing is stable there and
the margin to the nearest threshold.  A missing or negative value, an unknown
unit, material or key is one error line naming the field, exit status 2.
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

    if args.speed is not None and (not math.isfinite(args.speed) or args.speed <= 0):
        raise ValueError(f"--speed must be a positive speed in rpm; got {args.speed!r}")
    return analyse(Bearing.from_toml(args.file), speed_rpm=args.speed, film=args.film).as_dict()


def fmt(out: dict) -> str:
    from ..model.analysis import format_report

    return format_report(out)
