"""``python -m gbcore groups``: dimensionless groups from dimensional data (inch-lbf units).

Examples
--------
>>> from gbcore.cli import main
>>> main(["groups", "--clearance", "0.0013"])            # inch
                load = 0.201361
                   Q = 1950.68
          mass_ratio = 0.1
  length_to_diameter = 1
0
"""
from __future__ import annotations

from . import add_json_flag, add_subcommand

#: which option sets which parameter (in the units of the options; the bearing checks them in SI)
OPTIONS = {"length": "--length", "diameter": "--diameter", "clearance": "--clearance", "rotor_mass": "--rotor-weight",
           "sleeve_mass": "--bearing-weight", "viscosity": "--viscosity", "gas viscosity": "--viscosity",
           "ambient": "--ambient", "speed_rpm": "--speed", "supply_gauge": "--supply",
           "support stiffness": "--support-stiffness", "support damping": "--support-damping"}

#: the design bearing of section 3.4, in the units of the options (in, lbf, reyn, psi)
_DEFAULTS = {"length": 1.0, "diameter": 1.0, "clearance": 0.001, "rotor_weight": 2.96, "bearing_weight": 0.296,
             "viscosity": 2.62e-9, "ambient": 14.7}


#: the kind of physical value each option is (its range: gbcore.model.bearing_file.physical_range), and units
_KINDS = {"--length": "length", "--diameter": "length", "--clearance": "length", "--rotor-weight": "force",
          "--bearing-weight": "force", "--viscosity": "viscosity", "--ambient": "pressure", "--speed": "rpm",
          "--supply": "gauge", "--support-stiffness": "stiffness", "--support-damping": "damping"}
_UNITS = {"length": "in", "force": "lbf", "viscosity": "reyn", "pressure": "psi", "rpm": "rpm", "gauge": "psig",
          "stiffness": "lbf/in", "damping": "lbf s/in"}


def register(sub) -> None:
    d = _DEFAULTS
    p = add_subcommand(sub, "groups")
    p.add_argument("--length", type=float, default=d["length"], help="bearing length L, in")
    p.add_argument("--diameter", type=float, default=d["diameter"], help="journal diameter D, in")
    p.add_argument("--clearance", type=float, default=d["clearance"], help="radial clearance C, in")
    p.add_argument("--rotor-weight", type=float, default=d["rotor_weight"],
                   help="rotor weight per bearing, lbf")
    p.add_argument("--bearing-weight", type=float, default=d["bearing_weight"],
                   help="bearing sleeve weight, lbf")
    p.add_argument("--viscosity", type=float, default=d["viscosity"], help="gas viscosity, reyn")
    p.add_argument("--ambient", type=float, default=d["ambient"], help="ambient pressure, psi")
    p.add_argument("--speed", type=float, help="speed, rpm (gives Λ)")
    p.add_argument("--supply", type=float, help="supply pressure, psig (gives P̄s)")
    p.add_argument("--support-stiffness", type=float, help="total support stiffness, lbf/in (gives K̄p)")
    p.add_argument("--support-damping", type=float, help="total support damping, lbf s/in (gives C̄p)")
    add_json_flag(p)
    p.set_defaults(func=run, format=fmt)


def run(args) -> dict:
    import math

    from ..model.bearing import Bearing, Support
    from ..model.bearing_file import physical_range
    from ..theory.checks import check_number, check_positive

    # each option within the physical range of its kind, in the options' units (the design file's ranges)
    for option, kind in _KINDS.items():
        value = getattr(args, option.lstrip("-").replace("-", "_"))
        if value is not None:
            lo, hi = physical_range(kind, "inch")
            check_number(option, value, low=lo, high=hi, low_open=lo == 0.0 and kind != "gauge", allow_inf=(
                option == "--support-stiffness"), unit=_UNITS[kind])
    # the clearance's valid range follows from the diameter: a pair out of range names both options
    d = check_positive("diameter", args.diameter, "in")
    c = args.clearance
    if isinstance(c, float) and math.isfinite(c) and c > 0 and not 0.5e-6 * d <= c < 0.5 * d:
        raise ValueError(f"--clearance {c:g} with --diameter {d:g}: the radial clearance must lie between 1e-6 of "
                         f"the journal radius and the radius, [{0.5e-6 * d:g}, {0.5 * d:g}) in")
    support = None
    if args.support_stiffness is not None or args.support_damping is not None:
        support = Support.from_inch(0.0 if args.support_stiffness is None else args.support_stiffness,
                                    0.0 if args.support_damping is None else args.support_damping)
    b = Bearing.from_inch(diameter=args.diameter, length=args.length, clearance=args.clearance,
                          rotor_mass=args.rotor_weight, sleeve_mass=args.bearing_weight,
                          supply_gauge_psi=0.0 if args.supply is None else args.supply, feeding_parameter=1.0,
                          viscosity=args.viscosity, ambient_psi=args.ambient, support=support)
    g = b.groups()
    out = {"load": g.load, "Q": g.rotor_mass, "mass_ratio": g.mass_ratio,
           "length_to_diameter": g.length_to_diameter}
    if args.speed is not None:
        out["lambda"] = b.compressibility(args.speed)
    if args.supply is not None:
        out["ps"] = g.supply_pressure
    if args.support_stiffness is not None:       # an infinite stiffness is the rigid support: "inf" in strict JSON
        out["kp"] = g.support_stiffness if math.isfinite(g.support_stiffness) else "inf"
    if args.support_damping is not None:
        out["cp"] = g.support_damping
    return out


def fmt(out: dict) -> str:
    return "\n".join(f"{k:>20} = {v:.6g}" for k, v in out.items())
