"""Tests of gbcore.theory.feeding: orifice flow function, line-feed factor, concentric feed-plane balance."""
import math

import numpy as np
import pytest

from gbcore.theory import feeding as fd


def test_critical_ratio_and_choked_values():
    assert fd.critical_pressure_ratio(1.4) == pytest.approx(0.528282, abs=1e-6)
    assert fd.choked_flow(1.0, 1.4) == pytest.approx(0.684731, abs=1e-6)
    # hypothesis 1 of the notes: the same without sqrt(k)
    assert fd.choked_flow(1.0, 1.4, without_sqrt_k=True) == pytest.approx(0.578704, abs=1e-6)
    assert fd.choked_flow(0.6) == pytest.approx(0.6 * fd.choked_flow(1.0), rel=1e-15)


@pytest.mark.parametrize("k", [1.3, 1.4, 1.67])
def test_flow_function_continuous_with_zero_slope_at_critical_ratio(k):
    rs = fd.critical_pressure_ratio(k)
    h = 1e-7
    below, above = fd.flow_function([rs - h, rs + h], 0.8, k)
    assert above == pytest.approx(below, abs=1e-9)
    assert above == pytest.approx(fd.choked_flow(0.8, k), abs=1e-9)
    # the sub-critical formula has its maximum at r*: slope -> 0 from above
    assert abs(fd.flow_function_slope(rs + 1e-6, 0.8, k)) < 1e-4
    assert fd.flow_function_slope(rs - 1e-3, 0.8, k) == 0.0


def test_flow_function_subcritical_values_and_slope():
    r = np.array([0.6, 0.75, 0.9, 0.99])
    k = 1.4
    expected = np.sqrt(2 * k / (k - 1) * (r ** (2 / k) - r ** ((k + 1) / k)))
    np.testing.assert_allclose(fd.flow_function(r), expected, rtol=1e-14)
    assert fd.flow_function(1.0) == 0.0
    h = 1e-6
    fdiff = (fd.flow_function(r + h) - fd.flow_function(r - h)) / (2 * h)
    np.testing.assert_allclose(fd.flow_function_slope(r), fdiff, rtol=1e-6)
    assert np.all(fd.flow_function_slope(r) < 0)


def test_flow_function_rejects_bad_ratio():
    with pytest.raises(ValueError, match="pressure_ratio"):
        fd.flow_function(1.2)
    with pytest.raises(ValueError, match="adiabatic_exponent"):
        fd.flow_function(0.5, 1.0, 1.0)
    with pytest.raises(ValueError, match="discharge_coefficient"):
        fd.flow_function(0.5, 0.0)


def test_line_feed_factor_source_sink_formula():
    # rig of chapter 6: 8 holes of 0.0135 in diameter, R = 0.5 in, L/D = 1
    lam = fd.line_feed_factor(8, 0.0135 / 2 / 0.5, 1.0)
    assert lam == pytest.approx(1.0 - 2 / 8 * math.log(2 * math.sinh(8 * 0.0135 / 2 / 0.5 / 2)), rel=1e-15)
    assert lam == pytest.approx(1.556, abs=5e-4)   # the thesis prints 1.46: a known open point
    # ln[2 sinh(x)] = 0 at x = asinh(1/2): no correction
    x = math.asinh(0.5)
    assert fd.line_feed_factor(4, 2 * x / 4, 1.0) == pytest.approx(1.0, abs=1e-14)
    # a longer bearing needs less correction
    assert fd.line_feed_factor(8, 0.0135, 2.0) - 1 == pytest.approx((lam - 1) / 2, rel=1e-12)


def test_line_feed_factor_matches_a_direct_sum_of_point_sources():
    """The closed form rests on Σ_k ln|w − 2πik/N| = ln|2 sinh(Nw/2)| + const (a periodic row of sources).

    Check it by summing the row directly (truncated at |k| <= K; the tail is O(w² N/K)), comparing
    two points so that the constant drops out.
    """
    n, kmax = 6, 200000
    theta_k = 2 * np.pi * np.arange(-kmax, kmax + 1) / n
    ref = np.log(np.abs(np.where(theta_k == 0, 1.0, theta_k)))   # regularises each term at large k

    def row(w):
        return (np.log(np.abs(w - 1j * theta_k)) - ref).sum()

    w1, w2 = 0.01, 0.3
    closed = math.log(2 * math.sinh(n * w1 / 2)) - math.log(2 * math.sinh(n * w2 / 2))
    assert row(w1) - row(w2) == pytest.approx(closed, abs=2e-6)


def test_line_feed_factor_bad_input():
    with pytest.raises(ValueError, match="number_of_holes"):
        fd.line_feed_factor(0, 0.01, 1.0)
    with pytest.raises(ValueError, match="a/R"):
        fd.line_feed_factor(8, -0.01, 1.0)
    with pytest.raises(ValueError, match="λ"):
        fd.line_feed_factor(2, 3.0, 0.1)


@pytest.mark.parametrize("feed", fd.FEED_TYPES)
def test_feed_plane_just_above_ambient_has_its_asymptotic_stiffness(feed):
    """P̄_s → 1+ (P̄_s − 1 down to one ulp): the flow is sub-critical with M ≈ C_D √(2u), u = 1 − r, so the balance
    gives the restrictor stiffness q = λ δ (Λ_s C_D)² / (4 (P̄_s − 1)) to first order, finite however small P̄_s − 1."""
    lam, ld, lam_s, cd = 1.5, 0.8, 0.7, 0.9
    limit = lam * ld * (lam_s * cd) ** 2 / 4.0
    for ps in (1.0 + 1e-9, 1.0 + 1e-12, 1.0 + np.spacing(1.0)):
        rise = ps - 1.0                                     # exact
        s = fd.feed_plane_solution(ps, ld, lam_s, feed, lam, cd)
        assert not s.choked and np.isfinite(s.flow_slope) and s.flow > 0.0
        assert s.restrictor_stiffness * rise == pytest.approx(limit, rel=1e-6)
        # the balance (2.3.24) in the form that does not cancel: P_d0² − 1 = λ δ Λ_s P̄_s M_0
        assert (s.hole_pressure - 1.0) * (s.hole_pressure + 1.0) == pytest.approx(
            lam * ld * lam_s * ps * s.flow, rel=1e-6)


@pytest.mark.parametrize("ps,lam,feed", [(2.0, 1.0, "orifice"), (2.0, 1.5, "orifice"), (5.0, 1.5, "orifice"),
                                         (10.0, 1.5, "inherent"), (1.3, 1.2, "orifice")])
def test_feed_plane_flow_balance_holds(ps, lam, feed):
    s = fd.feed_plane_solution(ps, 1.0, 1.0, feed, lam)
    m0 = fd.flow_function(s.pressure_ratio)
    assert s.flow == pytest.approx(m0, rel=1e-12)
    assert (s.feed_plane_pressure**2 - 1) / 1.0 == pytest.approx(1.0 * ps * m0, rel=1e-10)   # 2.3.24
    assert s.hole_pressure**2 - 1 == pytest.approx(lam * (s.feed_plane_pressure**2 - 1), rel=1e-12)
    assert s.source_strength == pytest.approx((s.feed_plane_pressure**2 - 1) / 2.0, rel=1e-10)
    # the concentric profile: P0(0) = P0c, P0(δ) = 1, P0² linear
    z = np.linspace(0, 1, 5)
    p0 = s.concentric_pressure(z, 1.0)
    assert p0[0] == pytest.approx(s.feed_plane_pressure) and p0[-1] == pytest.approx(1.0)
    np.testing.assert_allclose(np.diff(p0**2, 2), 0.0, atol=1e-13)


def _critical_supply(lam=1.5):
    """Supply pressure at which the design orifice just chokes (bisection on the choked flag)."""
    lo, hi = 2.0, 5.0
    for _ in range(60):
        mid = 0.5 * (lo + hi)
        if fd.feed_plane_solution(mid, 1.0, 1.0, "orifice", lam).choked:
            hi = mid
        else:
            lo = mid
    return 0.5 * (lo + hi)


def test_choked_and_unchoked_on_both_sides_of_the_critical_pressure_ratio():
    rstar = fd.critical_pressure_ratio()
    unchoked = fd.feed_plane_solution(2.0, 1.0, 1.0, "orifice", 1.5)
    choked = fd.feed_plane_solution(5.0, 1.0, 1.0, "orifice", 1.5)
    assert not unchoked.choked and unchoked.pressure_ratio > rstar
    assert unchoked.restrictor_stiffness > 0 and unchoked.flow_slope < 0
    assert choked.choked and choked.pressure_ratio <= rstar
    assert choked.restrictor_stiffness == 0.0 and choked.corrected_restrictor_stiffness == 0.0
    assert choked.flow == pytest.approx(fd.choked_flow())
    # the design bearing is choked, but only just (notes §4)
    assert 0.49 < choked.pressure_ratio < rstar
    # just either side of the supply pressure where it chokes, the state is continuous
    pc = _critical_supply()
    a = fd.feed_plane_solution(pc * (1 - 1e-9), 1.0, 1.0, "orifice", 1.5)
    b = fd.feed_plane_solution(pc * (1 + 1e-9), 1.0, 1.0, "orifice", 1.5)
    assert not a.choked and b.choked
    assert a.feed_plane_pressure == pytest.approx(b.feed_plane_pressure, rel=1e-7)
    assert a.restrictor_stiffness < 1e-3   # q -> 0 continuously, since dM/dr -> 0 at r*


def test_choked_feed_plane_pressure_does_not_depend_on_line_feed_factor():
    a = fd.feed_plane_solution(5.0, 1.0, 1.0, "orifice", 1.0)
    b = fd.feed_plane_solution(5.0, 1.0, 1.0, "orifice", 1.5)
    assert a.choked and b.choked
    assert a.feed_plane_pressure == pytest.approx(b.feed_plane_pressure, rel=1e-15)
    assert b.hole_pressure > a.hole_pressure
    # not so when the orifice is not choked
    c = fd.feed_plane_solution(2.0, 1.0, 1.0, "orifice", 1.0)
    d = fd.feed_plane_solution(2.0, 1.0, 1.0, "orifice", 1.5)
    assert abs(c.feed_plane_pressure - d.feed_plane_pressure) > 1e-3


def test_corrected_restrictor_stiffness_and_boundary_constants():
    s = fd.feed_plane_solution(2.0, 1.0, 1.0, "orifice", 1.5)
    assert s.corrected_restrictor_stiffness == pytest.approx(
        1.5 * s.feed_plane_pressure / s.hole_pressure * s.restrictor_stiffness, rel=1e-15)
    a, a1 = s.boundary_constants()
    assert a == pytest.approx(s.source_strength - s.corrected_restrictor_stiffness * s.feed_plane_pressure)
    assert a1 == pytest.approx(s.corrected_restrictor_stiffness / s.feed_plane_pressure)
    # inherent compensation: the S term cancels (curtain area ∝ H)
    t = fd.feed_plane_solution(2.0, 1.0, 1.0, "inherent", 1.5)
    assert t.feed_plane_pressure == pytest.approx(s.feed_plane_pressure)
    ai, a1i = t.boundary_constants()
    assert ai == pytest.approx(-t.corrected_restrictor_stiffness * t.feed_plane_pressure)
    assert a1i == pytest.approx(a1)


def test_hydrodynamic_case_has_no_feed():
    for s in (fd.feed_plane_solution(1.0, 1.0, 1.0), fd.feed_plane_solution(3.0, 1.0, 0.0)):
        assert s.feed_plane_pressure == 1.0 and s.source_strength == 0.0
        assert s.boundary_constants() == (0.0, 0.0)
        np.testing.assert_array_equal(s.concentric_pressure(np.linspace(0, 1, 4), 1.0), 1.0)


def test_hypothesis_one_lowers_the_choked_flow_only():
    ref = fd.feed_plane_solution(5.0, 1.0, 1.0, "orifice", 1.5)
    h1 = fd.feed_plane_solution(5.0, 1.0, 1.0, "orifice", 1.5, choked_without_sqrt_k=True)
    assert h1.choked
    assert h1.feed_plane_pressure**2 - 1 == pytest.approx((ref.feed_plane_pressure**2 - 1) / math.sqrt(1.4),
                                                          rel=1e-12)
    a = fd.feed_plane_solution(2.0, 1.0, 1.0, "orifice", 1.5)
    b = fd.feed_plane_solution(2.0, 1.0, 1.0, "orifice", 1.5, choked_without_sqrt_k=True)
    assert a == b


@pytest.mark.parametrize("kw,match", [
    (dict(supply_pressure=0.9), "supply_pressure"),
    (dict(length_to_diameter=0.0), "L/D"),
    (dict(feeding_parameter=-1.0), "feeding_parameter"),
    (dict(feed="capillary"), "feed"),
    (dict(line_feed_factor=0.0), "line_feed_factor"),
])
def test_feed_plane_bad_input(kw, match):
    args = dict(supply_pressure=2.0, length_to_diameter=1.0, feeding_parameter=1.0)
    args.update(kw)
    with pytest.raises(ValueError, match=match):
        fd.feed_plane_solution(**args)
