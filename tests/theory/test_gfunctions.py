"""Tests of gbcore.theory.gfunctions: the G functions, their ODE coefficients and the bicomplex channels."""
import numpy as np
import pytest
import sympy as sp
from scipy.integrate import solve_bvp

from gbcore.theory import gfunctions as gf
from gbcore.theory.feeding import feed_plane_solution

FEEDS = {
    "hydrodynamic": feed_plane_solution(1.0, 1.0, 0.0),
    "orifice Ps=2 (unchoked)": feed_plane_solution(2.0, 1.0, 1.0, "orifice", 1.5),
    "orifice Ps=5 (choked)": feed_plane_solution(5.0, 1.0, 1.0, "orifice", 1.5),
    "inherent Ps=4": feed_plane_solution(4.0, 1.0, 0.8, "inherent", 1.46),
}


@pytest.mark.parametrize("name", list(FEEDS))
def test_g2_equals_i_times_g0_minus_g1_to_round_off(name):
    lam = np.array([0.0, 0.3, 1.0, 5.0, 10.0])[:, None]
    gam = np.array([0.0, 0.25, 0.5, 1.0, 2.0])[None, :]
    for m in (10, 37):
        g = gf.g_functions(FEEDS[name], 1.0, lam, gam, m)
        err = np.abs(g.g2 - 1j * (g.g0[None] - g.g1)).max()
        assert err < 1e-13


def test_channels_coincide_at_zero_frequency_and_differ_otherwise():
    g = gf.g_functions(FEEDS["orifice Ps=2 (unchoked)"], 1.0, 2.0, np.array([0.0, 0.4]))
    np.testing.assert_allclose(g.g1[0, 0], g.g1[1, 0], atol=1e-15)
    np.testing.assert_allclose(g.g1[:, 0], np.broadcast_to(g.g0[0], (2, 11)), atol=1e-15)  # G1 = G0 at γ=0
    np.testing.assert_allclose(g.g2[:, 0], 0.0, atol=1e-15)                                # G2 = 0 at γ=0
    assert np.abs(g.g1[0, 1] - g.g1[1, 1]).max() > 1e-2


def test_bicomplex_parts_round_trip_and_unit_algebra():
    rng = np.random.default_rng(1)
    x = rng.normal(size=(4, 3))
    ch = gf.from_bicomplex_parts(*x)
    np.testing.assert_allclose(np.array(gf.bicomplex_parts(ch)), x, atol=1e-15)
    # j itself: x2 = 1 -> channels (−i, +i) = CHANNEL_J; and i*j has x3 = 1 with channels (+1, −1)
    np.testing.assert_allclose(gf.from_bicomplex_parts(0, 0, 1, 0), gf.CHANNEL_J)
    np.testing.assert_allclose(gf.from_bicomplex_parts(0, 0, 0, 1), [1, -1])
    # products are channel-wise: j*j = −1 and i*j ≠ −1
    jj = gf.CHANNEL_J * gf.CHANNEL_J
    np.testing.assert_allclose(gf.bicomplex_parts(jj), (-1, 0, 0, 0), atol=1e-15)
    ij = 1j * gf.CHANNEL_J
    assert gf.bicomplex_parts(ij) == pytest.approx((0, 0, 0, 1))


def test_ode_coefficients_are_symbolic_and_match_the_channels():
    p0, lam, gam, g0, i_s, j_s = sp.symbols("P0 Lambda gamma G0 I_s J_s")
    e1, f1 = gf.ode_coefficients(1, p0, lam, gam, i_unit=i_s, j_unit=j_s)
    e2, f2 = gf.ode_coefficients(2, p0, lam, gam, g0, i_unit=i_s, j_unit=j_s)
    e0, f0 = gf.ode_coefficients(0, p0, lam, gam, i_unit=i_s, j_unit=j_s)
    assert sp.simplify(e1 - (1 + (i_s * lam + 2 * j_s * gam * lam) / p0)) == 0
    assert sp.simplify(f1 + p0**2) == 0 and sp.simplify(f0 + p0**2) == 0
    assert sp.simplify(f2 + 2 * i_s * j_s * gam * lam * g0) == 0
    assert sp.simplify(e0 - (1 + i_s * lam / p0)) == 0
    # numeric channel form = the symbolic form with i -> 1j and j -> ∓1j
    vals = {p0: 1.7, lam: 2.3, gam: 0.6, g0: 0.4 - 0.2j}
    en, fn = gf.ode_coefficients(2, 1.7, 2.3, 0.6, 0.4 - 0.2j)
    for c, jv in enumerate(gf.CHANNEL_J):
        sub = {**vals, i_s: 1j, j_s: jv}
        assert complex(e2.subs(sub)) == pytest.approx(en[c])
        assert complex(f2.subs(sub)) == pytest.approx(fn[c])
    with pytest.raises(ValueError, match="g0"):
        gf.ode_coefficients(2, 1.0, 1.0, 1.0)
    with pytest.raises(ValueError, match="n must be"):
        gf.ode_coefficients(3, 1.0, 1.0, 1.0)


def _bvp_integral(feed, delta, e_fun, f_fun, u_end, a, a1):
    """∫_0^δ u/P0 dζ from scipy's solve_bvp on u'' = E u + F (complex split into reals)."""
    def rhs(z, y):
        u = y[0] + 1j * y[1]
        d2 = e_fun(z) * u + f_fun(z)
        return np.vstack([y[2], y[3], d2.real, d2.imag])

    def bc(ya, yb):
        u0, du0 = ya[0] + 1j * ya[1], ya[2] + 1j * ya[3]
        r0 = du0 - (a + a1 * u0)
        return np.array([r0.real, r0.imag, yb[0] - u_end.real, yb[1] - u_end.imag])

    z = np.linspace(0, delta, 41)
    sol = solve_bvp(rhs, bc, z, np.zeros((4, z.size)), tol=1e-10, max_nodes=100000)
    assert sol.success, sol.message
    zz = np.linspace(0, delta, 4001)
    u = sol.sol(zz)
    g = (u[0] + 1j * u[1]) / feed.concentric_pressure(zz, delta)
    return np.trapezoid(g, zz), sol


@pytest.mark.parametrize("name", ["hydrodynamic", "orifice Ps=2 (unchoked)", "orifice Ps=5 (choked)",
                                  "inherent Ps=4"])
def test_trapezoidal_scheme_against_scipy_solve_bvp(name):
    feed = FEEDS[name]
    delta, lam, gam = 1.0, 2.0, 0.7
    a, a1 = feed.boundary_constants()
    p0 = lambda z: feed.concentric_pressure(z, delta)  # noqa: E731
    i0, sol0 = _bvp_integral(feed, delta, lambda z: 1 + 1j * lam / p0(z), lambda z: -p0(z) ** 2, 1.0, a, a1)
    fine = gf.g_functions(feed, delta, lam, gam, 400)
    coarse = gf.g_functions(feed, delta, lam, gam, 10)
    assert fine.integral(fine.g0) == pytest.approx(i0, rel=2e-6)
    assert coarse.integral(coarse.g0) == pytest.approx(i0, rel=1e-2)
    for c, jv in enumerate(gf.CHANNEL_J):
        i1, _ = _bvp_integral(feed, delta, lambda z: 1 + (1j * lam + 2 * jv * gam * lam) / p0(z),
                              lambda z: -p0(z) ** 2, 1.0, a, a1)
        g0_of = lambda z: (sol0.sol(z)[0] + 1j * sol0.sol(z)[1]) / p0(z)  # noqa: E731
        i2, _ = _bvp_integral(feed, delta, lambda z: 1 + (1j * lam + 2 * jv * gam * lam) / p0(z),
                              lambda z: -2 * 1j * jv * gam * lam * g0_of(z), 0.0 + 0j, 0.0, a1)
        assert fine.integral(fine.g1[c]) == pytest.approx(i1, rel=2e-6)
        assert fine.integral(fine.g2[c]) == pytest.approx(i2, rel=2e-5, abs=1e-6)
        assert coarse.integral(coarse.g1[c]) == pytest.approx(i1, rel=1e-2)


def test_scheme_is_second_order():
    feed = FEEDS["orifice Ps=2 (unchoked)"]
    ref = gf.g_functions(feed, 1.0, 3.0, 0.8, 3200)
    iref = ref.integral(ref.g1)
    errs = []
    for m in (20, 40, 80):
        g = gf.g_functions(feed, 1.0, 3.0, 0.8, m)
        errs.append(np.abs(g.integral(g.g1) - iref).max())
    assert 3.5 < errs[0] / errs[1] < 4.5 and 3.5 < errs[1] / errs[2] < 4.5


def test_self_acting_long_bearing_g0_tends_to_ausman():
    # infinitely long self-acting bearing: G0 = 1/(1 + iΛ) away from the ends; the end layer adds
    # (1 − G∞)/√E to ∫G0, so the mean is linear in 1/δ and Richardson extrapolation removes it.
    feed = FEEDS["hydrodynamic"]
    lam = 1.3
    means = []
    for delta in (8.0, 16.0):
        g = gf.g_functions(feed, delta, lam, 0.0, int(400 * delta))
        means.append(g.integral(g.g0) / delta)
        assert g.g0[0] == pytest.approx(1 / (1 + 1j * lam), abs=3 * np.exp(-1.19 * delta) + 1e-7)  # mid-plane
    extrap = 2 * means[1] - means[0]
    assert extrap == pytest.approx(1 / (1 + 1j * lam), abs=1e-6)


def test_bad_input():
    feed = FEEDS["hydrodynamic"]
    with pytest.raises(ValueError, match="compressibility"):
        gf.g_functions(feed, 1.0, -1.0, 0.0)
    with pytest.raises(ValueError, match="gamma"):
        gf.g_functions(feed, 1.0, 1.0, -0.1)
    with pytest.raises(ValueError, match="increments"):
        gf.g_functions(feed, 1.0, 1.0, 0.1, 0)
    with pytest.raises(ValueError, match="L/D"):
        gf.g_functions(feed, 0.0, 1.0, 0.1)
    with pytest.raises(ValueError, match="ill-conditioned"):
        gf.g_functions(feed, 40.0, 1.0, 0.1, 400)


def test_march_is_continuous_where_it_changes_its_unknown():
    """Either side of |a_1| = SLOPE_UNKNOWN_ABOVE the march carries u(0) or u'(0); the profiles agree across it
    (to the digits carrying u(0) keeps there), and a far larger a_1 tends to the fixed end u(0) = −a/a_1 → P_0c²."""
    z = np.linspace(0.0, 1.0, 41)
    e, f = 1.0 + 2.0j / (1.5 - 0.5 * z), -(1.5 - 0.5 * z) ** 2
    a1 = gf.SLOPE_UNKNOWN_ABOVE
    below = gf.march(e, f, -1.5**2 * a1, a1, z[1], 1.0)
    above = gf.march(e, f, -1.5**2 * a1 * (1 + 1e-12), a1 * (1 + 1e-12), z[1], 1.0)
    assert np.abs(below - above).max() < 1e-11 * np.abs(below).max()
    for big in (1e8, 1e15):
        u = gf.march(e, f, -1.5**2 * big, big, z[1], 1.0)
        assert u[0] == pytest.approx(1.5**2, rel=10 / big)
        assert np.abs(u - below).max() < 10 / a1 * np.abs(below).max()
