"""Benchmark: the ROSS cross-check of chapter 3, against its 2-minute budget in ``make test``.

Run from the repository root::

    .venv/bin/python benchmarks/bench_ross.py

Times, in separate fresh processes where the cost is a first-call cost: importing ROSS (plotly,
pandas, numba, ccp); its first ``run_modal`` (numba compiles ROSS's orbit routines); one
frequency-keyed threshold (``gbcore.verify.ross_bridge.ross_threshold``: about 35 ROSS rotors, each built
anew, because a ROSS rotor's bearing coefficients cannot be changed after assembly); one speed-keyed
speed line on the 41-speed table; and the whole ``tests/verify/test_ross_bridge.py``, which must stay
under 120 s (the budget for the ROSS part of ``make test``).
"""
from __future__ import annotations

import subprocess
import sys
import time

BUDGET_S = 120.0


def timed_python(code: str) -> float:
    t = time.perf_counter()
    subprocess.run([sys.executable, "-c", code], check=True)
    return time.perf_counter() - t


def main() -> None:
    base = timed_python("import gbcore.verify.ross_bridge")
    imp = timed_python("from gbcore.verify import ross_bridge as rb; rb.import_ross()") - base
    first = timed_python(
        "from gbcore.verify import ross_bridge as rb, ross_cases as cr; rb.import_ross()\n"
        "c = cr.CASES_BY_ID['ps10_kp5_cp1_rotor_onset']; rb.ross_modes(c.film(), c.rotor(), 1.0, 0.4)") - base - imp

    from gbcore.verify import ross_bridge as rb, ross_cases as cr

    rb.import_ross()
    c = cr.CASES_BY_ID["ps10_kp5_cp1_rotor_onset"]
    rb.ross_modes(c.film(), c.rotor(), 1.0, 0.4)
    t = time.perf_counter()
    rb.ross_threshold(c.film(), c.rotor(), c.lambda_bracket, 0.3, c.mode)
    one = time.perf_counter() - t
    t = time.perf_counter()
    rb.speed_keyed_thresholds(c.film(), c.rotor(), cr.SPEED_TABLE, c.mode)
    line = time.perf_counter() - t

    t = time.perf_counter()
    subprocess.run([sys.executable, "-m", "pytest", "-q", "-p", "no:cacheprovider", "tests/verify/test_ross_bridge.py"],
                   check=True, stdout=subprocess.DEVNULL)
    suite = time.perf_counter() - t

    print(f"import ROSS                          {imp:6.1f} s (timed)")
    print(f"first run_modal (numba compile)      {first:6.1f} s (timed)")
    print(f"one frequency-keyed threshold        {one:6.1f} s (timed)")
    print(f"one speed-keyed speed line (41 pts)  {line:6.1f} s (timed)")
    print(f"tests/verify/test_ross_bridge.py     {suite:6.1f} s (timed), budget {BUDGET_S:.0f} s: "
          f"{'within' if suite <= BUDGET_S else 'OVER'}")
    if suite > BUDGET_S:
        sys.exit(1)


if __name__ == "__main__":
    main()
