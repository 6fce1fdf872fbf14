"""The system of eqs 3.2.1-3.2.4: identities of the 4-dof determinant, its mode functions and bad rotor input."""
import math

import numpy as np
import pytest

from gbcore.theory import stability as st
from tests.theory.stability.test_thresholds import Q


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


@pytest.mark.parametrize("kw, name", [
    (dict(rotor_mass=-1, mass_ratio=0.1, support_stiffness=1, support_damping=1), "rotor_mass"),
    (dict(rotor_mass=500, mass_ratio=-0.1, support_stiffness=1, support_damping=1), "mass_ratio"),
    (dict(rotor_mass=500, mass_ratio=0.1, support_stiffness=-1, support_damping=1), "support_stiffness"),
    (dict(rotor_mass=500, mass_ratio=0.1, support_stiffness=1, support_damping=float("nan")), "support_damping"),
])
def test_bad_rotor_input(kw, name):
    with pytest.raises(ValueError, match=name):
        st.SupportedRotor(**kw)
