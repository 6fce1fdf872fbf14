"""``python -m gbcore groups``: dimensionless groups from dimensional data (inch-lbf units)."""
from __future__ import annotations

from ..model import units
from ..thesis.cases import DESIGN_BEARING, BearingData
from . import add_json_flag, add_subcommand


def register(sub) -> None:
    d = DESIGN_BEARING
    p = add_subcommand(sub, "groups")
    p.add_argument("--length", type=float, default=d.length_in, help="bearing length L, in")
    p.add_argument("--diameter", type=float, default=d.diameter_in, help="journal diameter D, in")
    p.add_argument("--clearance", type=float, default=d.clearance_in, help="radial clearance C, in")
    p.add_argument("--rotor-weight", type=float, default=d.rotor_weight_lbf,
                   help="rotor weight per bearing, lbf")
    p.add_argument("--bearing-weight", type=float, default=d.bearing_weight_lbf,
                   help="bearing sleeve weight, lbf")
    p.add_argument("--viscosity", type=float, default=d.viscosity_reyn, help="gas viscosity, reyn")
    p.add_argument("--ambient", type=float, default=d.ambient_psi, help="ambient pressure, psi")
    p.add_argument("--speed", type=float, help="speed, rpm (gives Λ)")
    p.add_argument("--supply", type=float, help="supply pressure, psig (gives P̄s)")
    p.add_argument("--support-stiffness", type=float, help="total support stiffness, lbf/in (gives K̄p)")
    p.add_argument("--support-damping", type=float, help="total support damping, lbf s/in (gives C̄p)")
    add_json_flag(p)
    p.set_defaults(func=run, format=fmt)


def run(args) -> dict:
    b = BearingData(args.length, args.diameter, args.clearance, args.rotor_weight,
                    args.bearing_weight, args.viscosity, args.ambient)
    out = {"load": b.load_parameter(), "Q": b.rotor_mass_parameter(), "mass_ratio": b.mass_ratio(),
           "length_to_diameter": b.length_to_diameter}
    if args.speed is not None:
        out["lambda"] = b.compressibility(args.speed)
    if args.supply is not None:
        out["ps"] = units.supply_pressure_ratio(args.supply, args.ambient)
    if args.support_stiffness is not None:
        out["kp"] = b.support_stiffness_parameter(args.support_stiffness)
    if args.support_damping is not None:
        out["cp"] = b.support_damping_parameter(args.support_damping)
    return out


def fmt(out: dict) -> str:
    return "\n".join(f"{k:>20} = {v:.6g}" for k, v in out.items())
