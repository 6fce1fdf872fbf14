"""The tolerance study: per-design equality with gbcore.analyse, reproducibility, Dask, resume, statistics."""
import json
import math
import os
import signal
import subprocess
import sys
import time
import warnings

import numpy as np
import pandas as pd
import pytest

import gbcore
from gbcore.model.tolerance import sampling
from gbcore.model.tolerance.design import Start, evaluate, nominal_start
from gbcore.model.tolerance.result import sobol_indices, summarise, wilson_interval
from gbcore.model.tolerance.spec import apply_factors, load_study_file
from tests.helpers import EXAMPLES, ROOT

FILE = EXAMPLES / "rig-tolerances.toml"


@pytest.fixture(scope="module")
def rig():
    nominal, tol = load_study_file(FILE)
    return nominal, tol, nominal_start(gbcore.analyse(nominal))


def _rel(a, b):
    return abs(a - b) / abs(b)


def test_every_design_of_a_sample_equals_analyse(rig):
    """The continued designs (and the fallback) give gbcore.analyse's first onset and verdict to 1e-6."""
    nominal, tol, start = rig
    # the example's designs, and the same quantities at twice the example's widths (some unstable designs)
    x = sampling.factors(tol, samples=2, seed=7)
    wide = 1.0 + 2.0 * (sampling.factors(tol, samples=2, seed=8) - 1.0)
    paths = set()
    for f in np.vstack([x, wide]):
        design = apply_factors(nominal, tol, f)
        r = evaluate(design, start)
        a = gbcore.analyse(design)
        paths.add(r.path)
        assert r.stable == a.verdict.stable
        assert r.thresholds == len(a.thresholds)
        assert _rel(r.onset_rpm, a.first_onset_rpm) < 1e-6 and r.onset_mode == a.first_onset.mode
        assert _rel(r.onset_gamma, a.first_onset.gamma) < 1e-6
        assert _rel(r.margin_rpm, a.verdict.margin_rpm) < 1e-6
        assert _rel(r.eps0, a.verdict.eccentricity) < 1e-6
        assert _rel(r.searched_to_rpm, a.search_rpm[1]) < 1e-12
    assert paths == {"continued"}


def test_designs_whose_thresholds_change_in_number_fall_back_and_still_equal_analyse(tmp_path):
    """The turbocharger with wide support tolerances: on some designs a threshold appears in the window (the
    winding numbers disagree) or the continuation fails; those go through the full search, and every design
    still gives analyse's answer."""
    f = tmp_path / "turbo.toml"
    f.write_text((EXAMPLES / "turbocharger.toml").read_text() + """
[tolerances]
clearance = { distribution = "normal", relative_sd = 0.05, truncate_sd = 3.0 }
support_stiffness = { distribution = "uniform", relative_half_width = 0.4 }
support_damping = { distribution = "uniform", relative_half_width = 0.5 }
""")
    nominal, tol = load_study_file(f)
    start = nominal_start(gbcore.analyse(nominal))
    paths = []
    for x in sampling.factors(tol, samples=2, seed=2):
        design = apply_factors(nominal, tol, x)
        r, a = evaluate(design, start), gbcore.analyse(design)
        paths.append(r.path)
        assert r.stable == a.verdict.stable and r.thresholds == len(a.thresholds)
        if a.first_onset is None:
            assert math.isnan(r.onset_rpm)
        else:
            assert _rel(r.onset_rpm, a.first_onset_rpm) < 1e-6
    assert "continued" in paths and "full" in paths, paths


def test_a_start_that_misses_a_threshold_falls_back_on_the_full_search(rig):
    """Continued from no threshold at all, the window's winding number gives the missing onset away."""
    nominal, tol, _ = rig
    design = apply_factors(nominal, tol, [1.01, 0.98, 1.05, 0.9, 1.1])
    r = evaluate(design, Start((), (0.0, 0.0)))
    a = gbcore.analyse(design)
    assert r.path == "full" and _rel(r.onset_rpm, a.first_onset_rpm) < 1e-12


def test_same_seed_same_answer_other_seed_other_designs():
    a = gbcore.tolerance_study(FILE, samples=4, seed=11, scheduler="synchronous")
    b = gbcore.tolerance_study(FILE, samples=4, seed=11, scheduler="synchronous")
    c = gbcore.tolerance_study(FILE, samples=4, seed=12, scheduler="synchronous")
    assert a.as_dict() == b.as_dict()
    pd.testing.assert_frame_equal(a.frame, b.frame)
    assert not np.array_equal(a.frame.filter(like="f_").to_numpy(), c.frame.filter(like="f_").to_numpy())
    json.dumps(a.as_dict(), allow_nan=False)


def test_a_local_cluster_of_two_workers_gives_the_answer_of_this_process():
    """The default engine (a LocalCluster of two worker processes) and a running scheduler given by its
    address give, chunk for chunk, the answer of this process alone."""
    from distributed import LocalCluster

    local = gbcore.tolerance_study(FILE, samples=8, seed=5, scheduler="synchronous", chunk_groups=2)
    dist = gbcore.tolerance_study(FILE, samples=8, seed=5, workers=2, chunk_groups=2)
    assert dist.as_dict() == local.as_dict()
    pd.testing.assert_frame_equal(dist.frame, local.frame)
    with LocalCluster(n_workers=2, threads_per_worker=1, processes=False, dashboard_address=None) as cluster:
        remote = gbcore.tolerance_study(FILE, samples=8, seed=5, scheduler=cluster.scheduler_address,
                                        chunk_groups=2)
    assert remote.as_dict() == local.as_dict()


def test_a_study_killed_mid_run_resumes_with_only_the_missing_chunks(tmp_path):
    """SIGKILL a real run once it has written a chunk; the same study again computes the rest only and gives
    exactly the uninterrupted answer."""
    out = tmp_path / "study"
    cmd = [sys.executable, "-m", "gbcore", "tolerance", str(FILE), "--samples", "64", "--seed", "3",
           "--scheduler", "synchronous", "--chunk-groups", "2", "--out", str(out)]
    proc = subprocess.Popen(cmd, cwd=ROOT, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    try:
        deadline = time.monotonic() + 120
        while not list(out.glob("chunk-*.parquet")) and time.monotonic() < deadline and proc.poll() is None:
            time.sleep(0.01)
        os.kill(proc.pid, signal.SIGKILL)
    finally:
        proc.wait()
    done = {p.name: (p.stat().st_ino, p.stat().st_mtime_ns) for p in out.glob("chunk-*.parquet")}
    assert 1 <= len(done) < 32, "the run was killed before its first chunk or after its last"
    resumed = gbcore.tolerance_study(FILE, samples=64, seed=3, scheduler="synchronous", chunk_groups=2, out=out)
    whole = gbcore.tolerance_study(FILE, samples=64, seed=3, scheduler="synchronous", chunk_groups=2)
    assert resumed.as_dict() == whole.as_dict()
    pd.testing.assert_frame_equal(resumed.frame, whole.frame)
    for name, stamp in done.items():          # the chunks written before the kill were read, not computed again
        p = out / name
        assert (p.stat().st_ino, p.stat().st_mtime_ns) == stamp
    assert len(list(out.glob("chunk-*.parquet"))) == 32 and not list(out.glob("*.tmp"))


def test_a_chunk_of_another_study_is_ignored_with_one_warning_and_another_study_is_refused(tmp_path):
    out = tmp_path / "study"
    gbcore.tolerance_study(FILE, samples=4, seed=1, scheduler="synchronous", chunk_groups=2, out=out)
    other = tmp_path / "other"
    gbcore.tolerance_study(FILE, samples=4, seed=2, scheduler="synchronous", chunk_groups=2, out=other)
    (out / "chunk-000001.parquet").unlink()
    (other / "chunk-000001.parquet").rename(out / "chunk-000001.parquet")
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        again = gbcore.tolerance_study(FILE, samples=4, seed=1, scheduler="synchronous", chunk_groups=2, out=out)
    assert len(caught) == 1 and "chunk-000001.parquet" in str(caught[0].message)
    whole = gbcore.tolerance_study(FILE, samples=4, seed=1, scheduler="synchronous", chunk_groups=2)
    pd.testing.assert_frame_equal(again.frame, whole.frame)
    with pytest.raises(ValueError, match="holds another study"):
        gbcore.tolerance_study(FILE, samples=4, seed=9, scheduler="synchronous", chunk_groups=2, out=out)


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
    assert r.sobol_groups == 3 and "1 Saltelli groups with a failed design left out" in r.sobol_note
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
