"""Appendix II: Boffey's 1969 symposium paper, a rigid rotor in a flexibly supported self-acting bearing.

The thesis reprints, as Appendix II, the paper *"The stability of a rigid rotor in a flexibly
supported self-acting gas journal bearing"* (Southampton Gas Bearing Symposium, April 1969,
paper 12).  An infinitely long self-acting bearing is described by Ausman's linearized-ph
solution of the time-dependent Reynolds equation; the bearing sleeve (mass m_B, transverse
inertia I_B) sits on an isoelastic, viscously damped support; translatory and conical whirl
are treated separately, each leading to a 10th-order characteristic polynomial.

Everything here is **dimensionless**, in the paper's groups (nomenclature page of the paper;
``/work/shared/notes/ausman-appendix2-theory.md`` §0 for the reconstruction):

=====================================  ====================================================
group (paper symbol)                   definition
=====================================  ====================================================
compressibility number H               H = 6 μ ω / p_a (R/C)²
loading parameter F0                   F0 = m_R g / (π D L p_a)
cylindrical stability parameter Ω      Ω = m_R ω² C / (π D L p_a)     (OCR "Si", held as Ω/H²)
conical stability parameter Y          Y = I_R ω² C / (π D L³ p_a)    (held as Y/H²)
mass ratio m'                          m_B / m_R
inertia ratio I'                       I_B / I_R
stiffness ratio k'                     k C / (π D L p_a)
damping ratio c'                       c / (12 π μ L (R/C)³)   (so c C ω/(π D L p_a) = c' H)
angular stiffness ratio τ'             τ C / (π D L³ p_a)
angular damping ratio ν'               ν / (12 π μ L³ (R/C)³)
gyroscopic ratio γ                     I_P / I_R
complex exponent σ                     σ = λ/ω (Im σ is the whirl ratio)
=====================================  ====================================================

Because H ∝ ω, "varying H (speed only)" holds Ω/H², Y/H², F0 and all the support ratios
fixed; the support damping enters as c' H (ν' H).

Equation numbers in the docstrings are those of the paper (Appendix II).  The OCR keeps the
prose and fragments of the formulae only; the equations were re-derived (notes §1-§10) and the
tests check every identity the notes list (§13).  Choices the OCR cannot settle are marked
**[interp.]**; parameters the OCR lost are *calibrated openly* by
:func:`calibrate_conical_fig4` and :func:`calibrate_rigid_conical_parameter`, never typed in.
"""
from __future__ import annotations

import functools
import math
from dataclasses import dataclass, field, replace
from numbers import Real

import numpy as np
from scipy.optimize import brentq, least_squares, linear_sum_assignment

from .validate import check_range

__all__ = [
    "PAPER_LOAD_PARAMETER", "PAPER_CYLINDRICAL_PARAMETER", "PAPER_MASS_RATIO", "PAPER_INERTIA_RATIO",
    "SteadyState", "FilmCoefficients", "WhirlSystem", "WhirlZone", "Calibration",
    "load_from_eccentricity", "steady_state", "film_force", "film_force_quadrature",
    "film_partials", "perturbation_coefficients", "film_impedance", "small_eccentricity_impedance",
    "polynomial_matrix", "characteristic_polynomial", "state_matrix", "bairstow", "roots",
    "track_roots", "whirl_zones", "sleeve_energy_share", "rigid_onset", "stability_map",
    "calibrate_rigid_conical_parameter", "calibrate_conical_fig4", "fig4_system",
    "fig4_sensitivity",
]

# --------------------------------------------------------------------------- the paper's base case
#: loading parameter F0 of the paper's computations (OCR "• = O2", read as F0 = 0.2; notes §12.5)
PAPER_LOAD_PARAMETER = 0.2
#: Ω/H² of the paper's computations (OCR "Si/H2 = 0.454")
PAPER_CYLINDRICAL_PARAMETER = 0.454
#: mass ratio m' = m_B/m_R of the paper's computations (OCR "Wi1 = 0.1")
PAPER_MASS_RATIO = 0.1
#: inertia ratio I' = I_B/I_R of the paper's computations (OCR "7:' = 0.1")
PAPER_INERTIA_RATIO = 0.1

#: the four numbers of the Fig. 4 narrative: lower onset, lower cessation, upper onset, upper cessation
FIG4_TARGETS = (0.53, 6.0, 3.7, 10.0)
#: the rigid-support conical onset of the paper ("approximately H = 0.6")
RIGID_CONICAL_ONSET = 0.6

#: H range scanned for Fig. 4 and the maps (the locus is formal below it: ε0 → 1 as H → 0)
DEFAULT_H_RANGE = (0.2, 16.0)


# --------------------------------------------------------------------------- validation helpers

def _number(name: str, value, *, low: float | None = None, low_open: bool = False,
            high: float | None = None) -> float:
    """``value`` as a finite float inside the stated range, or ValueError naming it."""
    if isinstance(value, bool) or not isinstance(value, (Real, np.floating, np.integer)):
        raise ValueError(f"{name} must be a real number; got {value!r}")
    v = float(value)
    rng = (f"{'>' if low_open else '>='} {low:g}" if low is not None else "") + \
          (f"{' and ' if low is not None else ''}<= {high:g}" if high is not None else "")
    if not math.isfinite(v):
        raise ValueError(f"{name} must be finite; got {value!r} (valid range: {rng or 'finite'})")
    if low is not None and (v < low or (low_open and v == low)):
        raise ValueError(f"{name} = {v:g} is out of range (valid range: {rng})")
    if high is not None and v > high:
        raise ValueError(f"{name} = {v:g} is out of range (valid range: {rng})")
    return v


def _h_array(name: str, H) -> np.ndarray:
    h = np.asarray(H, dtype=float)
    if not np.all(np.isfinite(h)) or np.any(h <= 0):
        raise ValueError(f"{name} (compressibility number H) must be finite and > 0; got {H!r}")
    return h


# --------------------------------------------------------------------------- film: Ausman's linearized ph

def _E(eps2):
    return np.sqrt(1.0 - eps2)


def film_force(eps_x, eps_y, A, B, form: str = "paper"):
    """Film force on the journal, eqs (9)-(10), in units of π D L p_a.

    Ausman's linearized-ph solution ψ = p h/(p_a C) = 1 + A cos θ + B sin θ with
    h/C = 1 − ε_x cos θ − ε_y sin θ; the force is the exact integral of P = ψ/h:

    W_x = −[ε_x/(E(1+E)) + (A(ε_x² + E ε_y²) + B(1−E) ε_x ε_y)/(E(1+E) ε²)]   (9)
    W_y = −[ε_y/(E(1+E)) + (A(1−E) ε_x ε_y + B(ε_y² + E ε_x²))/(E(1+E) ε²)]   (10)

    with E = √(1−ε²).  Dimensionless throughout.

    Parameters
    ----------
    eps_x, eps_y : float or array
        Eccentricity components of the journal relative to the sleeve (ε < 1).
    A, B : float or array
        The ph amplitudes.
    form : {"paper", "regular"}
        ``"paper"`` is (9)-(10) as printed (singular at ε = 0); ``"regular"`` the equivalent form
        W_x = −f[ε_x + A − g ε_y q], W_y = −f[ε_y + B + g ε_x q] with f = 1/(E(1+E)),
        g = 1/(1+E), q = A ε_y − B ε_x, which holds down to ε = 0 (notes §3).

    Returns
    -------
    (W_x, W_y) : tuple of float or arrays
    """
    ex, ey, A, B = (np.asarray(v, dtype=float) for v in (eps_x, eps_y, A, B))
    e2 = ex**2 + ey**2
    if np.any(e2 >= 1.0):
        raise ValueError(f"eccentricity ratio must be < 1; got max ε = {np.sqrt(e2.max()):.6g}")
    E = _E(e2)
    if form == "paper":
        d = E * (1.0 + E)
        wx = -(ex / d + (A * (ex**2 + E * ey**2) + B * (1.0 - E) * ex * ey) / (d * e2))
        wy = -(ey / d + (A * (1.0 - E) * ex * ey + B * (ey**2 + E * ex**2)) / (d * e2))
    elif form == "regular":
        f = 1.0 / (E * (1.0 + E))
        g = 1.0 / (1.0 + E)
        q = A * ey - B * ex
        wx = -f * (ex + A - g * ey * q)
        wy = -f * (ey + B + g * ex * q)
    else:
        raise ValueError(f"form must be 'paper' or 'regular'; got {form!r}")
    return wx, wy


def film_force_quadrature(eps_x: float, eps_y: float, A: float, B: float, n: int = 256):
    """Film force on the journal by direct quadrature of P = ψ/h (units π D L p_a).

    W = −(1/2π) ∮ P (cos θ, sin θ) dθ with ψ = 1 + A cos θ + B sin θ and
    h = 1 − ε_x cos θ − ε_y sin θ; the trapezium rule on a periodic integrand converges
    geometrically.  An independent check of :func:`film_force` (notes §13.1).
    """
    n = int(_number("n", n, low=8))
    th = 2.0 * np.pi * np.arange(n) / n
    h = 1.0 - eps_x * np.cos(th) - eps_y * np.sin(th)
    if np.any(h <= 0):
        raise ValueError("eccentricity ratio must be < 1 (film thickness touches zero)")
    P = (1.0 + A * np.cos(th) + B * np.sin(th)) / h
    return -float(np.mean(P * np.cos(th))), -float(np.mean(P * np.sin(th)))


def load_from_eccentricity(eps, H):
    """Loading parameter F0 on the steady locus at eccentricity ε0 and compressibility H, eqs (25)-(26).

    Closed form of (25)-(26) with A0, B0 from (21)-(22) (notes §6):
    F0 = ε0 H √(H² + E0²) / (E0 (1+E0)(1+H²)), E0 = √(1−ε0²).  Dimensionless.
    """
    eps = np.asarray(eps, dtype=float)
    H = np.asarray(H, dtype=float)
    E = _E(eps**2)
    return eps * H * np.sqrt(H**2 + E**2) / (E * (1.0 + E) * (1.0 + H**2))


@dataclass(frozen=True)
class SteadyState:
    """Steady equilibrium of the journal in its sleeve (eqs 21-26); dimensionless.

    Attributes
    ----------
    load_parameter : float
        F0 = m_R g/(π D L p_a).
    compressibility : float or ndarray
        H.
    eccentricity : float or ndarray
        ε0.
    attitude : float or ndarray
        φ0 in radians, from the load line (x) towards the direction of rotation (y):
        tan φ0 = E0/H.
    eps_x, eps_y, A0, B0 : float or ndarray
        Components of ε0 and the constant ph amplitudes of (21)-(22).
    """

    load_parameter: float
    compressibility: object
    eccentricity: object
    attitude: object
    eps_x: object
    eps_y: object
    A0: object
    B0: object

    @property
    def attitude_deg(self):
        """Attitude angle φ0 in degrees."""
        return np.degrees(self.attitude)


def _eps_from_load_scalar(F0: float, H: float) -> float:
    """ε0 on the locus of F0 at one H (Brent's method on the closed form)."""
    def f(e):
        E = math.sqrt(1.0 - e * e)
        return e * H * math.sqrt(H * H + E * E) / (E * (1.0 + E) * (1.0 + H * H)) - F0
    return brentq(f, 0.0, 1.0 - 1e-16, xtol=1e-15, rtol=4 * np.finfo(float).eps, maxiter=200)


def _eps_from_load(F0: float, H: np.ndarray) -> np.ndarray:
    """ε0 solving F0 = load_from_eccentricity(ε0, H), vectorised bisection (H array)."""
    if H.size <= 4:
        return np.array([_eps_from_load_scalar(F0, float(h)) for h in H])
    lo = np.zeros_like(H)
    hi = np.ones_like(H)
    # F0(ε) increases monotonically from 0 (ε = 0) to ∞ (ε → 1); 56 bisections reach 1e-17.
    for _ in range(56):
        mid = 0.5 * (lo + hi)
        up = load_from_eccentricity(mid, H) > F0
        hi = np.where(up, mid, hi)
        lo = np.where(up, lo, mid)
    return 0.5 * (lo + hi)


def steady_state(load_parameter: float, compressibility) -> SteadyState:
    """Steady-state journal position for loading parameter F0 at compressibility H (Fig. 3).

    Solves (25)-(26) through their closed form (notes §6): tan φ0 = E0/H and
    F0 = ε0 H √(H²+E0²)/(E0(1+E0)(1+H²)).  Dimensionless (paper groups).

    Parameters
    ----------
    load_parameter : float
        F0 = m_R g/(π D L p_a) > 0.
    compressibility : float or array
        H > 0.

    Returns
    -------
    SteadyState
    """
    F0 = _number("load_parameter (F0)", load_parameter, low=0.0, low_open=True)
    H = _h_array("compressibility", compressibility)
    scalar = H.ndim == 0
    Ha = np.atleast_1d(H)
    eps = _eps_from_load(F0, Ha)
    E = _E(eps**2)
    phi = np.arctan2(E, Ha)
    ex, ey = eps * np.cos(phi), eps * np.sin(phi)
    A0 = (-ex + Ha * ey) / (1.0 + Ha**2)
    B0 = -(Ha * ex + ey) / (1.0 + Ha**2)
    out = (Ha, eps, phi, ex, ey, A0, B0)
    if scalar:
        out = tuple(float(v[0]) for v in out)
    return SteadyState(F0, *out)


def film_partials(eps_x, eps_y, H):
    """Partial derivatives of the film force (9)-(10) at the quasi-static A0, B0 (notes §7).

    E is differentiated (∂E/∂ε_x = −ε_x/E); A0, B0 are those of (21)-(22) at (ε_x, ε_y, H).
    Units π D L p_a per unit ε (or per unit A, B).  With Δ = E³(1+E)²(1+H²):

    W_x,εx = −[E²(1+E)(1+H²) − E²ε_y² + 2HE²ε_xε_y + (1+2E)H²ε_x²]/Δ, and so on.

    Returns
    -------
    dict with keys ``"xex", "xey", "yex", "yey", "xA", "xB", "yA", "yB"`` (x-force by ε_x, ...).
    """
    ex, ey, H = (np.asarray(v, dtype=float) for v in (eps_x, eps_y, H))
    E = _E(ex**2 + ey**2)
    D = E**3 * (1.0 + E) ** 2 * (1.0 + H**2)
    base = E**2 * (1.0 + E) * (1.0 + H**2)
    k = (1.0 + 2.0 * E) * H**2
    xex = -(base - E**2 * ey**2 + 2 * H * E**2 * ex * ey + k * ex**2) / D
    yey = -(base - E**2 * ex**2 - 2 * H * E**2 * ex * ey + k * ey**2) / D
    cross = (H * E**2 * (ex**2 - ey**2) - (E**2 + k) * ex * ey) / D
    d2 = E * (1.0 + E) ** 2
    return {"xex": xex, "xey": cross, "yex": cross.copy(), "yey": yey,
            "xA": -(1.0 + E - ey**2) / d2, "yB": -(1.0 + E - ex**2) / d2,
            "xB": -ex * ey / d2, "yA": -ex * ey / d2}


@dataclass(frozen=True)
class FilmCoefficients:
    """The seven constant coefficients G1...G7 of the linear film terms (notes §7); dimensionless.

    W_xt = G1 A_t + G2 B_t + G3 A_t' + G4 B_t',  W_yt = G5 A_t + G6 B_t + G4 A_t' + G7 B_t'
    (units π D L p_a; primes d/dτ, τ = ω t).  The numbering is the reconstruction's **[interp.]**:
    compare polynomials or roots, not G's by index, against another implementation.
    """

    steady: SteadyState
    G1: object
    G2: object
    G3: object
    G4: object
    G5: object
    G6: object
    G7: object

    def as_tuple(self):
        return (self.G1, self.G2, self.G3, self.G4, self.G5, self.G6, self.G7)


def perturbation_coefficients(load_parameter: float, compressibility) -> FilmCoefficients:
    """G1...G7 at a point of the steady locus of F0 (Ausman's constant coefficients; paper after eq. 30).

    Linearise (9)-(10) about the steady state and eliminate ε_xt, ε_yt with (23)-(24):
    G1 = W_x,A − W_x,εx + H W_x,εy,  G2 = W_x,B − H W_x,εx − W_x,εy,  G3 = −2H W_x,εx,
    G4 = −2H W_x,εy,  G5 = W_y,A − W_y,εx + H W_y,εy,  G6 = W_y,B − H W_y,εx − W_y,εy,
    G7 = −2H W_y,εy.  Dimensionless (paper groups).
    """
    s = steady_state(load_parameter, compressibility)
    H = np.asarray(s.compressibility, dtype=float)
    d = film_partials(s.eps_x, s.eps_y, H)
    g = (d["xA"] - d["xex"] + H * d["xey"], d["xB"] - H * d["xex"] - d["xey"], -2 * H * d["xex"],
         -2 * H * d["xey"], d["yA"] - d["yex"] + H * d["yey"], d["yB"] - H * d["yex"] - d["yey"],
         -2 * H * d["yey"])
    if np.ndim(s.compressibility) == 0:
        g = tuple(float(v) for v in g)
    return FilmCoefficients(s, *g)


@functools.lru_cache(maxsize=64)
def _coefficients_cached(F0: float, h_bytes: bytes):
    """G1...G7 on an H grid, cached (a map re-uses one grid for every support)."""
    return perturbation_coefficients(F0, np.frombuffer(h_bytes, dtype=float)).as_tuple()


def _film_blocks(G, H, sigma):
    """2×2 film matrix W_t = 𝒢(σ)·(A, B) and ε_t = ℰ(σ)·(A, B), at complex σ (broadcasting)."""
    G1, G2, G3, G4, G5, G6, G7 = G
    s = sigma
    Gm = np.array([[G1 + G3 * s, G2 + G4 * s], [G5 + G4 * s, G6 + G7 * s]])
    Em = np.array([[-(1 + 2 * H * s), -H * np.ones_like(s)], [H * np.ones_like(s), -(1 + 2 * H * s)]])
    return Gm, Em


def film_impedance(load_parameter: float, compressibility: float, sigma: complex) -> np.ndarray:
    """2×2 dynamic film impedance 𝒵(σ): (W_xt, W_yt) = 𝒵 (ε_xt, ε_yt) for motion ∝ e^{σ τ}.

    𝒵 = 𝒢(σ) ℰ(σ)⁻¹ with 𝒢 from G1...G7 and ℰ from (23)-(24).  Units π D L p_a per unit ε.
    As ε0 → 0 it tends to the isotropic classical first-order result
    (:func:`small_eccentricity_impedance`).
    """
    c = perturbation_coefficients(load_parameter, compressibility)
    Gm, Em = _film_blocks(c.as_tuple(), float(compressibility), complex(sigma))
    return Gm.astype(complex) @ np.linalg.inv(Em.astype(complex))


def small_eccentricity_impedance(compressibility, sigma):
    """Classical first-order perturbation impedance of the unloaded long bearing (notes §9).

    W_x + i W_y = z (ε_x + i ε_y) with z = −½ (2Hσ − iH)/(1 + 2Hσ − iH); units π D L p_a.
    Zero at σ = i/2: the unloaded bearing is neutral at exactly half-speed whirl.
    """
    H = np.asarray(compressibility, dtype=float)
    s = np.asarray(sigma, dtype=complex)
    return -0.5 * (2 * H * s - 1j * H) / (1 + 2 * H * s - 1j * H)


# --------------------------------------------------------------------------- the rotor-bearing system

_MODES = ("translatory", "conical")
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
        F0 = m_R g/(π D L p_a) > 0; fixes the steady locus for both modes.
    inertia_parameter : float
        Translatory: Ω/H² with Ω = m_R ω² C/(π D L p_a) (OCR "Si/H2").
        Conical: Y/H² with Y = I_R ω² C/(π D L³ p_a).  > 0.
    mass_ratio : float
        Translatory: m' = m_B/m_R.  Conical: the inertia ratio I' = I_B/I_R.  > 0 for a
        flexible support (ignored when ``stiffness`` is None).
    stiffness : float or None
        Translatory: k' = k C/(π D L p_a).  Conical: τ' = τ C/(π D L³ p_a).  >= 0;
        ``None`` is the rigid support (the polynomial drops from order 10 to 6).
    damping : float
        Translatory: c' = c/(12 π μ L (R/C)³).  Conical: ν' = ν/(12 π μ L³ (R/C)³).  >= 0.
    gyroscopic_ratio : float
        γ = I_P/I_R (conical only; the paper neglects it except in Fig. 8).  >= 0.
    gyroscopic_sign : {"physical", "reversed"}
        ``"physical"`` (default): spin +ω ẑ, the sense of the film's rotation, as in (5)-(6) of the
        reconstruction; it stiffens forward precession.  ``"reversed"``: the opposite coupling sign,
        the one that reproduces the paper's "destabilising" statement about Fig. 8 (notes §12.9).
        Not physical for this film; a named option for the comparison only.
    """

    mode: str
    load_parameter: float
    inertia_parameter: float
    mass_ratio: float = PAPER_MASS_RATIO
    stiffness: float | None = None
    damping: float = 0.0
    gyroscopic_ratio: float = 0.0
    gyroscopic_sign: str = "physical"

    def __post_init__(self):
        if self.mode not in _MODES:
            raise ValueError(f"mode must be one of {_MODES}; got {self.mode!r}")
        _number("load_parameter (F0)", self.load_parameter, low=0.0, low_open=True)
        name = "inertia_parameter (Ω/H²)" if self.mode == "translatory" else "inertia_parameter (Y/H²)"
        _number(name, self.inertia_parameter, low=0.0, low_open=True)
        if self.stiffness is not None:
            _number("stiffness (k')" if self.mode == "translatory" else "stiffness (τ')",
                    self.stiffness, low=0.0)
            _number("mass_ratio (m')" if self.mode == "translatory" else "mass_ratio (I')",
                    self.mass_ratio, low=0.0, low_open=True)
        _number("damping (c')" if self.mode == "translatory" else "damping (ν')", self.damping, low=0.0)
        _number("gyroscopic_ratio (I_P/I_R)", self.gyroscopic_ratio, low=0.0)
        if self.gyroscopic_ratio and self.mode != "conical":
            raise ValueError("gyroscopic_ratio applies to conical whirl only; got mode='translatory'")
        if self.gyroscopic_sign not in _GYRO_SIGNS:
            raise ValueError(f"gyroscopic_sign must be one of {_GYRO_SIGNS}; got {self.gyroscopic_sign!r}")

    @property
    def rigid(self) -> bool:
        """True for the rigidly supported bearing (C_t = D_t = 0)."""
        return self.stiffness is None

    @property
    def degree(self) -> int:
        """Order of the characteristic polynomial: 10 (flexible support) or 6 (rigid)."""
        return 6 if self.rigid else 10

    def equivalent_translatory(self):
        """Groups of the equivalent translatory problem (notes §10).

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

def _pmul(a, b):
    """Product of batched ascending-coefficient polynomials a[..., i], b[..., j]."""
    n = a.shape[-1] + b.shape[-1] - 1
    out = np.zeros(np.broadcast_shapes(a.shape[:-1], b.shape[:-1]) + (n,), dtype=np.result_type(a, b))
    for i in range(a.shape[-1]):
        out[..., i:i + b.shape[-1]] += a[..., i:i + 1] * b
    return out


def _padd(*polys):
    n = max(p.shape[-1] for p in polys)
    shape = np.broadcast_shapes(*(p.shape[:-1] for p in polys))
    out = np.zeros(shape + (n,), dtype=np.result_type(*polys))
    for p in polys:
        out[..., :p.shape[-1]] += p
    return out


def _stack(*cols):
    """Ascending polynomial coefficients from per-power arrays (broadcast to a common shape)."""
    cols = np.broadcast_arrays(*[np.asarray(c, dtype=float) for c in cols])
    return np.stack(cols, axis=-1)


def _blocks(system: WhirlSystem, H):
    """Polynomial blocks of the 4×4 matrix of (35)-(38) / (45)-(48), ascending in σ, batched over H.

    Returns P (rotor rows, A/B columns), K (rotor rows, C/D columns), Q (support rows, A/B
    columns) as 2×2 lists of arrays of shape (nH, deg+1), and S (support rows' diagonal).
    """
    H = np.atleast_1d(_h_array("compressibility", H))
    om_h2, m, k, c, gam = system.equivalent_translatory()
    G1, G2, G3, G4, G5, G6, G7 = _coefficients_cached(float(system.load_parameter), H.tobytes())
    Om = om_h2 * H**2
    z = np.zeros_like(H)
    P = [[_stack(G1, G3 - gam * Om * H, Om, 2 * Om * H),
          _stack(G2, G4 + gam * Om, Om * H + 2 * gam * Om * H, z)],
         [_stack(G5, G4 - gam * Om, -Om * H - 2 * gam * Om * H, z),
          _stack(G6, G7 - gam * Om * H, Om, 2 * Om * H)]]
    K = [[_stack(z, z, -Om), _stack(z, -gam * Om, z)],
         [_stack(z, gam * Om, z), _stack(z, z, -Om)]]
    Q = [[_stack(G1, G3), _stack(G2, G4)], [_stack(G5, G4), _stack(G6, G7)]]
    S = None if k is None else _stack(k + z, c * H, m * Om)
    return H, P, K, Q, S


def polynomial_matrix(system: WhirlSystem, compressibility: float, sigma: complex) -> np.ndarray:
    """The matrix of eqs (35)-(38) (translatory) or of (45)-(48) ×12 (conical) at one σ.

    Columns (A1, B1, C1, D1); 4×4 for a flexible support, 2×2 (A1, B1) for a rigid one.
    Dimensionless (paper groups).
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
    """
    scalar = np.ndim(compressibility) == 0
    H, P, K, Q, S = _blocks(system, compressibility)
    if system.rigid:
        T = P
    else:
        T = [[_padd(_pmul(S, P[i][j]), -(_pmul(K[i][0], Q[0][j]) + _pmul(K[i][1], Q[1][j])))
              for j in range(2)] for i in range(2)]
    det = _padd(_pmul(T[0][0], T[1][1]), -_pmul(T[0][1], T[1][0]))
    det = det[..., :system.degree + 1][..., ::-1]
    return det[0] if scalar else det


def state_matrix(system: WhirlSystem, compressibility) -> np.ndarray:
    """First-order (state-space) form of the linear equations (27)-(30) / (45)-(48), batched over H.

    State (A, A', A'', B, B', B'', C, C', D, D') (the first six for a rigid support); primes are
    d/dτ.  The eigenvalues are the roots σ of the characteristic polynomial; they need no
    determinant expansion, hence an independent check.  Dimensionless.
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


# --------------------------------------------------------------------------- root tracking and zones

def track_roots(system: WhirlSystem, h_grid) -> np.ndarray:
    """Roots along an increasing H grid, reordered so that column j follows one branch (notes §11).

    Successive root sets are matched by minimum total distance in the complex plane (Hungarian
    assignment, :func:`scipy.optimize.linear_sum_assignment`), so that a zone belongs to a root
    branch and not to max Re σ.  Returns a complex array of shape (len(h_grid), degree).
    """
    h = _h_array("h_grid", h_grid)
    if h.ndim != 1 or h.size < 2 or np.any(np.diff(h) <= 0):
        raise ValueError("h_grid must be a strictly increasing 1-D array of at least 2 values of H")
    r = roots(system, h)
    out = np.empty_like(r)
    out[0] = r[0]
    for i in range(1, len(h)):
        cost = np.abs(out[i - 1][:, None] - r[i][None, :])
        _, col = linear_sum_assignment(cost)
        out[i] = r[i][col]
    return out


@dataclass(frozen=True)
class WhirlZone:
    """One unstable zone of one root branch; dimensionless.

    Attributes
    ----------
    onset, cessation : float or None
        H where Re σ of the branch crosses zero upwards / downwards.  ``onset`` is None when the
        branch is already unstable at the start of the range scanned, ``cessation`` None when it
        is still unstable at its end.
    whirl_onset, whirl_cessation : float or None
        Whirl ratio Im σ (orbital speed / rotor speed) at the crossings.
    sleeve_share_onset, sleeve_share_cessation : float or None
        Share of the kinetic energy carried by the bearing sleeve in the critical mode at the
        crossings (small: a rotor mode; near 1: a bearing mode).  None for a rigid support.
    branch : int
        Column of :func:`track_roots` the zone lives on.
    peak_growth : float
        Largest Re σ of the branch inside the zone on the scan grid.
    """

    onset: float | None
    cessation: float | None
    whirl_onset: float | None
    whirl_cessation: float | None
    sleeve_share_onset: float | None
    sleeve_share_cessation: float | None
    branch: int
    peak_growth: float

    def as_dict(self) -> dict:
        return {"onset": self.onset, "cessation": self.cessation, "whirl_onset": self.whirl_onset,
                "whirl_cessation": self.whirl_cessation,
                "sleeve_share_onset": self.sleeve_share_onset,
                "sleeve_share_cessation": self.sleeve_share_cessation,
                "branch": self.branch, "peak_growth": self.peak_growth}


def _nearest_root(system, H, target):
    r = roots(system, float(H))
    return r[np.argmin(np.abs(r - target))]


def _bisect_crossing(system, h_a, h_b, r_a, r_b, xtol=1e-10):
    """H in (h_a, h_b) where the branch through r_a, r_b has Re σ = 0; returns (H, σ)."""
    la, lb = math.log(h_a), math.log(h_b)

    def branch_root(lh):
        t = (lh - la) / (lb - la)
        return _nearest_root(system, math.exp(lh), (1 - t) * r_a + t * r_b)

    try:
        lh = brentq(lambda x: branch_root(x).real, la, lb, xtol=xtol, rtol=4 * np.finfo(float).eps)
    except ValueError as exc:
        raise ValueError(f"crossing of Re σ = 0 between H = {h_a:.6g} and {h_b:.6g} could not be "
                         f"bracketed on its branch (root tracking lost the branch): {exc}") from exc
    return math.exp(lh), complex(branch_root(lh))


def sleeve_energy_share(system: WhirlSystem, compressibility: float, sigma: complex) -> float:
    """Share of the kinetic energy carried by the bearing sleeve in the mode of root σ.

    The null vector (A1, B1, C1, D1) of :func:`polynomial_matrix` gives the sleeve motion
    (C1, D1) and the rotor's absolute motion (C1 + ε_x1, D1 + ε_y1) with ε from (23)-(24); with
    masses m' and 1 (translatory) or inertias I' and 1 (conical):
    share = m'|C,D|² / (m'|C,D|² + |C+ε_x, D+ε_y|²).  None for a rigid support.  Dimensionless.
    """
    if system.rigid:
        return None
    Mx = polynomial_matrix(system, compressibility, sigma)
    _, _, vh = np.linalg.svd(Mx)
    v = vh[-1].conj()
    A1, B1, C1, D1 = v
    H = float(compressibility)
    ex = -(1 + 2 * H * sigma) * A1 - H * B1
    ey = -(1 + 2 * H * sigma) * B1 + H * A1
    sleeve = system.mass_ratio * (abs(C1) ** 2 + abs(D1) ** 2)
    rotor = abs(C1 + ex) ** 2 + abs(D1 + ey) ** 2
    return float(sleeve / (sleeve + rotor))


def whirl_zones(system: WhirlSystem, h_range=DEFAULT_H_RANGE, n: int = 240,
                energy: bool = True) -> list[WhirlZone]:
    """Unstable zones of every root branch over a range of H (onset, cessation, whirl ratios).

    The roots are tracked on ``n`` log-spaced values of H (:func:`track_roots`); each change of
    sign of Re σ on a branch is located by Brent's method on that branch.  Conjugate branches
    (Im σ < 0) are mirror images and are dropped.  Zones are sorted by onset.

    Parameters
    ----------
    system : WhirlSystem
    h_range : (float, float)
        0 < LO < HI.  Do not scan down towards H = 0: ε0 → 1 there (notes §11).
    n : int
        Number of grid values of H (>= 20).  The lower-zone cessation is nearly tangential;
        the crossing itself is bisected, so ``n`` only has to resolve the sign pattern.
    energy : bool
        Compute the sleeve's kinetic-energy share at each crossing.

    Returns
    -------
    list of WhirlZone
    """
    lo, hi = check_range("h_range", h_range)
    n = int(_number("n", n, low=20))
    h = np.geomspace(lo, hi, n)
    tr = track_roots(system, h)
    zones = []
    for j in range(tr.shape[1]):
        re = tr[:, j].real
        unstable = re > 0
        if not unstable.any():
            continue
        # crossings between grid points i and i+1
        idx = np.nonzero(unstable[1:] != unstable[:-1])[0]
        events = []
        for i in idx:
            Hc, sc = _bisect_crossing(system, h[i], h[i + 1], tr[i, j], tr[i + 1, j])
            events.append(("onset" if unstable[i + 1] else "cessation", Hc, sc, i))
        start = None if not unstable[0] else (None, None, 0)
        cur = start
        for kind, Hc, sc, i in events:
            if kind == "onset":
                cur = (Hc, sc, i + 1)
            else:
                zones.append((j, cur, (Hc, sc, i)))
                cur = None
        if cur is not None:
            zones.append((j, cur, None))
    out = []
    for j, on, off in zones:
        i0 = on[2]
        i1 = off[2] if off is not None else len(h) - 1
        seg = tr[i0:i1 + 1, j]
        mid = seg[np.argmax(seg.real)] if seg.size else (on[1] if on[1] is not None else off[1])
        if mid.imag < -1e-12:
            continue        # the conjugate of a branch already listed
        son, soff = on[1], (off[1] if off else None)
        out.append(WhirlZone(
            onset=on[0], cessation=off[0] if off else None,
            whirl_onset=None if son is None else abs(son.imag),
            whirl_cessation=None if soff is None else abs(soff.imag),
            sleeve_share_onset=(sleeve_energy_share(system, on[0], son)
                                if energy and son is not None else None),
            sleeve_share_cessation=(sleeve_energy_share(system, off[0], soff)
                                    if energy and soff is not None else None),
            branch=int(j), peak_growth=float(seg.real.max()) if seg.size else 0.0))
    out.sort(key=lambda z: -np.inf if z.onset is None else z.onset)
    return out


def rigid_onset(system: WhirlSystem, h_range=DEFAULT_H_RANGE, n: int = 160) -> float | None:
    """Lowest whirl onset H of the rigidly supported bearing (support fields ignored).

    Returns None if the bearing is stable over the whole range.
    """
    rig = system.with_(stiffness=None)
    zs = [z for z in whirl_zones(rig, h_range, n, energy=False) if z.onset is not None]
    return min((z.onset for z in zs), default=None)


# --------------------------------------------------------------------------- maps (Figs 4, 6, 7, 8, 9, 10)

@dataclass(frozen=True)
class StabilityMap:
    """Whirl zones over a grid of support stiffness and damping ratios; dimensionless.

    Attributes
    ----------
    base : WhirlSystem
        The system whose ``stiffness`` and ``damping`` were replaced.
    stiffness, damping : ndarray
        The grid axes (k', c' for translatory; τ', ν' for conical whirl).
    h_range : (float, float)
    zones : tuple of tuple of list[WhirlZone]
        ``zones[i][j]`` for ``damping[i]``, ``stiffness[j]``.
    """

    base: WhirlSystem
    stiffness: np.ndarray
    damping: np.ndarray
    h_range: tuple
    zones: tuple = field(repr=False)

    @property
    def stable_everywhere(self) -> np.ndarray:
        """Boolean array (damping × stiffness): no unstable zone anywhere in ``h_range``."""
        return np.array([[len(z) == 0 for z in row] for row in self.zones])

    def boundaries(self, i: int):
        """Onset and cessation H of every zone at ``damping[i]`` as arrays over stiffness.

        Returns ``(lower_onset, lower_cessation, upper_onset, upper_cessation)`` of the rotor-mode
        and bearing-mode zones of :func:`classify_zones`; NaN where a zone does not exist or its
        end lies outside the range.
        """
        out = np.full((4, len(self.stiffness)), np.nan)
        for j, zs in enumerate(self.zones[i]):
            lower, upper = classify_zones(zs)
            for k, z in ((0, lower), (2, upper)):
                if z is not None:
                    out[k, j] = np.nan if z.onset is None else z.onset
                    out[k + 1, j] = np.nan if z.cessation is None else z.cessation
        return tuple(out)


def classify_zones(zones: list[WhirlZone]):
    """Split a list of zones into (lower, upper) as in the paper's Fig. 4, by the critical mode.

    *lower* is the earliest zone whose critical mode is a rotor mode (sleeve energy share at
    onset below one half), *upper* the earliest whose mode is a bearing mode (share of one half
    or more); either may be None (notes §11).  Without sleeve shares (``energy=False`` or a
    rigid support) the zones are taken in order of onset.
    """
    if not zones:
        return None, None
    if all(z.sleeve_share_onset is None for z in zones):
        return zones[0], (zones[1] if len(zones) > 1 else None)
    rotor = [z for z in zones if z.sleeve_share_onset is not None and z.sleeve_share_onset < 0.5]
    bearing = [z for z in zones if z.sleeve_share_onset is not None and z.sleeve_share_onset >= 0.5]
    return (rotor[0] if rotor else None), (bearing[0] if bearing else None)


def stability_map(base: WhirlSystem, stiffness_values, damping_values, h_range=DEFAULT_H_RANGE,
                  n: int = 160, energy: bool = True) -> StabilityMap:
    """Whirl zones of ``base`` for every (stiffness, damping) pair (Figs 4, 6, 7-10).

    Parameters
    ----------
    base : WhirlSystem
        Flexible-support system (its stiffness and damping are replaced).
    stiffness_values, damping_values : array_like
        k', c' (translatory) or τ', ν' (conical); each >= 0.
    h_range : (float, float)
    n : int
        H grid per system (see :func:`whirl_zones`).
    energy : bool
        Compute sleeve energy shares (needed to tell the upper zone apart).
    """
    k = np.atleast_1d(np.asarray(stiffness_values, dtype=float))
    c = np.atleast_1d(np.asarray(damping_values, dtype=float))
    if k.size == 0 or c.size == 0:
        raise ValueError("stiffness_values and damping_values must not be empty")
    if np.any(k < 0) or np.any(c < 0) or not (np.all(np.isfinite(k)) and np.all(np.isfinite(c))):
        raise ValueError("stiffness and damping values must be finite and >= 0")
    if base.rigid:
        raise ValueError("stability_map needs a flexible-support base system (stiffness not None)")
    rng = check_range("h_range", h_range)
    zones = tuple(tuple(whirl_zones(base.with_(stiffness=float(kj), damping=float(ci)), rng, n,
                                    energy=energy) for kj in k) for ci in c)
    return StabilityMap(base, k, c, rng, zones)


# --------------------------------------------------------------------------- calibrations (open)

@dataclass(frozen=True)
class Calibration:
    """Result of an open calibration of parameters the OCR lost; dimensionless.

    Attributes
    ----------
    parameters : dict
        Fitted values by name.
    data : dict
        The paper's numbers used, by name.
    fitted : dict
        The model's values of those numbers at the fitted parameters.
    n_data, n_parameters : int
    method : str
        What was done, in one line.
    """

    parameters: dict
    data: dict
    fitted: dict
    n_data: int
    n_parameters: int
    method: str


@functools.lru_cache(maxsize=8)
def calibrate_rigid_conical_parameter(load_parameter: float = PAPER_LOAD_PARAMETER,
                                      target_onset: float = RIGID_CONICAL_ONSET,
                                      gyroscopic_ratio: float = 0.0) -> Calibration:
    """Y/H² such that the rigid-support conical onset is ``target_onset`` (paper: "approximately H = 0.6").

    Y/H² is illegible in the OCR ("YIN2 = ", blank).  One number (the rigid onset) fixes one
    parameter: Brent's method on log(Y/H²) over [1e-3, 10] (the onset falls monotonically as the
    rotor inertia grows).  Deterministic; cached.  Dimensionless.
    """
    F0 = _number("load_parameter (F0)", load_parameter, low=0.0, low_open=True)
    tgt = _number("target_onset", target_onset, low=DEFAULT_H_RANGE[0], low_open=True,
                  high=DEFAULT_H_RANGE[1])

    def f(ly):
        o = rigid_onset(WhirlSystem("conical", F0, math.exp(ly), gyroscopic_ratio=gyroscopic_ratio))
        return (o if o is not None else DEFAULT_H_RANGE[1]) - tgt

    try:
        ly = brentq(f, math.log(1e-3), math.log(10.0), xtol=1e-12)
    except ValueError as exc:
        raise ValueError(f"no Y/H² in [1e-3, 10] gives a rigid conical onset at H = {tgt:g} "
                         f"for F0 = {F0:g}: {exc}") from exc
    y = math.exp(ly)
    onset = rigid_onset(WhirlSystem("conical", F0, y, gyroscopic_ratio=gyroscopic_ratio))
    return Calibration({"Y_over_H2": y}, {"rigid_onset": tgt}, {"rigid_onset": onset}, 1, 1,
                       "Brent root of rigid-support conical onset(Y/H²) − target")


def fig4_system(stiffness: float | None = None, damping: float | None = None,
                inertia_parameter: float | None = None, **changes) -> WhirlSystem:
    """The conical system of Fig. 4: F0 = 0.2, I' = 0.1, calibrated Y/H², fitted τ', ν' by default.

    Any field can be overridden (e.g. ``mass_ratio=0.05`` for Fig. 7, ``gyroscopic_ratio`` for
    Fig. 8).  Dimensionless (paper groups).
    """
    if stiffness is None or damping is None or inertia_parameter is None:
        cal = calibrate_conical_fig4()
        stiffness = cal.parameters["tau"] if stiffness is None else stiffness
        damping = cal.parameters["nu"] if damping is None else damping
        inertia_parameter = (cal.parameters["Y_over_H2"] if inertia_parameter is None
                             else inertia_parameter)
    s = WhirlSystem("conical", PAPER_LOAD_PARAMETER, inertia_parameter, PAPER_INERTIA_RATIO,
                    stiffness=stiffness, damping=damping)
    return s.with_(**changes) if changes else s


def _fig4_numbers(system: WhirlSystem, n: int = 240):
    """(lower onset, lower cessation, upper onset, upper cessation) of a system, NaN if missing."""
    lower, upper = classify_zones(whirl_zones(system, DEFAULT_H_RANGE, n))
    vals = []
    for z in (lower, upper):
        vals += [np.nan, np.nan] if z is None else [
            np.nan if z.onset is None else z.onset, np.nan if z.cessation is None else z.cessation]
    return np.array(vals)


@functools.lru_cache(maxsize=4)
def calibrate_conical_fig4(load_parameter: float = PAPER_LOAD_PARAMETER,
                           targets: tuple = FIG4_TARGETS,
                           rigid_target: float = RIGID_CONICAL_ONSET) -> Calibration:
    """Fit τ' and ν' of Fig. 4 to the four numbers of its narrative; Y/H² from the rigid onset.

    The OCR lost Y/H² and the example's τ' and ν'.  Step 1
    (:func:`calibrate_rigid_conical_parameter`): Y/H² from the rigid onset H = 0.6 (1 datum,
    1 parameter).  Step 2: τ', ν' by least squares (:func:`scipy.optimize.least_squares`) on the
    log-ratios of the lower onset 0.53, lower cessation 6.0, upper onset 3.7 and upper
    cessation 10.0 ("just above H = 10.0"); 4 data, 2 parameters, so two are predictions.  The
    start is the best point of a fixed 7 × 7 log grid (τ' 0.005-0.1, ν' 0.001-0.03):
    deterministic.  Cached.  Dimensionless.

    Returns
    -------
    Calibration with parameters ``Y_over_H2``, ``tau``, ``nu`` (paper units) and ``tau12``,
    ``nu12`` (the translatory equivalents 12τ', 12ν').
    """
    F0 = _number("load_parameter (F0)", load_parameter, low=0.0, low_open=True)
    tg = np.asarray(targets, dtype=float)
    if tg.shape != (4,) or np.any(tg <= 0):
        raise ValueError(f"targets must be four positive values of H; got {targets!r}")
    y = calibrate_rigid_conical_parameter(F0, rigid_target).parameters["Y_over_H2"]

    def resid(p):
        s = WhirlSystem("conical", F0, y, PAPER_INERTIA_RATIO, stiffness=math.exp(p[0]),
                        damping=math.exp(p[1]))
        v = _fig4_numbers(s)
        r = np.log(v / tg)
        return np.where(np.isfinite(r), r, 3.0)   # a missing zone end: a large, finite residual

    grid = [(math.log(t), math.log(v)) for t in np.geomspace(0.005, 0.1, 7)
            for v in np.geomspace(0.001, 0.03, 7)]
    costs = [float(np.sum(resid(p) ** 2)) for p in grid]
    p0 = np.array(grid[int(np.argmin(costs))])
    sol = least_squares(resid, p0, diff_step=1e-3, x_scale=1.0, xtol=1e-10, ftol=1e-12)
    if not sol.success:
        raise ValueError(f"Fig. 4 calibration did not converge: {sol.message}")
    tau, nu = (float(math.exp(v)) for v in sol.x)
    got = _fig4_numbers(WhirlSystem("conical", F0, y, PAPER_INERTIA_RATIO, stiffness=tau, damping=nu))
    names = ("lower_onset", "lower_cessation", "upper_onset", "upper_cessation")
    return Calibration(
        {"Y_over_H2": y, "tau": tau, "nu": nu, "tau12": 12 * tau, "nu12": 12 * nu},
        dict(zip(names, map(float, tg))), dict(zip(names, map(float, got))), 4, 2,
        "least squares on log(H_model/H_paper) over (log τ', log ν'), Y/H² from the rigid onset")


def fig4_sensitivity(rel: float = 0.1, n: int = 240) -> list[dict]:
    """How the Fig. 4 numbers move when each calibrated or read parameter moves by ±``rel``.

    Rows for Y/H², τ', ν' (calibrated) and F0 (read from a blurred OCR) each give the four
    H values at (1 − rel) and (1 + rel) times the parameter, others at their calibrated values,
    and the logarithmic sensitivity d ln H / d ln p by central difference.  Dimensionless.
    """
    rel = _number("rel", rel, low=0.0, low_open=True, high=0.5)
    cal = calibrate_conical_fig4()
    base = fig4_system()
    names = ("lower_onset", "lower_cessation", "upper_onset", "upper_cessation")
    rows = []
    for pname, field_name in (("Y/H²", "inertia_parameter"), ("τ'", "stiffness"),
                              ("ν'", "damping"), ("F0", "load_parameter")):
        v0 = getattr(base, field_name)
        lo = _fig4_numbers(base.with_(**{field_name: v0 * (1 - rel)}), n)
        hi = _fig4_numbers(base.with_(**{field_name: v0 * (1 + rel)}), n)
        sens = (np.log(hi) - np.log(lo)) / (math.log(1 + rel) - math.log(1 - rel))
        rows.append({"parameter": pname, "value": v0,
                     "minus": dict(zip(names, map(float, lo))), "plus": dict(zip(names, map(float, hi))),
                     "dlnH_dlnp": dict(zip(names, map(float, sens)))})
    del cal
    return rows
