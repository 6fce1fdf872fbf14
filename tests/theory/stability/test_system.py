"""Chapter 3 stability: identities of the 4-dof determinant, and thresholds checked two independent ways."""
import math

import numpy as np
import pytest

from gbcore.theory import film, stability as st
from gbcore.verify import eigenvalues as eig
from gbcore.thesis import printout
from tests.helpers import cli

DESIGN = film.FilmParameters(supply_pressure=5.0, length_to_diameter=1.0, feeding_parameter=1.0,
                             line_feed_factor=1.5)
Q = 524.9


@pytest.fixture(scope="module")
def design_film():
    return st.LoadedFilm(DESIGN, load=0.2)


def random_Z(rng, n=6):
    return rng.normal(size=(n, 2, 2)) + 1j * rng.normal(size=(n, 2, 2))


def test_block_determinant_equals_full_determinant():
    rng = np.random.default_rng(1)
    Z = random_Z(rng)
    lam = rng.uniform(0.2, 5, 6)
    gam = rng.uniform(0.1, 1.2, 6)
    r = st.SupportedRotor(Q, 0.1, 3.0, 7.0)
    full = np.linalg.det(st.system_matrix(Z, lam, gam, r))
    assert np.allclose(st.determinant(Z, lam, gam, r), full, rtol=1e-10, atol=0)


def test_determinant_factorises_into_mode_functions():
    rng = np.random.default_rng(2)
    Z = random_Z(rng)
    lam, gam = rng.uniform(0.2, 5, 6), rng.uniform(0.1, 1.2, 6)
    r = st.SupportedRotor(Q, 0.25, 1.5, 2.0)
    h = st.mode_functions(Z, lam, gam, r, normalise=False)
    assert np.allclose(h[:, 0] * h[:, 1], st.determinant(Z, lam, gam, r), rtol=1e-10)
    rigid = st.SupportedRotor(Q, 0.25, math.inf, 0.0)
    hr = st.mode_functions(Z, lam, gam, rigid, normalise=False)
    assert np.allclose(hr[:, 0] * hr[:, 1], st.determinant(Z, lam, gam, rigid), rtol=1e-10)


def test_isotropic_film_forward_and_backward_eigen_impedances():
    a, b = 1.3 + 0.4j, 0.7 + 0.2j
    Z = np.array([[a, b], [-b, a]])
    zf, zb = st.mode_impedances(Z)
    assert zf == pytest.approx(a - 1j * b)   # eigenvector (1, -j): forward orbit
    assert zb == pytest.approx(a + 1j * b)


def test_required_support_makes_the_system_neutral():
    rng = np.random.default_rng(3)
    Z = random_Z(rng)
    lam, gam = rng.uniform(0.2, 5, 6), rng.uniform(0.1, 1.2, 6)
    kp, cp = st.required_support(Z, lam, gam, Q, 0.1)
    for root in range(2):
        for n in range(6):
            r = st.SupportedRotor(Q, 0.1, 0.0, 0.0)
            S = kp[n, root] + 1j * gam[n] * lam[n] * cp[n, root] / 12 - 0.1 * st.rotor_inertia(lam[n], gam[n], Q)
            M = st.rotor_inertia(lam[n], gam[n], Q)
            tr = np.trace(Z[n])
            dt = np.linalg.det(Z[n])
            d = (S * M) ** 2 - S * M * (S - M) * tr + (S - M) ** 2 * dt
            assert abs(d) < 1e-9 * (abs(S) + M) ** 2 * (abs(Z[n]).max() + M) ** 2
            del r


@pytest.mark.parametrize("kp, cp, ps", [(10.0, 10.0, 5.0), (4.0, 10.0, 5.0), (1.0, 1.0, 5.0), (3.0, 0.1, 2.0)])
def test_thresholds_agree_with_eigenvalues_at_own_frequency(kp, cp, ps):
    params = film.FilmParameters(supply_pressure=ps, length_to_diameter=1.0, feeding_parameter=1.0,
                                 line_feed_factor=1.5)
    lf = st.LoadedFilm(params, load=0.2)
    rotor = st.SupportedRotor(Q, 0.1, kp, cp)
    found = st.thresholds(lf, rotor, (0.2, 8.0))
    assert found, "expected at least one threshold"
    for th in found:
        if th.whirl != "forward":
            continue
        lam, gam = eig.modal_threshold(lf, rotor, (th.compressibility * 0.97, th.compressibility * 1.03),
                                      th.gamma)
        assert lam == pytest.approx(th.compressibility, rel=1e-7)
        assert gam == pytest.approx(th.gamma, rel=1e-7)


def _modal_growth(lf, rotor, lam, gamma_guess):
    g = gamma_guess
    for _ in range(200):
        K, C = film.dynamic_coefficients(lf.params, lam, lf.eccentricity(lam), g)
        w, v = np.linalg.eig(st.state_matrix(K, C, lam, rotor))
        fw = [w[k] for k in range(8) if w[k].imag > 0 and st.mode_shape(v[:4, k], rotor.mass_ratio).whirl == "forward"]
        s = min(fw, key=lambda z: abs(z.imag - g))
        if abs(s.imag - g) < 1e-13:
            break
        g = s.imag
    return s.real


def test_onset_and_cessation_match_the_eigenvalues(design_film):
    # K̄p = 1, C̄p = 1 at P̄s = 5: the lower boundary folds, giving an onset and a cessation (section 3.4.3)
    rotor = st.SupportedRotor(Q, 0.1, 1.0, 1.0)
    found = [t for t in st.thresholds(design_film, rotor, (0.2, 8.0)) if t.whirl == "forward"]
    assert {t.kind for t in found} >= {"onset"}
    for t in found:
        below = _modal_growth(design_film, rotor, t.compressibility * 0.995, t.gamma)
        above = _modal_growth(design_film, rotor, t.compressibility * 1.005, t.gamma)
        if t.kind == "onset":
            assert below < 0 < above
        else:
            assert above < 0 < below


def test_printout_brackets_reference_theory(design_film):
    # Fig. 3.3.1: thresholds between Λ = 0.95 and 1.00 (K̄p = 10) and 1.10 and 1.20 (K̄p = 4), C̄p = 10.
    t10 = [t for t in st.thresholds(design_film, st.SupportedRotor(Q, 0.1, 10.0, 10.0), (0.5, 2.0))
           if t.kind == "onset"][0]
    assert 0.95 < t10.compressibility < 1.00 and t10.mode == "rotor"
    t4 = [t for t in st.thresholds(design_film, st.SupportedRotor(Q, 0.1, 4.0, 10.0), (0.5, 2.0))
          if t.kind == "onset"][0]
    # the honest gap: the clean theory puts it beyond the printout's bracket (notes §9), by about 0.1-0.2 in Λ
    assert 1.2 < t4.compressibility < 1.45


def test_stiff_support_tends_to_rigid(design_film):
    rigid = st.thresholds(design_film, st.SupportedRotor(Q, 0.1, math.inf, 0.0), (0.3, 3.0))
    stiff = st.thresholds(design_film, st.SupportedRotor(Q, 0.1, 1e7, 0.0), (0.3, 3.0))
    r0 = [t for t in rigid if t.whirl == "forward"][0]
    s0 = [t for t in stiff if t.whirl == "forward"][0]
    assert s0.compressibility == pytest.approx(r0.compressibility, rel=1e-5)
    assert s0.gamma == pytest.approx(r0.gamma, rel=1e-5)


def test_unloaded_self_acting_bearing_is_unstable_at_any_speed():
    # notes §11.5 / Appendix II §9: the forward channel of a concentric self-acting film loses its shear
    # term at γ = 1/2, where its eigen-impedance vanishes: neutral only for zero mass, unstable otherwise
    hydro = film.FilmParameters(supply_pressure=1.0, length_to_diameter=1.0, feeding_parameter=0.0)
    lf = st.LoadedFilm(hydro, eps0=1e-6)
    for lam in (0.5, 2.0, 8.0):
        z = st.mode_impedances(lf.impedance(lam, np.array([0.45, 0.5, 0.55])))[:, 0]
        assert abs(z[1]) < 1e-6 * abs(z[0])
        assert z[0].imag < 0 < z[2].imag          # effective damping changes sign at half speed
    rotor = st.SupportedRotor(Q, 0.1, math.inf, 0.0)
    assert not [t for t in st.thresholds(lf, rotor, (0.05, 10.0)) if t.whirl == "forward"]
    assert _modal_growth(lf, st.SupportedRotor(Q, 0.1, 1e6, 0.0), 1.0, 0.45) > 0


def test_loaded_self_acting_bearing_whirls_below_half_speed():
    # at W̄ = 0.2 the onset comes at large ε0, with a whirl ratio above 2 (γ below one half)
    hydro = film.FilmParameters(supply_pressure=1.0, length_to_diameter=1.0, feeding_parameter=0.0)
    lf = st.LoadedFilm(hydro, load=0.2)
    found = [t for t in st.thresholds(lf, st.SupportedRotor(Q, 0.1, math.inf, 0.0), (0.1, 20.0))
             if t.whirl == "forward" and t.kind == "onset"]
    assert len(found) == 1 and 0.3 < found[0].gamma < 0.5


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


def test_synchronous_whirl_rigid_equals_film_stiffness(design_film):
    r = st.SupportedRotor(Q, 0.1, math.inf, 0.0)
    sw = st.synchronous_whirl_speeds(design_film, r)
    lam = sw["lower"]
    Z = design_film.impedance(lam, 1.0)
    kf = float(np.real(Z[0, 0] + Z[1, 1]) / 2)
    assert lam**2 * Q / 72 == pytest.approx(kf, rel=1e-9)
    assert sw["upper"] is None


def test_thesis_procedure_reports_printout_columns():
    rows = printout.thesis_procedure(DESIGN, st.SupportedRotor(Q, 0.1, 10.0, 10.0), [0.6, 1.0], [0.136, 0.135])
    assert rows[0].error < 0 < rows[1].error          # stable at 0.60, unstable at 1.00, as printed
    assert rows[0].gamma > rows[1].gamma               # γΛ roughly constant along the root


@pytest.mark.parametrize("kw, name", [
    (dict(rotor_mass=-1, mass_ratio=0.1, support_stiffness=1, support_damping=1), "rotor_mass"),
    (dict(rotor_mass=500, mass_ratio=-0.1, support_stiffness=1, support_damping=1), "mass_ratio"),
    (dict(rotor_mass=500, mass_ratio=0.1, support_stiffness=-1, support_damping=1), "support_stiffness"),
    (dict(rotor_mass=500, mass_ratio=0.1, support_stiffness=1, support_damping=float("nan")), "support_damping"),
])
def test_bad_rotor_input(kw, name):
    with pytest.raises(ValueError, match=name):
        st.SupportedRotor(**kw)


def test_bad_ranges(design_film):
    r = st.SupportedRotor(Q, 0.1, 1.0, 1.0)
    with pytest.raises(ValueError, match="lambda_range"):
        st.thresholds(design_film, r, (2.0, 1.0))
    with pytest.raises(ValueError, match="lambda_range"):
        st.thresholds(design_film, r, (0.0, 1.0))
    with pytest.raises(ValueError, match="exactly one"):
        st.LoadedFilm(DESIGN)


_cli = cli


def test_cli_threshold_json_matches_library(design_film):
    import json
    r = _cli("threshold", "--kp", "10", "--cp", "10", "--lambda-range", "0.5", "2", "--json")
    assert r.returncode == 0, r.stderr
    out = json.loads(r.stdout)
    lib = st.thresholds(design_film, st.SupportedRotor(Q, 0.1, 10.0, 10.0), (0.5, 2.0))
    assert [t["lambda"] for t in out["thresholds"]] == pytest.approx([t.compressibility for t in lib], rel=1e-9)
    assert out["thresholds"][0]["mode"] == "rotor/lower"
    r = _cli("threshold", "--kp", "inf", "--cp", "0", "--json")
    assert r.returncode == 0 and json.loads(r.stdout)["kp"] == "inf"


@pytest.mark.parametrize("args, name", [
    (("threshold", "--kp", "-1"), "--kp"),
    (("threshold", "--cp", "-2"), "--cp"),
    (("threshold", "--Q", "0"), "--Q"),
    (("threshold", "--mass-ratio", "-0.1"), "--mass-ratio"),
    (("threshold", "--lambda-range", "2", "1"), "--lambda-range"),
    (("map", "--kp-range", "5", "5"), "--kp-range"),
    (("threshold", "--ps", "0.5"), "--ps"),
])
def test_cli_bad_input_exit_2(args, name):
    r = _cli(*args)
    assert r.returncode == 2 and name in r.stderr and "Traceback" not in r.stderr


def test_cli_map_writes_csv(tmp_path):
    import csv
    out = tmp_path / "map.csv"
    r = _cli("map", "--cp", "10", "--kp-range", "1", "30", "--lambda-range", "0.3", "5", "--out", str(out))
    assert r.returncode == 0, r.stderr
    rows = list(csv.DictReader(out.open()))
    assert len(rows) > 20 and {"kp", "lambda", "gamma", "kind", "segment"} <= set(rows[0])
    kinds = {row["kind"] for row in rows}
    assert kinds == {"onset", "cessation"}   # the fold at C̄p = 10
