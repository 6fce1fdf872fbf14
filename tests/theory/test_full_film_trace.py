"""The full film's threshold curves traced through folds: the same thresholds as separate searches, folds where
the number of roots changes."""
import math

import pytest

from gbcore.theory import full_film_search as fs
from gbcore.theory import full_film_trace as ft
from gbcore.verify import full_film as ff

#: the design bearing at P̄s = 5, W̄ = 0.2, C̄p = 1 (Fig. 3.4.8): the lower boundary folds back near K̄p = 0.47 at
#: Λ ≈ 5 and γ ≈ 0.05 (the crossover of section 3.4.3), the upper boundary runs at Λ ≈ 4-8
WINDOW, GAMMAS, KP_RANGE, CP = (0.8, 10.0), (0.02, 0.8), (0.25, 2.0), 1.0
KPS = (0.3, 0.6, 1.2)


@pytest.fixture(scope="module")
def traced():
    c = ff.design_case()
    scan = fs.FullFilmScan.build(c.params, WINDOW, GAMMAS, load=c.load)
    return c, scan, ft.trace_full_film(scan, 524.9, 0.1, CP, KP_RANGE, KPS, n_seeds=2)


def _search(c, scan, kp):
    from gbcore.theory import stability as st

    return fs.search_full_film(None, st.SupportedRotor(524.9, 0.1, float(kp), CP), scan=scan)


def test_the_traced_thresholds_are_the_point_by_point_search_at_each_kp(traced):
    c, scan, tr = traced
    assert tr.complete, tr.problems()
    assert len(tr) == 2 and {cv.label for cv in tr} == {"lower", "upper"}
    for kp in KPS:
        s = _search(c, scan, kp)
        assert s.complete
        on_curves = [t for cv in tr for k, t in zip(cv.support_stiffness, cv.thresholds) if k == kp]
        # every threshold of the speed line lies on a traced curve, and nothing else does
        assert len(on_curves) == len(s.thresholds), kp
        for t in s.thresholds:
            (m,) = [u for u in on_curves if abs(u.compressibility / t.compressibility - 1) < 1e-3]
            assert m.compressibility == pytest.approx(t.compressibility, rel=1e-6)
            assert m.gamma == pytest.approx(t.gamma, rel=1e-6)
            assert (m.kind, m.whirl, m.mode) == (t.kind, t.whirl, t.mode)


def test_a_traced_fold_lies_where_the_number_of_roots_changes(traced):
    c, scan, tr = traced
    (lower,) = [cv for cv in tr if cv.label == "lower"]
    (fold,) = lower.folds
    assert fold.turn == "min" and 0.3 < fold.support_stiffness < 0.6
    # the fold lies on the curve: the two grids' folds bracket-free, within the grids' error of each other
    kf, kc = fold.grid_support_stiffness
    assert abs(kf / kc - 1) < 0.05
    # just below the fold the speed line has two roots fewer (the onset and the cessation that meet there)
    below, above = (_search(c, scan, fold.support_stiffness * f) for f in (0.97, 1.03))
    assert below.complete and above.complete
    assert len(above.thresholds) - len(below.thresholds) == 2
    kinds = [sorted(t.kind for t in r.thresholds) for r in (above, below)]
    for k in ("onset", "cessation"):
        kinds[0].remove(k)
    assert kinds[0] == kinds[1]


def test_a_fold_is_the_extremum_of_kp_along_the_curve(traced):
    c, scan, tr = traced
    (lower,) = [cv for cv in tr if cv.label == "lower"]
    (fold,) = lower.folds
    kf = fold.grid_support_stiffness[0]
    # on the fine grid, K̄p along the curve is larger a little either side of the fold's Λ
    lam, gam, kp = ft.fold_on(scan.fine, 524.9, 0.1, CP, "forward", (fold.compressibility / 1.05,
                                                                    fold.compressibility * 1.05),
                              fold.gamma, math.log10(kf), "min")
    assert kp == pytest.approx(kf, rel=1e-9)
    for f in (0.99, 1.01):
        g, u = ft._at_lambda(scan.fine, lam * f, gam, math.log10(kp), 524.9, 0.1, CP, 0)
        assert 10.0 ** u > kp
    with pytest.raises(ValueError, match="no fold"):
        ft.fold_on(scan.fine, 524.9, 0.1, CP, "forward", (lam * 1.1, lam * 1.3), gam, math.log10(kp), "min")


def test_bad_input(traced):
    _, scan, _ = traced
    with pytest.raises(ValueError, match="n_seeds"):
        ft.trace_full_film(scan, 524.9, 0.1, 1.0, (1.0, 2.0), n_seeds=0)
    with pytest.raises(ValueError, match="support_stiffness"):
        ft.trace_full_film(scan, 524.9, 0.1, 1.0, (1.0, 2.0), [-1.0])
    with pytest.raises(ValueError, match="kp_range"):
        ft.trace_full_film(scan, 524.9, 0.1, 1.0, (2.0, 1.0))
    with pytest.raises(ValueError, match="support_damping"):
        ft.trace_full_film(scan, 524.9, 0.1, -1.0, (1.0, 2.0))


def test_the_drawn_line_passes_every_polished_point_and_follows_the_path_between(traced):
    """The line a map draws holds each threshold, fold and edge exactly, in order along the curve, with the traced
    path's points between them (not straight segments), each within the coarse film's offset of the path."""
    import numpy as np

    _, _, curves = traced
    for curve in curves:
        kp, lam = curve.line()
        anchors = ([(t.compressibility, k) for t, k in zip(curve.thresholds, curve.support_stiffness)]
                   + [(f.compressibility, f.support_stiffness) for f in curve.folds]
                   + [(l, k) for _, k, l in curve.edges])
        for a_lam, a_kp in anchors:
            assert np.any((lam == a_lam) & (kp == a_kp)), (a_lam, a_kp)
        positions = sorted(list(curve.positions) + list(curve.fold_positions) + [p for p, _, _ in curve.edges])
        between = sum(1 for i in range(len(curve.path)) if positions[0] < i < positions[-1] and i not in positions)
        assert len(kp) == len(anchors) + between and between > 0
        # every drawn point lies near the traced path (the shift is the coarse film's offset from the fine one: a
        # few per cent in Λ)
        path_lam, path_kp = curve.path[:, 0], curve.path[:, 2]
        near = [np.min(np.hypot(path_lam / l - 1.0, np.log10(path_kp / k))) for l, k in zip(lam, kp)]
        assert max(near) < 0.05, max(near)
