"""``python -m gbcore film``: steady load, attitude and the K̄, C̄ matrices of one gas film (dimensionless).

Defaults are the design bearing of section 3.4 (P̄_s = 5, L/D = 1, Λ_s = 1,
orifice, λ = 1.5, C_D = 1, 10 increments).  ``--eps`` gives ε_0; ``--load``
instead solves the journal-centre locus for ε_0 at that W̄.  Axes: x along the
steady line of centres, y 90° ahead in the sense of rotation.
"""
from __future__ import annotations

import math

from ..thesis.cases import (DESIGN_AXIAL_INCREMENTS, DESIGN_DISCHARGE_COEFFICIENT, DESIGN_FEEDING_PARAMETER,
                     DESIGN_LINE_FEED_FACTOR)
from ..theory.feeding import FEED_TYPES
from . import add_json_flag, add_subcommand


def register(sub) -> None:
    p = add_subcommand(sub, "film")
    add_film_arguments(p)
    p.add_argument("--lambda", dest="compressibility", type=float, default=1.0,
                   help="compressibility number Λ (>= 0); default 1.0")
    p.add_argument("--gamma", type=float, default=1.0, help="frequency ratio γ = ν/ω (>= 0); default 1.0")
    g = p.add_mutually_exclusive_group(required=True)
    g.add_argument("--eps", type=float, help="steady eccentricity ratio ε0, in [0, 1)")
    g.add_argument("--load", type=float, help="load W̄ = W/(pa L D) (>= 0): solve for ε0")
    add_json_flag(p)
    p.set_defaults(func=run, format=fmt)


def add_film_arguments(p) -> None:
    """The options that describe one bearing film (shared by ``film``, ``threshold`` and ``map``)."""
    p.add_argument("--ps", type=float, default=5.0,
                   help="supply pressure ratio P̄s = ps/pa, absolute (>= 1; 1 = hydrodynamic); default 5")
    p.add_argument("--ld", type=float, default=1.0, help="length-to-diameter ratio L/D (> 0); default 1")
    p.add_argument("--feed-param", type=float, default=DESIGN_FEEDING_PARAMETER,
                   help="feeding parameter Λs (>= 0); default 1.0")
    p.add_argument("--feed", choices=FEED_TYPES, default="orifice", help="restrictor type; default orifice")
    p.add_argument("--line-feed", type=float, default=DESIGN_LINE_FEED_FACTOR,
                   help="line-feed correction factor λ (> 0; 1 = none); default 1.5")
    p.add_argument("--cd", type=float, default=DESIGN_DISCHARGE_COEFFICIENT,
                   help="orifice discharge coefficient CD (> 0); default 1.0")
    p.add_argument("--increments", type=int, default=DESIGN_AXIAL_INCREMENTS,
                   help="axial increments m of the G-function integration (>= 1); default 10")
    p.add_argument("--variant", default="reference",
                   help="model variant: reference (default), choked-without-sqrt-k, concentric, "
                        "frozen-film, printout")


def film_parameters(args):
    """Validate the film options of :func:`add_film_arguments` and build the FilmParameters."""
    from ..theory import film

    _finite("--ps (supply pressure ratio P̄s)", args.ps, ">= 1", args.ps >= 1.0)
    _finite("--ld (L/D)", args.ld, "> 0", args.ld > 0.0)
    _finite("--feed-param (feeding parameter Λs)", args.feed_param, ">= 0", args.feed_param >= 0.0)
    _finite("--line-feed (line-feed factor λ)", args.line_feed, "> 0", args.line_feed > 0.0)
    _finite("--cd (discharge coefficient CD)", args.cd, "> 0", args.cd > 0.0)
    if args.increments < 1:
        raise ValueError(f"--increments must be an integer >= 1; got {args.increments!r}")
    if args.variant not in film.VARIANTS:
        raise ValueError(f"--variant must be one of {sorted(film.VARIANTS)}; got {args.variant!r}")
    return film.FilmParameters(args.ps, args.ld, args.feed_param, args.feed, args.line_feed, args.cd,
                               increments=args.increments, variant=film.VARIANTS[args.variant])


def _finite(name: str, v: float, rng: str, ok: bool) -> None:
    if not math.isfinite(v) or not ok:
        raise ValueError(f"{name} must be {rng}; got {v!r}")


def run(args) -> dict:
    from ..theory import film

    params = film_parameters(args)
    _finite("--lambda (compressibility number Λ)", args.compressibility, ">= 0", args.compressibility >= 0.0)
    _finite("--gamma (frequency ratio γ)", args.gamma, ">= 0", args.gamma >= 0.0)
    if args.eps is not None:
        _finite("--eps (eccentricity ratio ε0)", args.eps, "in [0, 1)", 0.0 <= args.eps < 1.0)
    else:
        _finite("--load (load W̄)", args.load, ">= 0", args.load >= 0.0)
    lam = args.compressibility
    if args.eps is not None:
        st = film.steady_state(params, lam, args.eps)
    else:
        st = film.eccentricity_for_load(params, lam, args.load)
    eps0 = float(st.eccentricity)
    k, c = film.dynamic_coefficients(params, lam, eps0, args.gamma)
    return {"ps": args.ps, "ld": args.ld, "feed_param": args.feed_param, "feed": args.feed,
            "line_feed": args.line_feed, "cd": args.cd, "lambda": lam, "gamma": args.gamma,
            "variant": args.variant, "eps0": eps0, "load": float(st.load),
            "attitude_deg": float(st.attitude_deg),
            "K": [[float(x) for x in row] for row in k], "C": [[float(x) for x in row] for row in c]}


def fmt(out: dict) -> str:
    lines = [f"P̄s = {out['ps']:g}, L/D = {out['ld']:g}, Λs = {out['feed_param']:g} ({out['feed']}), "
             f"λ = {out['line_feed']:g}, CD = {out['cd']:g}, variant {out['variant']}",
             f"Λ = {out['lambda']:g}, γ = {out['gamma']:g}",
             f"  eps0         = {out['eps0']:.6f}",
             f"  load W̄       = {out['load']:.6f}",
             f"  attitude     = {out['attitude_deg']:.4f} deg",
             "  (x along the line of centres, y 90° ahead in the sense of rotation)"]
    for name in ("K", "C"):
        m = out[name]
        lines.append(f"  {name}  = [[{m[0][0]: .6f} {m[0][1]: .6f}]")
        lines.append(f"        [{m[1][0]: .6f} {m[1][1]: .6f}]]")
    return "\n".join(lines)
