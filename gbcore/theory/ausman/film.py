"""Ausman's linearized-ph film of an infinitely long self-acting bearing (Appendix II, eqs (9)-(26)).

Dimensionless, in the paper's groups (see :mod:`gbcore.theory.ausman`): the
steady journal position for a load F₀ at compressibility number H, the film's
partial derivatives and its perturbation (impedance) coefficients at a complex
exponent σ.

Examples
--------
>>> from gbcore.theory.ausman.film import dynamic_impedance
>>> dynamic_impedance(load_parameter=0.1, compressibility=1.0, sigma=0.5j).shape
(2, 2)
"""
from __future__ import annotations

import functools
import math
from dataclasses import dataclass

import numpy as np

from ..checks import check_array, check_integer, check_number

# --------------------------------------------------------------------------- validation helpers

#: largest compressibility number H accepted (the paper's figures end at H = 10; beyond 10⁶ the closed forms
#: lose their digits and overflow)
MAX_COMPRESSIBILITY = 1.0e6


def _h_array(name: str, H) -> np.ndarray:
    """Compressibility numbers H in (0, 10⁶] as an array, through :func:`gbcore.theory.checks.check_array`."""
    return check_array(f"{name} (compressibility number H)", H, low=0.0, low_open=True, high=MAX_COMPRESSIBILITY)


# --------------------------------------------------------------------------- film: Ausman's linearized ph

def _E(eps2):
    return np.sqrt(1.0 - eps2)


def film_force(eps_x, eps_y, A, B, form: str = "paper"):
    """Film force on the journal, eqs (9)-(10), in units of π D L :math:`p_a`.

    Ausman's linearized-ph solution ψ = p h/(:math:`p_a` C) = 1 + A cos θ + B sin θ with
    h/C = 1 − :math:`ε_x` cos θ − :math:`ε_y` sin θ; the force is the exact integral of P = ψ/h:

    | :math:`W_x = −[ε_x/(E(1+E)) + (A(ε_x^2 + E ε_y^2) + B(1−E) ε_x ε_y)/(E(1+E) ε^2)]`   (9)
    | :math:`W_y = −[ε_y/(E(1+E)) + (A(1−E) ε_x ε_y + B(ε_y^2 + E ε_x^2))/(E(1+E) ε^2)]`   (10)

    with E = √(1−ε²).  Dimensionless throughout.

    Parameters
    ----------
    eps_x, eps_y : float or array
        Eccentricity components of the journal relative to the sleeve (ε < 1).
    A, B : float or array
        The ph amplitudes.
    form : {"paper", "regular"}
        ``"paper"`` is (9)-(10) as printed (singular at ε = 0); ``"regular"`` the equivalent form
        :math:`W_x = −f[ε_x + A − g ε_y q]`, :math:`W_y = −f[ε_y + B + g ε_x q]` with f = 1/(E(1+E)),
        g = 1/(1+E), :math:`q = A ε_y − B ε_x`, which holds down to ε = 0.

    Returns
    -------
    tuple of float or arrays
        The force components :math:`(W_x, W_y)`.

    Examples
    --------
    Both forms give the same force; only the regular one holds at the concentric position:

    >>> from gbcore.theory.ausman.film import film_force
    >>> wx, wy = film_force(0.3, 0.2, A=-0.1, B=0.05)
    >>> round(float(wx), 4), round(float(wy), 4)
    (-0.113, -0.1357)
    >>> wx, wy = film_force(0.0, 0.0, A=-0.1, B=0.05, form="regular")
    >>> round(float(wx), 4), round(float(wy), 4)
    (0.05, -0.025)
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
    """Film force on the journal by direct quadrature of P = ψ/h (units π D L :math:`p_a`).

    W = −(1/2π) ∮ P (cos θ, sin θ) dθ with ψ = 1 + A cos θ + B sin θ and
    h = 1 − :math:`ε_x` cos θ − :math:`ε_y` sin θ; the trapezium rule on a periodic integrand converges
    geometrically.  An independent check of :func:`film_force`.

    Examples
    --------
    >>> from gbcore.theory.ausman.film import film_force, film_force_quadrature
    >>> wx, wy = film_force_quadrature(0.3, 0.2, A=-0.1, B=0.05, n=64)
    >>> round(wx, 4), round(wy, 4)
    (-0.113, -0.1357)
    >>> [round(float(w), 4) for w in film_force(0.3, 0.2, -0.1, 0.05)]
    [-0.113, -0.1357]
    """
    n = check_integer("n", n, low=8)
    th = 2.0 * np.pi * np.arange(n) / n
    h = 1.0 - eps_x * np.cos(th) - eps_y * np.sin(th)
    if np.any(h <= 0):
        raise ValueError("eccentricity ratio must be < 1 (film thickness touches zero)")
    P = (1.0 + A * np.cos(th) + B * np.sin(th)) / h
    return -float(np.mean(P * np.cos(th))), -float(np.mean(P * np.sin(th)))


def load_from_eccentricity(eps, H):
    """Loading parameter F₀ on the steady locus at eccentricity ε₀ and compressibility H, eqs (25)-(26).

    Closed form of (25)-(26) with A₀, B₀ from (21)-(22):
    F₀ = ε₀ H √(H² + E₀²) / (E₀ (1+E₀)(1+H²)), E₀ = √(1−ε₀²).  Dimensionless.

    Examples
    --------
    The load grows without bound as the journal approaches the bearing:

    >>> import numpy as np
    >>> from gbcore.theory.ausman.film import load_from_eccentricity
    >>> np.round(load_from_eccentricity([0.1, 0.5, 0.9], 1.0), 4)
    array([0.0355, 0.2046, 0.7843])
    """
    eps = np.asarray(eps, dtype=float)
    H = np.asarray(H, dtype=float)
    E = _E(eps**2)
    return eps * H * np.sqrt(H**2 + E**2) / (E * (1.0 + E) * (1.0 + H**2))


@dataclass(frozen=True)
class JournalPosition:
    """Steady equilibrium of the journal in its sleeve (eqs 21-26); dimensionless.

    Attributes
    ----------
    load_parameter : float
        F₀ = :math:`m_R g/(π D L p_a)`.
    compressibility : float or ndarray
        H.
    eccentricity : float or ndarray
        ε₀.
    attitude : float or ndarray
        φ₀ in radians, from the load line (x) towards the direction of rotation (y):
        tan φ₀ = E₀/H.
    eps_x, eps_y, A0, B0 : float or ndarray
        Components of ε₀ and the constant ph amplitudes of (21)-(22).

    Examples
    --------
    >>> from gbcore.theory.ausman.film import journal_position
    >>> j = journal_position(load_parameter=0.1, compressibility=1.0)
    >>> round(float(j.attitude_deg), 2), round(j.eps_x, 4), round(j.eps_y, 4)
    (43.9, 0.1961, 0.1887)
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
        """Attitude angle φ₀ in degrees."""
        return np.degrees(self.attitude)


def _eps_from_load_scalar(F0: float, H: float) -> float:
    """ε₀ on the locus of F₀ at one H (Brent's method on the closed form)."""
    from scipy.optimize import brentq             # imported where used: the command line starts without scipy

    def f(e):
        E = math.sqrt(1.0 - e * e)
        return e * H * math.sqrt(H * H + E * E) / (E * (1.0 + E) * (1.0 + H * H)) - F0
    if not f(_EPS_TOP) > 0.0:
        raise _cannot_carry(F0, H)
    return brentq(f, 0.0, _EPS_TOP, xtol=1e-15, rtol=4 * np.finfo(float).eps, maxiter=200)


#: the largest ε₀ the closed form is evaluated at (1 − 10⁻¹⁶: the journal touching the bearing)
_EPS_TOP = 1.0 - 1e-16


def _cannot_carry(F0: float, H) -> ValueError:
    return ValueError(f"load_parameter F0 = {F0:g} cannot be carried at compressibility H = {float(np.min(H)):g}: "
                      "the journal would touch the bearing (ε0 → 1); a smaller F0 or a larger H is needed")


def _eps_from_load(F0: float, H: np.ndarray) -> np.ndarray:
    """ε₀ solving F₀ = ``load_from_eccentricity(ε₀, H)``, vectorised bisection (H array)."""
    if H.size <= 4:
        return np.array([_eps_from_load_scalar(F0, float(h)) for h in H])
    if np.any(~(load_from_eccentricity(_EPS_TOP, H) > F0)):
        raise _cannot_carry(F0, H[~(load_from_eccentricity(_EPS_TOP, H) > F0)])
    lo = np.zeros_like(H)
    hi = np.ones_like(H)
    # F0(ε) increases monotonically from 0 (ε = 0) to ∞ (ε → 1); 56 bisections reach 1e-17.
    for _ in range(56):
        mid = 0.5 * (lo + hi)
        up = load_from_eccentricity(mid, H) > F0
        hi = np.where(up, mid, hi)
        lo = np.where(up, lo, mid)
    return 0.5 * (lo + hi)


def journal_position(load_parameter: float, compressibility) -> JournalPosition:
    """Steady-state journal position for loading parameter F₀ at compressibility H (Fig. 3).

    Solves (25)-(26) through their closed form: tan φ₀ = E₀/H and
    F₀ = ε₀ H √(H²+E₀²)/(E₀(1+E₀)(1+H²)).  Dimensionless (paper groups).

    Parameters
    ----------
    load_parameter : float
        F₀ = :math:`m_R g/(π D L p_a)` > 0.
    compressibility : float or array
        H > 0.

    Returns
    -------
    JournalPosition

    Examples
    --------
    As the speed rises the journal moves towards the centre and the attitude angle closes:

    >>> import numpy as np
    >>> from gbcore.theory.ausman.film import journal_position, load_from_eccentricity
    >>> j = journal_position(0.1, [0.5, 1.0, 4.0])
    >>> np.round(j.eccentricity, 4), np.round(j.attitude_deg, 2)
    (array([0.418 , 0.2721, 0.2002]), array([61.17, 43.9 , 13.76]))
    >>> round(float(load_from_eccentricity(j.eccentricity[1], 1.0)), 6)
    0.1
    """
    F0 = check_number("load_parameter (F0)", load_parameter, low=0.0, low_open=True)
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
    return JournalPosition(F0, *out)


def film_partials(eps_x, eps_y, H):
    """Partial derivatives of the film force (9)-(10) at the quasi-static A₀, B₀.

    E is differentiated (:math:`∂E/∂ε_x = −ε_x/E`); A₀, B₀ are those of (21)-(22) at :math:`(ε_x, ε_y, H)`.
    Units π D L :math:`p_a` per unit ε (or per unit A, B).  With Δ = E³(1+E)²(1+H²):

    :math:`W_{x,ε_x} = −[E^2(1+E)(1+H^2) − E^2 ε_y^2 + 2H E^2 ε_x ε_y + (1+2E) H^2 ε_x^2]/Δ`, and so on.

    Returns
    -------
    dict
        The partials, keyed ``"xex"``, ``"xey"``, ``"yex"``, ``"yey"``, ``"xA"``, ``"xB"``, ``"yA"``, ``"yB"``
        (``"xex"`` the x-force by :math:`ε_x`, and so on).

    Examples
    --------
    >>> from gbcore.theory.ausman.film import film_partials, journal_position
    >>> j = journal_position(0.1, 1.0)
    >>> d = film_partials(j.eps_x, j.eps_y, 1.0)
    >>> round(float(d["xex"]), 4), round(float(d["yey"]), 4), round(float(d["xey"]), 4)
    (-0.5512, -0.5296, -0.0204)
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
    """The seven constant coefficients G₁...G₇ of the linear film terms; dimensionless.

    :math:`W_{xt} = G_1 A_t + G_2 B_t + G_3 A_t' + G_4 B_t'`,  :math:`W_{yt} = G_5 A_t + G_6 B_t + G_4 A_t' + G_7 B_t'`
    (units π D L :math:`p_a`; primes d/dτ, τ = ω t).  The numbering is the reconstruction's **[interp.]**:
    compare polynomials or roots, not G's by index, against another implementation.

    Examples
    --------
    >>> from gbcore.theory.ausman.film import perturbation_coefficients
    >>> c = perturbation_coefficients(0.1, 1.0)
    >>> round(c.steady.eccentricity, 4), len(c.as_tuple()), round(c.G3, 4)
    (0.2721, 7, 1.1023)
    """

    steady: JournalPosition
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
    """G₁...G₇ at a point of the steady locus of F₀ (Ausman's constant coefficients; paper after eq. 30).

    Linearise (9)-(10) about the steady state and eliminate :math:`ε_{xt}`, :math:`ε_{yt}` with (23)-(24):
    :math:`G_1 = W_{x,A} − W_{x,ε_x} + H W_{x,ε_y}`,  :math:`G_2 = W_{x,B} − H W_{x,ε_x} − W_{x,ε_y}`,
    :math:`G_3 = −2H W_{x,ε_x}`,  :math:`G_4 = −2H W_{x,ε_y}`,  :math:`G_5 = W_{y,A} − W_{y,ε_x} + H W_{y,ε_y}`,
    :math:`G_6 = W_{y,B} − H W_{y,ε_x} − W_{y,ε_y}`,  :math:`G_7 = −2H W_{y,ε_y}`.  Dimensionless (paper groups).

    Examples
    --------
    >>> from gbcore.theory.ausman.film import perturbation_coefficients
    >>> c = perturbation_coefficients(load_parameter=0.1, compressibility=1.0)
    >>> [round(g, 4) for g in c.as_tuple()]
    [0.0108, 0.5616, 1.1023, 0.0408, -0.5192, 0.0308, 1.0592]
    """
    s = journal_position(load_parameter, compressibility)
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
    """G₁...G₇ on an H grid, cached (a map re-uses one grid for every support)."""
    return perturbation_coefficients(F0, np.frombuffer(h_bytes, dtype=float)).as_tuple()


def _film_blocks(G, H, sigma):
    """2×2 film matrix :math:`W_t` = 𝒢(σ)·(A, B) and :math:`ε_t` = ℰ(σ)·(A, B), at complex σ (broadcasting)."""
    G1, G2, G3, G4, G5, G6, G7 = G
    s = sigma
    Gm = np.array([[G1 + G3 * s, G2 + G4 * s], [G5 + G4 * s, G6 + G7 * s]])
    Em = np.array([[-(1 + 2 * H * s), -H * np.ones_like(s)], [H * np.ones_like(s), -(1 + 2 * H * s)]])
    return Gm, Em


def dynamic_impedance(load_parameter: float, compressibility: float, sigma: complex) -> np.ndarray:
    """2×2 dynamic film impedance 𝒵(σ): :math:`(W_{xt}, W_{yt}) = 𝒵 (ε_{xt}, ε_{yt})` for motion ∝ :math:`e^{στ}`.

    𝒵 = 𝒢(σ) ℰ(σ)⁻¹ with 𝒢 from G₁...G₇ and ℰ from (23)-(24).  Units π D L :math:`p_a` per unit ε.
    As ε₀ → 0 it tends to the isotropic classical first-order result
    (:func:`small_eccentricity_impedance`).

    Examples
    --------
    >>> import numpy as np
    >>> from gbcore.theory.ausman.film import dynamic_impedance
    >>> np.round(dynamic_impedance(0.1, 1.0, sigma=0.5j), 4)
    array([[-0.2372-0.108j , -0.1184+0.206j ],
           [ 0.0895-0.2097j, -0.2201-0.0999j]])
    """
    c = perturbation_coefficients(load_parameter, compressibility)
    Gm, Em = _film_blocks(c.as_tuple(), float(compressibility), complex(sigma))
    return Gm.astype(complex) @ np.linalg.inv(Em.astype(complex))


def small_eccentricity_impedance(compressibility, sigma):
    """Classical first-order perturbation impedance of the unloaded long bearing.

    :math:`W_x + i W_y = z (ε_x + i ε_y)` with z = −½ (2Hσ − iH)/(1 + 2Hσ − iH); units π D L :math:`p_a`.
    Zero at σ = i/2: the unloaded bearing is neutral at exactly half-speed whirl.

    Examples
    --------
    The loaded film's impedance tends to it as the load vanishes (:math:`z = Z_{xx} + i Z_{yx}`):

    >>> import numpy as np
    >>> from gbcore.theory.ausman.film import dynamic_impedance, small_eccentricity_impedance
    >>> complex(small_eccentricity_impedance(1.0, 0.25j)), complex(small_eccentricity_impedance(1.0, 0.5j))
    ((-0.1+0.2j), 0j)
    >>> Z = dynamic_impedance(1e-6, 1.0, 0.25j)
    >>> complex(np.round(Z[0, 0] + 1j * Z[1, 0], 4))
    (-0.1+0.2j)
    """
    H = np.asarray(compressibility, dtype=float)
    s = np.asarray(sigma, dtype=complex)
    return -0.5 * (2 * H * s - 1j * H) / (1 + 2 * H * s - 1j * H)
