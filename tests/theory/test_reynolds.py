"""The full nonlinear Reynolds solver: discretisation, conservation, limits, bad input, CLI."""
import json
import math

import numpy as np
import pytest
import sympy as sp

from gbcore.verify import derivation
from gbcore.theory import feeding, film
from gbcore.theory import reynolds as R
from gbcore.verify import linearization as lin
from tests.helpers import cli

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


def test_from_film_round_trip_and_variant_rejected():
    p = film.FilmParameters(5.0, 1.0, 1.0, "inherent", 1.5, 0.8)
    b = lin.reynolds_bearing(p)
    assert (b.supply_pressure, b.length_to_diameter, b.feeding_parameter, b.feed,
            b.line_feed_factor, b.discharge_coefficient) == (5.0, 1.0, 1.0, "inherent", 1.5, 0.8)
    with pytest.raises(ValueError, match="variant"):
        lin.reynolds_bearing(film.FilmParameters(5.0, 1.0, 1.0, variant=film.PRINTOUT_HYPOTHESIS))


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


def test_validity_limit_brackets_the_threshold():
    b, lam = lin.comparison_cases()["hydrodynamic, Λ = 1"]
    e = lin.validity_limit(b, lam, 10.0)
    below, above = lin.compare_with_linearized(b, lam, [e - 0.01, e + 0.01]).load_gap_percent
    assert abs(below) < 10.0 < abs(above)


def _cli(*args):
    return cli("reynolds", *args)


def test_cli_json_matches_solver():
    r = _cli("--ps", "5", "--lam", "1", "--eps", "0.3", "--linearized", "--json")
    assert r.returncode == 0, r.stderr
    d = json.loads(r.stdout)
    s = R.solve_reynolds(R.ReynoldsBearing(1.0, 5.0, 1.0), 1.0, 0.3, lin.COMPARISON_GRID)
    assert d["load"] == pytest.approx(s.load, rel=1e-12)
    assert d["attitude_deg"] == pytest.approx(math.degrees(s.attitude_angle), rel=1e-12)
    assert abs(d["load_gap_percent"]) < 5


@pytest.mark.parametrize("args,word", [(("--lam", "1", "--eps", "1.2"), "eccentricity"),
                                       (("--ps", "0.5", "--lam", "1", "--eps", "0.2"), "supply_pressure"),
                                       (("--lam", "1", "--eps", "0.2", "--n-zeta", "2"), "n-zeta")])
def test_cli_bad_input_exit_2(args, word):
    r = _cli(*args)
    assert r.returncode == 2
    assert word in r.stderr and "Traceback" not in r.stderr
