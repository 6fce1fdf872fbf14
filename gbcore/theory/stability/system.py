"""The rotor–sleeve–support system of chapter 3 (eqs 3.2.1-3.2.4), dimensionless.

A rigid, symmetric rotor of dimensionless mass Q per bearing (journal amplitudes
X₂, Y₂), a bearing sleeve of mass ratio m̄ = :math:`m_b/m_r` (amplitudes X₁, Y₁) on an
isoelastic support of stiffness K̄p and viscous damping C̄p, coupled by the
gas film's impedance Z̄ = K̄ + jγC̄ at the whirl frequency.

With the rotor inertia 𝓜 = γ²Λ²Q/72 and the sleeve-plus-support impedance
S = K̄p + jγΛC̄p/12 − m̄𝓜, the amplitudes satisfy (3.2.4)::

    [ S·I + Z̄     −Z̄      ] [X₁ Y₁]ᵀ
    [  −Z̄      −𝓜·I + Z̄ ] [X₂ Y₂]ᵀ = 0.

All four blocks are polynomials in Z̄ and commute, so the determinant is

    Δ(Λ, γ) = det(−S𝓜·I + (S − 𝓜) Z̄)
            = (S𝓜)² − S𝓜(S − 𝓜) tr Z̄ + (S − 𝓜)² det Z̄,

a number complex in the *time* unit j (Python's ``1j``).  It factorises into
one function per whirl sense (:func:`~gbcore.theory.stability.mode_functions`), whose zeros are the
thresholds (:func:`~gbcore.theory.stability.thresholds`).  The time-domain form
of the same system is :func:`~gbcore.theory.stability.state_matrix`.

Examples
--------
>>> from gbcore.theory.stability import SupportedRotor, determinant
>>> import numpy as np
>>> rotor = SupportedRotor(rotor_mass=524.9, mass_ratio=0.1,
...                        support_stiffness=10.0, support_damping=10.0)
>>> # a film impedance Z̄ = K̄ + jγC̄
>>> Z = np.array([[2.0 + 1.0j, 0.5], [-0.5, 2.0 + 1.0j]])
>>> complex(np.round(determinant(Z, 1.0, 0.5, rotor), 3))
(-43.791-35.772j)
"""
from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from ..checks import check_number as _check

# --------------------------------------------------------------------------- parameters

#: the largest Q, m̄, finite K̄p and C̄p accepted: beyond 10⁹ the 4 × 4 system overflows floating point
#: (the thesis' groups are 0.1 to 2000; a support stiffer than 10⁹ is rigid: give inf)
MAX_GROUP = 1.0e9


@dataclass(frozen=True)
class SupportedRotor:
    """Rotor, sleeve and support of one bearing (eqs 3.2.1-3.2.4), dimensionless.

    Attributes
    ----------
    rotor_mass : float
        Q = :math:`2m_r p_a C^5/(μ^2 R^4 L D)`, rotor mass per bearing (> 0).
    mass_ratio : float
        m̄ = :math:`m_b/m_r` (≥ 0).
    support_stiffness : float
        K̄p = :math:`k_p C/(p_a L D)` (≥ 0; ``math.inf`` for a rigid support).
    support_damping : float
        C̄p = :math:`2c_p C^3/(μ R^2 L D)` (≥ 0).

    Examples
    --------
    >>> import math
    >>> from gbcore.theory.stability import SupportedRotor
    >>> rotor = SupportedRotor(rotor_mass=524.9, mass_ratio=0.1, support_stiffness=10.0, support_damping=10.0)
    >>> rotor.rigid, SupportedRotor(524.9, 0.1, math.inf, 0.0).rigid
    (False, True)
    >>> SupportedRotor(524.9, 0.1, -1.0, 10.0)
    Traceback (most recent call last):
    ...
    ValueError: support_stiffness K̄p must be a number >= 0 or inf; got -1.0
    """

    rotor_mass: float
    mass_ratio: float
    support_stiffness: float
    support_damping: float

    def __post_init__(self):
        _check("rotor_mass Q", self.rotor_mass, low_open=True, high=MAX_GROUP)
        _check("mass_ratio m̄", self.mass_ratio, high=MAX_GROUP)
        k = _check("support_stiffness K̄p", self.support_stiffness, allow_inf=True)
        if not math.isinf(k):
            _check("support_stiffness K̄p", k, high=MAX_GROUP, allow_inf=True)
        _check("support_damping C̄p", self.support_damping, high=MAX_GROUP)

    @property
    def rigid(self) -> bool:
        """True for a rigid support (K̄p = ∞)."""
        return math.isinf(self.support_stiffness)


# --------------------------------------------------------------------------- the determinant

def rotor_inertia(compressibility, gamma, rotor_mass):
    """𝓜 = γ²Λ²Q/72, the rotor's inertia term in eq. 3.2.4.

    Examples
    --------
    >>> import numpy as np
    >>> from gbcore.theory.stability import rotor_inertia
    >>> round(float(rotor_inertia(1.0, 0.5, rotor_mass=524.9)), 4)
    1.8226
    >>> rotor_inertia(2.0, np.array([0.25, 0.5]), rotor_mass=72.0)
    array([0.25, 1.  ])
    """
    return np.asarray(gamma) ** 2 * np.asarray(compressibility) ** 2 * rotor_mass / 72.0


def support_impedance(compressibility, gamma, rotor: SupportedRotor):
    """K̄p + jγΛC̄p/12, the support's impedance in eq. 3.2.4 (1j = time unit j).

    Examples
    --------
    >>> from gbcore.theory.stability import SupportedRotor, support_impedance
    >>> rotor = SupportedRotor(524.9, 0.1, support_stiffness=10.0, support_damping=10.0)
    >>> complex(support_impedance(1.2, 0.5, rotor))
    (10+0.5j)
    """
    return rotor.support_stiffness + 1j * np.asarray(gamma) * np.asarray(compressibility) \
        * rotor.support_damping / 12.0


def system_matrix(Z, compressibility, gamma, rotor: SupportedRotor) -> np.ndarray:
    """The 4×4 matrix of eq. 3.2.4 acting on (X₁, Y₁, X₂, Y₂), shape (..., 4, 4).

    Examples
    --------
    Its determinant is :func:`determinant`'s Δ:

    >>> import numpy as np
    >>> from gbcore.theory.stability import SupportedRotor, determinant, system_matrix
    >>> rotor = SupportedRotor(524.9, 0.1, 10.0, 10.0)
    >>> Z = np.array([[2.0 + 1.0j, 0.5], [-0.5, 2.0 + 1.0j]])
    >>> A = system_matrix(Z, 1.0, 0.5, rotor)
    >>> A.shape, complex(np.round(np.linalg.det(A), 3)), complex(np.round(determinant(Z, 1.0, 0.5, rotor), 3))
    ((4, 4), (-43.791-35.772j), (-43.791-35.772j))
    """
    Z = np.asarray(Z)
    M = rotor_inertia(compressibility, gamma, rotor.rotor_mass)
    eye = np.eye(2)
    if rotor.rigid:
        # X₁ = Y₁ = 0: the sleeve rows reduce to the identity, the journal rows to (Z̄ − 𝓜 I)
        M = np.asarray(M)[..., None, None]
        zero = np.zeros_like(Z)
        top = np.concatenate([np.broadcast_to(eye, Z.shape) + zero, zero], axis=-1)
        bottom = np.concatenate([zero, -M * eye + Z], axis=-1)
        return np.concatenate([top, bottom], axis=-2)
    S = support_impedance(compressibility, gamma, rotor) - rotor.mass_ratio * M
    S = np.asarray(S)[..., None, None]
    M = np.asarray(M)[..., None, None]
    top = np.concatenate([S * eye + Z, -Z], axis=-1)
    bottom = np.concatenate([-Z, -M * eye + Z], axis=-1)
    return np.concatenate([top, bottom], axis=-2)


def determinant(Z, compressibility, gamma, rotor: SupportedRotor):
    """Δ(Λ, γ) of eq. 3.2.4, j-complex (Python complex), by the commuting-block formula.

    For a rigid support (K̄p = ∞) the sleeve row is divided out and
    :math:`Δ_{rigid}` = det(Z̄ − 𝓜 I) is returned instead.

    Examples
    --------
    Δ vanishes at a threshold of the speed line:

    >>> from gbcore.theory.film import FilmParameters
    >>> from gbcore.theory.stability import LoadedFilm, SupportedRotor, thresholds
    >>> film = LoadedFilm(FilmParameters(5.0, 1.0, 1.0, line_feed_factor=1.5), load=0.2)
    >>> rotor = SupportedRotor(524.9, 0.1, 10.0, 10.0)
    >>> t = thresholds(film, rotor, (0.4, 2.5))[0]
    >>> lam, gam = t.compressibility, t.gamma
    >>> Z = film.impedance(lam, gam)
    >>> round(float(abs(determinant(Z, lam, gam, rotor))), 8)
    0.0
    """
    Z = np.asarray(Z)
    tr = Z[..., 0, 0] + Z[..., 1, 1]
    dt = Z[..., 0, 0] * Z[..., 1, 1] - Z[..., 0, 1] * Z[..., 1, 0]
    M = rotor_inertia(compressibility, gamma, rotor.rotor_mass)
    if rotor.rigid:
        return M * M - M * tr + dt
    S = support_impedance(compressibility, gamma, rotor) - rotor.mass_ratio * M
    a = -S * M
    b = S - M
    return a * a + a * b * tr + b * b * dt


def required_support(Z, compressibility, gamma, rotor_mass: float, mass_ratio: float):
    """The support (K̄p, C̄p) pairs that make the system neutral at (Λ, γ).

    Δ = 0 is a quadratic in S = K̄p + jγΛC̄p/12 − m̄𝓜::

        S²(𝓜² − 𝓜 tr Z̄ + det Z̄) + S(𝓜² tr Z̄ − 2𝓜 det Z̄) + 𝓜² det Z̄ = 0,

    whose two roots give K̄p = Re S + m̄𝓜 and C̄p = 12 Im S/(γΛ).

    Returns
    -------
    (kp, cp) : real arrays of shape (..., 2), the two roots in no particular order.

    Examples
    --------
    At a threshold found for K̄p = C̄p = 10, one of the two roots is that support:

    >>> import numpy as np
    >>> from gbcore.theory.film import FilmParameters
    >>> from gbcore.theory.stability import LoadedFilm, SupportedRotor, thresholds
    >>> film = LoadedFilm(FilmParameters(5.0, 1.0, 1.0, line_feed_factor=1.5), load=0.2)
    >>> rotor = SupportedRotor(524.9, 0.1, 10.0, 10.0)
    >>> t = thresholds(film, rotor, (0.4, 2.5))[0]
    >>> lam, gam = t.compressibility, t.gamma
    >>> Z = film.impedance(lam, gam)
    >>> kp, cp = required_support(Z, lam, gam, rotor_mass=524.9, mass_ratio=0.1)
    >>> np.round(kp, 2), np.round(cp, 2)
    (array([10.  ,  6.24]), array([ 10.  , -86.12]))
    """
    Z = np.asarray(Z)
    lam = np.asarray(compressibility, float)
    gam = np.asarray(gamma, float)
    tr = Z[..., 0, 0] + Z[..., 1, 1]
    dt = Z[..., 0, 0] * Z[..., 1, 1] - Z[..., 0, 1] * Z[..., 1, 0]
    M = rotor_inertia(lam, gam, rotor_mass)
    qa = M * M - M * tr + dt
    qb = M * M * tr - 2.0 * M * dt
    qc = M * M * dt
    disc = np.sqrt(qb * qb - 4.0 * qa * qc + 0j)
    roots = np.stack([(-qb + disc) / (2.0 * qa), (-qb - disc) / (2.0 * qa)], axis=-1)
    kp = roots.real + mass_ratio * np.asarray(M)[..., None]
    with np.errstate(divide="ignore", invalid="ignore"):
        cp = 12.0 * roots.imag / (np.asarray(gam * lam)[..., None])
    return kp, cp


def null_vector(Z, compressibility, gamma, rotor: SupportedRotor) -> np.ndarray:
    """Amplitudes (X₁, Y₁, X₂, Y₂) at a root of Δ (smallest singular vector), normalised.

    Examples
    --------
    At a threshold the journal (X₂, Y₂) moves about seven times as far as the sleeve (X₁, Y₁):

    >>> import numpy as np
    >>> from gbcore.theory.film import FilmParameters
    >>> from gbcore.theory.stability import LoadedFilm, SupportedRotor, thresholds
    >>> film = LoadedFilm(FilmParameters(5.0, 1.0, 1.0, line_feed_factor=1.5), load=0.2)
    >>> rotor = SupportedRotor(524.9, 0.1, 10.0, 10.0)
    >>> t = thresholds(film, rotor, (0.4, 2.5))[0]
    >>> lam, gam = t.compressibility, t.gamma
    >>> Z = film.impedance(lam, gam)
    >>> v = null_vector(Z, lam, gam, rotor)
    >>> np.round(np.abs(v), 3), round(float(np.abs(system_matrix(Z, lam, gam, rotor) @ v).max()), 10)
    (array([0.097, 0.102, 0.682, 0.718]), 0.0)
    """
    A = system_matrix(Z, compressibility, gamma, rotor)
    if rotor.rigid:
        A = A[2:, 2:]
    _, _, vh = np.linalg.svd(A)
    v = vh[-1].conj()
    if rotor.rigid:
        v = np.concatenate([[0.0, 0.0], v])
    return v / np.linalg.norm(v)


@dataclass(frozen=True)
class ModeShape:
    """How a neutral mode moves (from :func:`null_vector`).

    Examples
    --------
    The mode at the onset of the design bearing on K̄p = C̄p = 10 (:func:`mode_shape`):

    >>> from gbcore.theory.stability import mode_shape, null_vector
    >>> from gbcore.theory.film import FilmParameters
    >>> from gbcore.theory.stability import LoadedFilm, SupportedRotor, thresholds
    >>> film = LoadedFilm(FilmParameters(5.0, 1.0, 1.0, line_feed_factor=1.5), load=0.2)
    >>> rotor = SupportedRotor(524.9, 0.1, 10.0, 10.0)
    >>> t = thresholds(film, rotor, (0.4, 2.5))[0]
    >>> lam, gam = t.compressibility, t.gamma
    >>> Z = film.impedance(lam, gam)
    >>> m = mode_shape(null_vector(Z, lam, gam, rotor), mass_ratio=0.1)
    >>> m.whirl, m.mode, m.branch
    ('forward', 'rotor', 'lower')
    """

    whirl: str          #: "forward" or "backward": sense of the journal orbit
    mode: str           #: "rotor" or "bearing": which mass carries most kinetic energy
    branch: str         #: "lower" (journal and sleeve in phase) or "upper" (anti-phase)
    sleeve_energy_share: float   #: :math:`\bar m |X_1|^2 / (\bar m |X_1|^2 + |X_2|^2)`


def mode_shape(vector: np.ndarray, mass_ratio: float) -> ModeShape:
    """Classify a mode from its amplitudes (X₁, Y₁, X₂, Y₂) (j-complex phasors).

    Examples
    --------
    At the onset of the design bearing the sleeve carries 0.2 % of the kinetic energy: a rotor mode.

    >>> from gbcore.theory.stability import mode_shape, null_vector
    >>> from gbcore.theory.film import FilmParameters
    >>> from gbcore.theory.stability import LoadedFilm, SupportedRotor, thresholds
    >>> film = LoadedFilm(FilmParameters(5.0, 1.0, 1.0, line_feed_factor=1.5), load=0.2)
    >>> rotor = SupportedRotor(524.9, 0.1, 10.0, 10.0)
    >>> t = thresholds(film, rotor, (0.4, 2.5))[0]
    >>> lam, gam = t.compressibility, t.gamma
    >>> Z = film.impedance(lam, gam)
    >>> m = mode_shape(null_vector(Z, lam, gam, rotor), mass_ratio=0.1)
    >>> m.whirl, m.mode, m.branch, round(m.sleeve_energy_share, 4)
    ('forward', 'rotor', 'lower', 0.002)
    """
    x1, y1, x2, y2 = vector
    # orbit x = Re(X e^{jγτ}), y = Re(Y e^{jγτ}): x ẏ − y ẋ ∝ −Im(Y X̄); forward (x → y) when > 0
    journal = x2 if abs(x2) + abs(y2) > 1e-300 else x1
    spin = -np.imag(y2 * np.conj(x2)) if journal is x2 else -np.imag(y1 * np.conj(x1))
    sleeve = mass_ratio * (abs(x1) ** 2 + abs(y1) ** 2)
    rotor = abs(x2) ** 2 + abs(y2) ** 2
    share = float(sleeve / (sleeve + rotor)) if sleeve + rotor > 0 else 0.0
    phase = np.real(x1 * np.conj(x2) + y1 * np.conj(y2))
    return ModeShape("forward" if spin > 0 else "backward", "bearing" if share > 0.5 else "rotor",
                     "lower" if phase >= 0 else "upper", share)


def mode_impedances(Z) -> np.ndarray:
    """The film's two eigen-impedances (:math:`z_{forward}`, :math:`z_{backward}`), shape (..., 2).

    Z̄ (2×2, j-complex) has eigenvalues z with eigenvectors (X, Y) = (1, v);
    the journal orbit x = Re(X :math:`e^{jγτ}`), y = Re(Y :math:`e^{jγτ}`) turns forward (in
    the sense of rotation, x → y) when Im v < 0, since x ẏ − y ẋ ∝ −Im v.  For an
    isotropic film Z̄ = [[a, b], [−b, a]] they are a − jb (forward, v = −j) and
    a + jb (backward).  Δ of 3.2.4 factorises exactly into one factor per
    eigen-impedance (:func:`mode_functions`).

    Examples
    --------
    An isotropic film, a = 2 + 1j and b = 0.5:

    >>> import numpy as np
    >>> from gbcore.theory.stability import mode_impedances
    >>> mode_impedances(np.array([[2.0 + 1.0j, 0.5], [-0.5, 2.0 + 1.0j]]))
    array([2.+0.5j, 2.+1.5j])
    """
    Z = np.asarray(Z)
    zxx, zxy, zyx, zyy = Z[..., 0, 0], Z[..., 0, 1], Z[..., 1, 0], Z[..., 1, 1]
    half = (zxx + zyy) / 2.0
    root = np.sqrt(((zxx - zyy) / 2.0) ** 2 + zxy * zyx + 0j)
    z1, z2 = half + root, half - root
    # v = Y/X for z1, from whichever eigenvector formula is better conditioned
    use_xy = np.abs(zxy) >= np.abs(zyx)
    with np.errstate(divide="ignore", invalid="ignore"):
        v1 = np.where(use_xy, (z1 - zxx) / np.where(use_xy, zxy, 1.0),
                      zyx / np.where(use_xy, 1.0, z1 - zyy))
    forward_first = np.imag(v1) < 0
    zf = np.where(forward_first, z1, z2)
    zb = np.where(forward_first, z2, z1)
    return np.stack([zf, zb], axis=-1)


#: order of the modes in :func:`mode_impedances` and :func:`mode_functions`
WHIRL_SENSES = ("forward", "backward")


def mode_functions(Z, compressibility, gamma, rotor: SupportedRotor, normalise: bool = True):
    """One neutral-stability function per whirl sense, :math:`h_k = (S - M) z_k - S M`, shape (..., 2).

    Δ = :math:`h_{forward}` · :math:`h_{backward}` exactly (with 𝓜 = γ²Λ²Q/72,
    S = K̄p + jγΛC̄p/12 − m̄𝓜 and :math:`z_k` the film eigen-impedances), so the
    thresholds are the zeros of the factors; each factor is a smooth function
    of (Λ, γ) whose zero lines Re :math:`h_k` = 0 (natural frequency) and Im :math:`h_k` = 0
    (zero effective damping) cross transversally, whereas in Δ itself a
    lightly damped mode leaves only a narrow valley.  With ``normalise`` the
    factors are divided by the positive scale :math:`(|S| + M)(|z_k| + M)`, which
    changes neither their zeros nor their signs.  Rigid support: :math:`h_k` = :math:`z_k` − 𝓜.

    Examples
    --------
    Unnormalised, their product is the determinant Δ:

    >>> import numpy as np
    >>> from gbcore.theory.stability import SupportedRotor, determinant, mode_functions
    >>> rotor = SupportedRotor(524.9, 0.1, 10.0, 10.0)
    >>> Z = np.array([[2.0 + 1.0j, 0.5], [-0.5, 2.0 + 1.0j]])
    >>> h = mode_functions(Z, 1.0, 0.5, rotor, normalise=False)
    >>> np.round(h, 3)
    array([-2.112 +4.072j, -2.528+12.067j])
    >>> complex(np.round(h.prod(), 3)), complex(np.round(determinant(Z, 1.0, 0.5, rotor), 3))
    ((-43.791-35.772j), (-43.791-35.772j))
    """
    return mode_functions_of_eigen_impedances(mode_impedances(Z), compressibility, gamma, rotor, normalise)


def mode_functions_of_eigen_impedances(z, compressibility, gamma, rotor: SupportedRotor, normalise: bool = True):
    """:func:`mode_functions` from the film's eigen-impedances z (..., 2) (:func:`mode_impedances`).

    They depend on the film alone, not on the support: a search that tries
    many supports on one grid of Z̄ computes them once
    (:attr:`gbcore.theory.stability.ImpedanceGrid.eigen_impedances`).

    Examples
    --------
    The eigen-impedances of one film, tried with two supports:

    >>> import numpy as np
    >>> from gbcore.theory.stability import SupportedRotor, mode_functions_of_eigen_impedances, mode_impedances
    >>> z = mode_impedances(np.array([[2.0 + 1.0j, 0.5], [-0.5, 2.0 + 1.0j]]))
    >>> for kp in (10.0, 100.0):
    ...     h = mode_functions_of_eigen_impedances(z, 1.0, 0.5, SupportedRotor(524.9, 0.1, kp, 10.0))
    ...     print(np.round(h, 4))
    [-0.0467+0.09j   -0.0502+0.2396j]
    [0.0351+0.1243j 0.0306+0.3347j]
    """
    M = np.asarray(rotor_inertia(compressibility, gamma, rotor.rotor_mass))[..., None]
    if rotor.rigid:
        h = z - M
        return h / (np.abs(z) + M) if normalise else h
    S = np.asarray(support_impedance(compressibility, gamma, rotor)
                   - rotor.mass_ratio * rotor_inertia(compressibility, gamma, rotor.rotor_mass))[..., None]
    h = (S - M) * z - S * M
    return h / ((np.abs(S) + M) * (np.abs(z) + M)) if normalise else h


# --------------------------------------------------------------------------- independent check

def state_matrix(K, C, compressibility: float, rotor: SupportedRotor) -> np.ndarray:
    """First-order (8×8) matrix of the linear system with constant film K̄, C̄, in τ = ωt.

    Rotor:  (Λ²Q/72) X₂'' + C̄(X₂' − X₁') + K̄(X₂ − X₁) = 0;
    sleeve: m̄(Λ²Q/72) X₁'' + (ΛC̄p/12) X₁' + K̄p X₁ − [C̄(X₂' − X₁') + K̄(X₂ − X₁)] = 0,
    the time-domain form of 3.2.4.  Eigenvalues s: :math:`e^{sτ}`; Im s is the whirl frequency ratio.

    Examples
    --------
    With the film's K̄, C̄ frozen at a threshold, one eigenvalue lies on the imaginary axis at s = jγ:

    >>> import numpy as np
    >>> from gbcore.theory.film import FilmParameters
    >>> from gbcore.theory.stability import LoadedFilm, SupportedRotor, thresholds
    >>> film = LoadedFilm(FilmParameters(5.0, 1.0, 1.0, line_feed_factor=1.5), load=0.2)
    >>> rotor = SupportedRotor(524.9, 0.1, 10.0, 10.0)
    >>> t = thresholds(film, rotor, (0.4, 2.5))[0]
    >>> lam, gam = t.compressibility, t.gamma
    >>> Z = film.impedance(lam, gam)
    >>> A = state_matrix(Z.real, Z.imag / gam, lam, rotor)
    >>> s = np.linalg.eigvals(A)
    >>> critical = s[np.argmin(np.abs(s.real))]
    >>> A.shape, round(float(abs(critical.real)), 6), round(float(abs(critical.imag)), 4)
    ((8, 8), 0.0, 0.4481)
    """
    M0 = compressibility**2 * rotor.rotor_mass / 72.0
    K = np.asarray(K, float)
    C = np.asarray(C, float)
    Mb = rotor.mass_ratio * M0
    I2 = np.eye(2)
    kp, cp = rotor.support_stiffness, compressibility * rotor.support_damping / 12.0
    # q = (X1, Y1, X2, Y2); M q'' + D q' + S q = 0
    Mm = np.block([[Mb * I2, np.zeros((2, 2))], [np.zeros((2, 2)), M0 * I2]])
    D = np.block([[cp * I2 + C, -C], [-C, C]])
    S = np.block([[kp * I2 + K, -K], [-K, K]])
    Minv = np.linalg.inv(Mm)
    return np.block([[np.zeros((4, 4)), np.eye(4)], [-Minv @ S, -Minv @ D]])
