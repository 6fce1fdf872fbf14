"""The full film's dynamic coefficients: discrete derivatives, the ε₀ → 0 and γ → 0 limits, thresholds."""
import dataclasses
import math

import numpy as np
import pytest

from gbcore.theory import film
from gbcore.theory import reynolds as R
from gbcore.theory import reynolds_dynamic as rd
from gbcore.theory import stability as st
from gbcore.verify import full_film as ff

G24 = R.ReynoldsGrid(24, 6)
G48 = R.ReynoldsGrid(48, 12)
DESIGN = film.FilmParameters(5.0, 1.0, 1.0, "orifice", 1.5, 1.0, increments=100)
ROTOR = st.SupportedRotor(524.9, 0.1, 10.0, 10.0)


@pytest.mark.parametrize("bearing", [R.ReynoldsBearing(0.8, 2.0, 1.0, "orifice", 0.8, 1.5),
                                     R.ReynoldsBearing(1.0, 5.0, 0.8, "inherent", 0.6, 1.46),
                                     R.ReynoldsBearing(1.0)])
def test_thickness_derivative_matches_finite_differences(bearing):
    # ∂R/∂(e_x, e_y) at a general state: the residual of the steady solver differenced in e
    lam, ex, ey, h = 1.7, 0.35, -0.2, 1e-6
    x = np.random.default_rng(3).uniform(1.05, 1.8, G24.n_theta * G24.n_zeta)
    flow = None if bearing.hydrodynamic else R.restrictor_flow(bearing)
    m = rd.general_mesh(bearing, ex, ey, G24)
    d = rd.thickness_derivative(x, bearing, m, lam, flow)
    for k in range(2):
        e_p, e_m = np.array([ex, ey]), np.array([ex, ey])
        e_p[k] += h
        e_m[k] -= h
        rp = R.residual_and_jacobian(x, bearing, rd.general_mesh(bearing, *e_p, G24), lam, flow, False)[0]
        rm = R.residual_and_jacobian(x, bearing, rd.general_mesh(bearing, *e_m, G24), lam, flow, False)[0]
        fd = (rp - rm) / (2 * h)
        assert np.abs(d[:, k] - fd).max() < 1e-6 * np.abs(fd).max()


def test_general_mesh_along_x_is_the_steady_mesh():
    b = rd.bearing_of(DESIGN)
    m0, m1 = R.concentric_mesh(b, 0.4, G24), rd.general_mesh(b, 0.4, 0.0, G24)
    assert np.array_equal(m0.h, m1.h) and np.abs(m0.hf - m1.hf).max() < 1e-15


def test_force_rows_reproduce_the_steady_force():
    b = rd.bearing_of(DESIGN)
    s = R.solve_reynolds(b, 1.0, 0.3, G24)
    rows, end = rd.force_rows(rd.general_mesh(b, 0.3, 0.0, G24))
    F = rows @ s.pressure[:, :G24.n_zeta].T.ravel() + end
    assert F == pytest.approx([-s.radial_force, -s.tangential_force], abs=1e-14)


# --------------------------------------------------------------------------- ε₀ → 0: Lund's film

def test_concentric_full_film_is_isotropic():
    K, C = rd.linearize(DESIGN, 1.0, 0.0, G24).coefficients(0.45)
    assert K[0, 0] == pytest.approx(K[1, 1], abs=1e-10) and K[0, 1] == pytest.approx(-K[1, 0], abs=1e-10)
    assert C[0, 0] == pytest.approx(C[1, 1], abs=1e-10) and C[0, 1] == pytest.approx(-C[1, 0], abs=1e-10)


def test_limit_gap_shrinks_at_second_order_to_lund():
    # the full film linearized about ε₀ = 0 is Lund's first-order film: the gap is the grid error
    c = ff.lund_limit_convergence()
    assert np.all(np.diff(c.gap_m100) < 0)
    assert np.all((c.order > 1.8) & (c.order < 2.2))
    assert c.gap_m100[-1] < 5e-4
    # with the thesis' m = 10 the linearized film's own discretisation stops the gap shrinking
    assert c.gap_m10[-1] > c.gap_m100[-1]


def test_inherent_feed_limit_against_lund():
    # the rig's restrictor: curtain area ∝ H, so the feed depends on the film thickness too
    p = film.FilmParameters(4.06, 1.0, 0.82, "inherent", 1.46, 0.6, increments=100)
    gaps = []
    for g in (G24, G48):
        Z = rd.linearize(p, 0.5, 0.0, g).impedance(1j * 0.25)
        Zl = film.film_impedance(p, 0.5, 0.0, 0.25)
        gaps.append(np.abs(Z - Zl).max() / np.abs(Zl).max())
    assert gaps[1] < gaps[0] / 3.5 and gaps[1] < 2e-3


def test_full_dynamic_coefficients_convention_matches_film():
    K, C = rd.full_dynamic_coefficients(DESIGN, 1.2, 0.05, [0.3, 0.6], G48)
    Kl, Cl = film.dynamic_coefficients(DESIGN, 1.2, 0.05, np.array([0.3, 0.6]))
    assert K.shape == Kl.shape == (2, 2, 2)
    # same axes and normalisation: at small ε₀ every entry agrees to the grid error and O(ε₀²) (a sign or a
    # transposition would be an O(1) gap); the damping's grid error on 48 × 12 is 0.8 % (0.35 % on 96 × 24)
    assert np.abs(K - Kl).max() < 3e-3 * np.abs(Kl).max()
    assert np.abs(C - Cl).max() < 1.2e-2 * np.abs(Cl).max()
    Z = rd.full_film_impedance(DESIGN, 1.2, 0.05, 0.6, G48)
    assert np.allclose(Z, K[1] + 1j * 0.6 * C[1])


# --------------------------------------------------------------------------- γ → 0: the steady force

def test_static_stiffness_is_the_derivative_of_the_steady_force():
    assert ff.static_limit_gap() < 1e-8


@pytest.mark.parametrize("bearing", [R.ReynoldsBearing(1.0, 2.0, 1.0, "orifice", 0.8, 1.5), R.ReynoldsBearing(1.0)])
def test_attitude_terms_are_the_rotation_of_the_steady_force(bearing):
    # smooth feed (unchoked, or none): the grid breaks the rotation symmetry only by aliasing, which falls
    # off exponentially with n_θ (6e-8 on 24 × 6, round-off from 48 × 12 on)
    lin = rd.linearize(bearing, 1.3, 0.4, G48)
    K, _ = lin.coefficients(0.0)
    s = lin.steady
    assert K[0, 1] == pytest.approx(-s.tangential_force / 0.4, abs=1e-10)
    assert K[1, 1] == pytest.approx(s.radial_force / 0.4, abs=1e-10)


def test_attitude_terms_choked_feed_to_grid_error():
    # the design bearing's feed line crosses the choking pressure: the identity holds to the grid error
    assert ff.attitude_identity_gap() < 1e-4


def test_damping_at_zero_frequency_is_the_limit():
    lin = rd.linearize(DESIGN, 1.0, 0.3, G24)
    K0, C0 = lin.coefficients(0.0)
    K1, C1 = lin.coefficients(1e-4)
    assert np.abs(C1 - C0).max() < 1e-6 and np.abs(K1 - K0).max() < 1e-6


# --------------------------------------------------------------------------- the full film on a speed line

def test_load_balance_of_the_full_film():
    f = rd.FullFilm(DESIGN, load=0.2, grid=G24)
    eps = f.eccentricity([0.8, 1.1])
    for lam, e in zip((0.8, 1.1), eps):
        assert R.solve_reynolds(f.bearing, lam, e, G24).load == pytest.approx(0.2, rel=1e-9)
    # close to the linearized ε₀ at this small load
    lin = film.eccentricity_for_load(DESIGN, np.array([0.8, 1.1]), 0.2).eccentricity
    assert np.abs(eps - lin).max() < 2e-3
    Z = f.impedance(np.array([[0.8], [1.1]]), np.array([[0.3, 0.5]]))
    assert Z.shape == (2, 2, 2, 2) and np.iscomplexobj(Z)


def test_threshold_at_zero_eccentricity_is_lunds():
    # with ε₀ held at 0 the full film differs from Lund's only by the grid, so do the thresholds
    lf = st.LoadedFilm(DESIGN, eps0=0.0)
    start = [t for t in st.thresholds(lf, ROTOR, (0.4, 2.5)) if t.kind == "onset"][0]
    r = rd.converged_threshold(DESIGN, ROTOR, start, eps0=0.0, grid=G48)
    assert r.kind == "onset" and r.whirl == start.whirl
    assert abs(r.gap_percent) < 0.05


def test_design_threshold_converges_and_is_classified():
    gc = ff.threshold_grid_convergence()
    assert np.all(np.diff(gc.compressibility) > 0)
    assert 1.8 < gc.order[0] < 2.2
    # Richardson from (24, 6)+(48, 12) and from (48, 12)+(96, 24) agree to 1e-4 relative
    assert gc.extrapolated[0] == pytest.approx(gc.extrapolated[1], rel=1e-4)
    r = ff.design_threshold()
    assert r.extrapolated and r.kind == "onset" and r.whirl == "forward" and r.mode == "rotor"
    assert r.compressibility == pytest.approx(gc.extrapolated[1], rel=1e-4)
    # the linearized theory overstates the design bearing's threshold, by about half a per cent
    assert 0.3 < r.gap_percent < 0.7


def test_onset_classification_agrees_with_the_eigenvalue():
    f = rd.FullFilm(DESIGN, load=0.2, grid=G24)
    start = [t for t in st.thresholds(st.LoadedFilm(DESIGN, load=0.2), ROTOR, (0.4, 2.5)) if t.kind == "onset"][0]
    r = rd.polish_threshold(f, ROTOR, start)
    assert r.residual < 1e-10 and r.kind == "onset"
    below = rd.mode_eigenvalue(f.linearization(0.97 * r.compressibility), ROTOR, 1j * r.gamma)
    above = rd.mode_eigenvalue(f.linearization(1.03 * r.compressibility), ROTOR, 1j * r.gamma)
    assert below.s.real < 0 < above.s.real
    at = rd.mode_eigenvalue(f.linearization(r.compressibility), ROTOR, 1j * r.gamma)
    assert abs(at.s.real) < 1e-8 and at.whirl_ratio == pytest.approx(r.gamma, rel=1e-6)


def test_full_film_thresholds_and_dict():
    found = rd.full_film_thresholds(DESIGN, ROTOR, (0.4, 2.5), load=0.2, grid=G48, extrapolate=False)
    assert len(found) == 1
    d = found[0].as_dict()
    for key in ("lambda", "gamma", "kind", "mode", "whirl", "eps0", "residual", "lambda_linearized", "gap_percent"):
        assert key in d
    assert d["film"] == "full" and d["grid"] == [48, 12] and not d["extrapolated"]


def test_gap_crossing_interpolates():
    sw = rd.ThresholdSweep("x", np.array([0.1, 0.2, 0.3]), np.array([0.1, 0.2, 0.3]), np.zeros(3), np.ones(3),
                           np.ones(3), np.ones(3), np.ones(3), np.array([1.0, 3.0, 7.0]), (24, 6))
    assert rd.gap_crossing(sw, 5.0) == pytest.approx(0.25)
    assert math.isinf(rd.gap_crossing(sw, 10.0))


# --------------------------------------------------------------------------- bad input

def test_a_films_full_equation_counterpart_keeps_its_groups_and_its_old_name_warns():
    p = film.FilmParameters(5.0, 1.0, 1.0, "inherent", 1.5, 0.8)
    b = rd.bearing_of(p)
    assert (b.supply_pressure, b.length_to_diameter, b.feeding_parameter, b.feed,
            b.line_feed_factor, b.discharge_coefficient) == (5.0, 1.0, 1.0, "inherent", 1.5, 0.8)
    assert rd.bearing_of(b) is b
    from gbcore.verify import linearization as lin

    with pytest.warns(DeprecationWarning, match="bearing_of"):
        assert lin.reynolds_bearing(p) == b
    with pytest.raises(ValueError, match="film_model"):
        rd.bearing_of(film.FilmParameters(5.0, 1.0, 1.0, film_model=film.PRINTOUT_HYPOTHESIS))


def test_bad_input():
    with pytest.raises(ValueError, match="film_model"):
        rd.bearing_of(dataclasses.replace(DESIGN, film_model=film.CONCENTRIC_COEFFICIENTS))
    with pytest.raises(ValueError, match="exactly one"):
        rd.FullFilm(DESIGN, load=0.2, eps0=0.1)
    with pytest.raises(ValueError, match="compressibility"):
        rd.linearize(DESIGN, 0.0, 0.1, G24)
    with pytest.raises(ValueError, match="eccentricity"):
        rd.linearize(DESIGN, 1.0, 1.0, G24)
    with pytest.raises(ValueError, match="twice the spacing"):
        rd.half_grid(G24)
    with pytest.raises(ValueError, match="cannot carry"):
        rd.FullFilm(film.FilmParameters(1.0, 1.0, 0.0), load=5.0, grid=G24).eccentricity(0.1)
