"""``python -m gbcore orbit``: a whirl orbit integrated in time on the full, transient film (dimensionless).

The transient Reynolds equation (2.1.11, method of lines, the feed of 2.3.16) coupled to
the rotor, sleeve and support of eqs 3.2.1-3.2.3 (:func:`gbcore.theory.transient.orbit`),
started on the least stable mode of the linearized system at ``--amplitude`` clearances.
Film options as for ``film``, rotor and support as for ``threshold`` (defaults: the
design bearing of section 3.4 on K̄p = C̄p = 10, whose linearized threshold is Λ = 0.979);
ε₀ follows the load ``--load`` by the full steady load balance.  ``--gamma-range`` is
accepted for symmetry with ``threshold`` and not used.  Reports the growth per whirl
period (positive: the whirl grows), the whirl ratio ν/ω, the final amplitude and whether
the run is valid; contact of the journal with the bearing ends the run and is reported.

Examples
--------
>>> from gbcore.cli.app import build_parser
>>> from gbcore.cli.orbit import run
>>> argv = ["orbit", "--lambda", "1.2", "--periods", "6", "--n-theta", "24",
...         "--n-zeta", "6"]
>>> out = run(build_parser("orbit").parse_args(argv))
>>> out["outcome"], round(out["whirl_ratio"], 2)
('grows', 0.36)
"""
from __future__ import annotations

import math

from ..theory.checks import check_choice, check_integer, check_number
from . import add_json_flag, add_subcommand
from .film import add_film_arguments, film_from_options
from .threshold import OPTIONS as _THRESHOLD_OPTIONS
from .threshold import add_rotor_arguments

#: which option sets which parameter
OPTIONS = {**_THRESHOLD_OPTIONS, "compressibility": "--lambda"}


#: the caps of :mod:`gbcore.theory.transient` (MAX_PERIODS, MAX_N_THETA, MAX_N_ZETA), written out so that
#: ``--help`` does not import the integrator; a test holds them equal
_CAPS = (2000, 192, 48)


def register(sub) -> None:
    MAX_PERIODS, MAX_N_THETA, MAX_N_ZETA = _CAPS
    p = add_subcommand(sub, "orbit")
    add_film_arguments(p)
    add_rotor_arguments(p)
    p.add_argument("--lambda", dest="compressibility", type=float, required=True,
                   help="compressibility number Λ (the speed), > 0")
    p.add_argument("--periods", type=float, default=50.0,
                   help=f"length of the run in whirl periods (0 < periods <= {MAX_PERIODS}); default 50")
    p.add_argument("--amplitude", type=float, default=0.01,
                   help="initial journal whirl amplitude in clearances (0 < amplitude < 1); default 0.01")
    p.add_argument("--n-theta", type=int, default=48,
                   help=f"circumferential nodes of the film grid (24 <= n <= {MAX_N_THETA}); default 48")
    p.add_argument("--n-zeta", type=int, default=12,
                   help=f"axial intervals of the film grid (6 <= n <= {MAX_N_ZETA}); default 12")
    p.add_argument("--rtol", type=float, default=1e-5,
                   help="relative tolerance of the stiff integrator (1e-10 <= rtol <= 1e-2); default 1e-5")
    p.add_argument("--method", choices=("BDF", "Radau"), default="BDF", help="stiff integrator; default BDF")
    p.add_argument("--start", choices=("mode", "circular"), default="mode",
                   help="initial whirl: the least stable linear mode (default) or a circular journal whirl")
    p.add_argument("--samples", action="store_true",
                   help="include the sampled orbit (τ, journal and sleeve displacements) in the output")
    add_json_flag(p)
    p.set_defaults(func=run, format=fmt)


def run(args) -> dict:
    MAX_PERIODS, MAX_N_THETA, MAX_N_ZETA = _CAPS
    params = film_from_options(args)
    check_number("load W̄", args.load, low_open=True)
    lam = check_number("--lambda (compressibility number Λ)", args.compressibility, low_open=True)
    periods = check_number("--periods (whirl periods)", args.periods, low=0.0, high=float(MAX_PERIODS),
                           low_open=True)
    amplitude = check_number("--amplitude (initial whirl amplitude, clearances)", args.amplitude, low=0.0,
                             high=1.0, low_open=True, high_open=True)
    nt = check_integer("--n-theta (circumferential nodes)", args.n_theta, low=24, high=MAX_N_THETA)
    nz = check_integer("--n-zeta (axial intervals)", args.n_zeta, low=6, high=MAX_N_ZETA)
    rtol = check_number("--rtol (integrator tolerance)", args.rtol, low=1e-10, high=1e-2)
    check_choice("--method", args.method, ("BDF", "Radau"))
    check_choice("--start", args.start, ("mode", "circular"))
    from ..theory.reynolds import ReynoldsGrid
    from ..theory.reynolds_dynamic import FullFilm
    from ..theory.stability import SupportedRotor
    from ..theory.transient import orbit

    film = FullFilm(params, load=args.load, grid=ReynoldsGrid(nt, nz))
    rotor = SupportedRotor(args.rotor_mass, args.mass_ratio, args.kp, args.cp)
    o = orbit(film, rotor, lam, periods, amplitude, start=args.start, method=args.method, rtol=rtol)
    out = {"kp": args.kp if math.isfinite(args.kp) else "inf", "cp": args.cp, "Q": args.rotor_mass,
           "mass_ratio": args.mass_ratio, "load": args.load, "ps": args.ps, "feed": args.feed,
           "amplitude_initial": amplitude, "periods_requested": periods, "rtol": rtol, "method": args.method}
    out.update(o.as_dict(samples=args.samples))
    return out


def _f(v, spec: str) -> str:
    return "—" if v is None else format(v, spec)


def fmt(out: dict) -> str:
    lines = [f"orbit on the full film, grid {out['grid'][0]}×{out['grid'][1]}: Λ = {out['lambda']:g}, "
             f"ε0 = {_f(out['eps0'], '.4f')}, K̄p = {out['kp']}, C̄p = {out['cp']:g}, Q = {out['Q']:g}, "
             f"m̄ = {out['mass_ratio']:g}, W̄ = {out['load']:g}",
             f"  growth per period = {_f(out['growth_per_period'], '+.5f')}   "
             f"(linear eigenvalue: {_f(out['linear_growth_per_period'], '+.5f')})",
             f"  whirl ratio ν/ω   = {_f(out['whirl_ratio'], '.5f')}   "
             f"(linear: {_f(out['linear_whirl_ratio'], '.5f')}), {out['whirl']}",
             f"  amplitude         = {_f(out['amplitude'], '.5f')} clearances (journal, last period); "
             f"sleeve {_f(out['sleeve_amplitude'], '.5f')}",
             f"  min film          = {_f(out['min_film'], '.4f')} clearances",
             f"  outcome           = {out['outcome']} ({'valid' if out['valid'] else 'not valid'}): "
             f"{out['message']}"]
    return "\n".join(lines)
