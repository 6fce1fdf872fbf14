"""Hard cases for the threshold search (``gbcore.theory.stability.thresholds``): the narrowest folds, a window
edge between the two thresholds of a fold, and grids that fall anywhere across a fold.

The fold is the design bearing's forward rotor-mode boundary at C̄p = 10 turning in K̄p (``FOLD_KP``): just
above it a speed line holds an onset and a cessation ΔΛ ~ 0.017 √(K̄p/FOLD_KP − 1) apart, in one grid cell
of the search (4 % in Λ, 0.2 at Λ = 5) once K̄p is within 1e-4 of the fold.  The answers are checked against
a brute-force scan of the characteristic function's sign on a dense grid (``_dense_roots``), which shares
nothing with the search's cells, Newton steps or winding numbers.
"""
from __future__ import annotations

from functools import lru_cache

import numpy as np
import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from gbcore.theory import stability as stab
from gbcore.thesis.cases import DESIGN_ROTOR_MASS
from tests.theory.test_threshold_search import FOLD_KP, _dense_roots, _film, _same

WINDOW = (0.2, 8.0)


def _rotor(offset: float) -> stab.SupportedRotor:
    return stab.SupportedRotor(DESIGN_ROTOR_MASS, 0.1, FOLD_KP * (1 + offset), 10.0)


def _pair(found) -> list:
    return [t for t in found if t.whirl == "forward" and 5.035 < t.compressibility < 5.056]


@pytest.mark.parametrize("offset", [1e-11, 1e-12])
def test_the_narrowest_folds_are_two_thresholds_where_a_dense_scan_puts_them(offset):
    """ΔΛ = 5e-5 and 2e-5 (relative 1e-5 and 3.5e-6, γ 2.3e-7 apart at 1e-12): two roots, never merged into one
    nor lost, an onset and then a cessation, each within a third of the pair's gap of the dense scan's."""
    lf = _film(5.0)
    lam, gam = np.linspace(5.04550, 5.04567, 801), np.linspace(0.07050, 0.07062, 801)
    dense, step = _dense_roots(lf, _rotor(offset), lam, gam)
    found = _pair(stab.search_thresholds(lf, _rotor(offset), WINDOW).thresholds)
    assert len(dense) == 2
    assert [t.kind for t in found] == ["onset", "cessation"], found
    gap = dense[1] - dense[0]
    for t, x in zip(found, dense):
        assert abs(t.compressibility - x) < max(step, 0.3 * gap), (t.compressibility, dense)


@lru_cache(maxsize=1)
def _dense_pair_1e8() -> list:
    lam, gam = np.linspace(5.035, 5.056, 1051), np.linspace(0.0703, 0.0709, 1201)
    return _dense_roots(_film(5.0), _rotor(1e-8), lam, gam)[0]


@lru_cache(maxsize=1)
def _shared_grid() -> stab.ImpedanceGrid:
    return stab.ImpedanceGrid.build(_film(5.0), (0.1, 10.0))


@pytest.mark.parametrize("side", ["onset", "cessation"])
def test_a_window_edge_between_the_two_thresholds_of_a_fold_keeps_the_one_inside(side):
    """ΔΛ = 1.7e-3 (K̄p 1e-8 above the fold), the window's edge half-way between them: the threshold inside the
    window is found, with its kind; the one outside is not reported, on the window's own grid or on a wider
    grid shared with other searches (as the maps share one), whose cells straddle the edge."""
    lf = _film(5.0)
    rotor = _rotor(1e-8)
    dense = _dense_pair_1e8()
    assert len(dense) == 2
    mid = 0.5 * (dense[0] + dense[1])
    window = (WINDOW[0], mid) if side == "onset" else (mid, WINDOW[1])
    x = dense[0] if side == "onset" else dense[1]
    for grid in (None, _shared_grid()):
        found = _pair(stab.search_thresholds(lf, rotor, window, grid=grid).thresholds)
        assert [t.kind for t in found] == [side], (window, grid is None, found)
        assert abs(found[0].compressibility - x) < 0.3 * (dense[1] - dense[0])


@settings(max_examples=6, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(st.floats(0.0, 1.0), st.sampled_from([1e-6, 1e-8, 1e-9, 1e-11]))
def test_wherever_the_grid_falls_across_a_narrow_fold_the_pair_is_the_same(shift, offset):
    """The grid lines follow the window: a window starting a fraction of a cell later moves every cell boundary
    across the fold.  The pair found is the same as on the reference window's grid."""
    lf = _film(5.0)
    rotor = _rotor(offset)
    reference = _pair(stab.search_thresholds(lf, rotor, WINDOW).thresholds)
    shifted = stab.search_thresholds(lf, rotor, (WINDOW[0] * 1.04 ** shift, WINDOW[1]))
    assert shifted.complete
    found = _pair(shifted.thresholds)
    assert [t.kind for t in reference] == ["onset", "cessation"]
    assert len(found) == 2 and all(_same(a, b) for a, b in zip(reference, found)), (shift, offset, found)
