"""Threshold of translatory whirl of a rigid rotor in flexibly supported gas bearings (chapter 3).

The system of eqs 3.2.1-3.2.4: a rigid, symmetric rotor of dimensionless mass
Q per bearing (journal amplitudes X₂, Y₂), a bearing sleeve of mass ratio
m̄ = m_b/m_r (amplitudes X₁, Y₁) on an isoelastic support of stiffness K̄_p and
viscous damping C̄_p, coupled by the gas film's impedance Z̄ = K̄ + jγC̄ at the
whirl frequency.  Dimensionless throughout (thesis groups, see
:mod:`gbcore.units`); axes x along the steady line of centres, y 90° ahead in
the sense of rotation.

With the rotor inertia 𝓜 = γ²Λ²Q/72 and the sleeve-plus-support impedance
S = K̄_p + jγΛC̄_p/12 − m̄𝓜, the amplitudes satisfy (3.2.4)::

    [ S·I + Z̄     −Z̄      ] [X₁ Y₁]ᵀ
    [  −Z̄      −𝓜·I + Z̄ ] [X₂ Y₂]ᵀ = 0.

All four blocks are polynomials in Z̄ and commute, so the determinant is

    Δ(Λ, γ) = det(−S𝓜·I + (S − 𝓜) Z̄)
            = (S𝓜)² − S𝓜(S − 𝓜) tr Z̄ + (S − 𝓜)² det Z̄,

a number complex in the *time* unit j (Python's ``1j``).  Neutral stability
(the threshold) is Δ = 0: real and imaginary parts vanish together (section 3.3).

Three facts make the solvers here robust:

1. **Stability from analyticity.**  Z̄(jγ) is the boundary value of the film's
   Laplace-domain impedance Z̄(s), analytic in s = α + jγ, so at a root
   dΔ/ds = −j ∂Δ/∂γ and the root's growth rate changes with Λ as
   Re(ds/dΛ) = −det J / |∂Δ/∂γ|², J the Jacobian of (Re Δ, Im Δ) in (Λ, γ).
   A threshold is an *onset* (unstable above) when det J < 0, a *cessation*
   when det J > 0.  No sign convention for Δ has to be guessed.
2. **Required support.**  Δ is a quadratic in S: for any (Λ, γ) the support
   impedances that make the system neutral are its two roots S*, so
   K̄_p = Re S* + m̄𝓜 and C̄_p = 12 Im S*/(γΛ) are explicit.  A stability
   boundary at fixed C̄_p is a curve in (Λ, γ, K̄_p); it is followed by
   pseudo-arclength continuation, through folds, as the thesis' program
   "locked on" to a boundary.
3. **Every root.**  Thresholds for a given support are zeros of Δ in the
   (Λ, γ) plane.  The zero set of Im Δ is found by marching squares on a grid
   (the film impedance on that grid is computed once, vectorised, and reused
   for every support), every cell where Re Δ changes sign along it is polished
   by a 2-D Newton solve, and duplicates are merged.  Folds and several
   branches of Im Δ = 0 are therefore never confused, unlike the thesis'
   "step γ upward until Im Δ changes sign" (kept as :func:`thesis_procedure`
   for the printout of Fig. 3.3.1).

The mode of each threshold is read off the null vector of the 4×4 matrix:
``whirl`` forward or backward (sense of the journal orbit), ``mode`` rotor or
bearing (whether the sleeve carries more or less than half of the kinetic
energy), ``branch`` lower or upper (journal and sleeve in phase or in
anti-phase).
"""
from __future__ import annotations

import math
from dataclasses import dataclass, field
import numpy as np

from . import film as _film
from .validate import check_number as _check
from .validate import check_range as _check_range


# --------------------------------------------------------------------------- parameters

@dataclass(frozen=True)
class SupportedRotor:
    """Rotor, sleeve and support of one bearing (eqs 3.2.1-3.2.4), dimensionless.

    Attributes
    ----------
    rotor_mass : float
        Q = 2m_r p_a C⁵/(μ²R⁴LD), rotor mass per bearing (> 0).
    mass_ratio : float
        m̄ = m_b/m_r (>= 0).
    support_stiffness : float
        K̄_p = k_pC/(p_aLD) (>= 0; ``math.inf`` for a rigid support).
    support_damping : float
        C̄_p = 2c_pC³/(μR²LD) (>= 0).
    """

    rotor_mass: float
    mass_ratio: float
    support_stiffness: float
    support_damping: float

    def __post_init__(self):
        _check("rotor_mass Q", self.rotor_mass, low_open=True)
        _check("mass_ratio m̄", self.mass_ratio)
        _check("support_stiffness K̄p", self.support_stiffness, allow_inf=True)
        _check("support_damping C̄p", self.support_damping)

    @property
    def rigid(self) -> bool:
        """True for a rigid support (K̄_p = ∞)."""
        return math.isinf(self.support_stiffness)


@dataclass(frozen=True, eq=False)
class LoadedFilm:
    """The gas film along a speed line: ε₀ follows from the load at each Λ, or is held fixed.

    Parameters
    ----------
    params : gbcore.film.FilmParameters
    load : float, optional
        W̄ = W/(p_aLD): ε₀(Λ) from :func:`gbcore.film.eccentricity_for_load`.
    eps0 : float, optional
        A fixed ε₀ instead (the printout of Fig. 3.3.1 feeds ε₀ in).
    """

    params: _film.FilmParameters
    load: float | None = None
    eps0: float | None = None
    _cache: dict = field(default_factory=dict, repr=False, compare=False)

    def __post_init__(self):
        if (self.load is None) == (self.eps0 is None):
            raise ValueError("LoadedFilm needs exactly one of load (W̄ > 0) or eps0 (ε₀ in [0, 1))")
        if self.load is not None:
            _check("load W̄", self.load, low_open=True)
        else:
            e = _check("eps0 ε₀", self.eps0)
            if e >= 1.0:
                raise ValueError(f"eps0 ε₀ must be in [0, 1); got {self.eps0!r}")

    def eccentricity(self, compressibility) -> np.ndarray:
        """ε₀ at each Λ (array in, array out)."""
        lam = np.asarray(compressibility, dtype=float)
        if self.eps0 is not None:
            return np.full(lam.shape, float(self.eps0))
        flat = lam.ravel()
        out = np.empty(flat.shape)
        missing = [i for i, x in enumerate(flat) if float(x) not in self._cache]
        if missing:
            xs = np.unique(flat[missing])
            eps = _film.eccentricity_for_load(self.params, xs, self.load).eccentricity
            for x, e in zip(xs, np.atleast_1d(eps)):
                self._cache[float(x)] = float(e)
        for i, x in enumerate(flat):
            out[i] = self._cache[float(x)]
        return out.reshape(lam.shape)

    def impedance(self, compressibility, gamma) -> np.ndarray:
        """Z̄ = K̄ + jγC̄ (..., 2, 2) at broadcast (Λ, γ); Python's 1j is the time unit j."""
        lam, gam = np.broadcast_arrays(np.asarray(compressibility, float), np.asarray(gamma, float))
        eps = self.eccentricity(lam)
        return _film.film_impedance(self.params, lam, eps, gam)


# --------------------------------------------------------------------------- the determinant

def rotor_inertia(compressibility, gamma, rotor_mass):
    """𝓜 = γ²Λ²Q/72, the rotor's inertia term in eq. 3.2.4."""
    return np.asarray(gamma) ** 2 * np.asarray(compressibility) ** 2 * rotor_mass / 72.0


def support_impedance(compressibility, gamma, rotor: SupportedRotor):
    """K̄_p + jγΛC̄_p/12, the support's impedance in eq. 3.2.4 (1j = time unit j)."""
    return rotor.support_stiffness + 1j * np.asarray(gamma) * np.asarray(compressibility) \
        * rotor.support_damping / 12.0


def system_matrix(Z, compressibility, gamma, rotor: SupportedRotor) -> np.ndarray:
    """The 4×4 matrix of eq. 3.2.4 acting on (X₁, Y₁, X₂, Y₂), shape (..., 4, 4)."""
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

    For a rigid support (K̄_p = ∞) the sleeve row is divided out and
    Δ_rigid = det(Z̄ − 𝓜 I) is returned instead.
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
    """The support (K̄_p, C̄_p) pairs that make the system neutral at (Λ, γ).

    Δ = 0 is a quadratic in S = K̄_p + jγΛC̄_p/12 − m̄𝓜::

        S²(𝓜² − 𝓜 tr Z̄ + det Z̄) + S(𝓜² tr Z̄ − 2𝓜 det Z̄) + 𝓜² det Z̄ = 0,

    whose two roots give K̄_p = Re S + m̄𝓜 and C̄_p = 12 Im S/(γΛ).

    Returns
    -------
    (kp, cp) : real arrays of shape (..., 2), the two roots in no particular order.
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
    """Amplitudes (X₁, Y₁, X₂, Y₂) at a root of Δ (smallest singular vector), normalised."""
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
    """How a neutral mode moves (from :func:`null_vector`)."""

    whirl: str          #: "forward" or "backward": sense of the journal orbit
    mode: str           #: "rotor" or "bearing": which mass carries most kinetic energy
    branch: str         #: "lower" (journal and sleeve in phase) or "upper" (anti-phase)
    sleeve_energy_share: float   #: m̄|X₁|² / (m̄|X₁|² + |X₂|²)


def mode_shape(vector: np.ndarray, mass_ratio: float) -> ModeShape:
    """Classify a mode from its amplitudes (X₁, Y₁, X₂, Y₂) (j-complex phasors)."""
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


# --------------------------------------------------------------------------- thresholds

@dataclass(frozen=True)
class Threshold:
    """A neutral-stability point of the system on a speed line.

    Attributes
    ----------
    compressibility : float
        Λ at the threshold.
    gamma : float
        γ = ν/ω, the whirl frequency ratio there (whirl ratio 1/γ).
    kind : str
        "onset" (unstable just above this Λ) or "cessation" (stable just above).
    whirl, mode, branch, sleeve_energy_share
        See :class:`ModeShape`.
    eccentricity : float
        ε₀ at the threshold.
    residual : float
        |Δ| at the polished root relative to the scale of its terms.
    """

    compressibility: float
    gamma: float
    kind: str
    whirl: str
    mode: str
    branch: str
    sleeve_energy_share: float
    eccentricity: float
    residual: float

    def as_dict(self) -> dict:
        return {"lambda": self.compressibility, "gamma": self.gamma, "kind": self.kind,
                "mode": f"{self.mode}/{self.branch}", "whirl": self.whirl,
                "sleeve_energy_share": self.sleeve_energy_share, "eps0": self.eccentricity,
                "residual": self.residual}


def mode_impedances(Z) -> np.ndarray:
    """The film's two eigen-impedances (z_forward, z_backward), shape (..., 2).

    Z̄ (2×2, j-complex) has eigenvalues z with eigenvectors (X, Y) = (1, v);
    the journal orbit x = Re(X e^{jγτ}), y = Re(Y e^{jγτ}) turns forward (in
    the sense of rotation, x → y) when Im v < 0, since x ẏ − y ẋ ∝ −Im v.  For an
    isotropic film Z̄ = [[a, b], [−b, a]] they are a − jb (forward, v = −j) and
    a + jb (backward).  Δ of 3.2.4 factorises exactly into one factor per
    eigen-impedance (:func:`mode_functions`).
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
    """One neutral-stability function per whirl sense, h_k = (S − 𝓜) z_k − S𝓜, shape (..., 2).

    Δ = h_forward · h_backward exactly (with 𝓜 = γ²Λ²Q/72,
    S = K̄_p + jγΛC̄_p/12 − m̄𝓜 and z_k the film eigen-impedances), so the
    thresholds are the zeros of the factors; each factor is a smooth function
    of (Λ, γ) whose zero lines Re h_k = 0 (natural frequency) and Im h_k = 0
    (zero effective damping) cross transversally, whereas in Δ itself a
    lightly damped mode leaves only a narrow valley.  With ``normalise`` the
    factors are divided by the positive scale (|S| + 𝓜)(|z_k| + 𝓜), which
    changes neither their zeros nor their signs.  Rigid support: h_k = z_k − 𝓜.
    """
    z = mode_impedances(Z)
    M = np.asarray(rotor_inertia(compressibility, gamma, rotor.rotor_mass))[..., None]
    if rotor.rigid:
        h = z - M
        return h / (np.abs(z) + M) if normalise else h
    S = np.asarray(support_impedance(compressibility, gamma, rotor)
                   - rotor.mass_ratio * rotor_inertia(compressibility, gamma, rotor.rotor_mass))[..., None]
    h = (S - M) * z - S * M
    return h / ((np.abs(S) + M) * (np.abs(z) + M)) if normalise else h


def _polish(film: LoadedFilm, rotor: SupportedRotor, k: int, lam0: float, gam0: float,
            lam_range, gam_range, tol: float = 1e-12, max_iter: int = 40):
    """2-D Newton on (Re h_k, Im h_k) = 0 from (Λ₀, γ₀); returns (Λ, γ, J) or None if it does not converge."""
    lam, gam = float(lam0), float(gam0)
    span = np.array([lam_range[1] - lam_range[0], gam_range[1] - gam_range[0]])
    for _ in range(max_iter):
        hl = 1e-6 * max(1.0, abs(lam))
        hg = 1e-6 * max(1.0, abs(gam))
        L = np.array([lam, lam + hl, lam - hl, lam, lam])
        G = np.array([gam, gam, gam, gam + hg, gam - hg])
        h = mode_functions(film.impedance(L, G), L, G, rotor)[:, k]
        f = np.array([h[0].real, h[0].imag])
        dl = (h[1] - h[2]) / (2 * hl)
        dg = (h[3] - h[4]) / (2 * hg)
        J = np.array([[dl.real, dg.real], [dl.imag, dg.imag]])
        try:
            step = np.linalg.solve(J, -f)
        except np.linalg.LinAlgError:
            return None
        shrink = max(1.0, float(np.max(np.abs(step) / (0.05 * span))))
        step = step / shrink
        lam, gam = lam + step[0], gam + step[1]
        if not (gam > 0.0 and lam > 0.0):
            return None
        if shrink == 1.0 and abs(step[0]) < tol * max(1.0, abs(lam)) and abs(step[1]) < tol * max(1.0, abs(gam)):
            return lam, gam, J
    return None


def _polish_hybrid(film, rotor, k, lam0, gam0, tol=1e-13):
    """Fallback: MINPACK's hybrid method (scipy.optimize.root, 'hybr') from the same start."""
    from scipy.optimize import root

    def f(x):
        if x[0] <= 0 or x[1] <= 0:
            return [1.0, 1.0]
        h = mode_functions(film.impedance(x[0], x[1]), x[0], x[1], rotor)[k]
        return [h.real, h.imag]

    sol = root(f, [lam0, gam0], method="hybr", options={"xtol": tol, "maxfev": 200})
    if not sol.success or np.max(np.abs(sol.fun)) > 1e-10:
        return None
    lam, gam = sol.x
    hl, hg = 1e-6 * max(1.0, lam), 1e-6 * max(1.0, gam)
    fl = (np.array(f([lam + hl, gam])) - np.array(f([lam - hl, gam]))) / (2 * hl)
    fg = (np.array(f([lam, gam + hg])) - np.array(f([lam, gam - hg]))) / (2 * hg)
    return float(lam), float(gam), np.column_stack([fl, fg])


def _zero_crossings(values, axis):
    """Boolean mask of grid edges along ``axis`` where ``values`` changes sign."""
    a = np.take(values, range(values.shape[axis] - 1), axis=axis)
    b = np.take(values, range(1, values.shape[axis]), axis=axis)
    return (np.sign(a) != np.sign(b)) & np.isfinite(a) & np.isfinite(b)


@dataclass(frozen=True, eq=False)
class ImpedanceGrid:
    """Z̄ of a :class:`LoadedFilm` on a (Λ, γ) grid, computed once and reused for every support."""

    film: LoadedFilm
    compressibility: np.ndarray
    gamma: np.ndarray
    impedance: np.ndarray

    @classmethod
    def build(cls, film: LoadedFilm, lambda_range, gamma_range=(0.02, 1.5), n_lambda: int = 61,
              n_gamma: int = 151) -> "ImpedanceGrid":
        lo, hi = _check_range("lambda_range", lambda_range)
        glo, ghi = _check_range("gamma_range", gamma_range)
        lam = np.linspace(lo, hi, int(n_lambda))
        gam = np.linspace(glo, ghi, int(n_gamma))
        Z = film.impedance(lam[:, None], gam[None, :])
        return cls(film, lam, gam, Z)


def _root_cells(h, lam, gam):
    """Cells of the grid where the zero line of Im h crosses with Re h changing sign along it.

    Marching squares: the crossings of Im h = 0 with the cell edges, with the
    linearly interpolated Re h there; a cell holds a root when two of its
    crossings have opposite Re signs.  Returns (cell, guess) pairs.
    """
    im, re = h.imag, h.real
    cells: dict = {}
    for axis in (0, 1):
        for i, j in np.argwhere(_zero_crossings(im, axis)):
            i2, j2 = (i + 1, j) if axis == 0 else (i, j + 1)
            t = im[i, j] / (im[i, j] - im[i2, j2])
            r = re[i, j] + t * (re[i2, j2] - re[i, j])
            li = lam[i] + (t * (lam[i + 1] - lam[i]) if axis == 0 else 0.0)
            gj = gam[j] + (t * (gam[j + 1] - gam[j]) if axis == 1 else 0.0)
            neighbours = ((i, j), (i - 1, j)) if axis == 1 else ((i, j), (i, j - 1))
            for ci, cj in neighbours:
                if 0 <= ci < len(lam) - 1 and 0 <= cj < len(gam) - 1:
                    cells.setdefault((ci, cj), []).append((li, gj, r))
    out = []
    for cell, pts in sorted(cells.items()):
        rs = [p[2] for p in pts]
        if not (min(rs) < 0.0 < max(rs)):
            continue
        pa, pb = min(pts, key=lambda p: p[2]), max(pts, key=lambda p: p[2])
        w = pa[2] / (pa[2] - pb[2])
        out.append((cell, (pa[0] + w * (pb[0] - pa[0]), pa[1] + w * (pb[1] - pa[1]))))
    return out


class ThresholdSearchError(ValueError):
    """Newton could not converge from a located root: says where, and carries the roots found elsewhere."""

    def __init__(self, message, compressibility, gamma, found=()):
        super().__init__(message)
        self.compressibility = compressibility
        self.gamma = gamma
        self.found = list(found)


def _resolve_cell(film, rotor, k, lam_cell, gam_cell, guess, lam_range, gam_range, depth: int = 2):
    """Polish the root marked in one grid cell; if Newton fails, look again on a finer grid of the cell.

    A cell can be marked without holding a root when the zero lines of Re h
    and Im h run nearly parallel through it (a mode with almost no damping
    either way, e.g. an undamped soft support): on the finer grid the mark
    then disappears and the cell is dropped.  A mark that survives two
    refinements and still defeats Newton is reported as a failure.
    """
    res = _polish(film, rotor, k, guess[0], guess[1], lam_range, gam_range)
    if res is None and depth == 0:
        res = _polish_hybrid(film, rotor, k, guess[0], guess[1])
    if res is not None:
        return [res]
    if depth == 0:
        raise ThresholdSearchError(
            f"threshold solver: Newton did not converge from the {WHIRL_SENSES[k]}-whirl root located in the "
            f"cell Λ in [{lam_cell[0]:.6g}, {lam_cell[1]:.6g}], γ in [{gam_cell[0]:.6g}, {gam_cell[1]:.6g}] "
            f"even on a refined grid", 0.5 * (lam_cell[0] + lam_cell[1]), 0.5 * (gam_cell[0] + gam_cell[1]))
    lam = np.linspace(*lam_cell, 7)
    gam = np.linspace(*gam_cell, 7)
    L, G = np.meshgrid(lam, gam, indexing="ij")
    h = mode_functions(film.impedance(L, G), L, G, rotor)[..., k]
    out = []
    for (ci, cj), g in _root_cells(h, lam, gam):
        out += _resolve_cell(film, rotor, k, (lam[ci], lam[ci + 1]), (gam[cj], gam[cj + 1]), g,
                             lam_range, gam_range, depth - 1)
    return out


def thresholds(film: LoadedFilm, rotor: SupportedRotor, lambda_range, gamma_range=(0.02, 1.5),
               n_lambda: int = 61, n_gamma: int = 151, grid: ImpedanceGrid | None = None) -> list[Threshold]:
    """Every threshold of translatory whirl with Λ in ``lambda_range`` (section 3.3, done robustly).

    For each whirl sense k, marching squares (:func:`_root_cells`) locate the
    cells of the (Λ, γ) grid where the zero line of Im h_k is crossed by
    Re h_k = 0 (:func:`mode_functions`); each is polished by 2-D Newton,
    classified (onset or cessation from det J, see the module docstring; mode
    from the null vector) and de-duplicated.  Pass ``grid`` to reuse the film
    impedance of an :class:`ImpedanceGrid` (it must cover the ranges).

    Returns
    -------
    list of Threshold, sorted by Λ.

    Raises
    ------
    ValueError
        For an empty range.
    ThresholdSearchError
        (a ValueError) when Newton does not converge from a located root even
        on a refined grid: the message names the cell, and ``.found`` holds
        the thresholds that were resolved.
    """
    lo, hi = _check_range("lambda_range", lambda_range)
    glo, ghi = _check_range("gamma_range", gamma_range)
    if grid is None or grid.film is not film:
        grid = ImpedanceGrid.build(film, (lo, hi), (glo, ghi), n_lambda, n_gamma)
    lam, gam = grid.compressibility, grid.gamma
    sel_l = (lam >= lo - 1e-12) & (lam <= hi + 1e-12)
    sel_g = (gam >= glo - 1e-12) & (gam <= ghi + 1e-12)
    lam, gam = lam[sel_l], gam[sel_g]
    Z = grid.impedance[np.ix_(sel_l, sel_g)]
    L, G = np.meshgrid(lam, gam, indexing="ij")
    h = mode_functions(Z, L, G, rotor)
    found = []
    failure = None
    for k in range(2):
        for (ci, cj), guess in _root_cells(h[..., k], lam, gam):
            try:
                resolved = _resolve_cell(film, rotor, k, (lam[ci], lam[ci + 1]), (gam[cj], gam[cj + 1]), guess,
                                         (lo, hi), (glo, ghi))
            except ThresholdSearchError as exc:
                failure = failure or exc
                continue
            for res in resolved:
                lr, gr, J = res
                if not (lo - 1e-9 <= lr <= hi + 1e-9 and glo - 1e-9 <= gr <= ghi + 1e-9):
                    continue
                if any(abs(lr - f[0]) < 1e-7 * max(1, lr) and abs(gr - f[1]) < 1e-7 and k == f[3]
                       for f in found):
                    continue
                found.append((lr, gr, J, k))
    out = []
    for lr, gr, J, k in sorted(found):
        Zr = film.impedance(lr, gr)
        hr = mode_functions(Zr, lr, gr, rotor)[k]
        shape = mode_shape(null_vector(Zr, lr, gr, rotor), rotor.mass_ratio)
        kind = "onset" if np.linalg.det(J) < 0 else "cessation"
        out.append(Threshold(lr, gr, kind, WHIRL_SENSES[k], shape.mode, shape.branch,
                             shape.sleeve_energy_share, float(film.eccentricity(lr)), float(abs(hr))))
    if failure is not None:
        failure.found = out
        raise failure
    return out


def is_stable(film: LoadedFilm, rotor: SupportedRotor, compressibility: float, found=None,
              lambda_floor: float = 0.05, **kw) -> bool:
    """Whether the speed line is stable at Λ: stable below the first onset, toggled by each threshold.

    At Λ → 0 a hybrid bearing's film has positive effective damping and is
    stable; this counts onsets minus cessations of every root below Λ.
    """
    lam = _check("compressibility Λ", compressibility, low_open=True)
    if found is None:
        found = thresholds(film, rotor, (min(lambda_floor, lam / 2), lam), **kw)
    unstable_roots = 0
    for t in found:
        if t.compressibility < lam:
            unstable_roots += 1 if t.kind == "onset" else -1
    return unstable_roots <= 0


# --------------------------------------------------------------------------- independent check

def state_matrix(K, C, compressibility: float, rotor: SupportedRotor) -> np.ndarray:
    """First-order (8×8) matrix of the linear system with constant film K̄, C̄, in τ = ωt.

    Rotor:  (Λ²Q/72) X₂'' + C̄(X₂' − X₁') + K̄(X₂ − X₁) = 0;
    sleeve: m̄(Λ²Q/72) X₁'' + (ΛC̄_p/12) X₁' + K̄_p X₁ − [C̄(X₂' − X₁') + K̄(X₂ − X₁)] = 0,
    the time-domain form of 3.2.4.  Eigenvalues s: e^{sτ}; Im s is the whirl frequency ratio.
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


def modal_threshold(film: LoadedFilm, rotor: SupportedRotor, lambda_bracket, gamma_guess: float,
                    whirl: str = "forward", tol: float = 1e-11) -> tuple[float, float]:
    """The threshold from the eigenvalues of the linear system (an independent check, not the method).

    At each Λ the film coefficients are evaluated at the mode's own whirl
    frequency: γ ← Im s of the tracked eigenvalue until it stops changing;
    the threshold is where that eigenvalue's real part crosses zero
    (:func:`scipy.optimize.brentq` on Λ).  The mode is tracked by nearness to
    ``gamma_guess`` among the eigenvalues of the requested whirl sense.
    """
    from scipy.optimize import brentq

    if rotor.rigid:
        raise ValueError("modal_threshold needs a finite support_stiffness K̄p")
    state = {"gamma": float(gamma_guess)}

    def growth(lam):
        g = state["gamma"]
        for _ in range(200):
            K, C = _film.dynamic_coefficients(film.params, lam, film.eccentricity(lam), g)
            w, v = np.linalg.eig(state_matrix(K, C, lam, rotor))
            cands = []
            for k in range(len(w)):
                if w[k].imag <= 0:
                    continue
                shape = mode_shape(v[:4, k], rotor.mass_ratio)
                if shape.whirl == whirl:
                    cands.append(w[k])
            if not cands:
                raise ValueError(f"modal_threshold: no {whirl} mode at Λ = {lam:g}")
            s = min(cands, key=lambda z: abs(z.imag - g))
            if abs(s.imag - g) < 1e-13:
                break
            g = s.imag
        else:
            raise ValueError(f"modal_threshold: whirl frequency did not settle at Λ = {lam:g}")
        state["gamma"] = g
        return s.real

    lo, hi = lambda_bracket
    root = brentq(growth, lo, hi, xtol=tol, rtol=1e-14)
    growth(root)
    return root, state["gamma"]


# --------------------------------------------------------------------------- synchronous whirl

def synchronous_whirl_speeds(film: LoadedFilm, rotor: SupportedRotor, lambda_range=(0.01, 20.0),
                             n: int = 200) -> dict[str, float | None]:
    """Rigid-body synchronous whirl speeds Λ of the two translatory modes (Fig. 3.4.15).

    γ = 1, damping dropped, isotropic film stiffness K_f = Re(Z̄_xx + Z̄_yy)/2 at
    γ = 1; the in-phase ("lower") and anti-phase ("upper") modes satisfy
    m̄𝓜² − 𝓜[K_f(1 + m̄) + K̄_p] + K_f K̄_p = 0 with 𝓜 = Λ²Q/72, solved for Λ
    (K_f depends on Λ) by :func:`scipy.optimize.brentq` after a scan.  A rigid
    support has only the lower mode, 𝓜 = K_f.  ``None`` when a mode has no
    synchronous speed in the range.
    """
    from scipy.optimize import brentq

    lo, hi = _check_range("lambda_range", lambda_range)

    def kf(lam):
        Z = film.impedance(lam, 1.0)
        return np.real(Z[..., 0, 0] + Z[..., 1, 1]) / 2.0

    def modes(k):
        k = np.asarray(k, float)
        if rotor.rigid:
            return k, np.full(k.shape, math.inf)
        mb, kp = rotor.mass_ratio, rotor.support_stiffness
        if mb == 0.0:
            return k * kp / (k + kp), np.full(k.shape, math.inf)
        b = k * (1 + mb) + kp
        disc = np.sqrt(np.maximum(b * b - 4 * mb * k * kp, 0.0))
        return (b - disc) / (2 * mb), (b + disc) / (2 * mb)

    out = {}
    lams = np.geomspace(lo, hi, n)
    k_scan = kf(lams)                       # one vectorised film evaluation for the scan
    for name, idx in (("lower", 0), ("upper", 1)):
        def f(lam, idx=idx):
            return lam**2 * rotor.rotor_mass / 72.0 - float(modes(kf(lam))[idx])
        vals = lams**2 * rotor.rotor_mass / 72.0 - modes(k_scan)[idx]
        root = None
        for a, b, fa, fb in zip(lams[:-1], lams[1:], vals[:-1], vals[1:]):
            if np.isfinite(fa) and np.isfinite(fb) and fa * fb < 0:
                root = brentq(f, a, b, xtol=1e-12)
                break
        out[name] = root
    return out


# --------------------------------------------------------------------------- the thesis' procedure

@dataclass(frozen=True)
class PrintoutRow:
    """One row of the thesis' procedure (section 3.3): γ where Im Δ first changes sign, and ERROR = Re Δ."""

    compressibility: float
    eccentricity: float
    gamma: float | None
    error: float | None


def thesis_procedure(params: _film.FilmParameters, rotor: SupportedRotor, compressibility, eccentricity,
                     gamma_start: float = 0.2, gamma_step: float = 0.01, gamma_max: float = 3.0) -> list[PrintoutRow]:
    """The thesis' own search (section 3.3), for the printout of Fig. 3.3.1.

    For each (Λ, ε₀) fed in: step γ upwards from ``gamma_start`` by
    ``gamma_step`` until Im Δ changes sign, refine that root of Im Δ
    (:func:`scipy.optimize.brentq`), and report ERROR = Re Δ there (negative:
    stable).  Δ is the determinant of 3.2.4 exactly as :func:`determinant`.
    This can jump between branches of Im Δ = 0; :func:`thresholds` does not.
    """
    from scipy.optimize import brentq

    rows = []
    for lam, eps in zip(np.atleast_1d(compressibility), np.atleast_1d(eccentricity)):
        lam, eps = float(lam), float(eps)

        def im(g):
            return determinant(_film.film_impedance(params, lam, eps, g), lam, g, rotor).imag

        gs = np.arange(gamma_start, gamma_max + gamma_step / 2, gamma_step)
        vals = determinant(_film.film_impedance(params, lam, eps, gs), lam, gs, rotor).imag
        hit = np.nonzero(np.sign(vals[:-1]) != np.sign(vals[1:]))[0]
        if len(hit) == 0:
            rows.append(PrintoutRow(lam, eps, None, None))
            continue
        k = hit[0]
        g = brentq(im, gs[k], gs[k + 1], xtol=1e-13)
        err = determinant(_film.film_impedance(params, lam, eps, g), lam, g, rotor).real
        rows.append(PrintoutRow(lam, eps, float(g), float(err)))
    return rows


# --------------------------------------------------------------------------- stability maps

@dataclass(frozen=True)
class BoundaryCurve:
    """A stability boundary at fixed C̄_p, followed through the (K̄_p, Λ) plane (Figs 3.4.6-3.4.14).

    Attributes
    ----------
    support_damping : float
        C̄_p of the curve.
    whirl : str
        "forward" or "backward".
    support_stiffness, compressibility, gamma : ndarray
        K̄_p, threshold Λ and threshold frequency ratio γ at each traced point,
        in tracing order (a fold in Λ appears as K̄_p turning back).
    kind : ndarray of str
        "onset" or "cessation" at each point (whether the speed line at that
        K̄_p becomes unstable or stable as Λ rises through the boundary).
    mode : ndarray of str
        "rotor" or "bearing" at each point (kinetic-energy share of the sleeve).
    ends : tuple of str
        Why the trace stopped at each end: "domain" (left the K̄_p, Λ or γ
        window) or "gap" (the corrector failed; the map has a gap there, and
        plotting must not draw through it).
    """

    support_damping: float
    whirl: str
    support_stiffness: np.ndarray
    compressibility: np.ndarray
    gamma: np.ndarray
    kind: np.ndarray
    mode: np.ndarray
    ends: tuple

    @property
    def label(self) -> str:
        """"lower" for a mainly rotor-mode boundary, "upper" for a bearing-mode one."""
        share_bearing = np.mean(self.mode == "bearing") if len(self.mode) else 0.0
        return "upper" if share_bearing > 0.5 else "lower"

    def as_rows(self) -> list[dict]:
        return [{"cp": self.support_damping, "kp": float(k), "lambda": float(l), "gamma": float(g),
                 "kind": str(t), "mode": str(m), "whirl": self.whirl, "boundary": self.label}
                for k, l, g, t, m in zip(self.support_stiffness, self.compressibility, self.gamma,
                                         self.kind, self.mode)]


@dataclass(frozen=True)
class Unresolved:
    """A place where the threshold search could not converge (a map marks it, never draws through it)."""

    support_stiffness: float
    compressibility: float
    gamma: float
    message: str


@dataclass(frozen=True)
class BoundaryMap:
    """The traced boundaries at one C̄_p, and the places the search could not resolve.

    Iterating over it (or indexing it) gives the :class:`BoundaryCurve` objects.
    """

    curves: tuple
    unresolved: tuple = ()

    def __iter__(self):
        return iter(self.curves)

    def __len__(self):
        return len(self.curves)

    def __getitem__(self, i):
        return self.curves[i]


class _Tracer:
    """Pseudo-arclength continuation of h_k(Λ, γ; K̄_p) = 0 in y = (Λ, γ, log₁₀ K̄_p)."""

    def __init__(self, film, rotor_mass, mass_ratio, cp, k, box, ds=0.01, ds_min=1e-4, ds_max=0.025):
        self.film, self.q, self.mb, self.cp, self.k = film, rotor_mass, mass_ratio, cp, k
        self.box = np.asarray(box, float)          # [[Λlo, Λhi], [γlo, γhi], [log Kp lo, hi]]
        self.w = 1.0 / (self.box[:, 1] - self.box[:, 0])
        self.ds, self.ds_min, self.ds_max = ds, ds_min, ds_max

    def _rotor(self, logkp):
        return SupportedRotor(self.q, self.mb, 10.0 ** logkp, self.cp)

    def residual_and_jacobian(self, y):
        lam, gam, u = y
        hl, hg, hu = 1e-6 * max(1.0, lam), 1e-6 * max(1.0, gam), 1e-6
        L = np.array([lam, lam + hl, lam - hl, lam, lam])
        G = np.array([gam, gam, gam, gam + hg, gam - hg])
        Z = self.film.impedance(L, G)
        hs = []
        for uu in (u, u + hu, u - hu):
            hs.append(mode_functions(Z, L, G, self._rotor(uu))[:, self.k])
        h0 = hs[0]
        cols = [(h0[1] - h0[2]) / (2 * hl), (h0[3] - h0[4]) / (2 * hg), (hs[1][0] - hs[2][0]) / (2 * hu)]
        J = np.array([[c.real for c in cols], [c.imag for c in cols]])
        return np.array([h0[0].real, h0[0].imag]), J

    @staticmethod
    def tangent(J):
        t = np.cross(J[0], J[1])
        n = np.linalg.norm(t)
        return t / n if n > 0 else t

    def inside(self, y):
        return bool(np.all(y >= self.box[:, 0]) and np.all(y <= self.box[:, 1]))

    def correct(self, y_pred, t, tol=1e-10, max_iter=10):
        y = y_pred.copy()
        for _ in range(max_iter):
            f, J = self.residual_and_jacobian(y)
            A = np.vstack([J, t * self.w**2])
            b = -np.concatenate([f, [np.dot(t * self.w**2, y - y_pred)]])
            try:
                dy = np.linalg.solve(A, b)
            except np.linalg.LinAlgError:
                return None
            y = y + dy
            if not np.all(np.isfinite(y)) or y[0] <= 0 or y[1] <= 0:
                return None
            if np.max(np.abs(dy) * self.w) < tol:
                f, J = self.residual_and_jacobian(y)
                return y, J
        return None

    def run(self, y0, direction, max_points=400):
        """Follow the curve from y0 (on it) in ``direction`` (+1/−1); returns (points, end reason)."""
        f, J = self.residual_and_jacobian(y0)
        t = self.tangent(J / self.w) * direction
        # metric: step in scaled coordinates; tangent computed in scaled space, mapped back
        pts = [y0]
        jacs = [J]
        ds = self.ds
        y = y0
        end = "domain"
        while len(pts) < max_points:
            ts = t / self.w                     # step direction in real coordinates
            ts = ts / np.linalg.norm(ts * self.w)
            res = self.correct(y + ds * ts, ts)
            if res is None:
                ds /= 2
                if ds < self.ds_min:
                    end = "gap"
                    break
                continue
            y_new, J_new = res
            t_new = self.tangent(J_new / self.w)
            if np.dot(t_new, t) < 0:
                t_new = -t_new
            if not self.inside(y_new):
                pts.append(y_new)
                jacs.append(J_new)
                break
            pts.append(y_new)
            jacs.append(J_new)
            y, t = y_new, t_new
            ds = min(ds * 1.5, self.ds_max)
        return pts, jacs, end


def trace_boundaries(film: LoadedFilm, rotor_mass: float, mass_ratio: float, support_damping: float,
                     kp_range=(0.1, 100.0), lambda_range=(0.1, 10.0), gamma_range=(0.02, 1.5),
                     n_seeds: int = 6, grid: ImpedanceGrid | None = None) -> list[BoundaryCurve]:
    """Every stability boundary at fixed C̄_p in the window, traced through folds (Figs 3.4.6-3.4.9).

    Seeds are the thresholds (:func:`thresholds`) on ``n_seeds`` speed lines
    at log-spaced K̄_p; from each seed not already on a traced curve the curve
    h_k(Λ, γ; K̄_p) = 0 is followed both ways by pseudo-arclength continuation
    in (Λ, γ, log₁₀ K̄_p) until it leaves the window or the corrector fails
    (recorded as a gap).  A fold — the boundary turning back in K̄_p — is an
    ordinary point of the curve; the band it encloses is stable at all speeds.

    Returns
    -------
    BoundaryMap
        Iterable over the :class:`BoundaryCurve` objects; ``.unresolved``
        lists the speed lines whose threshold search did not converge
        somewhere (where, and why), which a plot must mark.
    """
    cp = _check("support_damping C̄p", support_damping)
    klo, khi = _check_range("kp_range", kp_range)
    lo, hi = _check_range("lambda_range", lambda_range)
    glo, ghi = _check_range("gamma_range", gamma_range)
    if grid is None or grid.film is not film:
        grid = ImpedanceGrid.build(film, (lo, hi), (glo, ghi))
    box = [[lo, hi], [glo, ghi], [math.log10(klo), math.log10(khi)]]
    curves = []
    unresolved = []
    traced: list[tuple[int, np.ndarray]] = []
    w = 1.0 / (np.array(box)[:, 1] - np.array(box)[:, 0])
    for kp in np.geomspace(klo, khi, n_seeds):
        rotor = SupportedRotor(rotor_mass, mass_ratio, float(kp), cp)
        try:
            seeds = thresholds(film, rotor, (lo, hi), (glo, ghi), grid=grid)
        except ThresholdSearchError as exc:
            unresolved.append(Unresolved(float(kp), exc.compressibility, exc.gamma, str(exc)))
            seeds = exc.found
        for th in seeds:
            k = WHIRL_SENSES.index(th.whirl)
            y0 = np.array([th.compressibility, th.gamma, math.log10(kp)])
            if any(kk == k and _distance_to_polyline(y0, pts, w) < 2e-3 for kk, pts in traced):
                continue
            tr = _Tracer(film, rotor_mass, mass_ratio, cp, k, box)
            back, jb, end_b = tr.run(y0, -1)
            fwd, jf, end_f = tr.run(y0, +1)
            pts = np.array(back[::-1] + fwd[1:])
            jacs = jb[::-1] + jf[1:]
            traced.append((k, pts))
            curves.append(_make_curve(film, rotor_mass, mass_ratio, cp, k, pts, jacs, (end_b, end_f)))
    return BoundaryMap(tuple(curves), tuple(unresolved))


def _distance_to_polyline(y, pts, w) -> float:
    """Smallest scaled distance from point y to the polyline through pts (rows)."""
    p = np.asarray(pts) * w
    q = np.asarray(y) * w
    if len(p) == 1:
        return float(np.linalg.norm(p[0] - q))
    a, b = p[:-1], p[1:]
    ab = b - a
    t = np.clip(np.einsum("ij,ij->i", q - a, ab) / np.maximum(np.einsum("ij,ij->i", ab, ab), 1e-300), 0, 1)
    return float(np.min(np.linalg.norm(a + t[:, None] * ab - q, axis=1)))


def _make_curve(film, q, mb, cp, k, pts, jacs, ends) -> BoundaryCurve:
    kinds, modes = [], []
    for y, J in zip(pts, jacs):
        rotor = SupportedRotor(q, mb, 10.0 ** y[2], cp)
        kinds.append("onset" if np.linalg.det(J[:, :2]) < 0 else "cessation")
        Z = film.impedance(y[0], y[1])
        modes.append(mode_shape(null_vector(Z, y[0], y[1], rotor), mb).mode)
    return BoundaryCurve(cp, WHIRL_SENSES[k], 10.0 ** pts[:, 2], pts[:, 0], pts[:, 1],
                         np.array(kinds), np.array(modes), tuple(ends))


# --------------------------------------------------------------------------- rigid-support check (Lund)

def rigid_critical_mass(film: LoadedFilm, compressibility, gamma_range=(0.02, 1.5), n_gamma: int = 300):
    """Critical rotor inertia on a rigid support at each Λ: (γ, 𝓜_c) with 𝓜_c = Λ²Q_c/72 (Fig. 3.3.3).

    On a rigid support the threshold is z_f(γ) = 𝓜 for the forward
    eigen-impedance: Im z_f(γ) = 0 fixes γ (zero effective damping) and
    𝓜_c = Re z_f there; a heavier rotor is unstable.  Lund's threshold
    parameter M C ω²/((p_s − p_a)LD) equals 𝓜_c/(γ²(P̄_s − 1)), since
    m C ω²/(p_a LD) = Q Λ²/72.  The lowest such γ with Re z_f > 0 is taken;
    NaN where there is none (the film is then unstable for any mass, or stable
    for every mass), which a plot must show as a gap.
    """
    from scipy.optimize import brentq

    lam = np.atleast_1d(np.asarray(compressibility, float))
    glo, ghi = _check_range("gamma_range", gamma_range)
    gam = np.linspace(glo, ghi, n_gamma)
    out_g = np.full(lam.shape, np.nan)
    out_m = np.full(lam.shape, np.nan)
    zf = mode_impedances(film.impedance(lam[:, None], gam[None, :]))[..., 0]
    for i, L in enumerate(lam):
        im = zf[i].imag
        idx = np.nonzero((np.sign(im[:-1]) != np.sign(im[1:])) & (zf[i, :-1].real > 0))[0]
        if len(idx) == 0:
            continue
        j = idx[0]
        g = brentq(lambda x: mode_impedances(film.impedance(L, x))[0].imag, gam[j], gam[j + 1], xtol=1e-13)
        out_g[i] = g
        out_m[i] = mode_impedances(film.impedance(L, g))[0].real
    return out_g, out_m
