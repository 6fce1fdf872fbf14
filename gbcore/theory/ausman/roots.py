"""Roots of the Appendix II characteristic polynomial: companion matrix, state space, or Bairstow as the paper did.

Examples
--------
>>> from gbcore.theory.ausman.roots import bairstow
>>> # x² - 3x + 2
>>> sorted(round(float(r.real), 6) for r in bairstow([1.0, -3.0, 2.0]))
[1.0, 2.0]
"""
from __future__ import annotations

import math

import numpy as np


from .system import WhirlSystem, characteristic_polynomial, state_matrix

def _companion_roots(coeffs: np.ndarray) -> np.ndarray:
    """Roots of batched polynomials (descending coefficients) as eigenvalues of companion matrices.

    The batched equivalent of :func:`numpy.roots`: the same companion matrix, the same LAPACK
    eigenvalue solver (with balancing).
    """
    c = np.atleast_2d(coeffs)
    if np.any(c[:, 0] == 0) or not np.all(np.isfinite(c)):
        raise ValueError("characteristic polynomial has a zero leading coefficient or non-finite "
                         "coefficients; cannot form its companion matrix")
    n = c.shape[1] - 1
    comp = np.zeros((c.shape[0], n, n))
    comp[:, 0, :] = -c[:, 1:] / c[:, :1]
    comp[:, np.arange(1, n), np.arange(n - 1)] = 1.0
    return np.linalg.eigvals(comp)


def bairstow(coeffs, tol: float = 1e-14, max_iter: int = 500, max_restarts: int = 60,
             polish: bool = True) -> np.ndarray:
    """Roots of a real polynomial by Bairstow's method, as the paper's program did.

    Quadratic factors x² − r x − s are extracted by Newton iteration on the remainder of the
    double synthetic division, with deflation; each converged quadratic is solved exactly.  A
    failed start is restarted from a deterministic sequence of initial guesses, and the
    roots are finally polished by Newton on the undeflated polynomial.

    Parameters
    ----------
    coeffs : array_like
        Real coefficients in descending powers (numpy order), leading coefficient non-zero.

    Raises
    ------
    ValueError
        If a quadratic factor does not converge after ``max_restarts`` starts (the degree left
        and the last residual are named).

    Examples
    --------
    The cube roots of unity, x³ − 1 = 0:

    >>> import numpy as np
    >>> from gbcore.theory.ausman.roots import bairstow
    >>> np.round(bairstow([1.0, 0.0, 0.0, -1.0]), 4)
    array([-0.5+0.866j, -0.5-0.866j,  1. +0.j   ])
    """
    a = np.asarray(coeffs, dtype=float)
    if a.ndim != 1 or a.size < 2 or a[0] == 0 or not np.all(np.isfinite(a)):
        raise ValueError("bairstow needs finite real coefficients with a non-zero leading one")
    orig = a / a[0]
    a = orig.copy()
    out: list[complex] = []
    rng_guesses = [(0.0, 0.0)] + [(math.cos(1.3 * k) * (1 + 0.1 * k), math.sin(0.7 * k) * (1 + 0.1 * k))
                                  for k in range(1, max_restarts)]
    while a.size - 1 > 2:
        n = a.size - 1
        done = False
        scale = max(abs(a[-1]) ** (1.0 / n), 1e-300)
        last = np.inf
        for r0, s0 in rng_guesses:
            r, s = r0 * scale, s0 * scale**2
            for _ in range(max_iter):
                b = np.zeros(n + 1)
                cc = np.zeros(n + 1)
                b[0] = a[0]
                b[1] = a[1] + r * b[0]
                for i in range(2, n + 1):
                    b[i] = a[i] + r * b[i - 1] + s * b[i - 2]
                cc[0] = b[0]
                cc[1] = b[1] + r * cc[0]
                for i in range(2, n):
                    cc[i] = b[i] + r * cc[i - 1] + s * cc[i - 2]
                det = cc[n - 2] ** 2 - cc[n - 1] * cc[n - 3]
                if det == 0 or not np.isfinite(det):
                    break
                dr = (-b[n - 1] * cc[n - 2] + b[n] * cc[n - 3]) / det
                ds = (-b[n] * cc[n - 2] + b[n - 1] * cc[n - 1]) / det
                r += dr
                s += ds
                last = abs(dr) + abs(ds)
                if last <= tol * (abs(r) + abs(s) + 1e-300):
                    done = True
                    break
            if done:
                break
        if not done:
            raise ValueError(f"bairstow did not converge: quadratic factor of the degree-{n} "
                             f"deflated polynomial, last step {last:.3g}, after {len(rng_guesses)} starts")
        out.extend(np.roots([1.0, -r, -s]).astype(complex))
        a = b[:n - 1].copy()
    if a.size - 1 >= 1:
        out.extend(np.roots(a).astype(complex))
    res = np.array(out, dtype=complex)
    if polish:
        d = np.polyder(orig)
        for _ in range(3):
            den = np.polyval(d, res)
            step = np.where(den != 0, np.polyval(orig, res) / np.where(den != 0, den, 1), 0)
            res = res - step
    return res


_ROOT_METHODS = ("companion", "state_space", "bairstow")


def roots(system: WhirlSystem, compressibility, method: str = "companion") -> np.ndarray:
    """Roots σ = λ/ω of the characteristic equation; Re σ > 0 is unstable, Im σ the whirl ratio.

    Parameters
    ----------
    system : WhirlSystem
    compressibility : float or array
        H (> 0).
    method : {"companion", "state_space", "bairstow"}
        ``"companion"`` (default): companion-matrix eigenvalues of the expanded determinant
        (:func:`numpy.roots`, batched); ``"state_space"``: eigenvalues of :func:`state_matrix`;
        ``"bairstow"``: the paper's method (:func:`bairstow`, one H at a time).

    Returns
    -------
    ndarray (complex), shape (degree,) or (nH, degree).  Dimensionless.

    Examples
    --------
    A rigidly supported bearing at H = 1: every root is damped (stable), and the least damped
    one whirls at about half the rotor speed; the three methods agree:

    >>> from gbcore.theory.ausman.system import WhirlSystem
    >>> from gbcore.theory.ausman.roots import roots
    >>> s = WhirlSystem("translatory", load_parameter=0.2, inertia_parameter=0.1)
    >>> r = roots(s, 1.0)
    >>> r.shape, round(float(r.real.max()), 4), round(float(abs(r[r.real.argmax()].imag)), 4)
    ((6,), -0.0451, 0.5034)
    >>> [round(float(roots(s, 1.0, method=m).real.max()), 4) for m in ("state_space", "bairstow")]
    [-0.0451, -0.0451]
    """
    scalar = np.ndim(compressibility) == 0
    if method == "companion":
        r = _companion_roots(characteristic_polynomial(system, np.atleast_1d(compressibility)))
    elif method == "state_space":
        r = np.linalg.eigvals(state_matrix(system, np.atleast_1d(compressibility)))
    elif method == "bairstow":
        c = characteristic_polynomial(system, np.atleast_1d(compressibility))
        r = np.array([bairstow(ci) for ci in c])
    else:
        raise ValueError(f"method must be one of {_ROOT_METHODS}; got {method!r}")
    return r[0] if scalar else r
