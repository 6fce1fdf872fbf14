"""``python -m gbcore oring``: O-ring properties (sections 6.1, 6.3) and the reduction of a
resonance curve (section 5.1.1), in inch-lbf-s units.

* ``python -m gbcore oring --material "nitrile 60" [--json]`` (or ``oring show ...``):
  the tabulated k, c of one O-ring and the K̄p, C̄p of the two O-rings of a rig bearing;
  without ``--material``, every material.
* ``python -m gbcore oring reduce --csv FILE [--json]``: a measured resonance curve
  (columns frequency in c/s and amplitude in in) reduced to k and c by the bandwidth
  (5.1.1) and energy (5.1.2) methods and eq. 5.1.3.  A curve with fewer than 5 points or
  no clear peak is reported as such (``status``), not reduced to a number.

Examples
--------
>>> from gbcore.cli import main
>>> main(["oring", "--material", "viton 60"])
material      f c/s  k lbf/in c lbf s/in     Kp      Cp thesis Kp thesis Cp    eta  source
viton 60        250     15800      11.60  2.795  155.63      2.80     156.0  1.153  thesis section 6.3
Kp, Cp: 2 O-rings per bearing, C = 0.0013 in, mu = 2.62e-09 reyn
0
"""
from __future__ import annotations

import csv
import math

from ..model import supports
from ..thesis import oring_tests as orings
from ..model import units
from ..thesis.cases import RIG_BEARING
from . import add_json_flag, add_subcommand

#: the apparatus options (reduce only), by attribute of the apparatus
_APPARATUS = {"weight": "loading_weight_lbf", "added_weight": "added_weight_lbf", "force": "force_lbf",
              "oring_arm": "oring_arm_in", "mass_arm": "mass_arm_in", "drive_arm": "drive_arm_in",
              "pickup_arm": "pickup_arm_in"}
#: which option sets which parameter of the apparatus
OPTIONS = {"loading_weight_lbf": "--weight", "added_weight_lbf": "--added-weight", "force_lbf": "--force",
           "oring_arm_in": "--oring-arm", "mass_arm_in": "--mass-arm", "drive_arm_in": "--drive-arm",
           "pickup_arm_in": "--pickup-arm", "material": "--material"}


def register(sub) -> None:
    """Add the ``oring`` subcommand (``show`` or ``reduce``), its options and its ``run`` and ``fmt``, to ``sub``.

    Examples
    --------
    >>> import argparse
    >>> parser = argparse.ArgumentParser(prog="gbcore")
    >>> register(parser.add_subparsers(dest="command"))
    >>> args = parser.parse_args(["oring", "reduce", "--csv", "curve.csv", "--peak-to-peak"])
    >>> args.action, args.csv, args.peak_to_peak, args.weight
    ('reduce', 'curve.csv', True, None)
    >>> parser.parse_args(["oring"]).action
    'show'
    """
    a = orings.THESIS_APPARATUS
    p = add_subcommand(sub, "oring", description="show: tabulated O-ring properties and K̄p, C̄p (two O-rings per rig bearing). "
                    "reduce: a resonance curve (CSV: frequency c/s, amplitude in) to k and c.")
    p.add_argument("action", nargs="?", choices=["show", "reduce"], default="show",
                   help="show (default) or reduce")
    p.add_argument("--material", help="show: one material, e.g. 'nitrile 60' (default: all)")
    p.add_argument("--csv", help="reduce: CSV file with columns frequency (c/s) and amplitude (in); "
                                 "a header row and '#' comment lines are allowed")
    p.add_argument("--peak-to-peak", action="store_true",
                   help="reduce: the amplitude column is the peak-to-peak reading (Wayne-Kerr meter)")
    p.add_argument("--weight", type=float, help="reduce: loading weight, lbf (default: the thesis' apparatus, {a.loading_weight_lbf:g})".format(a=a))
    p.add_argument("--added-weight", type=float, help="reduce: allowance for beam and drive inertia at the mass arm, lbf (default: the thesis' apparatus, {a.added_weight_lbf:g})".format(a=a))
    p.add_argument("--force", type=float, help="reduce: drive force amplitude P0, lbf (default: the thesis' apparatus, {a.force_lbf:g})".format(a=a))
    p.add_argument("--oring-arm", type=float, help="reduce: hinge to O-ring a, in (default: the thesis' apparatus, {a.oring_arm_in:g})".format(a=a))
    p.add_argument("--mass-arm", type=float, help="reduce: hinge to loading mass, in (default: the thesis' apparatus, {a.mass_arm_in:g})".format(a=a))
    p.add_argument("--drive-arm", type=float, help="reduce: hinge to drive force, in (default: the thesis' apparatus, {a.drive_arm_in:g})".format(a=a))
    p.add_argument("--pickup-arm", type=float, help="reduce: hinge to pickup, in (default: the thesis' apparatus, {a.pickup_arm_in:g})".format(a=a))
    add_json_flag(p)
    p.set_defaults(func=run, format=fmt)


def _show(material: str | None) -> dict:
    names = [supports.oring(material).material] if material else [r["material"] for r in orings.oring_table_rows()]
    rows = []
    for name in names:
        p = supports.oring(name)
        kp, cp = supports.support_parameters(p.stiffness_lbf_in, p.damping_lbf_s_in, RIG_BEARING)
        rows.append({"material": p.material, "frequency_hz": p.frequency_hz,
                     "stiffness_lbf_in": p.stiffness_lbf_in, "damping_lbf_s_in": p.damping_lbf_s_in,
                     "kp": kp, "cp": cp, "thesis_kp": p.thesis_kp, "thesis_cp": p.thesis_cp,
                     "loss_factor": p.loss_factor(), "source": p.source})
    return {"action": "show", "n_rings_per_bearing": supports.ORINGS_PER_BEARING,
            "clearance_in": units.inch_from_si(RIG_BEARING.clearance),
            "viscosity_reyn": RIG_BEARING.gas.viscosity / units.PASCAL_SECOND_PER_REYN,
            "orings": rows}


def read_curve_csv(path: str) -> tuple[list[float], list[float]]:
    """Frequency and amplitude columns of a CSV (header optional; columns named frequency/amplitude
    are used if present, else the first two).

    Examples
    --------
    Comment lines are skipped and the named columns found in any order:

    >>> import os, tempfile
    >>> path = os.path.join(tempfile.mkdtemp(), "curve.csv")
    >>> with open(path, "w") as fh:
    ...     _ = fh.write("# nitrile 60, peak amplitude\\namplitude (in),frequency (c/s)\\n"
    ...                  "0.0011,70\\n0.0014,75\\n0.0012,80\\n")
    >>> read_curve_csv(path)
    ([70.0, 75.0, 80.0], [0.0011, 0.0014, 0.0012])
    >>> with open(path, "w") as fh:
    ...     _ = fh.write("frequency,amplitude\\n70,0.0011\\n75,n/a\\n")
    >>> read_curve_csv(path)  # doctest: +ELLIPSIS
    Traceback (most recent call last):
    ...
    ValueError: --csv: line 3 of '...curve.csv' is not two comma-separated numbers: ['75', 'n/a']

    A row in another format is named by its line, not taken for a header:

    >>> with open(path, "w") as fh:
    ...     _ = fh.write("70;0.0011\\n75;0.0014\\n")
    >>> read_curve_csv(path)  # doctest: +ELLIPSIS
    Traceback (most recent call last):
    ...
    ValueError: --csv: line 1 of '...curve.csv' is not two comma-separated numbers: ['70;0.0011']
    """
    try:
        with open(path, newline="", encoding="utf-8") as fh:
            # (each row with its line number in the file, which the messages name)
            lines = [(n, ln) for n, ln in enumerate(fh, 1) if ln.strip() and not ln.lstrip().startswith("#")]
    except UnicodeDecodeError:
        raise ValueError(f"--csv: {path!r} is not a UTF-8 text file (a CSV of frequency and amplitude)") from None
    except OSError as exc:
        raise ValueError(f"--csv: cannot read {path!r}: {exc.strerror}") from None
    rows = [(n, r) for (n, _), r in zip(lines, csv.reader(ln for _, ln in lines)) if r]
    if not rows:
        raise ValueError(f"--csv: {path!r} has no data rows")
    fi, ai = 0, 1
    first_line, first = rows[0]
    try:
        float(first[0])
    except (ValueError, IndexError):
        if len(first) < 2:
            # (one field that is no number: not a header of two columns but a row in another format)
            raise ValueError(f"--csv: line {first_line} of {path!r} is not two comma-separated numbers: "
                             f"{first!r}") from None
        head = [h.strip().lower() for h in first]
        fi = next((i for i, h in enumerate(head) if h.startswith("freq")), 0)
        ai = next((i for i, h in enumerate(head) if h.startswith("amp")), 1)
        rows = rows[1:]
        if not rows:
            raise ValueError(f"--csv: {path!r} has no data rows (a header only)")
    f, a = [], []
    for n, r in rows:
        try:
            fv, av = float(r[fi]), float(r[ai])
        except (ValueError, IndexError):
            raise ValueError(f"--csv: line {n} of {path!r} is not two comma-separated numbers: {r!r}") from None
        if not (math.isfinite(fv) and math.isfinite(av)):
            raise ValueError(f"--csv: line {n} of {path!r} is not finite: {r!r}")
        f.append(fv)
        a.append(av)
    return f, a


def _reduce(args) -> dict:
    if not args.csv:
        raise ValueError("reduce needs --csv FILE (columns frequency in c/s, amplitude in in)")
    base = orings.THESIS_APPARATUS
    given = {k: getattr(args, k) for k in _APPARATUS}
    value = {k: (getattr(base, attr) if given[k] is None else given[k]) for k, attr in _APPARATUS.items()}
    app = orings.LeverApparatus(value["oring_arm"], value["mass_arm"], value["drive_arm"], value["pickup_arm"],
                                value["weight"], value["added_weight"], value["force"])
    f, a = read_curve_csv(args.csv)
    out = {"action": "reduce", "csv": args.csv, "n_points": len(f),
           "amplitude_kind": "peak_to_peak" if args.peak_to_peak else "peak",
           "equivalent_mass_lbf_s2_in": app.equivalent_mass(), "equivalent_force_lbf": app.equivalent_force()}
    try:
        r = orings.reduce_resonance_curve(f, a, app, "peak_to_peak" if args.peak_to_peak else "peak")
    except orings.ResonanceCurveError as exc:
        out.update({"status": exc.reason, "reason": str(exc)})
        return out
    out.update(r.as_dict())
    kp, cp = supports.support_parameters(r.stiffness_lbf_in, r.damping_bandwidth_lbf_s_in, RIG_BEARING)
    out.update({"kp_two_rings": kp, "cp_two_rings_bandwidth": cp})
    return out


def run(args) -> dict:
    """The ``oring`` subcommand: the tabulated O-rings (``show``) or a resonance curve reduced (``reduce``).

    Examples
    --------
    The book's synthetic resonance curve of a 60° nitrile O-ring (``examples/``), reduced to k and c:

    >>> from gbcore.cli.app import build_parser
    >>> argv = ["oring", "reduce", "--csv", "examples/oring_resonance_nitrile60.csv"]
    >>> out = run(build_parser("oring").parse_args(argv))
    >>> out["status"], out["n_points"], round(out["resonance_hz"], 1)
    ('reduced', 16, 78.3)
    >>> round(out["stiffness_lbf_in"], -1), round(out["damping_bandwidth_lbf_s_in"], 2)
    (12240.0, 9.49)
    >>> show = run(build_parser("oring").parse_args(["oring", "--material", "nitrile 60"]))
    >>> row = show["orings"][0]
    >>> row["stiffness_lbf_in"], round(row["kp"], 2), round(row["cp"], 2)
    (17300.0, 3.06, 72.45)
    """
    if args.action == "reduce":
        if args.material:
            raise ValueError("--material belongs to 'oring show', not 'oring reduce'")
        return _reduce(args)
    if args.csv:
        raise ValueError("--csv belongs to 'oring reduce'")
    given = [f"--{k.replace('_', '-')}" for k in _APPARATUS if getattr(args, k) is not None]
    if args.peak_to_peak or given:
        raise ValueError(f"{(given or ['--peak-to-peak'])[0]} belongs to 'oring reduce', not 'oring show'")
    return _show(args.material)


def fmt(out: dict) -> str:
    """The text that ``oring`` prints for a result of :func:`run` (a table for ``show``, k and c for ``reduce``).

    Examples
    --------
    >>> from gbcore.cli.app import build_parser
    >>> argv = ["oring", "reduce", "--csv", "examples/oring_resonance_nitrile60.csv"]
    >>> print(fmt(run(build_parser("oring").parse_args(argv))))
    examples/oring_resonance_nitrile60.csv: 16 points
      resonance f0           = 78.32 c/s
      half-power band        = 61.35 - 91.22 c/s (bandwidth 29.86 c/s)
      k  (eq. 5.1.3)         = 1.224e+04 lbf/in
      c  bandwidth (5.1.1)   = 9.487 lbf s/in
      c  energy    (5.1.2)   = 6.911 lbf s/in (ratio 0.728)
      Kp, Cp (two O-rings, bandwidth c) = 2.165, 127.3
    """
    if out["action"] == "show":
        lines = [f"{'material':<12} {'f c/s':>6} {'k lbf/in':>9} {'c lbf s/in':>10} "
                 f"{'Kp':>6} {'Cp':>7} {'thesis Kp':>9} {'thesis Cp':>9} {'eta':>6}  source"]
        for r in out["orings"]:
            lines.append(f"{r['material']:<12} {r['frequency_hz']:>6.0f} {r['stiffness_lbf_in']:>9.0f} "
                         f"{r['damping_lbf_s_in']:>10.2f} {r['kp']:>6.3f} {r['cp']:>7.2f} "
                         f"{r['thesis_kp']:>9.2f} {r['thesis_cp']:>9.1f} {r['loss_factor']:>6.3f}  {r['source']}")
        lines.append(f"Kp, Cp: {out['n_rings_per_bearing']} O-rings per bearing, C = {out['clearance_in']} in, "
                     f"mu = {out['viscosity_reyn']:.3g} reyn")
        return "\n".join(lines)
    if out["status"] != "reduced":
        return f"{out['csv']}: {out['n_points']} points: not reduced ({out['status']}): {out['reason']}"
    return "\n".join([
        f"{out['csv']}: {out['n_points']} points",
        f"  resonance f0           = {out['resonance_hz']:.4g} c/s",
        f"  half-power band        = {out['lower_hz']:.4g} - {out['upper_hz']:.4g} c/s "
        f"(bandwidth {out['bandwidth_hz']:.4g} c/s)",
        f"  k  (eq. 5.1.3)         = {out['stiffness_lbf_in']:.4g} lbf/in",
        f"  c  bandwidth (5.1.1)   = {out['damping_bandwidth_lbf_s_in']:.4g} lbf s/in",
        f"  c  energy    (5.1.2)   = {out['damping_energy_lbf_s_in']:.4g} lbf s/in "
        f"(ratio {out['energy_to_bandwidth']:.3f})",
        f"  Kp, Cp (two O-rings, bandwidth c) = {out['kp_two_rings']:.4g}, {out['cp_two_rings_bandwidth']:.4g}",
    ])
