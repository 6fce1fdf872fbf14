"""``python -m gbcore rig ACTION``: the test rig of chapter 4 and the predictions of chapter 6 (inch-lbf, rpm).

* ``rig table``: Table I with units;
* ``rig groups [--temperature C] [--viscosity REYN]``: the section 6.1 groups
  computed from Table I against the thesis' values, and the single assumption
  that would close each gap;
* ``rig thresholds [--material M] [--psig P ...] [--groups thesis|table] [--film-model M]``:
  threshold speeds (rpm), whirl frequencies (Hz) and synchronous speeds
  against supply pressure (Fig. 6.3.1);
* ``rig turbine [--efficiency ETA]``: the drive-turbine estimate of section 4.2.2.

Examples
--------
>>> from gbcore.cli.app import build_parser
>>> from gbcore.cli.rig import run
>>> # Table I of the thesis
>>> out = run(build_parser("rig").parse_args(["rig", "table"]))
>>> out["action"], round(out["mean_clearance_in"], 5)
('table', 0.0013)
"""
from __future__ import annotations

import math

from . import add_json_flag, add_subcommand
from .film import add_film_model_argument

ACTIONS = ("table", "groups", "thresholds", "turbine")
#: the options of each action, with their defaults (an option given to another action is an error)
ACTION_OPTIONS = {"groups": {"temperature": 20.0, "viscosity": None},
                  "thresholds": {"material": "viton 60", "psig": [45.0, 55.0], "group_set": "thesis",
                                 "film_model": "reference"},
                  "turbine": {"efficiency": 1.0}}
#: which option sets which parameter
OPTIONS = {"gauge_psi": "--psig", "efficiency": "--efficiency", "DriveTurbine.efficiency": "--efficiency",
           "gas temperature": "--temperature", "gas viscosity": "--viscosity", "material": "--material",
           "film_model": "--film-model"}
#: the most supply pressures of one call
MAX_PRESSURES = 50


def register(sub) -> None:
    p = add_subcommand(sub, "rig")
    p.add_argument("action", nargs="?", choices=ACTIONS, default="groups", help="what to show (default groups)")
    p.add_argument("--temperature", type=float, help="groups: air temperature, °C (default 20)")
    p.add_argument("--viscosity", type=float,
                   help="groups: air viscosity, reyn (default 2.62e-9 at 20 °C, else Sutherland's law)")
    p.add_argument("--material",
                   help="thresholds: O-ring material of the section 6.1 table, 'viton 60' or 'rigid' "
                        "(default viton 60)")
    p.add_argument("--psig", type=float, nargs="+",
                   help="thresholds: supply pressures, psig (default 45 55)")
    p.add_argument("--groups", dest="group_set", choices=("thesis", "table"),
                   help="thresholds: the groups section 6.1 prints (default) or those computed from Table I")
    add_film_model_argument(p, prefix="thresholds: ")
    p.add_argument("--efficiency", type=float, help="turbine: turbine efficiency in (0, 1] (default 1)")
    add_json_flag(p)
    p.set_defaults(func=run, format=fmt)


def _options_of(args) -> None:
    """Refuse an option of another action; fill in the defaults of this one."""
    for action, opts in ACTION_OPTIONS.items():
        for name, default in opts.items():
            if action != args.action and getattr(args, name) is not None:
                flag = "--groups" if name == "group_set" else f"--{name.replace('_', '-')}"
                raise ValueError(f"{flag} belongs to 'rig {action}', not 'rig {args.action}'")
            if action == args.action and getattr(args, name) is None:
                setattr(args, name, default)


def run(args) -> dict:
    from ..model import units
    from ..model.bearing import AIR, Gas
    from ..model.film_models import resolve_film_model
    from ..thesis import rig, turbine
    from ..thesis.cases import RIG_GROUPS, TABLE_I

    _options_of(args)
    if args.action == "table":
        return {"action": "table", "source": TABLE_I.source, "rows": TABLE_I.rows(),
                "mean_clearance_in": TABLE_I.mean_clearance_in}
    if args.action == "groups":
        from ..model.bearing_file import physical_range
        from ..theory.checks import check_number

        check_number("--temperature", args.temperature, low=-273.15, low_open=True,
                     high=physical_range("temperature")[1], unit="°C")
        if args.viscosity is not None:
            lo, hi = physical_range("viscosity", "inch")
            check_number("--viscosity", args.viscosity, low=lo, high=hi, unit="reyn")
            gas = Gas.air(args.temperature, viscosity=args.viscosity * units.PASCAL_SECOND_PER_REYN)
        elif args.temperature == 20.0:
            gas = AIR
        else:
            gas = Gas.air(args.temperature)
        g = rig.table_groups(gas=gas)
        t = RIG_GROUPS
        keys = ("feeding_parameter", "load", "line_feed_factor", "rotor_mass", "mass_ratio")
        c = rig.gap_closers()
        return {"action": "groups", "gas": {"viscosity_reyn": gas.viscosity / units.PASCAL_SECOND_PER_REYN,
                                            "temperature_c": gas.temperature_c},
                "rows": [{"group": k, "thesis": getattr(t, k), "table": getattr(g, k),
                          "gap_percent": 100.0 * (getattr(g, k) / getattr(t, k) - 1.0)} for k in keys],
                "gap_closers": dict(c.__dict__)}
    if args.action == "thresholds":
        film_model = resolve_film_model(args.film_model, "--film-model")
        if len(args.psig) > MAX_PRESSURES:
            raise ValueError(f"--psig takes at most {MAX_PRESSURES} pressures; got {len(args.psig)}")
        for p in args.psig:
            if not (math.isfinite(p) and 0 < p <= 1000):
                raise ValueError(f"--psig must be supply pressures in (0, 1000] psig; got {p!r}")
        s = rig.support(args.material)
        groups = RIG_GROUPS if args.group_set == "thesis" else rig.table_groups()
        rows = [rig.threshold_at(s, p, groups=groups, film_model=film_model).as_dict()
                for p in args.psig]
        for r in rows:
            r.pop("thresholds")
        return {"action": "thresholds", "support": s.name, "kp": s.support_stiffness if math.isfinite(
            s.support_stiffness) else None, "cp": s.support_damping, "groups": args.group_set,
            "film_model": args.film_model, "rows": rows}
    # turbine
    if not math.isfinite(args.efficiency) or not 0 < args.efficiency <= 1:
        raise ValueError(f"--efficiency must lie in (0, 1]; got {args.efficiency!r}")
    from dataclasses import replace

    t = replace(turbine.DRIVE_TURBINE, efficiency=args.efficiency)
    n = turbine.turbine_balance_speed(t)
    return {"action": "turbine", "efficiency": t.efficiency, "jet_velocity_in_s": t.jet_velocity_in_s(),
            "mass_flow_lbf_s_in": t.mass_flow(), "runaway_rpm": t.runaway_speed_rpm(), "balance_rpm": n,
            "friction_w_at_balance": units.watt_from_in_lbf_per_s(turbine.bearing_friction_power(n)),
            "rig_maximum_rpm": turbine.RIG_MAXIMUM_SPEED_RPM,
            "efficiency_for_rig_maximum": turbine.efficiency_for_speed(turbine.RIG_MAXIMUM_SPEED_RPM, t),
            "assumptions": t.source}


def fmt(out: dict) -> str:
    a = out["action"]
    if a == "table":
        lines = [f"Table I ({out['source']})"]
        for r in out["rows"]:
            lines.append(f"  {r['description']:<55} {r['value']!s:>10} {r['unit']}")
        lines.append(f"  {'mean radial clearance':<55} {out['mean_clearance_in']:>10.5f} in")
        return "\n".join(lines)
    if a == "groups":
        g = out["gas"]
        lines = [f"section 6.1 groups from Table I (μ = {g['viscosity_reyn']:.4g} reyn, {g['temperature_c']:g} °C)",
                 f"  {'group':<20} {'thesis':>9} {'Table I':>9} {'gap %':>7}"]
        for r in out["rows"]:
            lines.append(f"  {r['group']:<20} {r['thesis']:>9.4g} {r['table']:>9.4g} {r['gap_percent']:>7.2f}")
        c = out["gap_closers"]
        lines += ["  what would close the gaps (one assumption at a time, from 20 °C air):",
                  f"    Λs = 0.82: air at {c['temperature_fixed_viscosity_c']:.1f} °C (μ fixed), "
                  f"{c['temperature_sutherland_c']:.1f} °C (Sutherland μ), μ = {c['viscosity_for_feeding_reyn']:.4g}"
                  f" reyn, or C = {c['clearance_for_feeding_in']:.6f} in",
                  f"    Q = 1920: rotor {c['rotor_weight_for_q_lbf']:.3f} lb or μ = {c['viscosity_for_q_reyn']:.4g} reyn",
                  f"    W̄ = 0.195: rotor {c['rotor_weight_for_load_lbf']:.3f} lb; "
                  f"m̄ = 0.385: rotor {c['rotor_weight_for_mass_ratio_lbf']:.3f} lb",
                  f"    λ = 1.46: feed holes of {c['hole_diameter_for_line_feed_in']:.4f} in"]
        return "\n".join(lines)
    if a == "thresholds":
        lines = [f"{out['support']} (K̄p = {out['kp']}, C̄p = {out['cp']:.4g}); groups {out['groups']}, "
                 f"film model {out['film_model']}",
                 f"  {'psig':>6} {'threshold rpm':>14} {'whirl Hz':>9} {'gamma':>7} {'sync rpm':>9} {'ratio':>6}"]
        for r in out["rows"]:
            sync = r["synchronous_rpm"].get("lower")
            if r["speed_rpm"] is None:
                lines.append(f"  {r['gauge_psi']:>6.1f} {'> ' + format(r['max_speed_rpm'], ',.0f'):>14}")
                continue
            lines.append(f"  {r['gauge_psi']:>6.1f} {r['speed_rpm']:>14,.0f} {r['whirl_frequency_hz']:>9.1f} "
                         f"{r['gamma']:>7.3f} {sync:>9,.0f} {r['whirl_ratio']:>6.2f}")
        return "\n".join(lines)
    return "\n".join([
        f"drive turbine (section 4.2.2), efficiency {out['efficiency']:.3f}",
        f"  jet velocity {out['jet_velocity_in_s']:,.0f} in/s, runaway {out['runaway_rpm']:,.0f} rpm",
        f"  turbine power = Petroff friction of two bearings at {out['balance_rpm']:,.0f} rpm "
        f"({out['friction_w_at_balance']:.1f} W)",
        f"  the rig reached {out['rig_maximum_rpm']:,.0f} rpm: that needs an efficiency of "
        f"{100 * out['efficiency_for_rig_maximum']:.1f} %",
        f"  ({out['assumptions']})"])
