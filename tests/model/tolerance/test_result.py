"""A tolerance study's statistics: Sobol indices, failed and censored designs, the Wilson interval."""
import math

import numpy as np
import pandas as pd
from gbcore.model.tolerance import sampling
from gbcore.model.tolerance.result import sobol_indices, summarise, wilson_interval
from gbcore.model.tolerance.spec import load_study_file
from tests.model.tolerance.test_study import FILE


def test_sobol_indices_of_the_ishigami_function_are_the_published_ones():
    """Ishigami & Homma (a = 7, b = 0.1): S1 = 0.314, 0.442, 0; ST = 0.558, 0.442, 0.244 (Saltelli et al. 2008)."""
    from SALib.test_functions import Ishigami

    problem = {"num_vars": 3, "names": ["x1", "x2", "x3"], "bounds": [[-math.pi, math.pi]] * 3}
    from SALib.sample import sobol

    x = sobol.sample(problem, 4096, calc_second_order=False, seed=1)
    s = sobol_indices(problem, Ishigami.evaluate(x), seed=1)
    for name, s1, st in (("x1", 0.3139, 0.5576), ("x2", 0.4424, 0.4424), ("x3", 0.0, 0.2437)):
        assert abs(s[name]["S1"] - s1) < 0.02 and abs(s[name]["ST"] - st) < 0.02, (name, s[name])
        assert s[name]["S1_conf"] < 0.05 and s[name]["ST_conf"] < 0.05


def _frame(onset, stable, searched, path=None, error=None, d=1):
    n = len(onset)
    return pd.DataFrame({"sample": np.arange(n), "onset_rpm": onset, "stable": stable, "searched_to_rpm": searched,
                         "path": path or ["continued"] * n, "error": error or [""] * n})


def test_failed_designs_are_counted_with_their_reason_and_their_groups_left_out_of_the_indices():
    _, tol = load_study_file(FILE)
    tol = tol[:1]                                             # one quantity: groups of three designs
    rng = np.random.default_rng(0)
    onset = 30000 + 1000 * rng.random(12)
    path = ["continued"] * 12
    error = [""] * 12
    path[3], error[3] = "failed", "ValueError: threshold search: did not converge"
    stable = [True] * 12
    stable[3] = None
    r = summarise(_frame(onset, stable, [1e5] * 12, path, error), tol, sampling.problem(tol), 4, 0, "t", 2e4, {})
    assert r.failed == 1 and r.failures == {"ValueError: threshold search: did not converge": 1}
    assert r.failed_samples == ((3, "ValueError: threshold search: did not converge"),)
    assert r.sobol_groups == 3 and "1 Saltelli group with a failed design left out" in r.sobol_note
    assert r.draws == 7                                      # rows A and B of four groups, less the failed A of the second


def test_designs_without_an_onset_enter_the_quantiles_as_censored():
    _, tol = load_study_file(FILE)
    tol = tol[:1]
    onset = [30000.0, np.nan, 31000.0] * 2 + [np.nan] * 6
    r = summarise(_frame(onset, [True] * 12, [9e4] * 12), tol, sampling.problem(tol), 4, 0, "t", 2e4, {})
    # draws (rows A and B): 30000, 31000, 30000, 31000, and four without an onset up to 90,000 rpm
    assert r.censored == 4
    assert r.onset_quantiles["p05"] == {"rpm": 30000.0, "at_least_rpm": None}
    assert r.onset_quantiles["p95"] == {"rpm": None, "at_least_rpm": 9e4}
    assert r.unstable == 0 and r.unstable_ci[0] == 0.0


def test_wilson_interval_holds_the_fraction():
    lo, hi = wilson_interval(7, 100)
    assert lo < 0.07 < hi and 0 < lo and hi < 1
