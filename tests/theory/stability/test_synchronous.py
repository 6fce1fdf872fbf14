"""Synchronous whirl: on a rigid support its speed is where the rotor's inertia equals the film stiffness."""
import math

import numpy as np
import pytest

from gbcore.theory import stability as st
from tests.theory.stability.test_thresholds import Q, design_film


def test_synchronous_whirl_rigid_equals_film_stiffness(design_film):
    r = st.SupportedRotor(Q, 0.1, math.inf, 0.0)
    sw = st.synchronous_whirl_speeds(design_film, r)
    lam = sw["lower"]
    Z = design_film.impedance(lam, 1.0)
    kf = float(np.real(Z[0, 0] + Z[1, 1]) / 2)
    assert lam**2 * Q / 72 == pytest.approx(kf, rel=1e-9)
    assert sw["upper"] is None
