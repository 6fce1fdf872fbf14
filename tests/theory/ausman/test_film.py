"""The long-bearing film of the 1969 paper (Appendix II): forces, locus and impedance against quadrature, limits and finite differences."""
from __future__ import annotations

import numpy as np
import pytest

from gbcore.theory import ausman as a
from tests.theory.ausman.test_system import F0


# --------------------------------------------------------------------------- film force (notes §3, §13.1)

@pytest.mark.parametrize("ex,ey,A,B", [(0.3, 0.2, 0.1, -0.05), (-0.6, 0.5, -0.3, 0.2),
                                       (0.05, -0.01, 0.02, 0.03), (0.9, 0.1, -0.5, -0.4)])
def test_force_formulas_equal_direct_quadrature(ex, ey, A, B):
    paper = np.array(a.film_force(ex, ey, A, B))
    regular = np.array(a.film_force(ex, ey, A, B, form="regular"))
    quad = np.array(a.film_force_quadrature(ex, ey, A, B, n=4096))
    assert np.allclose(paper, quad, rtol=1e-11, atol=1e-12)
    assert np.allclose(regular, paper, rtol=1e-12, atol=1e-14)


def test_regular_form_at_zero_eccentricity_is_classical():
    # ψ = 1 + A cos θ + B sin θ with h = 1: W = −(A, B)/2
    wx, wy = a.film_force(0.0, 0.0, 0.3, -0.2, form="regular")
    assert wx == pytest.approx(-0.15) and wy == pytest.approx(0.1)


def test_film_force_rejects_eccentricity_one():
    with pytest.raises(ValueError, match="eccentricity"):
        a.film_force(0.8, 0.6, 0.0, 0.0)


# --------------------------------------------------------------------------- steady locus (notes §6, §13.2)

def test_closed_form_locus_solves_equations_25_26():
    H = np.array([0.3, 0.7, 1.0, 3.0, 10.0, 50.0])
    s = a.journal_position(F0, H)
    wx, wy = a.film_force(s.eps_x, s.eps_y, s.A0, s.B0)
    assert np.allclose(-wx, F0, rtol=1e-12) and np.allclose(wy, 0.0, atol=1e-13)
    E = np.sqrt(1 - s.eccentricity**2)
    assert np.allclose(np.tan(s.attitude), E / H, rtol=1e-12)
    # (21)-(22)
    assert np.allclose(s.eps_x, -s.A0 - H * s.B0) and np.allclose(s.eps_y, -s.B0 + H * s.A0)


def test_locus_limits():
    # small ε: F0 = ½ ε H/√(1+H²), tan φ = 1/H
    s = a.journal_position(1e-7, 2.0)
    assert s.eccentricity == pytest.approx(2e-7 * np.sqrt(5) / 2.0, rel=1e-6)
    assert np.tan(s.attitude) == pytest.approx(0.5, rel=1e-6)
    # H → ∞: φ → 0, ε/(E(1+E)) → F0
    s = a.journal_position(F0, 1e5)
    E = np.sqrt(1 - s.eccentricity**2)
    assert s.attitude < 1e-4 and s.eccentricity / (E * (1 + E)) == pytest.approx(F0, rel=1e-6)
    # H → 0: ε → 1
    assert a.journal_position(F0, 1e-4).eccentricity > 0.999


# --------------------------------------------------------------------------- linear film (§7, §13.3-4, §13.7)

@pytest.mark.parametrize("ex,ey,H", [(0.4, 0.35, 1.3), (0.7, -0.2, 0.4), (0.1, 0.6, 8.0)])
def test_closed_form_partials_equal_finite_differences(ex, ey, H):
    A0 = (-ex + H * ey) / (1 + H**2)
    B0 = -(H * ex + ey) / (1 + H**2)
    d = a.film_partials(ex, ey, H)
    h = 1e-6

    def W(*v):
        return np.array(a.film_force(*v))

    fd = {"ex": (W(ex + h, ey, A0, B0) - W(ex - h, ey, A0, B0)) / (2 * h),
          "ey": (W(ex, ey + h, A0, B0) - W(ex, ey - h, A0, B0)) / (2 * h),
          "A": (W(ex, ey, A0 + h, B0) - W(ex, ey, A0 - h, B0)) / (2 * h),
          "B": (W(ex, ey, A0, B0 + h) - W(ex, ey, A0, B0 - h)) / (2 * h)}
    for var, (dx, dy) in fd.items():
        assert d["x" + var] == pytest.approx(dx, rel=1e-7, abs=1e-9)
        assert d["y" + var] == pytest.approx(dy, rel=1e-7, abs=1e-9)
    # the symmetry that leaves seven G's (any point, quasi-static A0, B0)
    assert d["xey"] == pytest.approx(d["yex"], rel=1e-14)
    assert fd["ey"][0] == pytest.approx(fd["ex"][1], rel=1e-6)


def test_small_eccentricity_impedance_is_classical_first_order_theory():
    H, sig = 1.5, 0.3 + 0.45j
    z = a.small_eccentricity_impedance(H, sig)
    errs = []
    for f in (1e-3, 1e-6):
        Z = a.dynamic_impedance(f, H, sig)
        errs.append(abs(Z[0, 0] + 1j * Z[1, 0] - z))
        assert abs(Z[0, 0] - Z[1, 1]) < 10 * f and abs(Z[0, 1] + Z[1, 0]) < 10 * f
    assert errs[1] < 1e-10 and errs[1] < 1e-2 * errs[0]   # O(ε) convergence, round-off at ε → 0
    assert abs(a.small_eccentricity_impedance(H, 0.5j)) < 1e-15   # neutral at half speed
