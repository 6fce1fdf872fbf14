"""The pure-Python mode functions, and the grid shortcut, against the numpy reference of eq. 3.2.4."""
import math

import numpy as np
import pytest

from gbcore.theory import stability as st
from gbcore.theory.stability.mode_kernel import mode_function_point
from gbcore.thesis.cases import design_groups

ROTORS = [st.SupportedRotor(524.9, 0.1, 3.0, 1.0), st.SupportedRotor(524.9, 0.1, math.inf, 0.0),
          st.SupportedRotor(524.9, 0.0, 0.3, 0.0), st.SupportedRotor(1920.0, 0.385, 2.8, 156.0)]


@pytest.fixture(scope="module")
def film_points():
    rng = np.random.default_rng(7)
    lam, gam = rng.uniform(0.05, 12.0, (30, 20)), rng.uniform(0.0, 2.0, (30, 20))
    lf = design_groups(5.0).loaded_film()
    return lf, lam, gam, lf.impedance(lam, gam)


@pytest.mark.parametrize("rotor", ROTORS, ids=["flexible", "rigid", "massless sleeve", "rig on Viton"])
@pytest.mark.parametrize("normalise", [True, False])
def test_point_form_equals_the_reference(film_points, rotor, normalise):
    lf, lam, gam, Z = film_points
    ref = st.mode_functions(Z, lam, gam, rotor, normalise=normalise)
    for idx in [(0, 0), (7, 3), (29, 19)]:
        for k in (0, 1):
            p = mode_function_point(Z[idx], lam[idx], gam[idx], rotor, k, normalise)
            assert abs(p - ref[idx][k]) <= 1e-12 * abs(ref[idx][k])


def test_point_impedance_is_the_array_impedance(film_points):
    lf, lam, gam, Z = film_points
    for idx in [(0, 0), (12, 5), (29, 19)]:
        assert np.array_equal(lf.impedance_at(lam[idx], gam[idx]), lf.impedance(lam[idx], gam[idx]))
    # a few points at once (the five of a finite-difference Jacobian), as the array call computes them
    assert np.array_equal(lf.impedance_at(lam[3, :5], gam[3, :5]), lf.impedance(lam[3, :5], gam[3, :5]))
    with pytest.raises(ValueError, match="compressibility"):
        lf.impedance_at(-1.0, 0.5)
    with pytest.raises(ValueError, match="compressibility"):
        lf.impedance_at(np.array([1.0, np.nan]), np.array([0.5, 0.5]))


@pytest.mark.parametrize("rotor", ROTORS, ids=["flexible", "rigid", "massless sleeve", "rig on Viton"])
def test_mode_functions_from_a_grids_eigen_impedances_are_the_same_numbers(film_points, rotor):
    grid = st.ImpedanceGrid.build(film_points[0], (0.1, 10.0), (0.02, 1.5))
    L, G = np.meshgrid(grid.compressibility, grid.gamma, indexing="ij")
    with np.errstate(invalid="ignore"):           # NaN where the film cannot carry the load
        ref = st.mode_functions(grid.impedance, L, G, rotor)
    assert np.array_equal(st.mode_functions_of_eigen_impedances(grid.eigen_impedances, L, G, rotor), ref,
                          equal_nan=True)
