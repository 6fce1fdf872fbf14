"""``python -m gbcore reynolds``: load and attitude of the full nonlinear Reynolds equation (dimensionless).

Examples
--------
>>> from gbcore.cli import main
>>> main(["reynolds", "--ps", "5", "--lam", "1", "--eps", "0.2", "--n-theta",
...       "36", "--n-zeta", "12"])
full Reynolds equation, L/D = 1, P̄s = 5, Λs = 1 (orifice, λ = 1), Λ = 1, ε = 0.2
  load W̄          = 0.33701
  attitude φ0     = 3.789 deg
  feed/end flow   = 10.755737 / 10.755737
0
"""
from __future__ import annotations

import math

from ..theory import reynolds as _rey
from ..theory.checks import check_number
from ..verify import linearization as _lin
from . import add_json_flag, add_subcommand, check_size

#: the finest grid a command solves (a 512 × 128 grid takes about a minute)
MAX_N_THETA, MAX_N_ZETA = 512, 128
#: which option sets which parameter
OPTIONS = {"length_to_diameter": "--ld", "supply_pressure": "--ps", "feeding_parameter": "--lambda-s",
           "feed": "--feed", "line_feed_factor": "--line-feed-factor", "discharge_coefficient": "--cd",
           "compressibility": "--lam", "eccentricity": "--eps", "n_theta": "--n-theta", "n_zeta": "--n-zeta",
           "tol": "--tol"}
#: the range of Newton tolerances a command takes (below 1e-14 the residual's round-off decides anyway)
TOL_RANGE = (1e-14, 1e-4)


def register(sub) -> None:
    p = add_subcommand(sub, "reynolds")
    p.add_argument("--ld", type=float, default=1.0, help="L/D (δ), > 0 (default 1)")
    p.add_argument("--ps", type=float, default=1.0,
                   help="supply pressure ratio P̄s = p_s/p_a, >= 1 (default 1: hydrodynamic)")
    p.add_argument("--lambda-s", dest="lambda_s", type=float, default=1.0,
                   help="feeding parameter Λs, >= 0 (default 1; ignored when P̄s = 1)")
    p.add_argument("--feed", choices=["orifice", "inherent"], default="orifice", help="restrictor type")
    p.add_argument("--line-feed-factor", type=float, default=1.0, help="λ of eq. 2.3.25a, > 0 (default 1)")
    p.add_argument("--cd", type=float, default=1.0, help="discharge coefficient C_D, 0 < C_D <= 1")
    p.add_argument("--lam", type=float, required=True, help="compressibility number Λ, >= 0")
    p.add_argument("--eps", type=float, required=True, help="eccentricity ratio ε, 0 <= ε < 1")
    p.add_argument("--n-theta", type=int, default=_lin.COMPARISON_GRID.n_theta,
                   help=f"circumferential nodes, 24 to {MAX_N_THETA}")
    p.add_argument("--n-zeta", type=int, default=_lin.COMPARISON_GRID.n_zeta,
                   help=f"axial intervals over 0 <= ζ <= L/D, 6 to {MAX_N_ZETA}")
    p.add_argument("--tol", type=float, default=1e-10,
                   help=f"Newton tolerance on the residual, relative to its scale (max(1, P̄s², Λ); never below "
                        f"the round-off of its own terms), {TOL_RANGE[0]:g} to {TOL_RANGE[1]:g}; default 1e-10")
    p.add_argument("--linearized", action="store_true",
                   help="also print the linearized ph load and attitude (gbcore.theory.film, m = 100)")
    add_json_flag(p)
    p.set_defaults(func=run, format=fmt)


def run(args) -> dict:
    ps = args.ps
    lam_s = args.lambda_s if ps != 1.0 else 0.0
    bearing = _rey.ReynoldsBearing(args.ld, ps, lam_s, args.feed, args.cd, args.line_feed_factor)
    check_size("--n-theta", args.n_theta, MAX_N_THETA, low=24)
    check_size("--n-zeta", args.n_zeta, MAX_N_ZETA, low=6)
    tol = check_number("tol", args.tol, low=TOL_RANGE[0], high=TOL_RANGE[1])
    grid = _rey.ReynoldsGrid(args.n_theta, args.n_zeta)
    s = _rey.solve_reynolds(bearing, args.lam, args.eps, grid, tol=tol)
    att = s.attitude_angle
    out = {"ld": args.ld, "ps": ps, "lambda_s": lam_s, "feed": args.feed,
           "line_feed_factor": args.line_feed_factor, "lam": args.lam, "eps": args.eps,
           "load": s.load, "attitude_deg": None if math.isnan(att) else math.degrees(att),
           "radial_force": s.radial_force, "tangential_force": s.tangential_force,
           "feed_flow": s.feed_flow, "end_flow": s.end_flow,
           "grid": [grid.n_theta, grid.n_zeta], "tol": tol, "newton_residual": s.residual_norm}
    if args.linearized:
        if args.eps <= 0.0:
            raise ValueError("--linearized needs --eps > 0 (valid range: 0 < ε < 1)")
        c = _lin.compare_with_linearized(bearing, args.lam, [args.eps], grid)
        out["load_linearized"] = float(c.load_linearized[0])
        out["attitude_linearized_deg"] = float(c.attitude_linearized_deg[0])
        out["load_gap_percent"] = float(c.load_gap_percent[0])
    return out


def fmt(out: dict) -> str:
    lines = [f"full Reynolds equation, L/D = {out['ld']:g}, P̄s = {out['ps']:g}, Λs = {out['lambda_s']:g} "
             f"({out['feed']}, λ = {out['line_feed_factor']:g}), Λ = {out['lam']:g}, ε = {out['eps']:g}",
             f"  load W̄          = {out['load']:.5f}",
             "  attitude φ0     = " + ("—" if out["attitude_deg"] is None else f"{out['attitude_deg']:.3f} deg"),
             f"  feed/end flow   = {out['feed_flow']:.6f} / {out['end_flow']:.6f}"]
    if "load_linearized" in out:
        lines += [f"  linearized ph   : W̄ = {out['load_linearized']:.5f}, "
                  f"φ0 = {out['attitude_linearized_deg']:.3f} deg, load gap {out['load_gap_percent']:+.2f} %"]
    return "\n".join(lines)
