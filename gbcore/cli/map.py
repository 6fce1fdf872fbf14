"""``python -m gbcore map``: trace the stability boundaries at fixed C̄p through the (K̄p, Λ) plane (Figs 3.4.6-3.4.9).

``--cp`` takes one or several support dampings; all are traced in one call on
one shared film grid.  ``--out`` writes the traced points as CSV (checked before
anything is computed).
"""
from __future__ import annotations

import csv

from . import add_json_flag, add_subcommand, check_output_path
from .film import add_film_arguments, film_from_options
from .threshold import OPTIONS as _THRESHOLD_OPTIONS
from .threshold import add_rotor_arguments, loaded_film

#: which option sets which parameter
OPTIONS = {**_THRESHOLD_OPTIONS, "kp_range": "--kp-range"}
#: the most support dampings one call traces
MAX_CURVES = 20


def register(sub) -> None:
    p = add_subcommand(sub, "map")
    add_film_arguments(p)
    add_rotor_arguments(p, with_kp=False)
    p.add_argument("--cp", type=float, nargs="+", default=[10.0], metavar="CP",
                   help=f"support damping C̄p (>= 0), one or several (at most {MAX_CURVES}); default 10")
    p.add_argument("--kp-range", nargs=2, type=float, metavar=("LO", "HI"), default=(0.1, 100.0),
                   help="support stiffness window (0 < LO < HI); default 0.1 100")
    p.add_argument("--lambda-range", nargs=2, type=float, metavar=("LO", "HI"), default=(0.1, 10.0),
                   help="compressibility number window (0 < LO < HI <= 10000); default 0.1 10")
    p.add_argument("--out", help="CSV file for the traced points (one row per point; a blank 'segment' "
                                 "change marks a new curve, an end 'gap' a failed continuation)")
    add_json_flag(p)
    p.set_defaults(func=run, format=fmt)


def run(args) -> dict:
    from ..theory import stability as st
    from ..theory.checks import check_number, check_range
    from ..theory.film import check_lambda_range

    check_output_path("--out", args.out)
    if not 1 <= len(args.cp) <= MAX_CURVES:
        raise ValueError(f"--cp takes 1 to {MAX_CURVES} values; got {len(args.cp)}")
    cps = [check_number("support_damping C̄p", c) for c in args.cp]
    params = film_from_options(args)
    film = loaded_film(args, params)
    st.SupportedRotor(args.rotor_mass, args.mass_ratio, 1.0, 0.0)          # checks Q and m̄
    kp_range = check_range("kp_range", args.kp_range)
    if kp_range[1] > 1e6 or kp_range[0] < 1e-6:
        raise ValueError(f"kp_range must lie within [1e-06, 1e+06] (a support stiffer than 10⁶ film units is rigid); "
                         f"got {tuple(args.kp_range)}")
    lam_range = check_lambda_range(args.lambda_range)
    gam_range = check_range("gamma_range", args.gamma_range)
    grid = st.ImpedanceGrid.build(film, lam_range, gam_range)
    rows, curves, unresolved = [], [], []
    for cp in cps:
        bmap = st.trace_boundaries(film, args.rotor_mass, args.mass_ratio, cp, kp_range, lam_range, gam_range,
                                   grid=grid)
        for c in bmap:
            i = len(curves)
            curves.append({"segment": i, "cp": cp, "boundary": c.label, "whirl": c.whirl, "ends": list(c.ends),
                           "n_points": int(len(c.support_stiffness)),
                           "kp_min": float(c.support_stiffness.min()), "kp_max": float(c.support_stiffness.max()),
                           "lambda_min": float(c.compressibility.min()),
                           "lambda_max": float(c.compressibility.max())})
            rows += [{"segment": i, **r} for r in c.as_rows()]
        unresolved += [{"cp": cp, "kp": u.support_stiffness, "lambda": u.compressibility, "gamma": u.gamma,
                        "message": u.message} for u in bmap.unresolved]
    if args.out:
        with open(args.out, "w", newline="") as fh:
            w = csv.DictWriter(fh, fieldnames=["segment", "boundary", "whirl", "cp", "kp", "lambda", "gamma",
                                               "kind", "mode"])
            w.writeheader()
            w.writerows(rows)
    return {"cp": cps, "film_model": args.film_model, "out": args.out, "curves": curves, "points": rows,
            "unresolved": unresolved, "valid": not unresolved,
            "warnings": [f"C̄p = {u['cp']:g}: near K̄p = {u['kp']:.4g}: {u['message']}" for u in unresolved]}


def fmt(out: dict) -> str:
    lines = [f"C̄p = {', '.join(format(c, 'g') for c in out['cp'])} (film model {out['film_model']}): "
             f"{len(out['curves'])} boundary curve(s)"]
    for c in out["curves"]:
        gap = " — GAP at an end (continuation failed)" if "gap" in c["ends"] else ""
        lines.append(f"  [{c['segment']}] C̄p = {c['cp']:g} {c['boundary']:<5} {c['whirl']:<8} {c['n_points']:>4} "
                     f"points, K̄p {c['kp_min']:.4g}-{c['kp_max']:.4g}, Λ {c['lambda_min']:.4g}-"
                     f"{c['lambda_max']:.4g}{gap}")
    for u in out["unresolved"]:
        lines.append(f"  UNRESOLVED at C̄p = {u['cp']:g} near K̄p = {u['kp']:.4g}, Λ = {u['lambda']:.4g}: "
                     f"{u['message']}")
    if out["out"]:
        lines.append(f"  points written to {out['out']}")
    return "\n".join(lines)
