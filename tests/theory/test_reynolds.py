"""The full nonlinear Reynolds solver: discretisation, conservation, limits, bad input, CLI."""
import math

import numpy as np
import pytest
import sympy as sp
from hypothesis import given, settings, strategies as st

from gbcore.verify import derivation
from gbcore.theory import feeding, film
from gbcore.theory import reynolds as R
from gbcore.verify import linearization as lin

COARSE = R.ReynoldsGrid(36, 8)


def _fd_jacobian(x, bearing, mesh, lam, flow, h=1e-6):
    J = np.zeros((x.size, x.size))
    for k in range(x.size):
        e = np.zeros_like(x)
        e[k] = h
        rp = R.residual_and_jacobian(x + e, bearing, mesh, lam, flow, False)[0]
        rm = R.residual_and_jacobian(x - e, bearing, mesh, lam, flow, False)[0]
        J[:, k] = (rp - rm) / (2 * h)
    return J


@pytest.mark.parametrize("restrictor,ps,lf", [("orifice", 2.0, 1.5), ("inherent", 5.0, 1.0)])
def test_analytic_jacobian_matches_finite_differences(restrictor, ps, lf):
    b = R.ReynoldsBearing(0.8, ps, 1.0, restrictor, line_feed_factor=lf)
    g = R.ReynoldsGrid(24, 6)
    m = R.concentric_mesh(b, 0.45, g)
    flow = R.restrictor_flow(b)
    x = np.random.default_rng(1).uniform(1.1, 1.6, g.n_theta * g.n_zeta)
    _, J = R.residual_and_jacobian(x, b, m, 2.3, flow)
    Jn = _fd_jacobian(x, b, m, 2.3, flow)
    assert np.abs(J.toarray() - Jn).max() < 1e-6 * np.abs(Jn).max()


def _feed_state(b, m, lam, v, x):
    """Residual and Jacobian with the feed-plane unknowns v (as the Newton solver iterates them)."""
    pc, dpc, s, ds, _ = R.feed_in_deficit(b, m, v)
    x = x.copy()
    x[:v.size] = pc
    return R.residual_and_jacobian(x, b, m, 2.3, R.restrictor_flow(b), feed_unknown=(s, ds, dpc))


@pytest.mark.parametrize("restrictor,ps,lf", [("orifice", 1.0 + 1e-6, 1.5), ("inherent", 5.0, 1.0)])
def test_jacobian_in_the_feed_deficit_matches_finite_differences(restrictor, ps, lf):
    # feed-plane unknowns on both sides of the point where the flow stops, one of them there, one choked
    b = R.ReynoldsBearing(0.8, ps, 1.0, restrictor, line_feed_factor=lf)
    g = R.ReynoldsGrid(24, 6)
    m = R.concentric_mesh(b, 0.45, g)
    rng = np.random.default_rng(2)
    x = rng.uniform(1.1, 1.6, g.n_theta * g.n_zeta)
    v = rng.choice([-1.0, 1.0], g.n_theta) * rng.uniform(0.5, 1.0, g.n_theta) * rng.choice([1e-6, 1e-4, 1e-2, 0.3],
                                                                                          g.n_theta)
    v[:2] = (0.9, -0.9)
    _, J = _feed_state(b, m, 2.3, v, x)
    y = np.concatenate([v, x[v.size:]])
    Jn = np.zeros((y.size, y.size))
    for k in range(y.size):
        h = 1e-4 * abs(v[k]) if k < v.size else 1e-6
        e = np.zeros_like(y)
        e[k] = h
        rp = _feed_state(b, m, 2.3, (y + e)[:v.size], np.concatenate([x[:v.size], (y + e)[v.size:]]))[0]
        rm = _feed_state(b, m, 2.3, (y - e)[:v.size], np.concatenate([x[:v.size], (y - e)[v.size:]]))[0]
        Jn[:, k] = (rp - rm) / (2 * h)
    assert np.abs(J.toarray() - Jn).max() < 1e-5 * np.abs(Jn).max()


@pytest.mark.parametrize("restrictor,lf", [("orifice", 1.0), ("inherent", 1.5)])
def test_feed_in_deficit_is_the_feed_source(restrictor, lf):
    # the two forms of the restrictor (in P_c for the dynamic film and the orbits, in v for Newton) agree:
    # forward, reversed and choked both ways
    b = R.ReynoldsBearing(1.0, 2.0, 1.5, restrictor, discharge_coefficient=0.8, line_feed_factor=lf)
    m = R.concentric_mesh(b, 0.4, R.ReynoldsGrid(24, 6))
    v = np.linspace(-0.9, 0.9, 24)
    pc, dpc, s, ds, pd = R.feed_in_deficit(b, m, v)
    s_p, ds_p, pd_p = R.feed_source(b, m, pc, R.restrictor_flow(b))
    u, rstar = 1.0 - pd / 2.0, feeding.critical_pressure_ratio()
    assert u.min() < 1.0 - 1.0 / rstar and u.max() > 1.0 - rstar          # choked reversed, choked forward
    assert np.allclose(pd, pd_p, rtol=1e-14, atol=0.0)
    assert np.allclose(s, s_p, rtol=1e-12, atol=0.0)
    assert np.allclose(ds, ds_p * dpc, rtol=1e-9, atol=1e-12)
    assert np.allclose(R.deficit_of(b, pc), v, rtol=1e-12, atol=1e-15)


@pytest.mark.parametrize("restrictor", ["orifice", "inherent"])
def test_feed_source_is_smooth_where_the_flow_stops(restrictor):
    # in P the source's slope is infinite there (M ≈ C_D √(2u)); in the Newton unknown v it is finite and
    # the same from both sides: ½ Λs P̄s C_D √(2/d) (times H for the inherent restrictor)
    b = R.ReynoldsBearing(1.0, 3.0, 2.0, restrictor, discharge_coefficient=0.7)
    m = R.concentric_mesh(b, 0.3, R.ReynoldsGrid(24, 6))
    v = np.array([-1e-9, -1e-100, 0.0, 1e-100, 1e-9] + [0.0] * 19)
    _, _, s, ds, pd = R.feed_in_deficit(b, m, v)
    area = m.h[:5] if restrictor == "inherent" else 1.0
    limit = 0.5 * 2.0 * 3.0 * 0.7 * math.sqrt(2.0 / R.DEFICIT_SCALE) * area
    assert np.allclose(ds[:5], limit, rtol=1e-4, atol=0.0)
    assert np.all(np.sign(s[:5]) == [-1, -1, 0, 1, 1]) and np.all(np.diff(s[:5]) >= 0)
    assert pd[2] == 3.0


@pytest.mark.parametrize("ps", [1.0 + 1e-13, 1.0 + 1e-7, 1.001])
@pytest.mark.parametrize("lam", [0.5, 3.0])
def test_supply_just_above_ambient_is_solved(ps, lam):
    # Newton on P failed here: the feed plane settles where a restrictor's flow stops (within 1e-13 of P̄s
    # at ε = 0, with the flow reversed round part of the feed line at ε > 0)
    s = R.solve_reynolds(R.ReynoldsBearing(1.0, ps, 1.0), lam, 0.3, COARSE)
    assert s.residual_norm <= 1e-10 * max(1.0, lam)
    assert s.feed_flow == pytest.approx(s.end_flow, rel=1e-9, abs=1e-12)


def test_feed_line_flowing_both_ways_just_above_ambient_converges():
    # a line search on the residual's largest entry crept here in steps of a few per cent (30 iterations at
    # ε = 1.8e-4); on its sum of squares Newton converges
    b = R.ReynoldsBearing(0.64, 1.0001, 0.063, "inherent", 0.71, 0.55)
    s = R.solve_reynolds(b, 11.7, 0.12, R.ReynoldsGrid(48, 12))
    assert s.hole_pressure.max() > b.supply_pressure > s.hole_pressure.min()
    assert s.feed_flow == pytest.approx(s.end_flow, rel=1e-8, abs=1e-12)


@pytest.mark.parametrize("ps", [1.0 + 1e-7, 1.0 + 1e-5, 1.001])
def test_concentric_feed_just_above_ambient_against_closed_form(ps):
    # the hole pressure 2e-14 to 2e-6 below the supply: still forward flow, the closed form's (eq. 2.3.24)
    b = R.ReynoldsBearing(1.0, ps, 1.0)
    c = R.solve_reynolds(b, 0.5, 0.0, COARSE)
    fp = feeding.feed_plane_solution(ps, 1.0, 1.0, "orifice", 1.0)
    assert np.abs(c.pressure[:, 0] - fp.feed_plane_pressure).max() < 1e-13
    assert np.all(c.hole_pressure < ps)
    assert c.feed_flow == pytest.approx(2 * math.pi * fp.source_strength, rel=1e-6)


def test_supply_just_above_ambient_approaches_two_hydrodynamic_half_bearings():
    # a feed plane held at P̄s -> 1 by ever larger restrictors (Λs) splits the film into two hydrodynamic
    # bearings of half the length, ambient at both ends (the linearized film's limit, FilmParameters); the
    # restrictor's deficit, and so the gap, falls as 1/Λs².  At Λs = 1 the full film is far from it.
    lam, eps = 3.0, 0.3
    half = R.solve_reynolds(R.ReynoldsBearing(0.25), lam, eps, R.ReynoldsGrid(36, 6)).load
    ratio = [R.solve_reynolds(R.ReynoldsBearing(0.5, 1.0 + 1e-9, ls), lam, eps, R.ReynoldsGrid(36, 12)).load / half
             for ls in (1.0, 30.0, 300.0)]
    assert ratio[0] == pytest.approx(1.8, abs=0.05)
    assert 0.0 < ratio[2] - 1.0 < 2e-4
    assert (ratio[1] - 1.0) / (ratio[2] - 1.0) == pytest.approx(100.0, rel=0.1)


@pytest.mark.parametrize("restrictor", ["orifice", "inherent"])
@pytest.mark.parametrize("ps,lf", [(2.0, 1.0), (5.0, 1.0), (2.0, 1.5), (5.0, 1.5)])
def test_hydrostatic_concentric_against_closed_form(restrictor, ps, lf):
    # eqs 2.3.23-2.3.24 (with 2.3.25a), solved independently by gbcore.theory.feeding
    b = R.ReynoldsBearing(1.0, ps, 1.0, restrictor, line_feed_factor=lf)
    s = R.solve_reynolds(b, 0.0, 0.0, COARSE)
    fp = feeding.feed_plane_solution(ps, 1.0, 1.0, restrictor, lf)
    p0 = np.sqrt(fp.feed_plane_pressure**2 - (fp.feed_plane_pressure**2 - 1.0) * s.zeta)
    assert np.abs(s.pressure - p0[None, :]).max() < 1e-10
    # the feed flow of one half bearing is 2π S = 2π (P0c² − 1)/(2δ)
    assert s.feed_flow == pytest.approx(2 * math.pi * fp.source_strength, rel=1e-10)
    assert s.feed_flow == pytest.approx(math.pi * (fp.feed_plane_pressure**2 - 1.0), rel=1e-10)
    assert s.load < 1e-12


@pytest.mark.parametrize("bearing,lam,eps", [
    (R.ReynoldsBearing(1.0, 5.0, 1.0), 5.0, 0.5),
    (R.ReynoldsBearing(1.0, 5.0, 1.0, "inherent", line_feed_factor=1.5), 1.0, 0.6),
    (R.ReynoldsBearing(0.5, 2.0, 1.0), 5.0, 0.6),  # reverse flow through part of the feed line
    (R.ReynoldsBearing(1.0, 2.0, 2.0), 0.0, 0.7),
])
def test_mass_conservation(bearing, lam, eps):
    s = R.solve_reynolds(bearing, lam, eps)
    # end flow recomputed from the returned pressure field, independently of the residual
    out = R.end_flow(s.pressure, s.theta, s.zeta, eps)
    assert out == pytest.approx(s.end_flow, rel=1e-12)
    assert abs(s.feed_flow - out) <= 1e-6 * abs(s.feed_flow)
    assert s.feed_flow > 0


def test_reverse_flow_where_the_film_exceeds_the_supply():
    s = R.solve_reynolds(R.ReynoldsBearing(1.0, 2.0, 1.0), 5.0, 0.6)
    assert s.hole_pressure.max() > 2.0          # film pressure above supply at the feed line
    assert abs(s.feed_flow - s.end_flow) <= 1e-6 * s.feed_flow


def test_hydrodynamic_end_flow_is_zero_and_film_is_symmetric_at_zero_speed():
    s = R.solve_reynolds(R.ReynoldsBearing(1.0), 3.0, 0.4, COARSE)
    assert s.feed_flow == 0.0 and abs(s.end_flow) < 1e-9
    s0 = R.solve_reynolds(R.ReynoldsBearing(1.0), 0.0, 0.4, COARSE)
    assert np.abs(s0.pressure - 1.0).max() < 1e-12 and s0.load < 1e-12
    # hydrostatic (Λ = 0): the film is symmetric about the line of centres, so f_t = 0
    h = R.solve_reynolds(R.ReynoldsBearing(1.0, 5.0, 1.0), 0.0, 0.5, COARSE)
    assert abs(h.tangential_force) < 1e-12 and h.radial_force > 0


def _load(bearing, lam, eps, k):
    return R.solve_reynolds(bearing, lam, eps, R.ReynoldsGrid(24 * k, 6 * k)).load


@pytest.mark.parametrize("bearing,lam,eps", [
    (R.ReynoldsBearing(1.0), 1.0, 0.5),
    (R.ReynoldsBearing(1.0, 5.0, 1.0), 5.0, 0.4),
])
def test_grid_convergence_second_order(bearing, lam, eps):
    w1, w2, w4 = (_load(bearing, lam, eps, k) for k in (1, 2, 4))
    order = math.log2(abs(w2 - w1) / abs(w4 - w2))
    assert 1.7 < order < 2.4, order
    # Richardson estimate of the error of the finest grid
    assert abs(w4 - w2) / 3 < 1e-3 * w4


def test_manufactured_solution_residual_is_second_order():
    # the discrete residual is −L[P]; L from the symbolic derivation (steady 2.1.11)
    th, ze = derivation.theta, derivation.zeta
    delta, eps, lam = 0.8, 0.5, 2.0
    Pm = 1 + (1 - (ze / delta) ** 2) * (0.5 + 0.3 * sp.cos(th) + 0.2 * sp.sin(2 * th))
    Lf = sp.lambdify((th, ze), derivation.steady_reynolds_operator(Pm, eps, lam), "numpy")
    Pf = sp.lambdify((th, ze), Pm, "numpy")
    b = R.ReynoldsBearing(delta)
    errs = []
    for k in (1, 2, 4):
        g = R.ReynoldsGrid(24 * k, 8 * k)
        m = R.concentric_mesh(b, eps, g)
        T, Z = np.meshgrid(m.theta, m.zeta[:-1], indexing="ij")
        x = Pf(T, Z).T.ravel()
        r = R.residual_and_jacobian(x, b, m, lam, None, False)[0].reshape(g.n_zeta, g.n_theta).T
        exact = -Lf(T, Z)
        errs.append(np.abs(r[:, 1:] - exact[:, 1:]).max())   # interior rows (the feed row has its own BC)
    assert errs[0] / errs[1] > 3.5 and errs[1] / errs[2] > 3.5, errs


@pytest.mark.parametrize("label", ["hydrodynamic, Λ = 1", "P̄s = 2, Λ = 0", "P̄s = 5, Λ = 5"])
def test_small_eccentricity_limit_is_the_linearized_theory(label):
    # two independent codes: as ε → 0 the gap must vanish like ε²
    b, lam = lin.comparison_cases()[label]
    c = lin.compare_with_linearized(b, lam, [0.01, 0.1], R.ReynoldsGrid(144, 32))
    assert abs(c.load_gap_percent[0]) < 0.05
    assert abs(c.attitude_gap_deg[0]) < 0.05
    assert abs(c.load_gap_percent[1]) > 5 * abs(c.load_gap_percent[0])


@pytest.mark.parametrize("kwargs,match", [
    ({"eccentricity": 1.0}, "eccentricity"),
    ({"eccentricity": 1.3}, "eccentricity"),
    ({"eccentricity": -0.1}, "eccentricity"),
    ({"compressibility": -1.0}, "compressibility"),
])
def test_bad_operating_point(kwargs, match):
    args = {"bearing": R.ReynoldsBearing(1.0), "compressibility": 1.0, "eccentricity": 0.3}
    args.update(kwargs)
    with pytest.raises(ValueError, match=match):
        R.solve_reynolds(**args)


@pytest.mark.parametrize("make,match", [
    (lambda: R.ReynoldsBearing(1.0, 0.9, 1.0), "supply_pressure"),
    (lambda: R.ReynoldsBearing(0.0), "length_to_diameter"),
    (lambda: R.ReynoldsBearing(1.0, 2.0, -1.0), "feeding_parameter"),
    (lambda: R.ReynoldsBearing(1.0, 2.0, 1.0, "capillary"), "feed"),
    (lambda: R.ReynoldsBearing(1.0, 2.0, 1.0, discharge_coefficient=1.2), "discharge_coefficient"),
    (lambda: R.ReynoldsGrid(72, 3), "too coarse"),
    (lambda: R.ReynoldsGrid(12, 24), "n_theta"),
    (lambda: R.ReynoldsGrid(72.0, 24), "n_theta"),
])
def test_bad_parameters(make, match):
    with pytest.raises(ValueError, match=match):
        make()


def test_newton_that_does_not_converge_raises_naming_its_residual():
    with pytest.raises(R.ReynoldsConvergenceError, match="residual") as info:
        R.solve_reynolds(R.ReynoldsBearing(1.0, 5.0, 1.0), 5.0, 0.6, COARSE, max_iter=1,
                         max_continuation=3)
    assert isinstance(info.value, ValueError)


def test_line_feed_factor_above_one_has_a_floor_and_the_error_says_so():
    # P_d² = 1 + λ(P_c² − 1) has no real hole pressure below P_c = √(1 − 1/λ) when λ > 1; a film that would fall
    # further at the feed line (here λ = 0.9 gives 0.70 < 0.7746) has no solution, and the message says why
    b = R.ReynoldsBearing(0.3, 1.0 + 1e-9, 0.4, line_feed_factor=2.5, discharge_coefficient=0.7)
    with pytest.raises(R.ReynoldsConvergenceError, match=r"line-feed .* √\(1 − 1/λ\) = 0\.7746"):
        R.solve_reynolds(b, 27.0, 0.56, COARSE)
    lower = R.solve_reynolds(R.ReynoldsBearing(0.3, 1.0 + 1e-9, 0.4, line_feed_factor=0.9, discharge_coefficient=0.7),
                             27.0, 0.56, COARSE)
    assert lower.pressure[:, 0].min() < math.sqrt(1.0 - 1.0 / 2.5)


@settings(max_examples=30, deadline=None)
@given(excess=st.floats(-12.0, 1.3), feeding=st.floats(-2.0, 1.5), inherent=st.booleans(),
       line_feed=st.floats(-0.5, 0.6), cd=st.floats(0.3, 1.0), ld=st.floats(-0.7, 0.5),
       lam=st.floats(-2.0, 2.0), eps=st.floats(0.0, 0.95))
def test_every_fed_film_is_solved_or_is_beyond_the_line_feed_floor(excess, feeding, inherent, line_feed, cd, ld, lam,
                                                                   eps):
    # P̄s − 1 from 1e-12 to 20, Λs 0.01-30, λ 0.3-4, L/D 0.2-3, Λ 0.01-100, ε up to 0.95: Newton converges, or the
    # film needs a hole pressure the line-feed relation does not have (λ > 1), and the message says so
    b = R.ReynoldsBearing(10**ld, 1.0 + 10**excess, 10**feeding, "inherent" if inherent else "orifice", cd,
                          10**line_feed)
    try:
        s = R.solve_reynolds(b, 10**lam, eps, R.ReynoldsGrid(24, 6))
    except R.ReynoldsConvergenceError as exc:
        assert b.line_feed_factor > 1.0 and "line-feed correction does not reach" in str(exc), str(exc)
    else:
        assert s.residual_norm <= 1e-10 * max(1.0, b.supply_pressure**2, 10**lam)
        assert np.isfinite(s.load) and np.all(s.pressure > 0.0)


def test_validity_limit_brackets_the_threshold():
    b, lam = lin.comparison_cases()["hydrodynamic, Λ = 1"]
    e = lin.validity_limit(b, lam, 10.0)
    below, above = lin.compare_with_linearized(b, lam, [e - 0.01, e + 0.01]).load_gap_percent
    assert abs(below) < 10.0 < abs(above)


# --------------------------------------------------------------------------- short bearings: a tolerance relative to the residual's scale

@pytest.mark.parametrize("ld, lam, eps, beyond_1e_10", [(0.05, 0.001, 0.5, True), (0.05, 0.001, 0.3, True),
                                                       (0.1, 0.01, 0.5, False)])
def test_a_short_bearing_converges_to_the_short_bearing_theory(ld, lam, eps, beyond_1e_10):
    """L/D <= 0.1 at small Λ: Newton reaches the round-off of the residual's terms (they grow as 1/Δζ², and a
    fixed 1e-10 was out of reach: it stalled at 1.05-1.2e-10), and the load is that of the short-bearing
    (Ocvirk) theory of the same equation at small Λ, P = 1 + p with ∂/∂ζ(H³ ∂p/∂ζ) = Λ dH/dθ:
    W̄ = (π/6) Λ (L/D)² ε/(1 − ε²)^{3/2} at 90° attitude, to within the neglected circumferential flow (~ (L/D)²)."""
    grid = R.ReynoldsGrid(R.ReynoldsGrid().n_theta, 24)
    s = R.solve_reynolds(R.ReynoldsBearing(ld, 1.0, 0.0, "orifice", 1.0, 1.0), lam, eps, grid)
    short = math.pi / 6.0 * lam * ld ** 2 * eps / (1.0 - eps ** 2) ** 1.5
    assert abs(s.load / short - 1.0) < 1.5 * ld ** 2, (s.load, short)        # 0.30 % at L/D = 0.05, 0.96 % at 0.1
    assert abs(math.degrees(s.attitude_angle) - 90.0) < 0.01
    assert (s.residual_norm > 1e-10) == beyond_1e_10      # where the old fixed tolerance could not be met


def test_the_roundoff_floor_is_that_of_the_residuals_terms_and_below_the_tolerance_on_long_bearings():
    floors = {}
    for ld in (0.05, 1.0):
        b = R.ReynoldsBearing(ld, 1.0, 0.0, "orifice", 1.0, 1.0)
        grid = R.ReynoldsGrid(R.ReynoldsGrid().n_theta, 24)
        s = R.solve_reynolds(b, 1e-3 if ld < 1 else 1.0, 0.5, grid)
        m = R.concentric_mesh(b, 0.5, grid)
        x = s.pressure[:, :grid.n_zeta].T.ravel()
        r, J = R.residual_and_jacobian(x, b, m, s.compressibility, None)
        floors[ld] = R.roundoff_floor(J, x)
        assert np.max(np.abs(r)) <= max(1e-10 * max(1.0, s.compressibility), floors[ld])
    assert floors[1.0] < 1e-10 < floors[0.05]        # unchanged where 1e-10 is reachable; the floor where not
    # doubling the solution doubles the terms and so the floor
    assert R.roundoff_floor(J, 2.0 * x) == pytest.approx(2.0 * floors[1.0], rel=1e-12)
