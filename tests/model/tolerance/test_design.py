"""One design of a tolerance study: continued from the nominal thresholds, it gives gbcore.analyse's answer, falling back on the full search."""
import math

import numpy as np
import pytest

import gbcore
from gbcore.model.tolerance import sampling
from gbcore.model.tolerance.design import Start, evaluate, nominal_start
from gbcore.model.tolerance.spec import apply_factors, load_study_file
from tests.helpers import EXAMPLES
from tests.model.tolerance.test_study import FILE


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
