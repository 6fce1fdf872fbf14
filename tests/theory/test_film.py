"""Tests of gbcore.theory.film: steady force, load inversion, dynamic coefficients, variants; CLI."""
import dataclasses

import numpy as np
import pytest

from gbcore.theory import film
from gbcore.theory.film import (CHOKED_WITHOUT_SQRT_K, CONCENTRIC_COEFFICIENTS, FROZEN_FILM, PRINTOUT_HYPOTHESIS,
                         REFERENCE, FilmParameters, FilmModel)

DESIGN = FilmParameters(5.0, 1.0, 1.0, line_feed_factor=1.5)
CASES = {
    "hydrodynamic": FilmParameters(1.0, 1.0, 0.0),
    "Ps=2 orifice (unchoked)": FilmParameters(2.0, 1.0, 1.0, line_feed_factor=1.5),
    "Ps=5 orifice (choked)": DESIGN,
    "Ps=3 inherent": FilmParameters(3.0, 0.8, 0.82, "inherent", 1.46, 0.6),
    "Ps=5 H1": dataclasses.replace(DESIGN, film_model=CHOKED_WITHOUT_SQRT_K),
}


# --------------------------------------------------------------------------- parameters

@pytest.mark.parametrize("kw,match", [
    (dict(supply_pressure=0.5), "supply_pressure"),
    (dict(length_to_diameter=0.0), "L/D"),
    (dict(length_to_diameter=-1.0), "L/D"),
    (dict(feeding_parameter=-0.1), "feeding_parameter"),
    (dict(feed="porous"), "feed"),
    (dict(line_feed_factor=0.0), "line_feed_factor"),
    (dict(discharge_coefficient=0.0), "discharge_coefficient"),
    (dict(adiabatic_exponent=1.0), "adiabatic_exponent"),
    (dict(increments=0), "increments"),
    (dict(increments=2.5), "increments"),
    (dict(film_model="reference"), "film_model"),
])
def test_film_parameters_validation(kw, match):
    args = dict(supply_pressure=2.0, length_to_diameter=1.0, feeding_parameter=1.0)
    args.update(kw)
    with pytest.raises(ValueError, match=match):
        FilmParameters(**args)


def test_model_variant_validation_and_reference_default():
    assert FilmParameters(2.0, 1.0, 1.0).film_model is REFERENCE and REFERENCE.is_reference
    for v in (CHOKED_WITHOUT_SQRT_K, CONCENTRIC_COEFFICIENTS, FROZEN_FILM, PRINTOUT_HYPOTHESIS):
        assert not v.is_reference
    with pytest.raises(ValueError, match="squeeze_factor"):
        FilmModel(squeeze_factor=0.0)
    with pytest.raises(ValueError, match="frozen_film"):
        FilmModel(frozen_film=1)


@pytest.mark.parametrize("call", [
    lambda: film.steady_state(DESIGN, 1.0, 1.0),
    lambda: film.steady_state(DESIGN, 1.0, -0.1),
    lambda: film.steady_state(DESIGN, -1.0, 0.1),
    lambda: film.dynamic_coefficients(DESIGN, 1.0, 0.1, -0.5),
    lambda: film.dynamic_coefficients(DESIGN, 1.0, 1.2, 0.5),
    lambda: film.eccentricity_for_load(DESIGN, 1.0, -0.2),
    lambda: film.steady_state("design", 1.0, 0.1),
])
def test_bad_arguments_raise_value_error(call):
    with pytest.raises(ValueError):
        call()


# --------------------------------------------------------------------------- identities

@pytest.mark.parametrize("name", list(CASES))
def test_isotropic_as_eccentricity_tends_to_zero(name):
    lam = np.array([0.0, 0.5, 2.0, 7.0])[:, None]
    gam = np.array([0.0, 0.3, 0.5, 1.0, 1.7])[None, :]
    k, c = film.dynamic_coefficients(CASES[name], lam, 0.0, gam)
    for m in (k, c):
        scale = np.abs(m).max()
        assert np.abs(m[..., 0, 0] - m[..., 1, 1]).max() <= 1e-12 * scale
        assert np.abs(m[..., 0, 1] + m[..., 1, 0]).max() <= 1e-12 * scale


@pytest.mark.parametrize("name", list(CASES))
@pytest.mark.parametrize("eps0", [0.1, 0.45])
def test_zero_frequency_coefficients_are_derivatives_of_the_steady_force(name, eps0):
    p = CASES[name]
    lam = np.array([0.4, 1.5, 4.0])
    h = 1e-6
    up, dn, mid = (film.steady_state(p, lam, e) for e in (eps0 + h, eps0 - h, eps0))
    k, _ = film.dynamic_coefficients(p, lam, eps0, 0.0)
    np.testing.assert_allclose(k[:, 0, 0], (up.radial_force - dn.radial_force) / (2 * h), rtol=1e-7)
    np.testing.assert_allclose(k[:, 1, 0], (up.tangential_force - dn.tangential_force) / (2 * h),
                               rtol=1e-6, atol=1e-9)
    np.testing.assert_allclose(k[:, 0, 1], -mid.tangential_force / eps0, rtol=1e-6, atol=1e-9)
    np.testing.assert_allclose(k[:, 1, 1], mid.radial_force / eps0, rtol=1e-6)


def test_frozen_film_variant_breaks_the_derivative_identity():
    p = dataclasses.replace(DESIGN, film_model=FROZEN_FILM)
    h = 1e-6
    k, _ = film.dynamic_coefficients(p, 1.0, 0.3, 0.0)
    dfr = (film.steady_state(p, 1.0, 0.3 + h).radial_force - film.steady_state(p, 1.0, 0.3 - h).radial_force)
    assert abs(k[0, 0] - dfr / (2 * h)) > 0.5


def test_damping_at_zero_frequency_is_the_limit():
    k0, c0 = film.dynamic_coefficients(DESIGN, 2.0, 0.2, 0.0)
    k1, c1 = film.dynamic_coefficients(DESIGN, 2.0, 0.2, 1e-4)
    np.testing.assert_allclose(c0, c1, rtol=1e-6, atol=1e-9)
    np.testing.assert_allclose(k0, k1, rtol=1e-7, atol=1e-9)


def test_impedance_is_k_plus_j_gamma_c():
    gam = np.array([0.2, 1.0])
    z = film.film_impedance(DESIGN, 1.0, 0.2, gam)
    k, c = film.dynamic_coefficients(DESIGN, 1.0, 0.2, gam)
    np.testing.assert_allclose(z.real, k)
    np.testing.assert_allclose(z.imag, gam[:, None, None] * c)
    assert z.shape == (2, 2, 2)


def test_broadcasting_shapes():
    lam = np.linspace(0, 5, 4)[:, None, None]
    eps = np.array([0.1, 0.3])[None, :, None]
    gam = np.linspace(0, 2, 3)[None, None, :]
    k, c = film.dynamic_coefficients(DESIGN, lam, eps, gam)
    assert k.shape == c.shape == (4, 2, 3, 2, 2)
    k1, c1 = film.dynamic_coefficients(DESIGN, lam[2, 0, 0], eps[0, 1, 0], gam[0, 0, 2])
    np.testing.assert_allclose(k[2, 1, 2], k1, rtol=1e-13)
    np.testing.assert_allclose(c[2, 1, 2], c1, rtol=1e-13)
    s = film.steady_state(DESIGN, np.array([0.5, 1.0]), 0.1)
    assert s.load.shape == (2,)


@pytest.mark.parametrize("name", list(CASES))
def test_convergence_in_increments_10_against_200(name):
    p10 = CASES[name]
    p200 = dataclasses.replace(p10, increments=200)
    lam = np.array([0.5, 1.0, 3.0, 5.0])
    s10, s200 = film.steady_state(p10, lam, 0.2), film.steady_state(p200, lam, 0.2)
    np.testing.assert_allclose(s10.load, s200.load, rtol=0.01)
    for gam in (0.5, 1.0):
        k10, c10 = film.dynamic_coefficients(p10, lam, 0.2, gam)
        k200, c200 = film.dynamic_coefficients(p200, lam, 0.2, gam)
        for a, b in ((k10, k200), (c10, c200)):
            scale = np.abs(b).max(axis=(-2, -1), keepdims=True)
            assert np.all(np.abs(a - b) <= 0.01 * scale)


# --------------------------------------------------------------------------- limits

def _long_bearing_forces(lam, eps):
    """Self-acting long bearing: f_r, f_t Richardson-extrapolated in 1/δ (both are linear in 1/δ)."""
    out = []
    for delta in (8.0, 16.0):
        p = FilmParameters(1.0, delta, 0.0, increments=int(400 * delta))
        s = film.steady_state(p, lam, eps)
        out.append((s.radial_force, s.tangential_force))
    (r1, t1), (r2, t2) = out
    return 2 * r2 - r1, 2 * t2 - t1


@pytest.mark.parametrize("lam,eps", [(0.5, 0.1), (1.3, 0.3), (3.0, 0.6)])
def test_hydrodynamic_long_bearing_limit_is_ausman_closed_form(lam, eps):
    # Ausman / Boffey (1969) eq. 9-10 closed form (notes ausman §6), force ÷ p_aLD = π F0:
    # F0 = ε H √(H² + E²) / (E (1+E) (1+H²)),  tan φ0 = E/H,  E = √(1 − ε²)
    fr, ft = _long_bearing_forces(lam, eps)
    e = np.sqrt(1 - eps**2)
    load = np.pi * eps * lam * np.sqrt(lam**2 + e**2) / (e * (1 + e) * (1 + lam**2))
    assert np.hypot(fr, ft) == pytest.approx(load, rel=1e-6)
    assert np.arctan2(-ft, fr) == pytest.approx(np.arctan(e / lam), abs=1e-6)


def test_small_eccentricity_load_of_long_bearing():
    fr, ft = _long_bearing_forces(1.0, 1e-4)
    assert np.hypot(fr, ft) == pytest.approx(np.pi / 2 * 1e-4 * 1.0 / np.sqrt(2.0), rel=1e-6)


def test_hydrodynamic_film_carries_nothing_at_zero_speed():
    p = CASES["hydrodynamic"]
    s = film.steady_state(p, 0.0, 0.3)
    assert s.load < 1e-14
    assert abs(film.hydrostatic_stiffness(p)) < 1e-14
    with pytest.raises(ValueError, match="cannot carry"):
        film.eccentricity_for_load(p, 0.0, 0.2)


def test_eccentricity_for_load_inverts_steady_state():
    lam = np.array([0.3, 0.6, 1.0, 3.0, 8.0])
    for p in (CASES["hydrodynamic"], DESIGN, CASES["Ps=3 inherent"]):
        sol = film.eccentricity_for_load(p, lam, 0.2)
        assert np.all((sol.eccentricity > 0) & (sol.eccentricity < 1))
        back = film.steady_state(p, lam, sol.eccentricity)
        np.testing.assert_allclose(back.load, 0.2, rtol=1e-12)
        np.testing.assert_allclose(back.attitude_deg, sol.attitude_deg, rtol=1e-12)
    assert film.eccentricity_for_load(DESIGN, 1.0, 0.0).eccentricity == 0.0


def test_hydrodynamic_eccentricity_grows_towards_one_at_low_speed():
    eps = film.eccentricity_for_load(CASES["hydrodynamic"], np.array([0.2, 1.0, 5.0]), 0.2).eccentricity
    assert eps[0] > eps[1] > eps[2]


# --------------------------------------------------------------------------- hydrostatic stiffness and feeding

def test_hydrostatic_stiffness_isotropic_and_uncoupled():
    k, _ = film.dynamic_coefficients(DESIGN, 0.0, 0.0, 0.0)
    assert k[0, 1] == 0.0 and k[1, 0] == 0.0
    assert k[0, 0] == pytest.approx(k[1, 1], rel=1e-14)


def test_hydrostatic_stiffness_design_bearing_reference_and_hypothesis_one():
    ref = film.hydrostatic_stiffness(DESIGN)
    h1 = film.hydrostatic_stiffness(dataclasses.replace(DESIGN, film_model=CHOKED_WITHOUT_SQRT_K))
    # thesis section 3.4.3: "corresponds to Kp = 1.43"; hypothesis 1 reproduces it to its print
    assert h1 == pytest.approx(1.43, abs=0.005)
    # the clean theory is honestly ~12 % stiffer: pin the gap (book value 1.601 to 3 decimals)
    assert ref == pytest.approx(1.601, abs=0.0005)


def test_feed_plane_source_term_matters():
    # dropping S (inherent) or doubling it changes the hydrostatic stiffness markedly (notes §11.6)
    orifice = film.hydrostatic_stiffness(DESIGN)
    inherent = film.hydrostatic_stiffness(dataclasses.replace(DESIGN, feed="inherent"))
    assert abs(orifice - inherent) > 0.2 * orifice


def test_choked_results_do_not_depend_on_line_feed_factor():
    a = film.dynamic_coefficients(DESIGN, 1.0, 0.2, 0.5)
    b = film.dynamic_coefficients(dataclasses.replace(DESIGN, line_feed_factor=1.0), 1.0, 0.2, 0.5)
    np.testing.assert_allclose(a[0], b[0], rtol=1e-14)
    np.testing.assert_allclose(a[1], b[1], rtol=1e-14)
    p2 = CASES["Ps=2 orifice (unchoked)"]
    assert abs(film.hydrostatic_stiffness(p2)
               - film.hydrostatic_stiffness(dataclasses.replace(p2, line_feed_factor=1.0))) > 1e-2


def test_stiffness_continuous_across_choking():
    from tests.theory.test_feeding import _critical_supply
    pc = _critical_supply()
    lo = film.hydrostatic_stiffness(dataclasses.replace(DESIGN, supply_pressure=pc * (1 - 1e-9)))
    hi = film.hydrostatic_stiffness(dataclasses.replace(DESIGN, supply_pressure=pc * (1 + 1e-9)))
    assert lo == pytest.approx(hi, rel=1e-5)


# --------------------------------------------------------------------------- variants

def test_concentric_variant_equals_reference_at_zero_eccentricity_and_is_isotropic():
    pc = dataclasses.replace(DESIGN, film_model=CONCENTRIC_COEFFICIENTS)
    kr, cr = film.dynamic_coefficients(DESIGN, 1.0, 0.0, 0.6)
    kc, cc = film.dynamic_coefficients(pc, 1.0, 0.3, 0.6)
    np.testing.assert_allclose(kc, kr, rtol=1e-14)
    np.testing.assert_allclose(cc, cr, rtol=1e-14)
    # steady force is unchanged by the coefficient variant
    assert film.steady_state(pc, 1.0, 0.3).load == film.steady_state(DESIGN, 1.0, 0.3).load


def test_squeeze_factor_variant():
    same = dataclasses.replace(DESIGN, film_model=FilmModel(squeeze_factor=2.0))
    k1, c1 = film.dynamic_coefficients(same, 1.0, 0.2, 0.5)
    k0, c0 = film.dynamic_coefficients(DESIGN, 1.0, 0.2, 0.5)
    np.testing.assert_array_equal(k1, k0)
    strong = dataclasses.replace(DESIGN, film_model=FilmModel(squeeze_factor=2.4))
    k2, c2 = film.dynamic_coefficients(strong, 1.0, 0.2, 0.5)
    assert np.abs(c2 - c0).max() > 1e-3
    # κγ enters only through the product: κ = 2.4 at γ equals κ = 2 at 1.2γ (same G1, G2)
    k3, c3 = film.dynamic_coefficients(DESIGN, 1.0, 0.2, 0.6)
    np.testing.assert_allclose(k2, k3, rtol=1e-12)
    np.testing.assert_allclose(0.5 * c2, 0.6 * c3, rtol=1e-12)   # the j part γC̄ is the same


def test_printout_eccentricity_with_hypothesis_one():
    # Fig. 3.3.1 feeds in ε0 = 0.136 ... 0.135 for Λ = 0.6 ... 1.0 at W = 0.2, Ps = 5
    lam = np.linspace(0.6, 1.0, 9)
    h1 = film.eccentricity_for_load(dataclasses.replace(DESIGN, film_model=CHOKED_WITHOUT_SQRT_K), lam, 0.2)
    ref = film.eccentricity_for_load(DESIGN, lam, 0.2)
    assert np.all(np.abs(h1.eccentricity - 0.1355) < 0.0025)
    assert np.all(ref.eccentricity < 0.125)   # the clean film is stiffer: honest gap of ~0.013


def test_long_bearing_impedance_matches_ausman_small_eccentricity_form():
    # notes ausman §9: as ε0 -> 0 the long self-acting film gives W_x + iW_y = -Z_A (ε_x + iε_y) with
    # Z_A = (π/2)(2Hσ − iH)/(1 + 2Hσ − iH) (force ÷ p_aLD), σ = jγ.  With our isotropic Z̄ = [[A, B], [−B, A]]
    # the same product is A − iB; compare in both channels (j -> ∓i).  Z̄ is linear in the ζ integrals, hence
    # linear in 1/δ up to e^{-2δ}: extrapolate from δ = 8 and 12.
    lam, gam = 1.3, np.array([0.0, 0.3, 0.5, 0.8, 1.0])
    ks, cs = [], []
    for delta in (8.0, 12.0):
        k, c = film.dynamic_coefficients(FilmParameters(1.0, delta, 0.0, increments=int(400 * delta)), lam, 0.0, gam)
        ks.append(k)
        cs.append(c)
    k = (12 * ks[1] - 8 * ks[0]) / 4
    c = (12 * cs[1] - 8 * cs[0]) / 4
    for jv in (-1j, 1j):
        a = k[:, 0, 0] + jv * gam * c[:, 0, 0]
        b = k[:, 0, 1] + jv * gam * c[:, 0, 1]
        ausman = np.pi / 2 * (2 * lam * jv * gam - 1j * lam) / (1 + 2 * lam * jv * gam - 1j * lam)
        np.testing.assert_allclose(a - 1j * b, ausman, atol=1e-6)
    assert c[0, 0, 0] < 0 < c[2, 0, 0]   # negative direct damping at low γ is part of the theory


def test_the_old_names_of_the_film_model_still_read_and_say_they_are_old():
    with pytest.warns(DeprecationWarning, match="FilmParameters.film_model"):
        assert FilmParameters(2.0, 1.0, 1.0).variant is REFERENCE
    with pytest.warns(DeprecationWarning, match="use FilmModel"):
        assert film.ModelVariant is FilmModel
    with pytest.warns(DeprecationWarning, match="use FILM_MODELS"):
        assert film.VARIANTS is film.FILM_MODELS
    with pytest.raises(AttributeError, match="no attribute 'Variants'"):
        film.Variants


def test_gbcore_itself_uses_only_the_new_names():
    """One name per concept: outside the aliases that keep old code running, the package says film model."""
    import pathlib
    import re

    root = pathlib.Path(film.__file__).resolve().parents[1]
    old = re.compile(r"\bModelVariant\b|(?<![A-Z_])VARIANTS\b|\.variant\.")
    used = [f"{p.relative_to(root)}:{i}" for p in root.rglob("*.py")
            for i, line in enumerate(p.read_text().splitlines(), 1) if old.search(line) and "_RENAMED" not in line]
    assert not used, used
