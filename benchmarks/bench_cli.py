"""Benchmark: how fast the command line answers, as whole processes.

Run from the repository root::

    .venv/bin/python benchmarks/bench_cli.py

Times, as the best of interleaved runs of fresh processes:

* ``python -m gbcore groups --json`` against the baseline a bare ``python -c "import numpy"``
  (the command imports only its own subcommand and what that needs: no numba, no scipy);
* ``python -m gbcore ledger --json`` cold (an empty results cache: every claim computed, the ROSS
  cross-checks in a second process) and warm (the same cache again: every result read back).
  The cold run is made with ``GBCORE_CACHE`` pointing at a fresh directory, so that the timing does
  not depend on what the machine computed before; numba's own compilation cache (``__pycache__``
  beside the kernels) is left as it is, as it is on any machine after the first run.

Targets: ``groups --json`` within 2 x of ``import numpy``; warm ledger < 2 s, cold < 20 s.
"""
from __future__ import annotations

import os
import platform
import subprocess
import sys
import tempfile
import time

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))


def run(args, env=None) -> float:
    """Wall time of one fresh process (its output checked, then discarded)."""
    t = time.perf_counter()
    subprocess.run(args, check=True, capture_output=True, cwd=ROOT, env=env)
    return time.perf_counter() - t


def main() -> None:
    exe = sys.executable
    print(f"machine: {platform.processor() or platform.machine()}, {os.cpu_count()} cores, "
          f"Python {platform.python_version()}")
    numpy_t, groups_t = [], []
    for _ in range(10):
        numpy_t.append(run([exe, "-c", "import numpy"]))
        groups_t.append(run([exe, "-m", "gbcore", "groups", "--json"]))
    print(f"import numpy: {min(numpy_t):.3f} s; groups --json: {min(groups_t):.3f} s; "
          f"ratio {min(groups_t) / min(numpy_t):.2f} (target <= 2)")
    with tempfile.TemporaryDirectory() as cache:
        env = dict(os.environ, GBCORE_CACHE=cache)
        cold = run([exe, "-m", "gbcore", "ledger", "--json"], env)
        warm = min(run([exe, "-m", "gbcore", "ledger", "--json"], env) for _ in range(3))
    print(f"ledger --json: cold {cold:.1f} s (target < 20), warm {warm:.2f} s (target < 2)")


if __name__ == "__main__":
    main()
