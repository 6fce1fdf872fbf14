"""``python -m gbcore map``: trace the stability boundaries at fixed C̄p through the (K̄p, Λ) plane (Figs 3.4.6-3.4.9)."""
from __future__ import annotations

import csv
import math

from . import add_json_flag, add_subcommand
from .film import add_film_arguments, film_parameters
from .threshold import add_rotor_arguments, check_rotor_arguments


def register(sub) -> None:
    p = add_subcommand(sub, "map")
    add_film_arguments(p)
    add_rotor_arguments(p, with_kp=False)
    p.add_argument("--kp-range", nargs=2, type=float, metavar=("LO", "HI"), default=(0.1, 100.0),
                   help="support stiffness window (0 < LO < HI); default 0.1 100")
    p.add_argument("--lambda-range", nargs=2, type=float, metavar=("LO", "HI"), default=(0.1, 10.0),
                   help="compressibility number window (0 < LO < HI); default 0.1 10")
    p.add_argument("--out", help="CSV file for the traced points (one row per point; a blank 'segment' "
                                 "change marks a new curve, an end 'gap' a failed continuation)")
    add_json_flag(p)
    p.set_defaults(func=run, format=fmt)


def run(args) -> dict:
    from ..theory import stability as st

    params = film_parameters(args)
    args.kp = None
    check_rotor_arguments(args)
    for name in ("kp_range", "lambda_range"):
        lo, hi = getattr(args, name)
        if not (0.0 < lo < hi and math.isfinite(hi)):
            raise ValueError(f"--{name.replace('_', '-')} must satisfy 0 < LO < HI (a non-empty range); "
                             f"got {lo!r} {hi!r}")
    film = st.LoadedFilm(params, load=args.load)
    curves = st.trace_boundaries(film, args.rotor_mass, args.mass_ratio, args.cp, tuple(args.kp_range),
                                 tuple(args.lambda_range), tuple(args.gamma_range))
    rows = []
    for i, c in enumerate(curves):
        for r in c.as_rows():
            rows.append({"segment": i, **r})
    if args.out:
        with open(args.out, "w", newline="") as fh:
            w = csv.DictWriter(fh, fieldnames=["segment", "boundary", "whirl", "cp", "kp", "lambda", "gamma",
                                               "kind", "mode"])
            w.writeheader()
            w.writerows(rows)
    return {"cp": args.cp, "variant": args.variant, "out": args.out,
            "curves": [{"segment": i, "boundary": c.label, "whirl": c.whirl, "ends": list(c.ends),
                        "n_points": int(len(c.support_stiffness)),
                        "kp_min": float(c.support_stiffness.min()), "kp_max": float(c.support_stiffness.max()),
                        "lambda_min": float(c.compressibility.min()),
                        "lambda_max": float(c.compressibility.max())} for i, c in enumerate(curves)],
            "points": rows,
            "unresolved": [{"kp": u.support_stiffness, "lambda": u.compressibility, "gamma": u.gamma,
                            "message": u.message} for u in getattr(curves, "unresolved", ())]}


def fmt(out: dict) -> str:
    lines = [f"C̄p = {out['cp']:g} (variant {out['variant']}): {len(out['curves'])} boundary curve(s)"]
    for c in out["curves"]:
        gap = " — GAP at an end (continuation failed)" if "gap" in c["ends"] else ""
        lines.append(f"  [{c['segment']}] {c['boundary']:<5} {c['whirl']:<8} {c['n_points']:>4} points, "
                     f"K̄p {c['kp_min']:.4g}-{c['kp_max']:.4g}, Λ {c['lambda_min']:.4g}-{c['lambda_max']:.4g}{gap}")
    for u in out["unresolved"]:
        lines.append(f"  UNRESOLVED near K̄p = {u['kp']:.4g}, Λ = {u['lambda']:.4g}: {u['message']}")
    if out["out"]:
        lines.append(f"  points written to {out['out']}")
    return "\n".join(lines)
