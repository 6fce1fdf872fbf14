"""``python -m gbcore sweep FILE.toml QUANTITY VALUE [VALUE ...] [--speed RPM] [--json]``: one quantity varied.

The bearing of a design file (:mod:`gbcore.model.bearing_file`) analysed at each
value of one quantity (:func:`gbcore.model.sweep.sweep`): a field of the bearing
(``clearance``, ``supply_gauge_pressure``, ...) or ``support_stiffness`` /
``support_damping``, in SI (m, Pa, N/m, N s/m, ...).  One row per value: the first
onset speed (none up to the top of the search, which is given), stability and margin
at the operating speed, the whirl frequency and mode of the onset.

Examples
--------
>>> from gbcore.cli.app import build_parser
>>> from gbcore.cli.sweep import run
>>> # N s/m
>>> argv = ["sweep", "examples/rig.toml", "support_damping", "2000", "4000",
...         "--speed", "30000"]
>>> out = run(build_parser("sweep").parse_args(argv))
>>> [round(r["first_onset_rpm"]) for r in out["rows"]]
[29550, 35301]
"""
from __future__ import annotations

import math

from . import add_json_flag, add_subcommand, check_size

#: which option sets which parameter
OPTIONS = {"speed_rpm": "--speed", "quantity": "QUANTITY"}
#: the most values of one call
MAX_VALUES = 50


def register(sub) -> None:
    p = add_subcommand(sub, "sweep", description="Analyse the bearing of FILE.toml at each value of one quantity "
                                                 "(a field of the bearing, or support_stiffness / support_damping, "
                                                 "in SI units).")
    p.add_argument("file", metavar="FILE.toml", help="the design file (examples/rig.toml, examples/turbocharger.toml)")
    p.add_argument("quantity", metavar="QUANTITY", help="what to vary: support_damping, support_stiffness, clearance, "
                                                         "supply_gauge_pressure, ... (SI)")
    p.add_argument("values", metavar="VALUE", type=_value, nargs="+",
                   help=f"its values, SI (at most {MAX_VALUES}; a whole number, a number or a name)")
    p.add_argument("--speed", type=float, help="operating speed, rpm (> 0); overrides [operation] speed")
    add_json_flag(p)
    p.set_defaults(func=run, format=fmt)


def _value(text: str):
    """A value as typed: a whole number (feed_holes, increments), a number, or a name (feed, film_model)."""
    for kind in (int, float):
        try:
            return kind(text)
        except ValueError:
            pass
    return text


def run(args) -> dict:
    from ..model.bearing import Bearing
    from ..model.sweep import sweep

    if args.speed is not None and (not math.isfinite(args.speed) or args.speed <= 0):
        raise ValueError(f"--speed must be a positive speed in rpm; got {args.speed!r}")
    check_size("VALUE (the number of values)", len(args.values), MAX_VALUES)
    s = sweep(Bearing.from_toml(args.file), speed_rpm=args.speed, **{args.quantity: args.values})
    return {"file": args.file, "quantity": s.quantity, "speed_rpm": s.speed_rpm, "rows": s.rows(),
            "warnings": sorted({w for a in s.analyses for w in a.warnings})}


def fmt(out: dict) -> str:
    q = out["quantity"]
    speed = "" if out["speed_rpm"] is None else f" at {out['speed_rpm']:,.0f} rpm"
    lines = [f"{out['file']}: {q} varied{speed}",
             f"  {q:>22}  first onset rpm  searched to rpm  stable  margin rpm  whirl Hz  mode"]
    for r in out["rows"]:
        onset = "none" if r["first_onset_rpm"] is None else f"{r['first_onset_rpm']:,.0f}"
        stable = "-" if r["stable"] is None else ("yes" if r["stable"] else "NO")
        margin = "-" if r["margin_rpm"] is None else f"{r['margin_rpm']:+,.0f}"
        hz = "-" if r["whirl_frequency_hz"] is None else f"{r['whirl_frequency_hz']:.1f}"
        value = format(r[q], ".6g") if isinstance(r[q], (int, float)) else str(r[q])
        lines.append(f"  {value:>22}  {onset:>15}  {r['searched_to_rpm']:>15,.0f}  {stable:>6}  {margin:>10}  "
                     f"{hz:>8}  {r['mode'] or '-'}")
    lines += [f"  note: {w}" for w in out["warnings"]]
    return "\n".join(lines)
