"""``python -m gbcore threshold``: every threshold of translatory whirl on a speed line (chapter 3, dimensionless).

Film options as for ``film`` (defaults: the design bearing of section 3.4);
the rotor and support by ``--Q --mass-ratio --kp --cp`` (defaults: Q = 524.9,
m̄ = 0.1, the printout's K̄p = C̄p = 10); ε₀ follows the load ``--load`` at each Λ.
The search resolves every threshold in the window however wide
(:func:`gbcore.theory.stability.search_thresholds`); a part of the window it
cannot search or resolve is an error that says where, never "no threshold".
``--film full`` searches the full Reynolds equation's own characteristic function
over the window instead, each threshold polished and grid-extrapolated
(:func:`gbcore.theory.reynolds_dynamic.full_film_thresholds`, reference theory only).

Examples
--------
>>> from gbcore.cli.app import build_parser
>>> from gbcore.cli.threshold import run
>>> out = run(build_parser("threshold").parse_args(["threshold", "--kp", "10",
...     "--cp", "10"]))
>>> [(t["kind"], round(float(t["lambda"]), 3)) for t in out["thresholds"]]
[('onset', 0.979)]
"""
from __future__ import annotations

from ..thesis.cases import DESIGN_LOAD, DESIGN_MASS_RATIO, DESIGN_ROTOR_MASS
from . import add_json_flag, add_subcommand
from .film import FILM_OPTIONS, add_film_arguments, film_from_options

#: which option sets which parameter of the rotor, the support and the search
ROTOR_OPTIONS = {"load": "--load", "rotor_mass": "--Q", "mass_ratio": "--mass-ratio", "support_stiffness": "--kp",
                 "support_damping": "--cp", "gamma_range": "--gamma-range", "lambda_range": "--lambda-range",
                 "compressibility": "--lambda-range", "gamma": "--gamma-range", "params.film_model": "--film-model"}
OPTIONS = {**FILM_OPTIONS, **ROTOR_OPTIONS}


def add_rotor_arguments(p, with_kp: bool = True) -> None:
    """Load, rotor and support options shared by ``threshold``, ``map`` and ``orbit``.

    Examples
    --------
    Unset options take the design bearing's values; ``map`` leaves out ``--kp`` and ``--cp``:

    >>> import argparse
    >>> p = argparse.ArgumentParser()
    >>> add_rotor_arguments(p)
    >>> args = p.parse_args(["--kp", "inf", "--Q", "1920"])
    >>> args.rotor_mass, args.mass_ratio, args.kp, args.cp, args.gamma_range
    (1920.0, 0.1, inf, 10.0, (0.02, 1.5))
    >>> q = argparse.ArgumentParser()
    >>> add_rotor_arguments(q, with_kp=False)
    >>> hasattr(q.parse_args([]), "kp")
    False
    """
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
                   help="frequency ratios γ searched (0 < LO < HI <= 10000, HI/LO <= 1e13); default 0.02 1.5")


def loaded_film(args, params, lambda_range=None):
    """The film along the speed line at the load of ``--load`` (checked as load W̄ > 0).

    With ``lambda_range``, a load that the film cannot carry anywhere in it (ε₀ would exceed
    :data:`gbcore.theory.stability.validity.MAX_CARRIED_ECCENTRICITY` at each of nine speeds spread
    over the window) is refused as a bad ``--load``, naming the film's capacity at the window's top
    speed, instead of a search that finds nothing it can represent.

    Examples
    --------
    >>> from gbcore.cli.app import build_parser
    >>> from gbcore.cli.film import film_from_options
    >>> args = build_parser("threshold").parse_args(["threshold", "--load", "0.2"])
    >>> film = loaded_film(args, film_from_options(args))
    >>> round(float(film.eccentricity(1.0)), 4)          # ε0 at Λ = 1
    0.1219
    >>> heavy = build_parser("threshold").parse_args(["threshold", "--load", "1e5"])
    >>> loaded_film(heavy, film_from_options(heavy), (0.2, 8.0))
    Traceback (most recent call last):
    ...
    ValueError: --load: W̄ = 100000 cannot be carried by the film at Λ in [0.2, 8] (ε0 would exceed 0.99); valid: 0 < W̄ <= the film's capacity, W̄ = 25 at Λ = 8
    """
    import numpy as np

    from ..theory import stability as st
    from ..theory.checks import check_positive
    from ..theory.stability.validity import check_load_carried

    lf = st.LoadedFilm(params, load=check_positive("load W̄", args.load))
    if lambda_range is not None:
        check_load_carried(lf, np.geomspace(*lambda_range, 9), name="--load: W̄")
    return lf


def register(sub) -> None:
    """Add the ``threshold`` subcommand, its options and its ``run`` and ``fmt``, to the subparsers ``sub``.

    Examples
    --------
    >>> import argparse
    >>> parser = argparse.ArgumentParser(prog="gbcore")
    >>> register(parser.add_subparsers(dest="command"))
    >>> args = parser.parse_args(["threshold", "--lambda-range", "0.5", "2"])
    >>> args.lambda_range, args.kp, args.film, args.func is run
    ([0.5, 2.0], 10.0, 'linearized', True)
    """
    p = add_subcommand(sub, "threshold")
    add_film_arguments(p)
    add_rotor_arguments(p)
    p.add_argument("--lambda-range", nargs=2, type=float, metavar=("LO", "HI"), default=(0.2, 8.0),
                   help="range of compressibility number Λ searched (0 < LO < HI <= 10000, HI/LO <= 1e13); default 0.2 8")
    p.add_argument("--film", choices=("linearized", "full"), default="linearized",
                   help="the film: Lund's linearized ph (default) or the full Reynolds equation, searched over the "
                        "window on its own (reference theory only; 5-20 s)")
    add_json_flag(p)
    p.set_defaults(func=run, format=fmt)


def run(args) -> dict:
    """The ``threshold`` subcommand: every threshold of the speed line in ``--lambda-range``, and its validity.

    Examples
    --------
    On a rigid support the design bearing's onset comes at Λ = 0.961, a little below the 0.979 of the
    printout's support (K̄p = C̄p = 10):

    >>> from gbcore.cli.app import build_parser
    >>> out = run(build_parser("threshold").parse_args(["threshold", "--kp", "inf", "--cp", "0"]))
    >>> [(t["kind"], t["whirl"], round(float(t["lambda"]), 3), round(float(t["gamma"]), 3))
    ...  for t in out["thresholds"]]
    [('onset', 'forward', 0.961, 0.493)]
    >>> out["kp"], out["valid"]
    ('inf', True)
    """
    import math

    from ..theory import stability as st
    from ..theory.film import check_lambda_range

    params = film_from_options(args)
    lo, hi = check_lambda_range(args.lambda_range)
    glo, ghi = st.check_gamma_range(args.gamma_range)
    # the rotor's inputs are checked before the film is computed: a bad one is refused at once
    rotor = st.SupportedRotor(args.rotor_mass, args.mass_ratio, args.kp, args.cp)
    film = loaded_film(args, params, (lo, hi))
    out = {"lambda_range": [lo, hi], "gamma_range": [glo, ghi],
           "kp": args.kp if math.isfinite(args.kp) else "inf", "cp": args.cp, "Q": args.rotor_mass,
           "mass_ratio": args.mass_ratio, "load": args.load, "film_model": args.film_model, "film": args.film}
    if args.film == "full":
        from ..theory.reynolds_dynamic import full_film_thresholds

        found = full_film_thresholds(params, rotor, (lo, hi), (glo, ghi), load=args.load)
        rows = [t.as_dict() for t in found]
        valid, warnings, judged = True, [], {}    # no linearization to be outside of
    else:
        search = st.search_thresholds(film, rotor, (lo, hi), (glo, ghi)).checked()
        rows = [t.as_dict() for t in search.thresholds]
        # judged over every Λ line searched, not only at the thresholds found (a window with none in it
        # where the linearization fails has shown nothing)
        valid, warnings, judged = search.validity.valid, list(search.validity.warnings), search.validity.as_dict()
    out.update({"thresholds": rows, "valid": valid, "warnings": warnings})
    out.update({k: v for k, v in judged.items() if k != "valid"})
    return out


def fmt(out: dict) -> str:
    """The text that ``threshold`` prints for a result of :func:`run`.

    Examples
    --------
    >>> from gbcore.cli.app import build_parser
    >>> out = run(build_parser("threshold").parse_args(["threshold", "--lambda-range", "0.2", "0.8"]))
    >>> print(fmt(out))
    K̄p = 10.0, C̄p = 10, Q = 524.9, m̄ = 0.1, W̄ = 0.2; Λ in [0.2, 0.8], γ in [0.02, 1.5] (film model reference, linearized film)
      no threshold in the window (every part of it was searched)
    """
    lines = [f"K̄p = {out['kp']}, C̄p = {out['cp']:g}, Q = {out['Q']:g}, m̄ = {out['mass_ratio']:g}, "
             f"W̄ = {out['load']:g}; Λ in [{out['lambda_range'][0]:g}, {out['lambda_range'][1]:g}], "
             f"γ in [{out['gamma_range'][0]:g}, {out['gamma_range'][1]:g}] (film model {out['film_model']}, "
             f"{out['film']} film)"]
    if not out["thresholds"]:
        lines.append("  no threshold in the window (every part of it was searched)"
                     + ("" if out["valid"] else ", but the linearized film does not hold there: see below"))
    for t in out["thresholds"]:
        extra = (f"  ({t['gap_percent']:+.2f} % from the linearized film)" if t.get("gap_percent") is not None
                 else "  (no linearized counterpart)" if "gap_percent" in t else "")
        lines.append(f"  Λ = {t['lambda']:.6f}  γ = {t['gamma']:.6f}  {t['kind']:<9} {t['whirl']:<8} "
                     f"{t['mode']:<14} ε0 = {t['eps0']:.4f}{extra}")
    for w in out["warnings"]:
        lines.append(f"  NOT VALID: {w}")
    return "\n".join(lines)
