"""Benchmark: the tolerance study of the rig against a loop of gbcore.analyse over the same designs.

Run from the repository root (the full study: N = 16384, 114,688 designs)::

    .venv/bin/python benchmarks/bench_tolerance.py [--samples 16384] [--baseline 300] [--workers 2]

1. The study, as a person runs it: ``python -m gbcore tolerance examples/rig-tolerances.toml --samples N
   --seed 1 --out DIR --json`` in a fresh process, timed from its start to its end (the interpreter, the
   LocalCluster of ``--workers`` processes, their kernels, the designs, the statistics and the Parquet
   chunks all included).
2. The baseline, in this process after one warm-up call: :func:`gbcore.analyse` (``synchronous=False``:
   the same physics, without the synchronous speeds the study does not report) on ``--baseline`` designs
   of the same study, evenly spread over its samples, one after the other on one core.
3. The same designs' results in the study's chunks against the baseline's: the largest relative difference
   of the first onset speed and of the margin, and any verdict that differs.

Prints the machine (``lscpu``), the load (``uptime``) before and after, the wall and CPU time per design of
each (the study's CPU with its worker processes) and their ratios.  A duration is never asserted.
"""
from __future__ import annotations

import argparse
import json
import os
import resource
import subprocess
import sys
import tempfile
import time
from pathlib import Path

os.environ.setdefault("OMP_NUM_THREADS", "1")
ROOT = Path(__file__).resolve().parents[1]
FILE = ROOT / "examples" / "rig-tolerances.toml"


def _sh(cmd: str) -> str:
    return subprocess.run(cmd, shell=True, capture_output=True, text=True).stdout.strip()


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--samples", type=int, default=16384)
    ap.add_argument("--baseline", type=int, default=300)
    ap.add_argument("--workers", type=int, default=2)
    args = ap.parse_args()
    print("machine:\n  " + "\n  ".join(_sh("lscpu | head -n 16").splitlines()))
    print(f"load before: {_sh('uptime')}")
    with tempfile.TemporaryDirectory() as tmp:
        out = Path(tmp) / "study"
        cmd = [sys.executable, "-m", "gbcore", "tolerance", str(FILE), "--samples", str(args.samples), "--seed",
               "1", "--workers", str(args.workers), "--out", str(out), "--json"]
        cpu0 = resource.getrusage(resource.RUSAGE_CHILDREN)
        t0 = time.perf_counter()
        r = subprocess.run(cmd, cwd=ROOT, capture_output=True, text=True)
        wall = time.perf_counter() - t0
        cpu1 = resource.getrusage(resource.RUSAGE_CHILDREN)
        cpu = (cpu1.ru_utime + cpu1.ru_stime) - (cpu0.ru_utime + cpu0.ru_stime)
        if r.returncode:
            sys.exit(f"the study failed: {r.stderr.strip()}")
        study = json.loads(r.stdout)
        print(f"load after the study: {_sh('uptime')}")
        import numpy as np
        import pandas as pd

        import gbcore
        from gbcore.model.tolerance import sampling
        from gbcore.model.tolerance.spec import apply_factors, load_study_file

        frame = pd.concat([pd.read_parquet(p) for p in sorted(out.glob("chunk-*.parquet"))], ignore_index=True)
    n = study["designs"]
    nominal, tol = load_study_file(FILE)
    x = sampling.factors(tol, args.samples, 1)
    pick = np.unique(np.linspace(0, n - 1, args.baseline).round().astype(int))
    gbcore.analyse(nominal, synchronous=False)                       # warm-up: the kernels loaded
    t0, c0 = time.perf_counter(), time.process_time()
    base = [gbcore.analyse(apply_factors(nominal, tol, x[i]), synchronous=False) for i in pick]
    per_base = (time.perf_counter() - t0) / len(pick)
    cpu_base = (time.process_time() - c0) / len(pick)
    worst_onset = worst_margin = 0.0
    verdicts = 0
    for i, a in zip(pick, base):
        row = frame.iloc[i]
        if a.first_onset_rpm is not None:
            worst_onset = max(worst_onset, abs(row.onset_rpm - a.first_onset_rpm) / a.first_onset_rpm)
        if a.verdict.margin_rpm is not None:
            worst_margin = max(worst_margin, abs(row.margin_rpm - a.verdict.margin_rpm) / abs(a.verdict.margin_rpm))
        verdicts += bool(row.stable) != a.verdict.stable
    per_study = wall / n
    print(f"load after the baseline: {_sh('uptime')}")
    print(f"study: {n:,} designs (N = {args.samples}, {args.workers} workers) in {wall:.1f} s wall, whole process: "
          f"{1e3 * per_study:.2f} ms per design; CPU {cpu:.1f} s (its workers included), {1e3 * cpu / n:.2f} ms per "
          f"design; paths {study['paths']}, failed {study['failed']}")
    print(f"baseline: gbcore.analyse on {len(pick)} of the same designs, one core: {1e3 * per_base:.1f} ms wall, "
          f"{1e3 * cpu_base:.1f} ms CPU per design")
    print(f"ratio (baseline / study, per design): wall {per_base / per_study:.1f}x, CPU {cpu_base / (cpu / n):.1f}x")
    print(f"agreement on those designs: onset {worst_onset:.1e}, margin {worst_margin:.1e} (largest relative "
          f"difference), verdicts that differ: {verdicts}")
    print(f"unstable fraction {study['unstable_fraction']:.4f} (95 % {study['unstable_ci'][0]:.4f}-"
          f"{study['unstable_ci'][1]:.4f}); onset p05/p50/p95 "
          + ", ".join(f"{q['rpm']:,.0f}" if q["rpm"] else f">= {q['at_least_rpm']:,.0f}"
                      for q in study["onset_quantiles"].values()) + " rpm")


if __name__ == "__main__":
    main()
