"""The whirl system of the 1969 paper: its polynomial against the determinant of its matrix, and its limits."""
from __future__ import annotations

import numpy as np
import pytest

from gbcore.theory import ausman as a
from gbcore.thesis import appendix2 as a2

F0 = a2.PAPER_LOAD_PARAMETER


# --------------------------------------------------------------------------- polynomial and roots (§9, §13.5-8)

def _flex(k=5.0, c=1.0):
    return a.WhirlSystem("translatory", F0, a2.PAPER_CYLINDRICAL_PARAMETER, 0.1, stiffness=k, damping=c)


def test_polynomial_degree_leading_and_constant_terms():
    s = _flex(k=5.0, c=1.0)
    H = 1.7
    c = a.characteristic_polynomial(s, H)
    G = a.perturbation_coefficients(F0, H)
    Om = 0.454 * H**2
    assert len(c) == 11
    assert c[0] == pytest.approx((2 * Om * H) ** 2 * (0.1 * Om) ** 2, rel=1e-12)
    assert c[-1] == pytest.approx((G.G1 * G.G6 - G.G2 * G.G5) * 25.0, rel=1e-12)
    assert len(a.characteristic_polynomial(s.with_(stiffness=None), H)) == 7


def test_polynomial_equals_determinant_of_matrix():
    s = a2.fig4_system(stiffness=0.05, damping=0.01, inertia_parameter=0.09, gyroscopic_ratio=0.4)
    H, sig = 2.3, 0.17 + 0.61j
    assert np.polyval(a.characteristic_polynomial(s, H), sig) == pytest.approx(
        np.linalg.det(a.polynomial_matrix(s, H, sig)), rel=1e-11)


def test_conical_without_gyro_is_translatory_equivalent():
    c = a2.fig4_system(stiffness=0.04, damping=0.006, inertia_parameter=0.08)
    t = a.WhirlSystem("translatory", F0, 12 * 0.08, 0.1, stiffness=12 * 0.04, damping=12 * 0.006)
    assert np.allclose(np.sort_complex(a.roots(c, 1.9)), np.sort_complex(a.roots(t, 1.9)), rtol=1e-12)
    # and the gyroscopic term does change them
    g = c.with_(gyroscopic_ratio=0.5)
    assert not np.allclose(np.sort_complex(a.roots(g, 1.9)), np.sort_complex(a.roots(c, 1.9)))


def test_speed_scaling_damping_enters_as_cH():
    s = _flex(k=2.0, c=3.0)
    H = 2.5
    P = a.polynomial_matrix(s, H, 0.4j)
    S = 0.1 * 0.454 * H**2 * (0.4j) ** 2 + 3.0 * H * 0.4j + 2.0
    assert P[2, 2] == pytest.approx(S) and P[3, 3] == pytest.approx(S)
