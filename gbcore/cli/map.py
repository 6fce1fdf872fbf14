"""``python -m gbcore map``: trace the stability boundaries at fixed C̄p through the (K̄p, Λ) plane (Figs 3.4.6-3.4.9).

``--cp`` takes one or several support dampings; all are traced in one call on
one shared film grid.  ``--out`` writes the traced points as CSV (checked before
anything is computed).  ``--film full`` maps the full Reynolds film instead: its threshold
curves traced through folds (:func:`gbcore.theory.full_film_trace.trace_full_film`), each
reported at ``--kp-count`` support stiffnesses spread over ``--kp-range`` and at its folds
in K̄p, one scan of the film shared by every C̄p.

Examples
--------
>>> from gbcore.cli.app import build_parser
>>> from gbcore.cli.map import run
>>> argv = ["map", "--cp", "10", "--kp-range", "5", "20", "--lambda-range",
...         "0.5", "2"]
>>> out = run(build_parser("map").parse_args(argv))
>>> [(c["whirl"], c["cp"]) for c in out["curves"]]
[('forward', 10.0)]
"""
from __future__ import annotations

import csv

from . import add_json_flag, add_subcommand, check_output_path
from .film import add_film_arguments, film_from_options
from .threshold import OPTIONS as _THRESHOLD_OPTIONS
from .threshold import add_rotor_arguments, loaded_film

#: which option sets which parameter
OPTIONS = {**_THRESHOLD_OPTIONS, "kp_range": "--kp-range"}
#: the most support dampings one call traces
MAX_CURVES = 20


def register(sub) -> None:
    """Add the ``map`` subcommand, its options and its ``run`` and ``fmt``, to the subparsers ``sub``.

    Examples
    --------
    >>> import argparse
    >>> parser = argparse.ArgumentParser(prog="gbcore")
    >>> register(parser.add_subparsers(dest="command"))
    >>> args = parser.parse_args(["map", "--cp", "5", "20"])
    >>> args.cp, args.kp_range, args.film, args.func is run
    ([5.0, 20.0], (0.1, 100.0), 'linearized', True)
    """
    p = add_subcommand(sub, "map")
    add_film_arguments(p)
    add_rotor_arguments(p, with_kp=False)
    p.add_argument("--cp", type=float, nargs="+", default=[10.0], metavar="CP",
                   help=f"support damping C̄p (>= 0), one or several (at most {MAX_CURVES}); default 10")
    p.add_argument("--kp-range", nargs=2, type=float, metavar=("LO", "HI"), default=(0.1, 100.0),
                   help="support stiffness window (0 < LO < HI); default 0.1 100")
    p.add_argument("--lambda-range", nargs=2, type=float, metavar=("LO", "HI"), default=(0.1, 10.0),
                   help="compressibility number window (0 < LO < HI <= 10000, HI/LO <= 1e13); default 0.1 10")
    p.add_argument("--out", help="CSV file for the traced points (one row per point; a blank 'segment' "
                                 "change marks a new curve, an end 'gap' a failed continuation)")
    add_full_film_arguments(p)
    add_json_flag(p)
    p.set_defaults(func=run, format=fmt)


#: the most speed lines one full-film map searches
MAX_KP_COUNT = 64


def add_full_film_arguments(p) -> None:
    """``--film`` and ``--kp-count`` (the full-film map).

    Examples
    --------
    >>> import argparse
    >>> p = argparse.ArgumentParser()
    >>> add_full_film_arguments(p)
    >>> args = p.parse_args(["--film", "full", "--kp-count", "4"])
    >>> args.film, args.kp_count, p.parse_args([]).film
    ('full', 4, 'linearized')
    """
    p.add_argument("--film", choices=("linearized", "full"), default="linearized",
                   help="the film: Lund's linearized ph (default) or the full Reynolds equation (reference theory "
                        "only; about a minute a curve); both traced by continuation through folds")
    p.add_argument("--kp-count", type=int, default=12,
                   help=f"with --film full: the K̄p, log-spaced over --kp-range, at which each traced curve's "
                        f"thresholds are polished and reported (2 to {MAX_KP_COUNT}); default 12")


def run_full_film(args, cps, params, kp_range, lam_range, gam_range) -> dict:
    """``map --film full``: the full film's threshold curves traced through folds, one shared scan for every C̄p.

    Examples
    --------
    The arguments are those :func:`run` has checked.  Even the smallest map (two K̄p, a narrow window) solves
    the full Reynolds film some thousand times, a few seconds, so that call is not run here:

    >>> from gbcore.cli.app import build_parser
    >>> from gbcore.cli.film import film_from_options
    >>> argv = ["map", "--film", "full", "--cp", "10", "--kp-range", "5", "20", "--kp-count", "2"]
    >>> args = build_parser("map").parse_args(argv)
    >>> params = film_from_options(args)
    >>> out = run_full_film(args, [10.0], params, (5.0, 20.0), (0.8, 1.3), (0.1, 0.8))  # doctest: +SKIP
    >>> [(c["whirl"], c["ends"]) for c in out["curves"]]  # doctest: +SKIP
    [('forward', ['domain', 'domain'])]
    >>> [round(p["lambda"], 3) for p in out["points"]]  # doctest: +SKIP
    [0.943, 1.163]

    A bad ``--kp-count`` is refused before anything is computed:

    >>> args.kp_count = 1
    >>> run_full_film(args, [10.0], params, (5.0, 20.0), (0.8, 1.3), (0.1, 0.8))
    Traceback (most recent call last):
    ...
    ValueError: --kp-count must be a whole number in [2, 64] (the cap keeps the command to a reasonable time and memory); got 1
    """
    import numpy as np

    from ..theory.full_film_search import FullFilmScan
    from ..theory.full_film_trace import trace_full_film
    from . import check_size

    n = check_size("--kp-count", args.kp_count, MAX_KP_COUNT, low=2)
    kps = np.geomspace(kp_range[0], kp_range[1], n)
    scan = FullFilmScan.build(params, lam_range, gam_range, load=args.load)
    rows, curves, folds, unresolved = [], [], [], []
    for cp in cps:
        tr = trace_full_film(scan, args.rotor_mass, args.mass_ratio, cp, kp_range, kps)
        for c in tr:
            i = len(curves)
            path = c.path
            curves.append({"segment": i, "cp": cp, "boundary": c.label, "whirl": c.whirl, "ends": list(c.ends),
                           "n_points": len(c.thresholds), "kp_min": float(path[:, 2].min()),
                           "kp_max": float(path[:, 2].max()), "lambda_min": float(path[:, 0].min()),
                           "lambda_max": float(path[:, 0].max()), "folds": [f.as_dict() for f in c.folds]})
            folds += [{"segment": i, "cp": cp, "boundary": c.label, **f.as_dict()} for f in c.folds]
            rows += [{"segment": i, "boundary": c.label, "whirl": c.whirl, "cp": cp, "kp": float(k),
                      "lambda": t.compressibility, "gamma": t.gamma, "kind": t.kind, "mode": f"{t.mode}/{t.branch}",
                      "eps0": t.eccentricity} for k, t in zip(c.support_stiffness, c.thresholds)]
        unresolved += [{"cp": cp, "message": p} for p in tr.problems()]
    return {"cp": cps, "film_model": args.film_model, "film": "full", "out": args.out, "kp": [float(k) for k in kps],
            "curves": curves, "points": rows, "folds": folds, "unresolved": unresolved, "valid": not unresolved,
            "warnings": [f"C̄p = {u['cp']:g}: {u['message']}" for u in unresolved]}


def run(args) -> dict:
    """The ``map`` subcommand: the stability boundaries at each ``--cp``, written to ``--out`` as CSV if given.

    Examples
    --------
    Two support dampings on one shared film grid, the points written to a CSV file:

    >>> import os, tempfile
    >>> from gbcore.cli.app import build_parser
    >>> path = os.path.join(tempfile.mkdtemp(), "boundaries.csv")
    >>> argv = ["map", "--cp", "5", "20", "--kp-range", "5", "20", "--lambda-range", "0.5", "2", "--out", path]
    >>> out = run(build_parser("map").parse_args(argv))
    >>> [(c["cp"], c["boundary"], c["whirl"]) for c in out["curves"]], out["valid"]
    ([(5.0, 'lower', 'forward'), (20.0, 'lower', 'forward')], True)
    >>> with open(path) as fh:
    ...     print(fh.readline().strip())
    segment,boundary,whirl,cp,kp,lambda,gamma,kind,mode
    """
    from ..theory import stability as st
    from ..theory.checks import check_number, check_range
    from ..theory.film import check_lambda_range
    from ..theory.stability.validity import validity_along

    check_output_path("--out", args.out)
    if not 1 <= len(args.cp) <= MAX_CURVES:
        raise ValueError(f"--cp takes 1 to {MAX_CURVES} values; got {len(args.cp)}")
    cps = [check_number("support_damping C̄p", c) for c in args.cp]
    params = film_from_options(args)
    st.SupportedRotor(args.rotor_mass, args.mass_ratio, 1.0, 0.0)          # checks Q and m̄
    kp_range = check_range("kp_range", args.kp_range)
    if kp_range[1] > 1e6 or kp_range[0] < 1e-6:
        raise ValueError(f"kp_range must lie within [1e-06, 1e+06] (a support stiffer than 10⁶ film units is rigid); "
                         f"got {tuple(args.kp_range)}")
    lam_range = check_lambda_range(args.lambda_range)
    gam_range = st.check_gamma_range(args.gamma_range)
    if args.film == "full":
        out = run_full_film(args, cps, params, kp_range, lam_range, gam_range)
        _write_points(args.out, out["points"])
        return out
    film = loaded_film(args, params, lam_range)
    grid = st.ImpedanceGrid.build(film, lam_range, gam_range)
    # judged over every Λ line of the map's grid, whatever boundaries are traced
    validity = validity_along(film, grid.compressibility)
    rows, curves, unresolved = [], [], []
    for cp in cps:
        bmap = st.trace_boundaries(film, args.rotor_mass, args.mass_ratio, cp, kp_range, lam_range, gam_range,
                                   grid=grid)
        for c in bmap:
            i = len(curves)
            curves.append({"segment": i, "cp": cp, "boundary": c.label, "whirl": c.whirl, "ends": list(c.ends),
                           "n_points": int(len(c.support_stiffness)),
                           "kp_min": float(c.support_stiffness.min()), "kp_max": float(c.support_stiffness.max()),
                           "lambda_min": float(c.compressibility.min()),
                           "lambda_max": float(c.compressibility.max())})
            rows += [{"segment": i, **r} for r in c.as_rows()]
        unresolved += [{"cp": cp, "kp": u.support_stiffness, "lambda": u.compressibility, "gamma": u.gamma,
                        "message": u.message} for u in bmap.unresolved]
    _write_points(args.out, rows)
    return {"cp": cps, "film_model": args.film_model, "out": args.out, "curves": curves, "points": rows,
            "unresolved": unresolved, "valid": not unresolved and validity.valid,
            "max_eps0": validity.max_eccentricity,
            "beyond_validity_lambda": [list(b) for b in validity.beyond],
            "warnings": [f"C̄p = {u['cp']:g}: near K̄p = {u['kp']:.4g}: {u['message']}" for u in unresolved]
            + list(validity.warnings)}


def _write_points(path, rows) -> None:
    if path:
        with open(path, "w", newline="") as fh:
            w = csv.DictWriter(fh, fieldnames=["segment", "boundary", "whirl", "cp", "kp", "lambda", "gamma",
                                               "kind", "mode"], extrasaction="ignore")
            w.writeheader()
            w.writerows(rows)


def fmt(out: dict) -> str:
    """The text that ``map`` prints for a result of :func:`run`: one line per traced curve.

    Examples
    --------
    >>> from gbcore.cli.app import build_parser
    >>> argv = ["map", "--cp", "10", "--kp-range", "5", "20", "--lambda-range", "0.5", "2"]
    >>> print(fmt(run(build_parser("map").parse_args(argv))))
    C̄p = 10 (film model reference): 1 boundary curve(s)
      [0] C̄p = 10 lower forward    45 points, K̄p 4.94-20.65, Λ 0.9472-1.177
    """
    lines = [f"C̄p = {', '.join(format(c, 'g') for c in out['cp'])} (film model {out['film_model']}"
             f"{', full film' if out.get('film') == 'full' else ''}): {len(out['curves'])} boundary curve(s)"]
    for c in out["curves"]:
        gap = " — GAP at an end (continuation failed)" if "gap" in c["ends"] else ""
        lines.append(f"  [{c['segment']}] C̄p = {c['cp']:g} {c['boundary']:<5} {c['whirl']:<8} {c['n_points']:>4} "
                     f"points, K̄p {c['kp_min']:.4g}-{c['kp_max']:.4g}, Λ {c['lambda_min']:.4g}-"
                     f"{c['lambda_max']:.4g}{gap}")
        lines += [f"      fold in K̄p ({f['turn']}) at K̄p = {f['kp']:.6g}, Λ = {f['lambda']:.6g}, γ = {f['gamma']:.4g}"
                  for f in c.get("folds", [])]
    for u in out["unresolved"]:
        if "kp" not in u:
            lines.append(f"  UNRESOLVED at C̄p = {u['cp']:g}: {u['message']}")
            continue
        at = f", Λ = {u['lambda']:.4g}" if "lambda" in u else ""
        lines.append(f"  UNRESOLVED at C̄p = {u['cp']:g} near K̄p = {u['kp']:.4g}{at}: {u['message']}")
    if out["out"]:
        lines.append(f"  points written to {out['out']}")
    lines += [f"  NOT VALID: {w}" for w in out["warnings"] if w.startswith("for Λ in")]
    return "\n".join(lines)
