"""``python -m gbcore tolerance FILE --samples N --seed S [--scheduler ADDRESS] [--out DIR] [--json]``.

A design file with a ``[tolerances]`` table (``examples/rig-tolerances.toml``;
the format: :mod:`gbcore.model.tolerance.spec`) is studied under its
tolerances (:func:`gbcore.tolerance_study <gbcore.model.tolerance.study.tolerance_study>`): the
unstable fraction at the operating speed with its confidence interval, the onset quantiles, the Sobol
indices of the onset speed and every failed design with its reason.  The
designs run on a Dask LocalCluster of ``--workers`` processes, or on the
running scheduler given by ``--scheduler tcp://HOST:PORT``; with ``--out`` the
results are kept in Parquet chunks and a run started again with the same
command computes only what is missing.  A progress bar is drawn on stderr when
it is a terminal.

Examples
--------
>>> from gbcore.cli.app import build_parser
>>> from gbcore.cli.tolerance import run
>>> argv = ["tolerance", "examples/rig-tolerances.toml", "--samples", "2", "--scheduler", "synchronous"]
>>> args = build_parser("tolerance").parse_args(argv)
>>> out = run(args)
>>> out["designs"], 0.0 <= out["unstable_fraction"] <= 1.0
(14, True)
"""
from __future__ import annotations

from . import add_json_flag, add_subcommand, check_size

#: Saltelli groups per chunk by default (gbcore.model.tolerance.study.DEFAULT_CHUNK_GROUPS, not imported at start)
DEFAULT_CHUNK_GROUPS = 64

#: which option sets which parameter
OPTIONS = {"samples": "--samples", "seed": "--seed", "scheduler": "--scheduler", "workers": "--workers",
           "chunk_groups": "--chunk-groups"}


def register(sub) -> None:
    p = add_subcommand(sub, "tolerance", description="Study a bearing under the manufacturing tolerances of "
                       "its file's [tolerances] table: Monte Carlo statistics and Sobol indices of the whirl onset, "
                       "the designs as Dask tasks.")
    p.add_argument("file", metavar="FILE.toml", help="a design file with a [tolerances] table "
                                                     "(examples/rig-tolerances.toml)")
    p.add_argument("--samples", type=int, default=1024,
                   help="N, Saltelli groups (a power of two; the study has N × (quantities + 2) designs); "
                        "default 1024")
    p.add_argument("--seed", type=int, default=0, help="seed of the scrambled Sobol' sequence (default 0)")
    p.add_argument("--scheduler", metavar="ADDRESS",
                   help="a running Dask scheduler (tcp://HOST:PORT); default a LocalCluster on this machine; "
                        "'synchronous': in this process")
    p.add_argument("--workers", type=int, default=2, help="workers of the LocalCluster (default 2)")
    p.add_argument("--out", metavar="DIR", help="directory for the results in Parquet chunks (resumable)")
    p.add_argument("--chunk-groups", type=int, default=DEFAULT_CHUNK_GROUPS,
                   help=f"Saltelli groups per chunk, a task and a file (default {DEFAULT_CHUNK_GROUPS}; part of "
                        "the study's identity in --out)")
    add_json_flag(p)
    p.set_defaults(func=run, format=fmt)


def run(args) -> dict:
    import sys
    import warnings

    from ..model.tolerance import tolerance_study

    check_size("--workers", args.workers, 256)
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always", UserWarning)
        out = tolerance_study(args.file, samples=args.samples, seed=args.seed, scheduler=args.scheduler,
                              workers=args.workers, out=args.out, chunk_groups=args.chunk_groups).as_dict()
    for w in caught:                       # e.g. chunk files of another study in --out: one line each
        print(f"gbcore tolerance: warning: {' '.join(str(w.message).split())}", file=sys.stderr)
    return out


def _rpm(q: dict) -> str:
    return f"{q['rpm']:,.0f} rpm" if q["rpm"] is not None else f"≥ {q['at_least_rpm']:,.0f} rpm (censored)"


def fmt(out: dict) -> str:
    lo, hi = out["unstable_ci"]
    q = out["onset_quantiles"]
    lines = [out["title"],
             f"  {out['designs']:,} designs (N = {out['samples']}, seed {out['seed']}); "
             f"{out['draws']:,} Monte Carlo draws decided",
             f"  unstable at {out['operating_rpm']:,.0f} rpm: {out['unstable']} of {out['draws']} = "
             f"{100 * (out['unstable_fraction'] or 0):.2f} % (95 % interval {100 * lo:.2f}-{100 * hi:.2f} %)",
             f"  first onset: p05 {_rpm(q['p05'])}, p50 {_rpm(q['p50'])}, p95 {_rpm(q['p95'])}"
             + (f"; {out['censored']} draws without an onset in their search" if out["censored"] else ""),
             f"  nominal design: first onset {out['nominal']['onset_rpm']:,.0f} rpm" if out["nominal"]["onset_rpm"]
             else "  nominal design: no onset in the search"]
    if out["sobol"] is None:
        lines.append(f"  Sobol indices: none ({out['sobol_note']})")
    else:
        lines.append(f"  Sobol indices of the first onset speed ({out['sobol_groups']} groups; ± 95 % interval):")
        for name, s in sorted(out["sobol"].items(), key=lambda kv: -kv[1]["ST"]):
            lines.append(f"    {name:<22} S1 {s['S1']:6.3f} ± {s['S1_conf']:.3f}   ST {s['ST']:6.3f} ± "
                         f"{s['ST_conf']:.3f}")
        if out["sobol_note"]:
            lines.append(f"    note: {out['sobol_note']}")
    p = out["paths"]
    lines.append(f"  designs continued from the nominal: {p['continued']:,}; by the full search: {p['full']:,}; "
                 f"failed: {out['failed']:,}")
    for reason, n in out["failures"].items():
        lines.append(f"    {n} failed: {reason}")
    return "\n".join(lines)
