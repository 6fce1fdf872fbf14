"""Thresholds on a speed line, checked against the eigenvalues of the time-domain system and their limits."""
import math

import numpy as np
import pytest

from gbcore.theory import film, stability as st
from gbcore.verify import eigenvalues as eig

DESIGN = film.FilmParameters(supply_pressure=5.0, length_to_diameter=1.0, feeding_parameter=1.0,
                             line_feed_factor=1.5)
Q = 524.9


@pytest.fixture(scope="module")
def design_film():
    return st.LoadedFilm(DESIGN, load=0.2)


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


def test_bad_ranges(design_film):
    r = st.SupportedRotor(Q, 0.1, 1.0, 1.0)
    with pytest.raises(ValueError, match="lambda_range"):
        st.thresholds(design_film, r, (2.0, 1.0))
    with pytest.raises(ValueError, match="lambda_range"):
        st.thresholds(design_film, r, (0.0, 1.0))
    with pytest.raises(ValueError, match="exactly one"):
        st.LoadedFilm(DESIGN)
