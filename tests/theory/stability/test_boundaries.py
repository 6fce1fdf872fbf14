"""Stability boundaries traced at fixed C̄p: their points are thresholds; the fold's stable-at-all-speeds band."""

from gbcore.theory import stability as st
from tests.theory.stability.test_thresholds import Q, design_film


def test_traced_boundary_points_are_thresholds(design_film):
    curves = st.trace_boundaries(design_film, Q, 0.1, 1.0, kp_range=(0.2, 50), lambda_range=(0.3, 8.0),
                                 n_seeds=4)
    assert curves
    c = curves[0]
    for idx in (len(c.support_stiffness) // 3, 2 * len(c.support_stiffness) // 3):
        kp, lam = c.support_stiffness[idx], c.compressibility[idx]
        found = st.thresholds(design_film, st.SupportedRotor(Q, 0.1, float(kp), 1.0), (lam * 0.9, lam * 1.1))
        assert any(abs(t.compressibility - lam) < 1e-6 * lam for t in found)


def test_fold_gives_stable_at_all_speeds_band(design_film):
    # at C̄p = 10 the lower boundary turns back: below its minimum K̄p the speed line has no onset
    curves = st.trace_boundaries(design_film, Q, 0.1, 10.0, kp_range=(0.2, 50), lambda_range=(0.3, 8.0),
                                 n_seeds=4)
    lower = [c for c in curves if c.label == "lower"]
    assert lower
    kmin = lower[0].support_stiffness.min()
    assert 0.5 < kmin < 5.0
    assert set(lower[0].kind) == {"onset", "cessation"}
    found = st.thresholds(design_film, st.SupportedRotor(Q, 0.1, 0.8 * kmin, 10.0), (0.3, 8.0))
    assert not [t for t in found if t.mode == "rotor"]
