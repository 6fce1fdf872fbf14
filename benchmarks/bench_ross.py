"""Benchmark: the ROSS cross-check of chapter 3, against its 2-minute budget in ``make test``.

Run from the repository root::

    .venv/bin/python benchmarks/bench_ross.py

Times, in separate fresh processes where the cost is a first-call cost: importing ROSS (plotly, pandas,
numba, ccp); the first ``run_modal`` of a fresh process, with ROSS's orbit routine loaded from numba's disk
cache (:data:`gbcore.verify.ross_bridge.ROSS_NUMBA_FUNCTIONS`), against the same call with ROSS imported
plainly, which compiles it; the chapter's five thresholds (``gbcore.verify.ross_bridge.ross_threshold``,
each in its map-read bracket; each whirl-frequency iterate is a ROSS rotor built anew, because a ROSS
rotor's bearing coefficients cannot be changed after assembly), with the rotors they build, against the
same searches with the iteration it replaced (Steffensen's acceleration, :func:`scipy.optimize.fixed_point`,
each Λ started from the last one's γ); one speed-keyed speed line on the 41-speed table; and the whole
``tests/verify/test_ross_bridge.py``, which must stay under 120 s (the budget for the ROSS part of
``make test``).
"""
from __future__ import annotations

import math
import subprocess
import sys
import time

BUDGET_S = 120.0
CASE = "ps10_kp5_cp1_rotor_onset"
#: a fresh process's first ``run_modal`` (through ``ross_modes``), timed in that process, after ``IMPORT``
FIRST_MODAL = ("from gbcore.verify import ross_bridge as rb, ross_cases as cr\n{IMPORT}\nimport time\n"
               f"c = cr.CASES_BY_ID[{CASE!r}]; t = time.perf_counter()\n"
               "rb.ross_modes(c.film(), c.rotor(), 1.0, 0.4); print(time.perf_counter() - t)")


def timed_python(code: str) -> float:
    t = time.perf_counter()
    subprocess.run([sys.executable, "-c", code], check=True)
    return time.perf_counter() - t


def first_modal(import_code: str) -> float:
    """Seconds of the first ``run_modal`` in a fresh process that imports ROSS with ``import_code``."""
    out = subprocess.run([sys.executable, "-c", FIRST_MODAL.replace("{IMPORT}", import_code)], check=True,
                         capture_output=True, text=True).stdout
    return float(out.split()[-1])


def steffensen_threshold(rb, film, rotor, bracket, gamma_guess, mode):
    """The baseline: ross_threshold as it was, γ settled at each Λ by scipy's Steffensen iteration to 1e-11."""
    from scipy.optimize import brentq, fixed_point

    from gbcore.theory import film as _film

    system = rb.physical_system(rotor)
    state = {"gamma": gamma_guess}
    settled = {}

    def whirl(lam, g0):
        omega, eps = system.angular_speed(lam), float(film.eccentricity(lam))
        seen = {}

        def mode_at(g):
            g = float(g)
            if g not in seen:
                K, C = _film.dynamic_coefficients(film.params, lam, eps, g)
                r = rb.build_rotor(system, *system.film_coefficients(K, C, lam))
                seen[g] = rb.select_mode(rb.classify_modes(rb.eigenpairs(r, omega), r, omega, rotor.mass_ratio),
                                         "forward", mode)
            return seen[g]

        return mode_at(float(fixed_point(lambda x: mode_at(x).gamma, g0, xtol=1e-11, maxiter=200)))

    def log_dec(lam):
        lam = float(lam)
        if lam not in settled:
            settled[lam] = whirl(lam, state["gamma"])
            state["gamma"] = settled[lam].gamma
        return settled[lam].log_dec

    lo, hi = bracket
    log_dec(lo)
    g_lo = state["gamma"]
    log_dec(hi)
    state["gamma"] = g_lo
    root = float(brentq(log_dec, lo, hi, xtol=1e-10 * lo, rtol=4 * 2.220446049250313e-16))
    log_dec(root)
    return root, settled[root].gamma


def main() -> None:
    base = timed_python("import gbcore.verify.ross_bridge")
    imp = timed_python("from gbcore.verify import ross_bridge as rb; rb.import_ross()") - base
    cached = first_modal("rb.import_ross()")
    # the baseline: ROSS imported as it is without gbcore, numba's cache off, so its orbit routine is compiled
    compiled = first_modal("with rb._silenced():\n    import ross\nrb._ROSS = ross")

    from gbcore.verify import ross_bridge as rb, ross_cases as cr

    rb.import_ross()
    c = cr.CASES_BY_ID[CASE]
    rb.ross_modes(c.film(), c.rotor(), 1.0, 0.4)         # (ROSS's first run_modal, timed above)
    built = [0]
    build = rb.build_rotor

    def counted(*args, **kwargs):
        built[0] += 1
        return build(*args, **kwargs)

    rb.build_rotor = counted
    one = rotors = one_old = rotors_old = gap = 0.0
    for case in cr.CASES:                          # every case of the chapter, both ways
        built[0] = 0
        t = time.perf_counter()
        new = rb.ross_threshold(case.film(), case.rotor(), case.lambda_bracket, 0.3, case.mode)
        one, rotors = one + time.perf_counter() - t, rotors + built[0]
        built[0] = 0
        t = time.perf_counter()
        old = steffensen_threshold(rb, case.film(), case.rotor(), case.lambda_bracket, 0.3, case.mode)
        one_old, rotors_old = one_old + time.perf_counter() - t, rotors_old + built[0]
        gap = max(gap, abs(new.compressibility / old[0] - 1), abs(new.gamma / old[1] - 1))
    rb.build_rotor = build
    assert gap < 1e-9 and math.isfinite(gap), f"the two searches disagree: {gap:.3g}"
    t = time.perf_counter()
    rb.speed_keyed_thresholds(c.film(), c.rotor(), cr.SPEED_TABLE, c.mode)
    line = time.perf_counter() - t

    t = time.perf_counter()
    subprocess.run([sys.executable, "-m", "pytest", "-q", "-p", "no:cacheprovider", "tests/verify/test_ross_bridge.py"],
                   check=True, stdout=subprocess.DEVNULL)
    suite = time.perf_counter() - t

    print(f"import ROSS                          {imp:6.1f} s (timed)")
    print(f"first run_modal of a process         {cached:6.1f} s (timed) from numba's cache, "
          f"{compiled:.1f} s (timed) compiled ({compiled / cached:.1f}×)")
    print(f"the five frequency-keyed thresholds  {one:6.1f} s (timed), {rotors:.0f} rotors; Steffensen "
          f"{one_old:.1f} s (timed), {rotors_old:.0f} rotors ({one_old / one:.1f}×; thresholds within {gap:.0e})")
    print(f"one speed-keyed speed line (41 pts)  {line:6.1f} s (timed)")
    print(f"tests/verify/test_ross_bridge.py     {suite:6.1f} s (timed), budget {BUDGET_S:.0f} s: "
          f"{'within' if suite <= BUDGET_S else 'OVER'}")
    if suite > BUDGET_S:
        sys.exit(1)


if __name__ == "__main__":
    main()
