"""``python -m gbcore ausman {steady,zones}``: Appendix II, the 1969 paper (dimensionless groups).

All inputs are the paper's dimensionless groups (nomenclature page of Appendix II; see
:mod:`gbcore.theory.ausman`): loading parameter F₀, Ω/H² (translatory) or Y/H² (conical), mass
ratio m' or inertia ratio I', stiffness k' or τ', damping c' or ν', gyroscopic ratio :math:`I_P/I_R`.

Examples
--------
>>> from gbcore.cli import main
>>> # Appendix II's journal position
>>> main(["ausman", "steady", "--load-param", "0.1", "--H", "1.0"])
F0 = 0.1, H = 1:  eps0 = 0.272119, attitude = 43.8983 deg from the load line
0
"""
from __future__ import annotations


from ..theory import ausman
from ..thesis import appendix2
from . import add_json_flag, add_subcommand, check_size

#: the most H values of a zone scan (240 are the book's; the cap keeps the command to seconds)
MAX_POINTS = 5000
#: which option sets which parameter (the messages of gbcore.theory.ausman)
OPTIONS = {"load_parameter": "--load-param", "inertia_parameter (Ω": "--mass-param",
           "inertia_parameter (Y": "--conical-param", "mass_ratio": "--mass-ratio/--inertia-ratio",
           "stiffness": "--stiffness", "damping": "--damping", "gyroscopic_ratio": "--gyro",
           "compressibility": "--H", "h_range": "--h-range"}


def register(sub) -> None:
    p = add_subcommand(sub, "ausman")
    sp = p.add_subparsers(dest="ausman_command", metavar="{steady,zones}", required=True)

    s = sp.add_parser("steady", help="steady journal position: ε0 and attitude angle (Fig. 3)")
    s.add_argument("--load-param", type=float, required=True, metavar="F0",
                   help="loading parameter F0 = m_R g/(π D L p_a), > 0")
    s.add_argument("--H", type=float, required=True, help="compressibility number H, > 0")
    add_json_flag(s)
    s.set_defaults(func=run_steady, format=fmt_steady)

    z = sp.add_parser("zones", help="whirl zones: onset and cessation H with whirl ratios")
    z.add_argument("--mode", choices=["translatory", "conical"], required=True)
    z.add_argument("--load-param", type=float, required=True, metavar="F0",
                   help="loading parameter F0, > 0")
    z.add_argument("--mass-param", type=float, metavar="S_OVER_H2",
                   help="Ω/H² (cylindrical stability parameter over H²), > 0; required for "
                        "translatory whirl, unused for conical")
    z.add_argument("--conical-param", type=float, metavar="Y_OVER_H2",
                   help="Y/H² (conical stability parameter over H²), > 0; conical only. Default: "
                        "calibrated so that the rigid-support onset is H = 0.6 (the paper's value "
                        "is illegible); the output says which was used")
    z.add_argument("--mass-ratio", type=float, default=appendix2.PAPER_MASS_RATIO, metavar="M",
                   help="m' = m_B/m_R (translatory), > 0; default 0.1")
    z.add_argument("--inertia-ratio", type=float, default=appendix2.PAPER_INERTIA_RATIO, metavar="I",
                   help="I' = I_B/I_R (conical), > 0; default 0.1")
    z.add_argument("--stiffness", type=float, metavar="K",
                   help="k' (translatory) or τ' (conical), >= 0; required unless --rigid")
    z.add_argument("--damping", type=float, metavar="C",
                   help="c' (translatory) or ν' (conical), >= 0; required unless --rigid")
    z.add_argument("--gyro", type=float, default=0.0, metavar="IP_OVER_IR",
                   help="gyroscopic ratio I_P/I_R (conical), >= 0; default 0 (the paper's default)")
    z.add_argument("--reversed-gyro", action="store_true",
                   help="use the reversed gyroscopic sign (reproduces the paper's Fig. 8 statement; "
                        "not the physical sign)")
    z.add_argument("--rigid", action="store_true", help="rigid support (order-6 polynomial)")
    z.add_argument("--h-range", type=float, nargs=2, required=True, metavar=("LO", "HI"),
                   help="range of H scanned, 0 < LO < HI")
    z.add_argument("--points", type=int, default=240, help=f"grid values of H (20 to {MAX_POINTS}); default 240")
    add_json_flag(z)
    z.set_defaults(func=run_zones, format=fmt_zones)


def _number(option: str, v, low: float, open_: bool) -> float:
    from ..theory.checks import check_number

    return check_number(option, v, low=low, low_open=open_)


def run_steady(args) -> dict:
    F0 = _number("--load-param (F0)", args.load_param, 0.0, True)
    H = _number("--H (compressibility number H)", args.H, 0.0, True)
    s = ausman.journal_position(F0, H)
    return {"load_param": F0, "H": H, "eps0": s.eccentricity, "attitude_deg": s.attitude_deg,
            "attitude_rad": s.attitude}


def fmt_steady(o: dict) -> str:
    return (f"F0 = {o['load_param']:g}, H = {o['H']:g}:  eps0 = {o['eps0']:.6f}, "
            f"attitude = {o['attitude_deg']:.4f} deg from the load line")


def run_zones(args) -> dict:
    from ..theory.checks import check_range

    F0 = _number("--load-param (F0)", args.load_param, 0.0, True)
    lo, hi = check_range("--h-range", args.h_range)
    check_size("--points", args.points, MAX_POINTS, low=20)
    if args.rigid and (args.stiffness is not None or args.damping is not None):
        raise ValueError("--rigid cannot be combined with --stiffness or --damping (a rigid support has neither)")
    if not args.rigid and (args.stiffness is None or args.damping is None):
        raise ValueError("--stiffness and --damping are required unless --rigid is given")
    stiff = None if args.rigid else _number("--stiffness", args.stiffness, 0.0, False)
    damp = 0.0 if args.rigid else _number("--damping", args.damping, 0.0, False)
    source = None
    if args.mode == "translatory":
        if args.mass_param is None:
            raise ValueError("--mass-param (Ω/H²) is required for --mode translatory")
        if args.gyro:
            raise ValueError("--gyro applies to --mode conical only")
        if args.conical_param is not None:
            raise ValueError("--conical-param applies to --mode conical only (use --mass-param)")
        inertia = _number("--mass-param (Ω/H²)", args.mass_param, 0.0, True)
        ratio = _number("--mass-ratio (m')", args.mass_ratio, 0.0, True)
    else:
        if args.mass_param is not None:
            raise ValueError("--mass-param applies to --mode translatory only (use --conical-param)")
        if args.conical_param is None:
            inertia = appendix2.calibrate_rigid_conical_parameter(F0).parameters["Y_over_H2"]
            source = "calibrated: rigid-support conical onset at H = 0.6"
        else:
            inertia = _number("--conical-param (Y/H²)", args.conical_param, 0.0, True)
            source = "given"
        ratio = _number("--inertia-ratio (I')", args.inertia_ratio, 0.0, True)
    _number("--gyro (I_P/I_R)", args.gyro, 0.0, False)
    system = ausman.WhirlSystem(args.mode, F0, inertia, ratio, stiffness=stiff, damping=damp,
                                gyroscopic_ratio=args.gyro,
                                gyroscopic_sign="reversed" if args.reversed_gyro else "physical")
    zones = ausman.whirl_zones(system, (lo, hi), args.points)
    out = {"mode": args.mode, "load_param": F0, "inertia_param": inertia,
           "inertia_param_name": "Omega/H^2" if args.mode == "translatory" else "Y/H^2",
           "rigid": bool(args.rigid), "h_range": [lo, hi], "polynomial_degree": system.degree,
           "zones": [z.as_dict() for z in zones]}
    if source:
        out["inertia_param_source"] = source
    return out


def _f(v, spec=".4f"):
    return "—" if v is None else format(v, spec)


def fmt_zones(o: dict) -> str:
    lines = [f"{o['mode']} whirl, F0 = {o['load_param']:g}, {o['inertia_param_name']} = "
             f"{o['inertia_param']:.6g}{' (rigid support)' if o['rigid'] else ''}, "
             f"H in [{o['h_range'][0]:g}, {o['h_range'][1]:g}]"]
    if not o["zones"]:
        lines.append("  stable over the whole range")
    for z in o["zones"]:
        lines.append(f"  zone: onset H = {_f(z['onset'])} (whirl {_f(z['whirl_onset'])}), "
                     f"cessation H = {_f(z['cessation'])} (whirl {_f(z['whirl_cessation'])}), "
                     f"sleeve energy share at onset {_f(z['sleeve_share_onset'], '.3f')}")
    return "\n".join(lines)
