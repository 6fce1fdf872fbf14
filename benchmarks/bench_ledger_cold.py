"""Benchmark: the cold ledger, the critical path of the test suite (``tests/ledger/test_ledger.py::entries``).

Run from the repository root::

    .venv/bin/python benchmarks/bench_ledger_cold.py [--tree PATH] [--repeat N]

Times ``ledger.ledger()`` in a fresh interpreter with an empty results cache of its own, as the test
computes it: the real time, and the CPU time of the main process and of the worker it starts (the
children's CPU), so that the balance between the two shows.  ``--tree`` runs another checkout's
sources (an export of an older commit, say) with the same interpreter, for a before/after comparison
in one session.  The cold values are computed into a temporary cache that is thrown away.
"""
from __future__ import annotations

import argparse
import os
import resource
import subprocess
import sys
import tempfile
import time
from pathlib import Path

#: what the fresh interpreter runs: the whole ledger, then its own CPU time (the worker's is the children's)
CODE = ("import resource, sys\nfrom gbcore import ledger\nrows = ledger.ledger()\n"
        "me, kids = resource.getrusage(resource.RUSAGE_SELF), resource.getrusage(resource.RUSAGE_CHILDREN)\n"
        "print(len(rows), me.ru_utime + me.ru_stime, kids.ru_utime + kids.ru_stime)\n")
ENV = {"NPY_DISABLE_CPU_FEATURES": "X86_V4 AVX512_ICL AVX512_SPR", "OPENBLAS_CORETYPE": "Haswell"}


def cold_ledger(tree: Path) -> tuple[float, float, float, int]:
    """(real s, main CPU s, worker CPU s, rows) of one cold ledger computed from the sources in ``tree``."""
    with tempfile.TemporaryDirectory() as tmp:
        env = {**os.environ, **ENV, "GBCORE_CACHE": str(Path(tmp) / "cache"), "PYTHONPATH": str(tree)}
        t = time.perf_counter()
        out = subprocess.run([sys.executable, "-c", CODE], cwd=tree, env=env, capture_output=True, text=True,
                             check=True)
        real = time.perf_counter() - t
    rows, main_cpu, worker_cpu = out.stdout.split()[-3:]
    return real, float(main_cpu), float(worker_cpu), int(rows)


def main(argv=None) -> int:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--tree", type=Path, default=Path(__file__).resolve().parents[1])
    p.add_argument("--repeat", type=int, default=1)
    a = p.parse_args(argv)
    print(f"cold ledger from {a.tree} (load average {os.getloadavg()[0]:.2f}, {os.cpu_count()} CPUs)")
    for _ in range(a.repeat):
        real, main_cpu, worker_cpu, rows = cold_ledger(a.tree.resolve())
        print(f"  {rows} rows: {real:6.1f} s real; CPU {main_cpu:6.1f} s main process, {worker_cpu:6.1f} s worker "
              f"(load average now {os.getloadavg()[0]:.2f})", flush=True)
    return 0


if __name__ == "__main__":
    sys.exit(main())
