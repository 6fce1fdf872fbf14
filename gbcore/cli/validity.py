"""``python -m gbcore validity``: the full film against the thesis' linearized theory (dimensionless; beyond the thesis).

The validity map (:func:`gbcore.verify.validity_map.validity_map`): the first onset of the
full Reynolds film against that of the linearized film over P̄s ∈ {2, 5, 10}, W̄ ∈ {0.1, 0.2,
0.4} and four supports of section 3.4, with the ε₀ at which the gap passes 5 % and 10 %
(about two minutes cold; cached on disk).  ``--orbits`` adds the orbit cross-check
(:func:`gbcore.verify.orbit_threshold.orbit_cross_check`): the speed where transient whirl
orbits turn from decaying to growing, against the full film's threshold.

Examples
--------
>>> from gbcore.cli.app import build_parser
>>> # run(args) computes the whole map
>>> args = build_parser("validity").parse_args(["validity", "--json"])
>>> args.command, args.orbits, args.json
('validity', False, True)
"""
from __future__ import annotations

from . import add_json_flag, add_subcommand

OPTIONS: dict = {}


def register(sub) -> None:
    p = add_subcommand(sub, "validity")
    p.add_argument("--orbits", action="store_true",
                   help="also bisect transient orbits in Λ for the design bearing and the rig (about 20 s)")
    add_json_flag(p)
    p.set_defaults(func=run, format=fmt)


def run(args) -> dict:
    from ..verify.validity_map import validity_map

    out = validity_map().as_dict()
    if args.orbits:
        from ..verify.orbit_threshold import orbit_cross_check

        out["orbits"] = [r.as_dict() for r in orbit_cross_check()]
    return out


def fmt(out: dict) -> str:
    def e(v):
        return "never" if v is None else f"ε0 = {v:.3f}"

    lines = [f"full film ({out['grid'][0]} × {out['grid'][1]}, extrapolated) against the linearized film: "
             "first onsets, gap = Λ_lin/Λ_full − 1"]
    for p in out["points"]:
        gap = "—" if p["gap_percent"] is None else f"{p['gap_percent']:+6.2f} %"
        eps = "—" if p["eps0_full"] is None else f"{p['eps0_full']:.3f}"
        lam = "—" if p["lambda_full"] is None else f"{p['lambda_full']:.4f}"
        lin = "—" if p["lambda_linearized"] is None else f"{p['lambda_linearized']:.4f}"
        flag = "" if p["complete"] else "  NOT RESOLVED: " + "; ".join(p["problems"])
        lines.append(f"  P̄s = {p['ps']:>4g}  W̄ = {p['load']:<4g} K̄p = {p['kp']:<5g} C̄p = {p['cp']:<5g} "
                     f"Λ full {lam}  Λ lin {lin}  ε0 {eps}  gap {gap}{flag}")
    for pc in ("5", "10"):
        lines.append(f"  the gap first reaches {pc} % at {e(out['crossing_eps0'][pc])}; "
                     + ", ".join(f"P̄s = {ps}: {e(v[pc])}" for ps, v in out["crossing_eps0_by_ps"].items()))
    for r in out.get("orbits", []):
        lines.append(f"  orbits, {r['case']}: Λ = {r['lambda_orbit']:.4f} against the full film's "
                     f"{r['lambda_full_film']:.4f} ({r['gap_percent']:+.2f} %) and the linearized "
                     f"{r['lambda_linearized']:.4f} ({r['linearized_gap_percent']:+.2f} %)")
    return "\n".join(lines)
