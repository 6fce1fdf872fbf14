"""``python -m gbcore threshold``: every threshold of translatory whirl on a speed line (chapter 3, dimensionless).

Film options as for ``film`` (defaults: the design bearing of section 3.4);
the rotor and support by ``--Q --mass-ratio --kp --cp`` (defaults: Q = 524.9,
m̄ = 0.1, the printout's K̄p = C̄p = 10); ε0 follows the load ``--load`` at each Λ.
"""
from __future__ import annotations

import math

from ..thesis.cases import DESIGN_LOAD, DESIGN_MASS_RATIO, DESIGN_ROTOR_MASS
from . import add_json_flag, add_subcommand
from .film import _finite, add_film_arguments, film_parameters


def add_rotor_arguments(p, with_kp: bool = True) -> None:
    """Load, rotor and support options shared by ``threshold`` and ``map``."""
    p.add_argument("--load", type=float, default=DESIGN_LOAD, help=f"load W̄ = W/(pa L D) (> 0); default {DESIGN_LOAD:g}")
    p.add_argument("--Q", dest="rotor_mass", type=float, default=DESIGN_ROTOR_MASS,
                   help=f"rotor mass parameter Q (> 0); default {DESIGN_ROTOR_MASS:g}")
    p.add_argument("--mass-ratio", type=float, default=DESIGN_MASS_RATIO,
                   help=f"bearing/rotor mass ratio m̄ (>= 0); default {DESIGN_MASS_RATIO:g}")
    if with_kp:
        p.add_argument("--kp", type=float, default=10.0,
                       help="support stiffness K̄p (>= 0, or 'inf' for a rigid support); default 10")
    p.add_argument("--cp", type=float, default=10.0, help="support damping C̄p (>= 0); default 10")
    p.add_argument("--gamma-range", nargs=2, type=float, metavar=("LO", "HI"), default=(0.02, 1.5),
                   help="frequency ratios γ searched (0 < LO < HI); default 0.02 1.5")


def check_rotor_arguments(args) -> None:
    _finite("--load (load W̄)", args.load, "> 0", args.load > 0.0)
    _finite("--Q (rotor mass parameter)", args.rotor_mass, "> 0", args.rotor_mass > 0.0)
    _finite("--mass-ratio (m̄)", args.mass_ratio, ">= 0", args.mass_ratio >= 0.0)
    _finite("--cp (support damping C̄p)", args.cp, ">= 0", args.cp >= 0.0)
    if getattr(args, "kp", None) is not None and not (args.kp >= 0.0 and not math.isnan(args.kp)):
        raise ValueError(f"--kp (support stiffness K̄p) must be >= 0 (or inf); got {args.kp!r}")
    lo, hi = args.gamma_range
    if not (0.0 < lo < hi and math.isfinite(hi)):
        raise ValueError(f"--gamma-range must satisfy 0 < LO < HI; got {lo!r} {hi!r}")


def register(sub) -> None:
    p = add_subcommand(sub, "threshold")
    add_film_arguments(p)
    add_rotor_arguments(p)
    p.add_argument("--lambda-range", nargs=2, type=float, metavar=("LO", "HI"), default=(0.2, 8.0),
                   help="range of compressibility number Λ searched (0 < LO < HI); default 0.2 8")
    add_json_flag(p)
    p.set_defaults(func=run, format=fmt)


def run(args) -> dict:
    from ..theory import stability as st

    params = film_parameters(args)
    check_rotor_arguments(args)
    lo, hi = args.lambda_range
    if not (0.0 < lo < hi and math.isfinite(hi)):
        raise ValueError(f"--lambda-range must satisfy 0 < LO < HI (a non-empty range); got {lo!r} {hi!r}")
    film = st.LoadedFilm(params, load=args.load)
    rotor = st.SupportedRotor(args.rotor_mass, args.mass_ratio, args.kp, args.cp)
    found = st.thresholds(film, rotor, (lo, hi), tuple(args.gamma_range))
    return {"lambda_range": [lo, hi], "kp": args.kp if math.isfinite(args.kp) else "inf", "cp": args.cp, "Q": args.rotor_mass,
            "mass_ratio": args.mass_ratio, "load": args.load, "variant": args.variant,
            "thresholds": [t.as_dict() for t in found]}


def fmt(out: dict) -> str:
    lines = [f"K̄p = {out['kp']}, C̄p = {out['cp']:g}, Q = {out['Q']:g}, m̄ = {out['mass_ratio']:g}, "
             f"W̄ = {out['load']:g}; Λ in [{out['lambda_range'][0]:g}, {out['lambda_range'][1]:g}] "
             f"(variant {out['variant']})"]
    if not out["thresholds"]:
        lines.append("  no threshold in the range")
    for t in out["thresholds"]:
        lines.append(f"  Λ = {t['lambda']:.6f}  γ = {t['gamma']:.6f}  {t['kind']:<9} {t['whirl']:<8} "
                     f"{t['mode']:<14} ε0 = {t['eps0']:.4f}")
    return "\n".join(lines)
