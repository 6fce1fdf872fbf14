"""``python -m gbcore film``: steady load, attitude and the K̄, C̄ matrices of one gas film (dimensionless).

Defaults are the design bearing of section 3.4 (P̄s = 5, L/D = 1, :math:`Λ_s` = 1,
orifice, λ = 1.5, :math:`C_D` = 1, 10 increments).  ``--eps`` gives ε₀; ``--load``
instead solves the journal-centre locus for ε₀ at that W̄.  Axes: x along the
steady line of centres, y 90° ahead in the sense of rotation.  The answer
carries ``valid`` and ``warnings``: beyond the eccentricity where the
linearized film is known to be off (:data:`gbcore.theory.film.VALID_ECCENTRICITY`)
it says so.

Examples
--------
>>> from gbcore.cli import main
>>> main(["film", "--ps", "5", "--lambda", "1", "--gamma", "0.5", "--eps", "0.1"])
P̄s = 5, L/D = 1, Λs = 1 (orifice), λ = 1.5, CD = 1, film model reference
Λ = 1, γ = 0.5
  eps0         = 0.100000
  load W̄       = 0.163406
  attitude     = 3.8960 deg
  (x along the line of centres, y 90° ahead in the sense of rotation)
  K  = [[ 1.669827  0.103591]
        [-0.104188  1.645072]]
  C  = [[ 0.208302 -0.064168]
        [ 0.063846  0.207257]]
0
"""
from __future__ import annotations

import argparse
import sys

from ..thesis.cases import (DESIGN_AXIAL_INCREMENTS, DESIGN_DISCHARGE_COEFFICIENT, DESIGN_FEEDING_PARAMETER,
                            DESIGN_LINE_FEED_FACTOR)
from ..theory.feeding import FEED_TYPES
from ..theory.film import MAX_INCREMENTS
from . import add_json_flag, add_subcommand, check_size


#: which option sets which parameter of the film (the error messages name the parameter)
FILM_OPTIONS = {"supply_pressure": "--ps", "length_to_diameter": "--ld", "feeding_parameter": "--feed-param",
                "feed": "--feed", "line_feed_factor": "--line-feed", "discharge_coefficient": "--cd",
                "increments": "--increments", "film_model": "--film-model", "pressure_ratio": "--ps"}
OPTIONS = {**FILM_OPTIONS, "compressibility": "--lambda", "gamma": "--gamma", "eps0": "--eps", "load": "--load"}


def register(sub) -> None:
    """Add the ``film`` subcommand, its options and its ``run`` and ``fmt``, to the subparsers ``sub``.

    Examples
    --------
    >>> import argparse
    >>> parser = argparse.ArgumentParser(prog="gbcore")
    >>> register(parser.add_subparsers(dest="command"))
    >>> args = parser.parse_args(["film", "--eps", "0.1"])
    >>> args.compressibility, args.gamma, args.eps, args.load, args.func is run
    (1.0, 1.0, 0.1, None, True)
    """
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
    """The options that describe one bearing film (shared by ``film``, ``threshold``, ``map`` and ``orbit``).

    Examples
    --------
    Unset options take the design bearing's values (section 3.4):

    >>> import argparse
    >>> p = argparse.ArgumentParser()
    >>> add_film_arguments(p)
    >>> args = p.parse_args(["--ps", "2", "--feed", "inherent"])
    >>> args.ps, args.feed, args.line_feed, args.increments, args.film_model
    (2.0, 'inherent', 1.5, 10, 'reference')
    """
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
                   help=f"axial increments m of the G-function integration (1 to {MAX_INCREMENTS}); default 10")
    add_film_model_argument(p, default="reference")


class _DeprecatedFlag(argparse.Action):
    """Stores like the option it stands for and says once, on stderr, that its name is old."""

    def __call__(self, parser, namespace, values, option_string=None):
        if option_string == "--variant":
            print("gbcore: --variant is deprecated: name the film model with --film-model", file=sys.stderr)
        setattr(namespace, self.dest, values)


def add_film_model_argument(p, default=None, prefix: str = "") -> None:
    """``--film-model NAME`` (a key of :data:`gbcore.model.film_models.FILM_MODELS`; ``--variant`` still works).

    Examples
    --------
    >>> import argparse
    >>> p = argparse.ArgumentParser()
    >>> add_film_model_argument(p, default="reference")
    >>> p.parse_args(["--film-model", "printout"]).film_model, p.parse_args([]).film_model
    ('printout', 'reference')
    """
    from ..model.film_models import FILM_MODELS

    p.add_argument("--film-model", "--variant", dest="film_model", default=default, action=_DeprecatedFlag,
                   help=f"{prefix}film model: {', '.join(FILM_MODELS)} (default reference)")


def film_from_options(args):
    """The :class:`gbcore.theory.film.FilmParameters` of the options of :func:`add_film_arguments`.

    Every value is checked by the film itself; only the size of ``--increments`` is capped here.

    Examples
    --------
    >>> import argparse
    >>> p = argparse.ArgumentParser()
    >>> add_film_arguments(p)
    >>> params = film_from_options(p.parse_args(["--ps", "2", "--film-model", "printout"]))
    >>> params.supply_pressure, params.line_feed_factor, params.film_model.name
    (2.0, 1.5, 'printout hypothesis (H1+H2)')
    >>> film_from_options(p.parse_args(["--increments", "0"]))
    Traceback (most recent call last):
    ...
    ValueError: --increments must be a whole number in [1, 20000] (the cap keeps the command to a reasonable time and memory); got 0
    """
    from ..model.film_models import resolve_film_model
    from ..theory import film

    check_size("--increments", args.increments, MAX_INCREMENTS)
    return film.FilmParameters(args.ps, args.ld, args.feed_param, args.feed, args.line_feed, args.cd,
                               increments=args.increments, film_model=resolve_film_model(args.film_model,
                                                                                      "--film-model"))


def run(args) -> dict:
    """The ``film`` subcommand: the steady state and K̄, C̄ of the film at the options' Λ, γ and ε₀ (or load).

    Examples
    --------
    With ``--load``, ε₀ is solved for:

    >>> from gbcore.cli.app import build_parser
    >>> out = run(build_parser("film").parse_args(["film", "--lambda", "1", "--load", "0.2"]))
    >>> round(out["eps0"], 4), round(out["attitude_deg"], 2), out["valid"]
    (0.1219, 3.89, True)
    >>> [round(k, 4) for k in out["K"][0]]
    [1.7297, 0.0844]
    """
    import numpy as np

    from ..theory import film
    from ..theory.checks import check_number

    params = film_from_options(args)
    lam = check_number("compressibility Λ", args.compressibility)
    gamma = check_number("gamma γ", args.gamma)
    if args.eps is not None:
        eps = check_number("eps0 ε0", args.eps, high=1.0, high_open=True)
        st = film.steady_state(params, lam, eps)
    else:
        st = film.eccentricity_for_load(params, lam, check_number("load W̄", args.load))
    eps0 = float(st.eccentricity)
    k, c = film.dynamic_coefficients(params, lam, eps0, gamma)
    valid, warnings = film.validity(eps0)
    return {"ps": args.ps, "ld": args.ld, "feed_param": args.feed_param, "feed": args.feed,
            "line_feed": args.line_feed, "cd": args.cd, "lambda": lam, "gamma": gamma,
            "film_model": args.film_model, "eps0": eps0, "load": float(st.load),
            "attitude_deg": None if np.isnan(st.attitude_deg) else float(st.attitude_deg),
            "K": [[float(x) for x in row] for row in k], "C": [[float(x) for x in row] for row in c],
            "valid": valid, "warnings": warnings}


def fmt(out: dict) -> str:
    """The text that ``film`` prints for a result of :func:`run`.

    Examples
    --------
    Beyond the eccentricity where the linearized film holds, the text says so:

    >>> from gbcore.cli.app import build_parser
    >>> out = run(build_parser("film").parse_args(["film", "--lambda", "2", "--gamma", "0.5", "--eps", "0.5"]))
    >>> text = fmt(out).splitlines()
    >>> text[3]
    '  load W̄       = 1.036024'
    >>> text[-1][:40]
    '  NOT VALID: ε0 = 0.500 exceeds 0.3, the'
    """
    att = "— (no film force: no load line)" if out["attitude_deg"] is None else f"{out['attitude_deg']:.4f} deg"
    lines = [f"P̄s = {out['ps']:g}, L/D = {out['ld']:g}, Λs = {out['feed_param']:g} ({out['feed']}), "
             f"λ = {out['line_feed']:g}, CD = {out['cd']:g}, film model {out['film_model']}",
             f"Λ = {out['lambda']:g}, γ = {out['gamma']:g}",
             f"  eps0         = {out['eps0']:.6f}",
             f"  load W̄       = {out['load']:.6f}",
             f"  attitude     = {att}",
             "  (x along the line of centres, y 90° ahead in the sense of rotation)"]
    for name in ("K", "C"):
        m = out[name]
        lines.append(f"  {name}  = [[{m[0][0]: .6f} {m[0][1]: .6f}]")
        lines.append(f"        [{m[1][0]: .6f} {m[1][1]: .6f}]]")
    for w in out["warnings"]:
        lines.append(f"  NOT VALID: {w}")
    return "\n".join(lines)
