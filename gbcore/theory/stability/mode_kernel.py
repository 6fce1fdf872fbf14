"""The mode functions of eq. 3.2.4 at one point, in plain Python complex arithmetic.

The same arithmetic as :func:`gbcore.theory.stability.mode_impedances` and
:func:`gbcore.theory.stability.mode_functions` (the numpy reference, which the
tests hold it to within round-off), without numpy's per-call overhead: the
threshold polish and the boundary tracer's corrector evaluate them a few points
at a time, thousands of times.  On whole grids the numpy form is used, with the
film's eigen-impedances computed once per grid
(:attr:`gbcore.theory.stability.ImpedanceGrid.eigen_impedances`).

Examples
--------
>>> import numpy as np
>>> from gbcore.theory.stability import SupportedRotor, mode_functions
>>> from gbcore.theory.stability.mode_kernel import mode_function_point
>>> rotor = SupportedRotor(524.9, 0.1, 10.0, 10.0)
>>> # a film impedance Z̄ = K̄ + jγC̄
>>> Z = np.array([[2.0 + 1.0j, 0.5], [-0.5, 2.0 + 1.0j]])
>>> # the same number as numpy's path
>>> f = mode_function_point(Z, 1.0, 0.5, rotor, 0)
>>> same = np.isclose(f, mode_functions(Z, 1.0, 0.5, rotor)[0], rtol=1e-12)
>>> round(f.real, 6), round(f.imag, 6), bool(same)
(-0.046666, 0.089985, True)
"""
from __future__ import annotations

import math


def mode_function_point(Z, compressibility: float, gamma: float, rotor, k: int, normalise: bool = True) -> complex:
    """:math:`h_k` at one point (pure Python complex arithmetic: the boundary tracer's corrector calls it thousands of
    times, where numpy's per-call overhead would dominate)."""
    (a, b), (c, d) = Z.tolist()
    half = (a + d) / 2.0
    root = ((a - d) / 2.0) ** 2 + b * c
    root = complex(root) ** 0.5 if root != 0 else 0j
    z1, z2 = half + root, half - root
    if abs(b) >= abs(c):
        v1 = (z1 - a) / b if b != 0 else complex(math.nan, math.nan)
    else:
        den = z1 - d
        v1 = c / den if den != 0 else complex(math.nan, math.nan)
    z = (z1 if v1.imag < 0 else z2) if k == 0 else (z2 if v1.imag < 0 else z1)
    M = gamma * gamma * compressibility * compressibility * rotor.rotor_mass / 72.0
    if math.isinf(rotor.support_stiffness):
        h = z - M
        return h / (abs(z) + M) if normalise else h
    S = complex(rotor.support_stiffness - rotor.mass_ratio * M, gamma * compressibility * rotor.support_damping / 12.0)
    h = (S - M) * z - S * M
    return h / ((abs(S) + M) * (abs(z) + M)) if normalise else h
