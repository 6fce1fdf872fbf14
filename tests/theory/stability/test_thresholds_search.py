"""The threshold search holds for any window: it never loses a threshold by widening, and every
threshold it reports is an eigenvalue of the time-domain system on the imaginary axis."""
from __future__ import annotations

import math
from functools import lru_cache

import numpy as np
import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from gbcore.theory import film
from gbcore.theory import stability as stab
from gbcore.thesis.cases import DESIGN_ROTOR_MASS, design_groups


@lru_cache(maxsize=None)
def _film(supply_pressure: float) -> stab.LoadedFilm:
    return design_groups(supply_pressure).loaded_film()


def _same(a: stab.Threshold, b: stab.Threshold) -> bool:
    return (a.whirl == b.whirl and abs(a.compressibility - b.compressibility) <= 1e-7 * a.compressibility
            and abs(a.gamma - b.gamma) <= 1e-7 * a.gamma)


def _eigen_gap(lf: stab.LoadedFilm, rotor: stab.SupportedRotor, t: stab.Threshold) -> float:
    """Distance from jγ of the nearest eigenvalue of the 8 × 8 state matrix, the film taken at (Λ, γ) of t."""
    K, C = film.dynamic_coefficients(lf.params, t.compressibility, lf.eccentricity(t.compressibility), t.gamma)
    s = np.linalg.eigvals(stab.state_matrix(K, C, t.compressibility, rotor))
    return float(np.min(np.abs(s - 1j * t.gamma)))


supports = st.tuples(st.floats(0.1, 30.0), st.sampled_from([0.0, 0.1, 1.0, 10.0, 100.0]))
windows = st.tuples(st.floats(0.25, 2.0), st.floats(1.5, 5.0))          # (low, high / low) of the narrow window


@settings(max_examples=25, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(st.sampled_from([2.0, 5.0, 10.0]), supports, windows, st.floats(1.5, 20.0), st.floats(1.5, 20.0))
def test_widening_the_window_never_loses_a_threshold(ps, support, window, widen_low, widen_high):
    kp, cp = support
    lo, ratio = window
    narrow = (lo, lo * ratio)
    wide = (lo / widen_low, min(lo * ratio * widen_high, 200.0))
    lf = _film(ps)
    rotor = stab.SupportedRotor(DESIGN_ROTOR_MASS, 0.1, kp, cp)
    in_narrow = stab.search_thresholds(lf, rotor, narrow)
    in_wide = stab.search_thresholds(lf, rotor, wide, (0.02, 3.0))
    assert in_narrow.complete and in_wide.complete
    for t in in_narrow.thresholds:
        assert any(_same(t, u) for u in in_wide.thresholds), (ps, kp, cp, narrow, wide, t)
    for t in in_wide.thresholds:
        assert _eigen_gap(lf, rotor, t) < 1e-7 * max(1.0, t.gamma), (ps, kp, cp, t)
        assert t.kind in ("onset", "cessation") and wide[0] <= t.compressibility <= wide[1]


@pytest.mark.parametrize("window,gammas", [((0.2, 100.0), (0.02, 1.5)), ((0.2, 8.0), (0.02, 1000.0)),
                                           ((0.05, 500.0), (0.01, 100.0))])
def test_the_design_bearing_onset_in_any_window(window, gammas):
    """Λ = 0.979 on K̄p = C̄p = 10 (the printout's support) however wide the window."""
    found = stab.thresholds(_film(5.0), stab.SupportedRotor(DESIGN_ROTOR_MASS, 0.1, 10.0, 10.0), window, gammas)
    onsets = [t for t in found if t.kind == "onset"]
    assert onsets and onsets[0].compressibility == pytest.approx(0.97946, abs=1e-4)


def test_grid_resolution_follows_the_window():
    narrow = stab.grid_lines(0.2, 8.0, 1.04, 41)
    wide = stab.grid_lines(0.2, 800.0, 1.04, 41)
    for lines in (narrow, wide):
        assert np.max(lines[1:] / lines[:-1]) <= 1.04 * (1 + 1e-12)
    assert len(wide) >= len(narrow) + math.log(100.0) / math.log(1.04) - 1


def test_a_part_of_the_window_the_film_cannot_represent_is_reported_not_skipped():
    """A self-acting bearing at Λ → 0 cannot carry W̄ = 0.2 (ε₀ would have to reach 1 within 1e-18): the
    search says where, and never calls that part of the window stable."""
    lf = design_groups(1.0).loaded_film()
    rotor = stab.SupportedRotor(DESIGN_ROTOR_MASS, 0.1, 10.0, 10.0)
    result = stab.search_thresholds(lf, rotor, (1e-12, 5.0))
    assert not result.complete and result.undefined and result.undefined[0][0] == pytest.approx(1e-12)
    assert result.undefined[0][1] < 1e-3
    assert [t.compressibility for t in result.thresholds] == pytest.approx(
        [t.compressibility for t in stab.thresholds(lf, rotor, (0.01, 5.0))], rel=1e-9)
    with pytest.raises(stab.ThresholdSearchError, match="cannot represent"):
        stab.thresholds(lf, rotor, (1e-12, 5.0))


def test_overflowing_inputs_are_an_error_not_silence():
    with pytest.raises(ValueError, match="rotor_mass Q"):
        stab.SupportedRotor(1e300, 0.1, 10.0, 10.0)
    assert math.isinf(stab.SupportedRotor(524.9, 0.1, math.inf, 0.0).support_stiffness)


def test_the_winding_number_round_a_cell_counts_its_roots_with_their_kind():
    # argument principle: -1 round an onset, +1 round a cessation, 0 round a cell without a root
    import sys

    th = sys.modules["gbcore.theory.stability.thresholds"]
    lf = _film(5.0)
    rotor = stab.SupportedRotor(DESIGN_ROTOR_MASS, 0.1, 2.0, 10.0)     # the fold of Fig. 3.4.8: onset, then cessation
    found = stab.search_thresholds(lf, rotor, (0.1, 10.0)).thresholds
    assert {t.kind for t in found} == {"onset", "cessation"}
    for t in found:
        k = stab.WHIRL_SENSES.index(t.whirl)
        around = ((t.compressibility * 0.999, t.compressibility * 1.001), (t.gamma * 0.999, t.gamma * 1.001))
        beside = ((t.compressibility * 1.01, t.compressibility * 1.02), (t.gamma * 0.999, t.gamma * 1.001))
        assert th._windings(lf, rotor, k, [around, beside]) == [-1 if t.kind == "onset" else 1, 0]


@pytest.mark.parametrize("ps, kp_index", [(5.0, 1), (5.0, 2), (10.0, 8)])
def test_a_nearly_neutral_mode_does_not_leave_the_window_unresolved(ps, kp_index):
    # a lightly damped sleeve (C̄p = 0.1, K̄p 0.11-0.22) whose mode is almost neutral over a band of Λ: the zero
    # lines of Re h and Im h run together there and no solver converges in the cells between them; h does not
    # wind round those cells, so they hold no root, and the thresholds at the ends of the band are found
    lf = _film(ps)
    rotor = stab.SupportedRotor(DESIGN_ROTOR_MASS, 0.1, float(np.geomspace(0.1, 30, 60)[kp_index]), 0.1)
    result = stab.search_thresholds(lf, rotor, (0.1, 10.0))
    assert result.complete, result.problems()[:3]
    assert result.thresholds
    for t in result.thresholds:
        assert _eigen_gap(lf, rotor, t) < 1e-7 * max(1.0, t.gamma)


# --------------------------------------------------------------------------- no hang: sizes bounded at the source

def test_a_window_wider_than_thirteen_decades_is_refused_before_any_grid_is_built():
    lf = _film(5.0)
    rotor = stab.SupportedRotor(DESIGN_ROTOR_MASS, 0.1, 10.0, 10.0)
    for kw, name in (({"lambda_range": (0.2, 8.0), "gamma_range": (1e-300, 1.5)}, "gamma_range"),
                     ({"lambda_range": (1e-300, 8.0), "gamma_range": (0.02, 1.5)}, "lambda_range")):
        with pytest.raises(ValueError, match=rf"{name} must be .*HI/LO <= 1e\+13"):
            stab.search_thresholds(lf, rotor, **kw)
        with pytest.raises(ValueError, match=name):
            stab.ImpedanceGrid.build(lf, kw["lambda_range"], kw["gamma_range"])
    # thirteen decades are still a window (about 1,200 lines of γ: seconds, where 1e-300 took 97 s)
    assert stab.check_gamma_range((1.5e-13, 1.5)) == (1.5e-13, 1.5)
    assert film.check_lambda_range((1e-12, 5.0)) == (1e-12, 5.0)


def test_increments_are_bounded_in_the_python_api_as_on_the_command_line():
    import gbcore
    from tests.helpers import EXAMPLES

    with pytest.raises(ValueError, match=r"increments m must be a whole number in \[1, 20000\]; got 1000000000"):
        film.FilmParameters(5.0, 1.0, 1.0, increments=10**9)
    bearing = gbcore.Bearing.from_toml(EXAMPLES / "rig.toml")
    with pytest.raises(ValueError, match=r"increments .*\[1, 20000\]"):
        gbcore.analyse(bearing, increments=10**9)
    assert film.FilmParameters(5.0, 1.0, 1.0, increments=film.MAX_INCREMENTS).increments == 20000


# --------------------------------------------------------------------------- window edges on a shared grid

@pytest.mark.parametrize("edge", ["top", "bottom"])
def test_a_threshold_just_inside_the_window_is_found_on_a_shared_wider_grid(edge):
    """The maps and the analysis hand the search a grid wider than its window: a threshold between the last grid
    line inside the window and the window's edge lies in a cell that needs the line just outside, and is found
    as on a grid of the window's own (the search keeps one line beyond each edge)."""
    lf = _film(5.0)
    rotor = stab.SupportedRotor(DESIGN_ROTOR_MASS, 0.1, 10.0, 10.0)
    (t,) = [t for t in stab.thresholds(lf, rotor, (0.4, 2.5)) if t.kind == "onset"]
    grid = stab.ImpedanceGrid.build(lf, (0.2, 8.0))
    lines = grid.compressibility
    below = lines[lines < t.compressibility].max()
    above = lines[lines > t.compressibility].min()
    assert below < t.compressibility < above
    # the window's edge between the threshold and the grid line beyond it
    window = ((0.3, 0.5 * (t.compressibility + above)) if edge == "top"
              else (0.5 * (below + t.compressibility), 3.0))
    found = stab.search_thresholds(lf, rotor, window, grid=grid).thresholds
    assert any(_same(f, t) for f in found), (window, found)
    assert any(_same(f, t) for f in stab.search_thresholds(lf, rotor, window).thresholds)


# --------------------------------------------------------------------------- a fold, against a dense scan

#: the support stiffness where the design bearing's forward rotor-mode boundary at C̄p = 10 turns (a fold in K̄p:
#: two thresholds, an onset and a cessation, just above it; none just below), found by bisection on the search
FOLD_KP = 1.829641159138


def _dense_roots(lf, rotor, lam, gam, k=0):
    """Roots of h_k by brute force on a dense grid: on each Λ line the crossings of Im h = 0 in γ, Re h
    interpolated there, and the Λ where that changes sign along the branch (independent of the search's cells,
    Newton steps and winding numbers)."""
    Z = lf.impedance(lam[:, None], gam[None, :])
    h = stab.mode_functions(Z, lam[:, None], gam[None, :], rotor)[..., k]
    branch = []
    for i in range(lam.size):
        im, re = h[i].imag, h[i].real
        j = np.nonzero(np.sign(im[:-1]) != np.sign(im[1:]))[0]
        assert j.size <= 1, "one branch of Im h = 0 in the box"
        if j.size:
            t = im[j[0]] / (im[j[0]] - im[j[0] + 1])
            branch.append((lam[i], re[j[0]] + t * (re[j[0] + 1] - re[j[0]])))
    lb, rb = np.array(branch).T
    s = np.nonzero(np.sign(rb[:-1]) != np.sign(rb[1:]))[0]
    return [(lb[i] + rb[i] / (rb[i] - rb[i + 1]) * (lb[i + 1] - lb[i])) for i in s], lb[1] - lb[0]


@pytest.mark.parametrize("offset, pair", [(1e-7, True), (1e-8, True), (1e-10, True), (-1e-8, False)])
def test_a_narrow_fold_is_found_as_a_dense_scan_finds_it(offset, pair):
    lf = _film(5.0)
    rotor = stab.SupportedRotor(DESIGN_ROTOR_MASS, 0.1, FOLD_KP * (1 + offset), 10.0)
    lam, gam = np.linspace(5.035, 5.056, 1051), np.linspace(0.0703, 0.0709, 1201)
    dense, step = _dense_roots(lf, rotor, lam, gam)
    found = [t for t in stab.search_thresholds(lf, rotor, (0.2, 8.0)).thresholds
             if t.whirl == "forward" and 5.035 < t.compressibility < 5.056]
    assert len(dense) == (2 if pair else 0)
    assert len(found) == len(dense), (found, dense)
    assert [t.kind for t in found] == (["onset", "cessation"] if pair else [])
    # where the pair lies: the scan's own error grows as the fold closes (Re h along the branch is nearly
    # tangent to zero there, and it is interpolated linearly in γ), so the pair is located to a fraction of its gap
    for t, x in zip(found, dense):
        assert abs(t.compressibility - x) < max(step, 0.3 * abs(dense[-1] - dense[0])), (t.compressibility, dense)
