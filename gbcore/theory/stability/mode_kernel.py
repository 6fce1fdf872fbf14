"""The mode functions of eq. 3.2.4, compiled (numba): one pass over flat arrays of (Z̄, Λ, γ).

The same arithmetic as :func:`gbcore.theory.stability.mode_impedances`
and :func:`gbcore.theory.stability.mode_functions` (the numpy reference,
which the tests hold it to within round-off), without numpy's per-call overhead:
the threshold search and the boundary tracer evaluate them at a few points at a
time, thousands of times.
"""
from __future__ import annotations

import math
from functools import lru_cache

import numpy as np


def _mode_functions(zxx, zxy, zyx, zyy, lam, gam, q, mb, kp, cp, rigid, normalise, out):
    """h_k (n, 2) of flat arrays: forward first, backward second."""
    n = zxx.shape[0]
    for p in range(n):
        a, b, c, d = zxx[p], zxy[p], zyx[p], zyy[p]
        half = (a + d) / 2.0
        disc = ((a - d) / 2.0) ** 2 + b * c
        root = np.sqrt(disc + 0j)
        z1 = half + root
        z2 = half - root
        if abs(b) >= abs(c):
            v1 = (z1 - a) / b if b != 0 else complex(math.nan, math.nan)
        else:
            den = z1 - d
            v1 = c / den if den != 0 else complex(math.nan, math.nan)
        if v1.imag < 0:
            zf, zb = z1, z2
        else:
            zf, zb = z2, z1
        M = gam[p] * gam[p] * lam[p] * lam[p] * q / 72.0
        if rigid:
            hf = zf - M
            hb = zb - M
            if normalise:
                hf = hf / (abs(zf) + M)
                hb = hb / (abs(zb) + M)
        else:
            S = complex(kp - mb * M, gam[p] * lam[p] * cp / 12.0)
            hf = (S - M) * zf - S * M
            hb = (S - M) * zb - S * M
            if normalise:
                sc = abs(S) + M
                hf = hf / (sc * (abs(zf) + M))
                hb = hb / (sc * (abs(zb) + M))
        out[p, 0] = hf
        out[p, 1] = hb


@lru_cache(maxsize=1)
def _compiled():
    """The numba-compiled :func:`_mode_functions`; numba is imported on first use, not with gbcore."""
    from numba import njit

    return njit(cache=True)(_mode_functions)


def mode_functions_compiled(Z, compressibility, gamma, rotor, normalise: bool = True) -> np.ndarray:
    """h_k, shape (..., 2), of broadcast (Z̄ (..., 2, 2), Λ, γ): the compiled twin of the numpy reference."""
    Z = np.asarray(Z, dtype=complex)
    shape = np.broadcast_shapes(Z.shape[:-2], np.shape(compressibility), np.shape(gamma))
    Zb = np.broadcast_to(Z, shape + (2, 2)).reshape(-1, 2, 2)
    lam = np.ascontiguousarray(np.broadcast_to(np.asarray(compressibility, float), shape)).reshape(-1)
    gam = np.ascontiguousarray(np.broadcast_to(np.asarray(gamma, float), shape)).reshape(-1)
    out = np.empty((lam.size, 2), dtype=complex)
    rigid = math.isinf(rotor.support_stiffness)
    _compiled()(np.ascontiguousarray(Zb[:, 0, 0]), np.ascontiguousarray(Zb[:, 0, 1]),
                    np.ascontiguousarray(Zb[:, 1, 0]), np.ascontiguousarray(Zb[:, 1, 1]), lam, gam,
                    float(rotor.rotor_mass), float(rotor.mass_ratio), 0.0 if rigid else float(rotor.support_stiffness),
                    float(rotor.support_damping), rigid, bool(normalise), out)
    return out.reshape(shape + (2,))


def mode_function_point(Z, compressibility: float, gamma: float, rotor, k: int, normalise: bool = True) -> complex:
    """h_k at one point (pure Python complex arithmetic: the boundary tracer's corrector calls it thousands of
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
