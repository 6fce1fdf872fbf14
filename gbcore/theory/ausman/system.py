"""The rotor–sleeve–support system of Appendix II: translatory and conical whirl, eqs (27)-(48).

A :class:`WhirlSystem` holds the paper's groups (fixed as H varies); its
4×4 polynomial matrix in σ, the 10th-order (6th for a rigid support)
characteristic polynomial and the equivalent first-order state matrix.

Examples
--------
>>> from gbcore.theory.ausman.system import WhirlSystem, characteristic_polynomial
>>> # a rigid support
>>> s = WhirlSystem("translatory", load_parameter=0.2, inertia_parameter=0.1)
>>> characteristic_polynomial(s, compressibility=1.0).shape
(7,)
"""
from __future__ import annotations

import functools
from dataclasses import dataclass, replace

import numpy as np

from ..checks import check_number
from .film import _coefficients_cached, _h_array

# --------------------------------------------------------------------------- the rotor-bearing system

_MODES = ("translatory", "conical")
#: the largest value of any group of the paper accepted (beyond it the polynomial overflows floating point)
MAX_GROUP = 1.0e6
_GYRO_SIGNS = ("physical", "reversed")


@dataclass(frozen=True)
class WhirlSystem:
    """One bearing system of the paper, in its dimensionless groups (held fixed as H varies).

    Parameters
    ----------
    mode : {"translatory", "conical"}
        Translatory (cylindrical) whirl, eqs (1)-(4) and (27)-(30), or conical whirl,
        eqs (5)-(8) and (45)-(48).
    load_parameter : float
        F₀ = :math:`m_R` g/(π D L :math:`p_a`) > 0; fixes the steady locus for both modes.
    inertia_parameter : float
        Translatory: Ω/H² with Ω = :math:`m_R` ω² C/(π D L :math:`p_a`) (OCR "Si/H2").
        Conical: Y/H² with Y = :math:`I_R` ω² C/(π D L³ :math:`p_a`).  > 0.
    mass_ratio : float
        Translatory: m' = :math:`m_B/m_R`.  Conical: the inertia ratio I' = :math:`I_B/I_R`.  > 0, required for a
        flexible support; ignored (and may be None) when ``stiffness`` is None.
    stiffness : float or None
        Translatory: k' = k C/(π D L :math:`p_a`).  Conical: τ' = τ C/(π D L³ :math:`p_a`).  ≥ 0;
        ``None`` is the rigid support (the polynomial drops from order 10 to 6).
    damping : float
        Translatory: c' = c/(12 π μ L (R/C)³).  Conical: ν' = ν/(12 π μ L³ (R/C)³).  ≥ 0.
    gyroscopic_ratio : float
        γ = :math:`I_P/I_R` (conical only; the paper neglects it except in Fig. 8).  ≥ 0.
    gyroscopic_sign : {"physical", "reversed"}
        ``"physical"`` (default): spin +ω ẑ, the sense of the film's rotation, as in (5)-(6) of the
        reconstruction; it stiffens forward precession.  ``"reversed"``: the opposite coupling sign,
        the one that reproduces the paper's "destabilising" statement about Fig. 8.
        Not physical for this film; a named option for the comparison only.

    Examples
    --------
    A flexible support raises the order of the polynomial from 6 to 10; the conical problem maps
    onto the translatory one with its groups multiplied by 12:

    >>> from gbcore.theory.ausman.system import WhirlSystem
    >>> rigid = WhirlSystem("translatory", load_parameter=0.2, inertia_parameter=0.1)
    >>> flexible = rigid.with_(mass_ratio=1.0, stiffness=1.0, damping=0.5)
    >>> rigid.degree, flexible.degree, flexible.rigid
    (6, 10, False)
    >>> [round(v, 4) for v in flexible.with_(mode="conical").equivalent_translatory()]
    [1.2, 1.0, 12.0, 6.0, 0.0]
    """

    mode: str
    load_parameter: float
    inertia_parameter: float
    mass_ratio: float | None = None
    stiffness: float | None = None
    damping: float = 0.0
    gyroscopic_ratio: float = 0.0
    gyroscopic_sign: str = "physical"

    def __post_init__(self):
        if self.mode not in _MODES:
            raise ValueError(f"mode must be one of {_MODES}; got {self.mode!r}")
        check_number("load_parameter (F0)", self.load_parameter, low=0.0, low_open=True, high=MAX_GROUP)
        name = "inertia_parameter (Ω/H²)" if self.mode == "translatory" else "inertia_parameter (Y/H²)"
        check_number(name, self.inertia_parameter, low=0.0, low_open=True, high=MAX_GROUP)
        if self.stiffness is not None:
            check_number("stiffness (k')" if self.mode == "translatory" else "stiffness (τ')",
                    self.stiffness, low=0.0, high=MAX_GROUP)
            check_number("mass_ratio (m')" if self.mode == "translatory" else "mass_ratio (I')",
                    self.mass_ratio, low=0.0, low_open=True, high=MAX_GROUP)
        check_number("damping (c')" if self.mode == "translatory" else "damping (ν')", self.damping, low=0.0, high=MAX_GROUP)
        check_number("gyroscopic_ratio (I_P/I_R)", self.gyroscopic_ratio, low=0.0, high=MAX_GROUP)
        if self.gyroscopic_ratio and self.mode != "conical":
            raise ValueError("gyroscopic_ratio applies to conical whirl only; got mode='translatory'")
        if self.gyroscopic_sign not in _GYRO_SIGNS:
            raise ValueError(f"gyroscopic_sign must be one of {_GYRO_SIGNS}; got {self.gyroscopic_sign!r}")

    @property
    def rigid(self) -> bool:
        """True for the rigidly supported bearing (:math:`C_t = D_t = 0`)."""
        return self.stiffness is None

    @property
    def degree(self) -> int:
        """Order of the characteristic polynomial: 10 (flexible support) or 6 (rigid)."""
        return 6 if self.rigid else 10

    def equivalent_translatory(self):
        """Groups of the equivalent translatory problem.

        With the conical equations multiplied by 12: Ω → 12Y, m' → I', k' → 12τ', c' → 12ν'.
        Returns ``(Ω/H², m', k', c', γ_signed)`` (k' is None for the rigid support).
        """
        f = 12.0 if self.mode == "conical" else 1.0
        gam = self.gyroscopic_ratio * (1.0 if self.gyroscopic_sign == "physical" else -1.0)
        k = None if self.stiffness is None else f * self.stiffness
        return f * self.inertia_parameter, self.mass_ratio, k, f * self.damping, gam

    def with_(self, **changes) -> "WhirlSystem":
        """A copy with some fields changed (validated)."""
        return replace(self, **changes)


# --------------------------------------------------------------------------- polynomial algebra (batched)

@functools.lru_cache(maxsize=None)
def _products(n_a: int, n_b: int) -> np.ndarray:
    """The 0/1 matrix that sums the outer product of two coefficient vectors (lengths ``n_a``, ``n_b``) into
    their product."""
    m = np.zeros((n_a * n_b, n_a + n_b - 1))
    m[np.arange(n_a * n_b), np.add.outer(np.arange(n_a), np.arange(n_b)).ravel()] = 1.0
    m.flags.writeable = False
    return m


def _pmul(a, b):
    """Product of batched ascending-coefficient polynomials a[..., i], b[..., j] (broadcast over the batch)."""
    outer = a[..., :, None] * b[..., None, :]
    return outer.reshape(outer.shape[:-2] + (-1,)) @ _products(a.shape[-1], b.shape[-1])


def _blocks(system: WhirlSystem, H):
    """Polynomial blocks of the 4×4 matrix of (35)-(38) / (45)-(48), ascending in σ, batched over H.

    Returns H and the arrays P (rotor rows, A/B columns; shape (2, 2, nH, 4)), K (rotor rows, C/D
    columns; (2, 2, nH, 3)), Q (support rows, A/B columns; (2, 2, nH, 2)) and S (the support rows'
    diagonal; (nH, 3), None for a rigid support): ``P[i][j][h]`` holds the coefficients of σ⁰, σ¹, ...
    """
    H = np.atleast_1d(_h_array("compressibility", H))
    om_h2, m, k, c, gam = system.equivalent_translatory()
    G1, G2, G3, G4, G5, G6, G7 = _coefficients_cached(float(system.load_parameter), H.tobytes())
    Om = om_h2 * H**2
    P = np.zeros((2, 2, H.size, 4))
    P[0, 0, :, 0], P[0, 0, :, 1], P[0, 0, :, 2], P[0, 0, :, 3] = G1, G3 - gam * Om * H, Om, 2 * Om * H
    P[0, 1, :, 0], P[0, 1, :, 1], P[0, 1, :, 2] = G2, G4 + gam * Om, Om * H + 2 * gam * Om * H
    P[1, 0, :, 0], P[1, 0, :, 1], P[1, 0, :, 2] = G5, G4 - gam * Om, -Om * H - 2 * gam * Om * H
    P[1, 1, :, 0], P[1, 1, :, 1], P[1, 1, :, 2], P[1, 1, :, 3] = G6, G7 - gam * Om * H, Om, 2 * Om * H
    K = np.zeros((2, 2, H.size, 3))
    K[0, 0, :, 2], K[0, 1, :, 1], K[1, 0, :, 1], K[1, 1, :, 2] = -Om, -gam * Om, gam * Om, -Om
    Q = np.empty((2, 2, H.size, 2))
    Q[0, 0, :, 0], Q[0, 0, :, 1], Q[0, 1, :, 0], Q[0, 1, :, 1] = G1, G3, G2, G4
    Q[1, 0, :, 0], Q[1, 0, :, 1], Q[1, 1, :, 0], Q[1, 1, :, 1] = G5, G4, G6, G7
    if k is None:
        S = None
    else:
        S = np.empty((H.size, 3))
        S[:, 0], S[:, 1], S[:, 2] = k, c * H, m * Om
    return H, P, K, Q, S


def polynomial_matrix(system: WhirlSystem, compressibility: float, sigma: complex) -> np.ndarray:
    """The matrix of eqs (35)-(38) (translatory) or of (45)-(48) ×12 (conical) at one σ.

    Columns (A1, B1, C1, D1); 4×4 for a flexible support, 2×2 (A1, B1) for a rigid one.
    Dimensionless (paper groups).

    Examples
    --------
    The matrix is singular at a root σ of the characteristic polynomial:

    >>> import numpy as np
    >>> from gbcore.theory.ausman import WhirlSystem, polynomial_matrix, roots
    >>> s = WhirlSystem("translatory", load_parameter=0.2, inertia_parameter=0.1)
    >>> polynomial_matrix(s, 1.0, 0.5j).shape
    (2, 2)
    >>> sigma = roots(s, 1.0)[0]
    >>> round(float(abs(np.linalg.det(polynomial_matrix(s, 1.0, sigma)))), 8)
    0.0
    """
    _, P, K, Q, S = _blocks(system, compressibility)
    s = complex(sigma)

    def ev(p):
        return np.polynomial.polynomial.polyval(s, p[0])

    Pm = np.array([[ev(P[i][j]) for j in range(2)] for i in range(2)])
    if system.rigid:
        return Pm
    Km = np.array([[ev(K[i][j]) for j in range(2)] for i in range(2)])
    Qm = np.array([[ev(Q[i][j]) for j in range(2)] for i in range(2)])
    Sm = ev(S) * np.eye(2)
    return np.block([[Pm, Km], [Qm, Sm]])


def characteristic_polynomial(system: WhirlSystem, compressibility) -> np.ndarray:
    """Coefficients of det = 0 of (35)-(38) (or (45)-(48)), **descending** powers of σ (numpy order).

    For a flexible support det[[P, K], [Q, S·I]] = det(S P − K Q) (S is scalar), a polynomial of
    order 10 with leading coefficient (2ΩH)²(m'Ω)² and constant term (G1G6 − G2G5)k'²; for a
    rigid support det P, of order 6.  Dimensionless.

    Returns
    -------
    ndarray, shape (11,) or (7,) for scalar H, else (nH, 11) / (nH, 7).

    Examples
    --------
    >>> import numpy as np
    >>> from gbcore.theory.ausman.system import WhirlSystem, characteristic_polynomial
    >>> s = WhirlSystem("translatory", load_parameter=0.2, inertia_parameter=0.1)
    >>> np.round(characteristic_polynomial(s, 1.0), 4)
    array([0.04  , 0.04  , 0.5524, 0.3028, 1.8835, 0.2182, 0.4403])
    >>> characteristic_polynomial(s.with_(mass_ratio=1.0, stiffness=1.0), [1.0, 2.0]).shape
    (2, 11)
    """
    scalar = np.ndim(compressibility) == 0
    H, P, K, Q, S = _blocks(system, compressibility)
    T = P                                             # (row, column, H, power)
    if not system.rigid:
        T = _pmul(S, T)
        # (K Q)_ij = sum over l of K_il Q_lj, each a polynomial product
        KQ = _pmul(K[:, :, None], Q[None, :, :]).sum(axis=1)
        T[..., :KQ.shape[-1]] -= KQ
    det = _pmul(T[0, 0], T[1, 1]) - _pmul(T[0, 1], T[1, 0])
    det = det[..., :system.degree + 1][..., ::-1]
    return det[0] if scalar else det


def state_matrix(system: WhirlSystem, compressibility) -> np.ndarray:
    """First-order (state-space) form of the linear equations (27)-(30) / (45)-(48), batched over H.

    State (A, A', A'', B, B', B'', C, C', D, D') (the first six for a rigid support); primes are
    d/dτ.  The eigenvalues are the roots σ of the characteristic polynomial; they need no
    determinant expansion, hence an independent check.  Dimensionless.

    Examples
    --------
    >>> import numpy as np
    >>> from gbcore.theory.ausman.system import WhirlSystem, state_matrix
    >>> s = WhirlSystem("translatory", load_parameter=0.2, inertia_parameter=0.1)
    >>> A = state_matrix(s, 1.0)
    >>> A.shape, round(float(np.linalg.eigvals(A).real.max()), 4)
    ((6, 6), -0.0451)
    >>> state_matrix(s.with_(mass_ratio=1.0, stiffness=1.0), 1.0).shape
    (10, 10)
    """
    scalar = np.ndim(compressibility) == 0
    H, P, K, Q, S = _blocks(system, compressibility)
    n = len(H)
    if system.rigid:
        rows = [[P[0][0], P[0][1]], [P[1][0], P[1][1]]]
        degs = [3, 3]
    else:
        rows = [[P[0][0], P[0][1], K[0][0], K[0][1]], [P[1][0], P[1][1], K[1][0], K[1][1]],
                [Q[0][0], Q[0][1], S, np.zeros_like(S)], [Q[1][0], Q[1][1], np.zeros_like(S), S]]
        degs = [3, 3, 2, 2]
    m = len(degs)
    starts = np.concatenate([[0], np.cumsum(degs)[:-1]])
    N = int(sum(degs))
    M = np.zeros((n, m, m))
    R = np.zeros((n, m, N))   # lower-order terms: M x_top + R z = 0
    for i in range(m):
        for j in range(m):
            p = rows[i][j]
            for d in range(p.shape[-1]):
                if d == degs[j]:
                    M[:, i, j] = p[:, d]
                elif d < degs[j]:
                    R[:, i, starts[j] + d] = p[:, d]
                elif np.any(p[:, d] != 0):
                    raise AssertionError("polynomial entry exceeds its column degree")
    Acal = np.zeros((n, N, N))
    for j in range(m):
        for d in range(degs[j] - 1):
            Acal[:, starts[j] + d, starts[j] + d + 1] = 1.0
    top = -np.linalg.solve(M, R)           # highest derivatives in terms of the state
    for j in range(m):
        Acal[:, starts[j] + degs[j] - 1, :] = top[:, j, :]
    return Acal[0] if scalar else Acal
