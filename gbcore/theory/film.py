"""The gas film of a hybrid (or self-acting) journal bearing: steady force and dynamic coefficients.

Lund's "linearized ph" theory as used by the thesis (sections 2.3.1-2.3.5,
eqs 2.3.25b-2.3.36, Appendix I).  Dimensionless throughout, in the thesis'
groups: Λ = 6μω/:math:`p_a` (R/C)² (compressibility number), ε₀ = e/C (steady
eccentricity ratio), γ = ν/ω (frequency ratio), forces ÷ :math:`p_a L D`, stiffness
K̄ = k C/(:math:`p_a L D`), damping C̄ = c C ω/(:math:`p_a L D`).  Physical units only via
:mod:`gbcore.model.units`.

Axes (thesis section 3.2, Fig. 3.1.1(b))
----------------------------------------
Fixed axes through the steady journal position: **x along the steady line of
centres**, pointing from the bearing centre towards the journal centre (the
direction of the journal's displacement, towards the minimum film), and
**y 90° ahead of x in the sense of rotation**.  With the journal displaced
relative to the bearing by C(ε₁, ε₀ φ₁) :math:`e^{jγτ}` in (x, y), the dynamic
film force on the journal is −(:math:`p_a L D`)·Z̄·(ε₁, ε₀ φ₁)ᵀ :math:`e^{jγτ}` with
Z̄ = K̄ + jγC̄.  The steady load line lies φ₀ (the attitude angle) behind x.

The time unit j
---------------
:func:`film_impedance` returns Z̄ = K̄ + jγC̄ as a numpy complex array in which
**Python's ``1j`` stands for the TIME unit j** (a 90° phase lag in time,
:math:`e^{jγτ}`), not for the spatial unit i of :mod:`gbcore.theory.gfunctions`.  This is
what the rotor-bearing determinant (3.2.4) needs.  The real arrays K̄ and C̄
come from :func:`dynamic_coefficients`.

The reference theory and the hypotheses
---------------------------------------
The default (:data:`REFERENCE`) is the clean theory reconstructed in the
book.  :class:`FilmModel` holds named switches for the hypotheses about
what the thesis' own programme may have done differently (the book's page on
the thesis program, and :mod:`gbcore.thesis.program`); they are never the default.

Two engines, one set of numbers
-------------------------------
:func:`steady_state`, :func:`eccentricity_for_load`,
:func:`dynamic_coefficients` and :func:`film_impedance` run by default on the
compiled kernel of :mod:`gbcore.theory.film_kernel` (``engine="kernel"``): one
pass per point marches G₀ once and gives the steady integrals, ε₀ for a
load and Z̄ together.  ``engine="numpy"`` runs the vectorised numpy
implementation the kernel was written from (:func:`gbcore.theory.gfunctions.g_functions`
and the formulas of this module), kept as the reference; the two agree to
the last bit on the machines this was built on, and the tests hold them to 10⁻¹².

Examples
--------
>>> from gbcore.theory.film import FilmParameters, dynamic_coefficients
>>> p = FilmParameters(supply_pressure=5.0, length_to_diameter=1.0,
...                    feeding_parameter=1.0)
>>> K, C = dynamic_coefficients(p, compressibility=1.0, eps0=0.1, gamma=0.5)
>>> K.shape, round(float(K[0, 0]), 4)         # K̄xx
((2, 2), 1.6698)
"""
from __future__ import annotations

import math
import warnings
from dataclasses import dataclass, field
from functools import lru_cache

import numpy as np

from .checks import check_array, check_bool, check_choice, check_integer, check_number, check_positive, check_range
from .feeding import FEED_TYPES, FeedPlaneSolution, feed_plane_solution
from .gfunctions import bicomplex_parts, g_functions, march, ode_coefficients

#: the engines of the film functions: the compiled kernel (default) and the numpy reference
ENGINES = ("kernel", "numpy")
_kernel_module = None


def _kernel():
    """:mod:`gbcore.theory.film_kernel`, imported on first use (numba is only loaded when the film is)."""
    global _kernel_module
    if _kernel_module is None:
        from . import film_kernel
        _kernel_module = film_kernel
    return _kernel_module


def _use_kernel(engine) -> bool:
    if engine == "kernel":
        return True
    if engine == "numpy":
        return False
    raise ValueError(f"engine must be one of {ENGINES}; got {engine!r}")

# --------------------------------------------------------------------------- film models

@dataclass(frozen=True)
class FilmModel:
    """Switches for the hypotheses about the thesis' programme (:mod:`gbcore.thesis.program`); the defaults are the clean theory.

    Attributes
    ----------
    choked_flow_without_sqrt_k : bool
        Choked flow without √k: choked orifice flow M* = :math:`C_D (2/(k+1))^{(k+1)/(2(k−1))}`
        = 0.5787 :math:`C_D`, i.e. the isentropic value without its √k (0.6847 :math:`C_D`).
        Acts only when the restrictor is choked; it recovers the thesis'
        hydrostatic film stiffness 1.43 at P̄s = 5 (section 3.4.3).
    concentric_coefficients : bool
        Coefficients at ε₀ → 0: the dynamic coefficients 2.3.33-2.3.36 evaluated as if
        ε₀ → 0 (η = 1), i.e. without their ε₀ dependence; the G functions
        and the steady force are unchanged.  Suggested by the printout's γ.
    frozen_film : bool
        Drop the H₀⁻² term of the dynamic pressure, i.e. take
        :math:`P_{dyn} = ψ_{dyn}/H_0` as if the film thickness did not change with ε₁.
        Not physical (Z̄xx then loses its P₀ term and no longer equals
        :math:`∂f_{r0}/∂ε_0` at γ = 0); kept to show how much that term carries.
    squeeze_factor : float
        κ in the squeeze term κγΛ of the G₁, G₂ equations (2 from the
        Reynolds equation).  The printout fit: κ somewhat above 2, fitted to the
        printout with no physical derivation.
    name : str
        Short label for tables and legends.

    Examples
    --------
    Choked flow without √k recovers the thesis' hydrostatic stiffness 1.43 at P̄s = 5 (reference: 1.60):

    >>> m = FilmModel(choked_flow_without_sqrt_k=True, name="choked M* without √k")
    >>> m.is_reference, REFERENCE.is_reference
    (False, True)
    >>> p = FilmParameters(supply_pressure=5.0, length_to_diameter=1.0, feeding_parameter=1.0, film_model=m)
    >>> round(hydrostatic_stiffness(p), 4)
    1.4282
    """

    choked_flow_without_sqrt_k: bool = False
    concentric_coefficients: bool = False
    frozen_film: bool = False
    squeeze_factor: float = 2.0
    name: str = "reference"

    def __post_init__(self):
        for f in ("choked_flow_without_sqrt_k", "concentric_coefficients", "frozen_film"):
            check_bool(f"FilmModel.{f}", getattr(self, f))
        check_positive("FilmModel.squeeze_factor κ (2 is the Reynolds equation)", self.squeeze_factor)

    @property
    def is_reference(self) -> bool:
        """True when every switch is at its clean-theory value."""
        return (not self.choked_flow_without_sqrt_k and not self.concentric_coefficients
                and not self.frozen_film and self.squeeze_factor == 2.0)


#: the clean reference theory (the default everywhere)
REFERENCE = FilmModel()
#: choked flow without √k alone
CHOKED_WITHOUT_SQRT_K = FilmModel(choked_flow_without_sqrt_k=True, name="choked M* without √k (H1)")
#: the coefficients without their ε₀ dependence (at ε₀ → 0) alone
CONCENTRIC_COEFFICIENTS = FilmModel(concentric_coefficients=True, name="concentric coefficients (H2)")
#: the frozen-film simplification (not a hypothesis the printout supports)
FROZEN_FILM = FilmModel(frozen_film=True, name="frozen film")
#: the thesis program (:data:`gbcore.thesis.program.PROGRAM`): both of the above together, with the Reynolds
#: squeeze factor κ = 2; the printout fit fits κ on top of it with ``dataclasses.replace``.
PRINTOUT_HYPOTHESIS = FilmModel(choked_flow_without_sqrt_k=True, concentric_coefficients=True,
                                   name="printout hypothesis (H1+H2)")
#: every named film model, by a short key
FILM_MODELS = {"reference": REFERENCE, "choked-without-sqrt-k": CHOKED_WITHOUT_SQRT_K,
            "concentric": CONCENTRIC_COEFFICIENTS, "frozen-film": FROZEN_FILM,
            "printout": PRINTOUT_HYPOTHESIS}


# --------------------------------------------------------------------------- parameters

#: the largest supply pressure ratio accepted (the thesis goes to 10; beyond 10⁴ the feed-plane state overflows)
MAX_SUPPLY_PRESSURE = 1.0e4
#: the longest bearing accepted, L/D (beyond about 20 the thesis' shooting scheme is ill-conditioned)
MAX_LENGTH_TO_DIAMETER = 20.0
#: the largest feeding parameter :math:`Λ_s` and line-feed factor λ accepted (far beyond any bearing's)
MAX_FEEDING_PARAMETER = 1.0e4
MAX_LINE_FEED_FACTOR = 100.0
#: the largest compressibility number Λ and frequency ratio γ the film functions accept: the m-step
#: G-function march does not resolve the film beyond them (the thesis' maps stop at Λ = 10 to 40)
MAX_COMPRESSIBILITY = 1.0e4
MAX_GAMMA = 1.0e4
#: the widest window (hi/lo) of Λ or γ a search takes (thirteen decades: at most ~1,200 geometric grid lines)
MAX_WINDOW_RATIO = 1.0e13
#: the most axial increments of the G-function march (the thesis used 10; 100 converges; a long bearing of
#: L/D = 16 needs about 6,400 to reach its long-bearing limit; a march of 20,000 takes well under a second)
MAX_INCREMENTS = 20000
#: a steady film force below this (in units of :math:`p_a L D`) is no force: the attitude angle is undefined
ZERO_FORCE = 1e-12


def check_lambda_range(lambda_range) -> tuple[float, float]:
    """A window of Λ for a search, ``(lo, hi)`` with 0 < lo < hi ≤ :data:`MAX_COMPRESSIBILITY`, or ValueError.

    The ratio hi/lo is at most :data:`MAX_WINDOW_RATIO`: a search's geometric grid grows as log(hi/lo), and a
    window down to Λ = 10⁻³⁰⁰ (17,000 lines) would take minutes to say nothing more than one from 10⁻¹².

    Examples
    --------
    >>> check_lambda_range((0.2, 8))
    (0.2, 8.0)
    >>> check_lambda_range((1e-300, 8))
    Traceback (most recent call last):
    ...
    ValueError: lambda_range must be a pair (LO, HI) with 0 < LO < HI <= 10000, HI/LO <= 1e+13, both finite; got (1e-300, 8)
    """
    return check_range("lambda_range", lambda_range, high=MAX_COMPRESSIBILITY, max_ratio=MAX_WINDOW_RATIO)

@dataclass(frozen=True)
class FilmParameters:
    """Dimensionless description of one bearing film (thesis section 3.4; all ratios, no units).

    Attributes
    ----------
    supply_pressure : float
        P̄s = :math:`p_s/p_a`, absolute (≥ 1).  P̄s = 1 is the hydrodynamic
        (self-acting) bearing: no feed, whatever the feeding parameter.  Just
        above 1 it is not: the restrictors' stiffness grows as 1/(P̄s − 1)
        (:func:`gbcore.theory.feeding.feed_plane_solution`), the feed plane is
        held at ambient pressure (the holes vent the film), and the film tends
        to that of two hydrodynamic bearings of half the length.  That limit is
        the linearization's (perturbations small against P̄s − 1): the full
        Reynolds film (:func:`gbcore.theory.reynolds.solve_reynolds`) reaches it
        only as :math:`Λ_s` grows (a gap falling as :math:`1/Λ_s^2`); at :math:`Λ_s` = 1 (L/D = 0.5,
        Λ = 3, ε = 0.3) its load is 1.8 times that of the two half bearings.
    length_to_diameter : float
        δ = L/D (> 0), also the dimensionless half-length.
    feeding_parameter : float
        :math:`Λ_s` (≥ 0); orifice 6μNa²√(ℜT)/(:math:`p_a C^3`), inherent 6μNd√(ℜT)/(:math:`p_a C^2`).
    feed : {"orifice", "inherent"}
        Restrictor type (2.3.16).
    line_feed_factor : float
        λ (> 0), 2.3.25a; 1 means no correction.  See
        :func:`gbcore.theory.feeding.line_feed_factor` for the source/sink value.
    discharge_coefficient : float
        :math:`C_D` in (0, 1].
    adiabatic_exponent : float
        k (> 1); 1.4 for air.
    increments : int
        m, axial steps of the G-function integration (the thesis: 10).
    film_model : FilmModel
        :data:`REFERENCE` (default) or a documented hypothesis.

    Examples
    --------
    An orifice-fed bearing at five times ambient supply pressure, and a self-acting one:

    >>> p = FilmParameters(supply_pressure=5.0, length_to_diameter=1.0, feeding_parameter=1.0)
    >>> p.hydrodynamic, p.increments, round(p.feed_solution().feed_plane_pressure, 4)
    (False, 10, 2.1032)
    >>> FilmParameters(supply_pressure=1.0, length_to_diameter=0.5, feeding_parameter=0.0).hydrodynamic
    True
    >>> FilmParameters(supply_pressure=0.5, length_to_diameter=1.0, feeding_parameter=1.0)
    Traceback (most recent call last):
    ...
    ValueError: supply_pressure P̄_s (p_s/p_a, absolute; 1 = hydrodynamic) must be a number in [1, 10000]; got 0.5
    """

    supply_pressure: float
    length_to_diameter: float
    feeding_parameter: float
    feed: str = "orifice"
    line_feed_factor: float = 1.0
    discharge_coefficient: float = 1.0
    adiabatic_exponent: float = 1.4
    increments: int = 10
    film_model: FilmModel = field(default=REFERENCE)

    def __post_init__(self):
        check_number("supply_pressure P̄_s (p_s/p_a, absolute; 1 = hydrodynamic)", self.supply_pressure, low=1.0,
                     high=MAX_SUPPLY_PRESSURE)
        check_number("length_to_diameter L/D", self.length_to_diameter, low=0.0, low_open=True,
                     high=MAX_LENGTH_TO_DIAMETER)
        check_number("feeding_parameter Λ_s", self.feeding_parameter, high=MAX_FEEDING_PARAMETER)
        check_choice("feed", self.feed, FEED_TYPES)
        check_number("line_feed_factor λ (1 = no correction)", self.line_feed_factor, low=0.0, low_open=True,
                     high=MAX_LINE_FEED_FACTOR)
        check_number("discharge_coefficient C_D", self.discharge_coefficient, low=0.0, low_open=True, high=1.0)
        check_number("adiabatic_exponent k", self.adiabatic_exponent, low=1.0, low_open=True)
        check_integer("increments m", self.increments, high=MAX_INCREMENTS)   # the cap keeps a march from hanging
        if not isinstance(self.film_model, FilmModel):
            raise ValueError(f"film_model must be a FilmModel; got {self.film_model!r}")

    @property
    def variant(self) -> FilmModel:
        """Deprecated: the old name of ``film_model``."""
        warnings.warn("FilmParameters.variant is deprecated: read FilmParameters.film_model", DeprecationWarning,
                      stacklevel=2)
        return self.film_model

    @property
    def hydrodynamic(self) -> bool:
        """True for the self-acting bearing (P̄s = 1 or :math:`Λ_s` = 0): no feed."""
        return self.supply_pressure == 1.0 or self.feeding_parameter == 0.0

    def feed_solution(self) -> FeedPlaneSolution:
        """The concentric feed-plane state (:math:`P_{0c}`, :math:`P_{d0}`, q', ...), eqs 2.3.23-2.3.25a (cached)."""
        return _feed_solution(self)


@lru_cache(maxsize=256)
def _feed_solution(p: FilmParameters) -> FeedPlaneSolution:
    return feed_plane_solution(p.supply_pressure, p.length_to_diameter, p.feeding_parameter, p.feed,
                               p.line_feed_factor, p.discharge_coefficient, p.adiabatic_exponent,
                               p.film_model.choked_flow_without_sqrt_k)


def _check_params(params) -> FilmParameters:
    if not isinstance(params, FilmParameters):
        raise ValueError(f"params must be a FilmParameters; got {type(params).__name__}")
    return params


def _floats(name: str, value, **bounds) -> np.ndarray:
    """``value`` as a float array, with :func:`gbcore.theory.checks.check_array`'s message if it is not numbers."""
    try:
        return np.asarray(value, dtype=float)
    except (TypeError, ValueError):
        return check_array(name, value, **bounds)


# --------------------------------------------------------------------------- steady state

@dataclass(frozen=True)
class SteadyState:
    """Steady film force for given (Λ, ε₀) (eqs 2.3.27-2.3.28, 2.3.31-2.3.32); arrays broadcast.

    Attributes
    ----------
    compressibility : ndarray
        Λ.
    eccentricity : ndarray
        ε₀.
    radial_force : ndarray
        :math:`f_{r0}`, film force on the journal ÷ :math:`p_a L D`, component along the line of
        centres towards the maximum film (i.e. restoring: −x); > 0.
    tangential_force : ndarray
        :math:`f_{t0}`, component 90° ahead of the maximum film in the sense of rotation
        (i.e. along −y); < 0 for Λ > 0.
    load : ndarray
        W̄ = √(:math:`f_{r0}^2 + f_{t0}^2`) = W/(:math:`p_a L D`).
    attitude : ndarray
        φ₀ = atan(:math:`−f_{t0}/f_{r0}`), radians: the line of centres lies φ₀ ahead of
        the load line (in the sense of rotation).  Defined by its limit at ε₀ = 0;
        NaN where the film carries no force at all (P̄s = 1 at Λ = 0): there is no load line.
    attitude_deg : ndarray
        φ₀ in degrees.

    Examples
    --------
    >>> import numpy as np
    >>> p = FilmParameters(supply_pressure=5.0, length_to_diameter=1.0, feeding_parameter=1.0)
    >>> s = steady_state(p, compressibility=1.0, eps0=[0.05, 0.1, 0.2])
    >>> s.load.shape, np.round(s.load, 4)
    ((3,), array([0.0812, 0.1634, 0.3344]))
    >>> np.round(s.attitude_deg, 2)
    array([3.91, 3.9 , 3.84])
    """

    compressibility: np.ndarray
    eccentricity: np.ndarray
    radial_force: np.ndarray
    tangential_force: np.ndarray
    load: np.ndarray
    attitude: np.ndarray
    attitude_deg: np.ndarray


def _steady_integrals(params: FilmParameters, compressibility: np.ndarray):
    """A = :math:`(π/δ)∫(P_0 − G_0^r) dζ` and B = :math:`(π/δ)∫G_0^i dζ`.

    :math:`f_{r0} = ε/(η(1+η))·A`, :math:`f_{t0} = ε/(1+η)·B`.
    """
    delta = params.length_to_diameter
    g = g_functions(params.feed_solution(), delta, compressibility, 0.0, params.increments,
                    params.film_model.squeeze_factor)
    ig0 = g.integral(g.g0)
    ip0 = g.integral(g.p0)
    return math.pi / delta * (ip0 - ig0.real), math.pi / delta * ig0.imag


def _steady_from_integrals(lam, eps, a, b) -> SteadyState:
    eta = np.sqrt(1.0 - eps**2)
    fr_per = a / (eta * (1.0 + eta))
    ft_per = b / (1.0 + eta)
    fr, ft = eps * fr_per, eps * ft_per
    # no film force (a self-acting bearing at rest, where the integrals are round-off): no load line, the
    # attitude is undefined (NaN); film forces are O(0.01-10) in units of p_aLD
    none = np.hypot(fr_per, ft_per) <= ZERO_FORCE
    att = np.where(none, np.nan, np.arctan2(-ft_per, np.where(none, 1.0, fr_per)))
    return SteadyState(lam, eps, fr, ft, np.hypot(fr, ft), att, np.degrees(att))


def steady_state(params: FilmParameters, compressibility, eps0, *, engine: str = "kernel") -> SteadyState:
    """Steady load and attitude angle for given Λ and ε₀ (eqs 2.3.27-2.3.28, 2.3.31-2.3.32).

    :math:`f_{r0} = πε_0/(δη(1+η)) ∫_0^δ (P_0 − G_0^r) dζ`,  :math:`f_{t0} = πε_0/(δ(1+η)) ∫_0^δ G_0^i dζ`,
    η = √(1 − ε₀²), with the trapezoidal rule on the m increments.  The
    first-order film keeps the nonlinear 1/H in the force integral (Appendix I).

    Parameters
    ----------
    params : FilmParameters
    compressibility : float or array
        Λ (≥ 0).
    eps0 : float or array
        ε₀ in [0, 1); broadcast against ``compressibility``.
    engine : {"kernel", "numpy"}
        The compiled kernel (default) or the numpy reference (see the module's introduction).

    Returns
    -------
    SteadyState
        Dimensionless: forces ÷ :math:`p_a L D`, angles in rad and deg.

    Examples
    --------
    A self-acting bearing (P̄s = 1) at ε₀ = 0.3: the load grows and the attitude angle falls with Λ.

    >>> import numpy as np
    >>> p = FilmParameters(supply_pressure=1.0, length_to_diameter=1.0, feeding_parameter=0.0)
    >>> s = steady_state(p, compressibility=[1.0, 4.0], eps0=0.3)
    >>> np.round(s.load, 4), np.round(s.attitude_deg, 2)
    (array([0.1108, 0.3103]), array([73.51, 40.72]))
    """
    p = _check_params(params)
    kernel = _use_kernel(engine)
    lam = check_array("compressibility Λ", compressibility, high=MAX_COMPRESSIBILITY)
    eps = check_array("eps0 ε_0 (eccentricity ratio)", eps0, low=0.0, high=1.0, high_open=True)
    if kernel:
        r = _kernel().evaluate(p, lam, impedance=False, on_invalid=lambda: check_array("compressibility Λ", lam, high=MAX_COMPRESSIBILITY))
        a, b = r.steady_a.reshape(lam.shape), r.steady_b.reshape(lam.shape)
    else:
        a, b = _steady_integrals(p, lam)
    lam_b, eps_b, a_b, b_b = np.broadcast_arrays(lam, eps, a, b)
    return _steady_from_integrals(lam_b, eps_b, a_b, b_b)


def eccentricity_for_load(params: FilmParameters, compressibility, load, *, engine: str = "kernel") -> SteadyState:
    """ε₀ and attitude for a given load W̄ (the journal-centre locus, Fig. 3.4.1).

    In the linearized-ph theory the G functions do not depend on ε₀, so
    W̄(ε₀) = ε₀/(1+η) √((A/η)² + B²) with A, B from :func:`steady_state`'s
    integrals; W̄ grows monotonically from 0 to ∞ as ε₀ goes from 0 to 1, and
    with x = η the balance is the cubic (B² + W̄²)x³ − (B² − W̄²)x² + A²x − A² = 0,
    solved for its unique root in (0, 1] with :func:`scipy.optimize.brentq`
    (``engine="numpy"``) or with the same Brent iteration inside the compiled
    kernel (default), from the same G₀ march as the integrals.

    Parameters
    ----------
    params : FilmParameters
    compressibility : float or array
        Λ (≥ 0).
    load : float or array
        W̄ = W/(:math:`p_a L D`) (≥ 0), broadcast against ``compressibility``.
    engine : {"kernel", "numpy"}
        The compiled kernel (default) or the numpy reference (see the module's introduction).

    Returns
    -------
    SteadyState
        The state at the solution (``eccentricity`` is ε₀, ``attitude_deg`` φ₀).

    Raises
    ------
    ValueError
        If the film cannot carry the load (ε₀ would reach 1, e.g. a
        hydrodynamic bearing at Λ = 0), naming the (Λ, W̄) concerned.

    Examples
    --------
    >>> import numpy as np
    >>> p = FilmParameters(supply_pressure=5.0, length_to_diameter=1.0, feeding_parameter=1.0)
    >>> s = eccentricity_for_load(p, compressibility=[0.5, 1.0, 2.0], load=0.2)
    >>> np.round(s.eccentricity, 4)
    array([0.1231, 0.1219, 0.118 ])
    >>> hydrodynamic = FilmParameters(supply_pressure=1.0, length_to_diameter=1.0, feeding_parameter=0.0)
    >>> eccentricity_for_load(hydrodynamic, compressibility=0.0, load=0.1)
    Traceback (most recent call last):
    ...
    ValueError: the film cannot carry load W̄ = 0.1 at Λ = 0 (ε_0 would reach 1; P̄_s = 1)
    """
    p = _check_params(params)
    kernel = _use_kernel(engine)
    lam = check_array("compressibility Λ", compressibility, high=MAX_COMPRESSIBILITY)
    w = check_array("load W̄", load)
    if kernel:
        lam_b, w_b = np.broadcast_arrays(lam, w)
        r = _kernel().evaluate(p, lam_b, load=w_b, impedance=False)
        if np.any(r.status):
            raise _load_failure(p, lam_b.reshape(-1), w_b.reshape(-1), r.status, first=True)
        eps = r.eccentricity.reshape(lam_b.shape)
        if eps.ndim == 0:
            eps = eps[()]   # a numpy scalar, as np.sqrt returns it in the numpy engine
        return _steady_from_integrals(lam_b, eps, r.steady_a.reshape(lam_b.shape),
                                      r.steady_b.reshape(lam_b.shape))

    from scipy.optimize import brentq

    a, b = _steady_integrals(p, lam)
    lam_b, w_b, a_b, b_b = np.broadcast_arrays(lam, w, a, b)
    eta = np.empty(lam_b.shape)
    eta_min = 1e-9
    for idx in np.ndindex(lam_b.shape):
        aa, bb, ww = a_b[idx] ** 2, b_b[idx] ** 2, w_b[idx] ** 2
        if ww == 0.0:
            eta[idx] = 1.0
            continue

        def cubic(x, aa=aa, bb=bb, ww=ww):
            return ((bb + ww) * x - (bb - ww)) * x * x + aa * x - aa

        if cubic(eta_min) >= 0.0:
            raise ValueError(f"the film cannot carry load W̄ = {w_b[idx]:g} at Λ = {lam_b[idx]:g} "
                             f"(ε_0 would reach 1; P̄_s = {p.supply_pressure:g})")
        root, info = brentq(cubic, eta_min, 1.0, xtol=1e-15, rtol=4 * np.finfo(float).eps,
                            full_output=True)
        if not info.converged:
            raise ValueError(f"eccentricity_for_load: brentq did not converge at Λ = {lam_b[idx]:g}, "
                             f"W̄ = {w_b[idx]:g} ({info.flag})")
        eta[idx] = root
    eps = np.sqrt(np.clip(1.0 - eta**2, 0.0, 1.0))
    return _steady_from_integrals(lam_b, eps, a_b, b_b)


def _load_failure(p: FilmParameters, lam, w, status, first: bool = True) -> ValueError:
    """The ValueError of a kernel load solve that failed at some points (flat arrays).

    ``first`` names the first failing point in order (as :func:`eccentricity_for_load`
    does); otherwise the one with the smallest Λ.
    """
    bad = np.flatnonzero(status)
    i = int(bad[0]) if first else int(bad[np.argmin(lam[bad])])
    if status[i] == _kernel().STATUS_CANNOT_CARRY:
        return ValueError(f"the film cannot carry load W̄ = {w[i]:g} at Λ = {lam[i]:g} "
                          f"(ε_0 would reach 1; P̄_s = {p.supply_pressure:g})")
    return ValueError(f"eccentricity_for_load: Brent's method did not converge at Λ = {lam[i]:g}, "
                      f"W̄ = {w[i]:g}")


# --------------------------------------------------------------------------- dynamic coefficients

def _impedance_parts(p: FilmParameters, compressibility, eps0, gamma):
    """Real part K̄ and (j part)/γ = C̄ of Z̄ (..., 2, 2), and the broadcast γ."""
    lam = check_array("compressibility Λ", compressibility, high=MAX_COMPRESSIBILITY)
    eps = check_array("eps0 ε_0 (eccentricity ratio)", eps0, low=0.0, high=1.0, high_open=True)
    gam = check_array("gamma γ (frequency ratio)", gamma, high=MAX_GAMMA)
    lam_g, gam_g = np.broadcast_arrays(lam, gam)
    delta = p.length_to_diameter
    v = p.film_model
    feed = p.feed_solution()
    g = g_functions(feed, delta, lam_g, gam_g, p.increments, v.squeeze_factor)
    ip0 = g.integral(g.p0)
    ig0 = g.integral(g.g0)
    g0r, g0i = ig0.real, ig0.imag
    # i-real and i-imaginary parts of ∫G_1, ∫G_2, each = (real part) + j (j part)
    a0, a1, a2, a3 = bicomplex_parts(g.integral(g.g1))
    b0, b1, b2, b3 = bicomplex_parts(g.integral(g.g2))
    g1r, g1r_j, g1i, g1i_j = a0, a2, a1, a3
    g2r, g2r_j, g2i, g2i_j = b0, b2, b1, b3
    # j parts divided by γ; at γ = 0 their limit, from the exact γ-derivative of the G equations:
    # dG_1/dγ = jκΛY, dG_2/dγ = −ijκΛY with (P_0 Y)'' = E_0 (P_0 Y) + G_0, (P_0Y)(δ) = 0, same feed-plane a_1
    zero = gam_g == 0.0
    safe = np.where(zero, 1.0, gam_g)
    g1r_j, g1i_j, g2r_j, g2i_j = (x / safe for x in (g1r_j, g1i_j, g2r_j, g2i_j))
    if np.any(zero):
        _, a1c = feed.boundary_constants()
        e0, _ = ode_coefficients(0, g.p0, lam_g[..., None], 0.0)
        y = g.integral(march(e0, g.g0, 0.0, a1c, g.step, 0.0) / g.p0) * (v.squeeze_factor * lam_g)
        g1r_j = np.where(zero, y.real, g1r_j)
        g1i_j = np.where(zero, y.imag, g1i_j)
        g2r_j = np.where(zero, y.imag, g2r_j)
        g2i_j = np.where(zero, -y.real, g2i_j)

    e = np.zeros_like(eps) if v.concentric_coefficients else eps
    shape = np.broadcast_shapes(lam_g.shape, np.shape(e))
    e = np.broadcast_to(e, shape)
    eta = np.sqrt(1.0 - e**2)
    k = math.pi / delta
    c_xx = k / (eta * (1.0 + eta))
    c_t = k / (1.0 + eta)
    frozen = 0.0 if v.frozen_film else 1.0
    cp = frozen * (1.0 + eta - eta**2) / eta**2
    cg = frozen * e**2 * (1.0 + 2.0 * eta) / (eta**2 * (1.0 + eta))
    cyx = frozen * e**2 / (eta * (1.0 + eta))

    re = np.empty(shape + (2, 2))
    jp = np.empty(shape + (2, 2))
    re[..., 0, 0] = c_xx * (cp * ip0 - g1r - cg * g0r)           # 2.3.33
    jp[..., 0, 0] = c_xx * (-g1r_j)
    re[..., 0, 1] = -c_t * (g2r / eta + g0i)                       # 2.3.34
    jp[..., 0, 1] = -c_t * (g2r_j / eta)
    re[..., 1, 0] = c_t * (g1i + cyx * g0i)                        # 2.3.35
    jp[..., 1, 0] = c_t * g1i_j
    re[..., 1, 1] = c_t * (g2i + (ip0 - g0r) / eta)                # 2.3.36
    jp[..., 1, 1] = c_t * g2i_j
    return re, jp, np.broadcast_to(gam_g, shape)


def check_film_window(compressibility, gamma=None) -> None:
    """Refuse Λ beyond ``MAX_COMPRESSIBILITY`` or γ beyond ``MAX_GAMMA`` (the march does not resolve them).

    Examples
    --------
    A window inside the limits passes silently:

    >>> check_film_window([1.0, 10.0], gamma=0.5)
    >>> check_film_window(2e4)
    Traceback (most recent call last):
    ...
    ValueError: compressibility Λ must be a number or an array of numbers in [0, 10000]; got 20000.0
    """
    lam = np.asarray(compressibility, dtype=float)
    if lam.size and not np.all(lam <= MAX_COMPRESSIBILITY):      # NaN fails the comparison too
        check_array("compressibility Λ", lam, high=MAX_COMPRESSIBILITY)
    if gamma is not None:
        gam = np.asarray(gamma, dtype=float)
        if gam.size and not np.all(gam <= MAX_GAMMA):
            check_array("gamma γ (frequency ratio)", gam, high=MAX_GAMMA)


def _kernel_impedance(p: FilmParameters, compressibility, eps0, gamma):
    """K̄, C̄ and Z̄ (..., 2, 2) from the compiled kernel, with the numpy engine's checks, messages and shapes."""
    lam = _floats("compressibility Λ", compressibility, high=MAX_COMPRESSIBILITY)
    eps = _floats("eps0 ε_0 (eccentricity ratio)", eps0, low=0.0, high=1.0, high_open=True)
    gam = _floats("gamma γ (frequency ratio)", gamma, high=MAX_GAMMA)
    check_film_window(lam, gam)

    def invalid():
        check_array("compressibility Λ", compressibility, high=MAX_COMPRESSIBILITY)
        check_array("eps0 ε_0 (eccentricity ratio)", eps0, low=0.0, high=1.0, high_open=True)
        check_array("gamma γ (frequency ratio)", gamma, high=MAX_GAMMA)

    k = _kernel()
    shape, (kc, z, *_) = k._run(k.film_constants(p), lam, gam, eps, False, True, invalid)
    out = shape + (2, 2)
    return kc[0].reshape(out), kc[1].reshape(out), z.reshape(out)


def dynamic_coefficients(params: FilmParameters, compressibility, eps0, gamma, *, engine: str = "kernel"):
    """Frequency-dependent film stiffness K̄ and damping C̄ (eqs 2.3.29-2.3.36), vectorised.

    Z̄ = K̄ + jγC̄ with (η = √(1 − ε₀²), integrals :math:`∫_0^δ dζ` by the trapezoidal rule)::

        Z̄_xx =  π/(δη(1+η)) ∫ [(1+η−η²)/η² P_0 − G_1^r − ε_0²(1+2η)/(η²(1+η)) G_0^r]
        Z̄_xy = −π/(δ(1+η))  ∫ [G_2^r/η + G_0^i]
        Z̄_yx =  π/(δ(1+η))  ∫ [G_1^i + ε_0²/(η(1+η)) G_0^i]
        Z̄_yy =  π/(δ(1+η))  ∫ [G_2^i + (P_0 − G_0^r)/η]

    where G^r, G^i are the i-real and i-imaginary parts (each j-complex).  At
    γ = 0 they reduce exactly to the derivatives of the steady force
    (Z̄xx = :math:`∂f_{r0}/∂ε_0`, Z̄yx = :math:`∂f_{t0}/∂ε_0`, Z̄xy = :math:`−f_{t0}/ε_0`, Z̄yy = :math:`f_{r0}/ε_0`);
    at ε₀ → 0 they are isotropic.  At γ = 0 the damping is the exact γ → 0 limit
    (from the γ-derivative of the G equations, no small-γ differencing).

    Axes: x along the steady line of centres (towards the journal
    displacement), y 90° ahead in the sense of rotation (see the module's introduction).

    Parameters
    ----------
    params : FilmParameters
    compressibility : float or array
        Λ (≥ 0).
    eps0 : float or array
        ε₀ in [0, 1).
    gamma : float or array
        γ = ν/ω (≥ 0).  All three broadcast.
    engine : {"kernel", "numpy"}
        The compiled kernel (default) or the numpy reference (see the module's introduction).

    Returns
    -------
    (K, C) : real ndarrays of shape (..., 2, 2)
        K̄ = kC/(:math:`p_a L D`) and C̄ = cCω/(:math:`p_a L D`), index [..., row, col] with rows
        and columns (x, y): K[..., 0, 1] is K̄xy.

    Examples
    --------
    Two frequency ratios at once; K̄xx and C̄xx of each:

    >>> import numpy as np
    >>> p = FilmParameters(supply_pressure=5.0, length_to_diameter=1.0, feeding_parameter=1.0)
    >>> K, C = dynamic_coefficients(p, compressibility=1.0, eps0=0.1, gamma=[0.0, 1.0])
    >>> K.shape, np.round(K[:, 0, 0], 4), np.round(C[:, 0, 0], 4)
    ((2, 2, 2), array([1.655 , 1.7111]), array([0.2125, 0.1965]))
    """
    p = _check_params(params)
    if _use_kernel(engine):
        k, c, _ = _kernel_impedance(p, compressibility, eps0, gamma)
        return k, c
    re, c, _ = _impedance_parts(p, compressibility, eps0, gamma)
    return re, c


def film_impedance(params: FilmParameters, compressibility, eps0, gamma, *, engine: str = "kernel"):
    """Film impedance Z̄ = K̄ + jγC̄ (..., 2, 2) as a complex array: **Python's 1j is the TIME unit j**.

    This is the matrix that enters the rotor-bearing determinant (3.2.4).  The
    spatial unit i of the G functions never appears in it.  Arguments and axes
    as for :func:`dynamic_coefficients` (eqs 2.3.29-2.3.36); ``engine="numpy"``
    runs the numpy reference instead of the compiled kernel.

    Examples
    --------
    >>> import numpy as np
    >>> p = FilmParameters(supply_pressure=5.0, length_to_diameter=1.0, feeding_parameter=1.0)
    >>> np.round(film_impedance(p, compressibility=1.0, eps0=0.1, gamma=0.5), 4)
    array([[ 1.6698+0.1042j,  0.1036-0.0321j],
           [-0.1042+0.0319j,  1.6451+0.1036j]])
    """
    if _use_kernel(engine):
        return _kernel_impedance(_check_params(params), compressibility, eps0, gamma)[2]
    k, c = dynamic_coefficients(params, compressibility, eps0, gamma, engine="numpy")
    gam = check_array("gamma γ (frequency ratio)", gamma, high=MAX_GAMMA)
    return k + 1j * np.asarray(gam)[..., None, None] * c


def hydrostatic_stiffness(params: FilmParameters) -> float:
    """Hydrostatic film stiffness K̄ = kC/(:math:`p_a L D`) at Λ = 0, ε₀ → 0 (section 3.4.1; section 3.4.3's 1.43).

    At Λ = 0 the film is isotropic and has no cross-coupling;
    K̄ = :math:`(π/(2δ)) ∫_0^δ (P_0 − G_0) dζ` (2.3.33 with η = 1, γ = 0).
    Zero for a hydrodynamic bearing.

    Examples
    --------
    >>> p = FilmParameters(supply_pressure=5.0, length_to_diameter=1.0, feeding_parameter=1.0)
    >>> round(hydrostatic_stiffness(p), 4)
    1.601
    >>> self_acting = FilmParameters(supply_pressure=1.0, length_to_diameter=1.0, feeding_parameter=0.0)
    >>> round(abs(hydrostatic_stiffness(self_acting)), 12)
    0.0
    """
    k, _ = dynamic_coefficients(_check_params(params), 0.0, 0.0, 0.0)
    return float(k[0, 0])


# --------------------------------------------------------------------------- where the linearization holds

#: The steady eccentricity up to which the linearized film is trusted: the book's comparison with the full
#: Reynolds equation (chapter 2, :func:`gbcore.verify.linearization.comparison_table`) finds the linearized
#: load within 10 % of the full one up to ε₀ = 0.31 in its worst case (P̄s = 2, Λ = 0, L/D = 1), and further
#: in every other case.  Beyond it a result is flagged, not refused.
VALID_ECCENTRICITY = 0.30


def validity(eps0) -> tuple[bool, list[str]]:
    """Whether a state at steady eccentricity ε₀ lies where the linearized film holds, and why not.

    Returns ``(valid, warnings)``: ``valid`` is False when any ε₀ exceeds
    :data:`VALID_ECCENTRICITY`, with one warning that says by how much the
    linearization is known to be off there.

    Examples
    --------
    >>> validity(0.12)
    (True, [])
    >>> validity(0.998)[0]
    False
    """
    e = float(np.max(np.asarray(eps0, dtype=float)))
    if not e > VALID_ECCENTRICITY:
        return True, []
    return False, [f"ε0 = {e:.3f} exceeds {VALID_ECCENTRICITY:g}, the eccentricity up to which the book's "
                   "comparison with the full Reynolds equation finds the linearized load within 10 %; "
                   "the linearized film is less accurate here (see the chapters on the Reynolds equation "
                   "and beyond the thesis)"]


#: the old names of :class:`FilmModel` and :data:`FILM_MODELS`, still read (with a warning)
_RENAMED = {"ModelVariant": "FilmModel", "VARIANTS": "FILM_MODELS"}


def __getattr__(name):
    if name in _RENAMED:
        warnings.warn(f"gbcore.theory.film.{name} is deprecated: use {_RENAMED[name]}", DeprecationWarning,
                      stacklevel=2)
        return globals()[_RENAMED[name]]
    raise AttributeError(f"module {__name__!r} has no attribute {name!r}")
