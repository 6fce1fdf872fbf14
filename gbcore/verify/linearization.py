"""The linearization checked: the full Reynolds solution against Lund's linearized ph film (chapter 2).

The same dimensionless bearing, the same line-feed model: the full steady
solution of :mod:`gbcore.theory.reynolds` against the steady force of
:mod:`gbcore.theory.film`, so that the gap between them is the linearization
alone.

Examples
--------
>>> from gbcore.theory.reynolds import ReynoldsBearing, ReynoldsGrid
>>> from gbcore.verify.linearization import compare_with_linearized
>>> c = compare_with_linearized(ReynoldsBearing(1.0, 5.0, 1.0), 1.0, [0.1, 0.5],
...                             grid=ReynoldsGrid(36, 12))
>>> # % gap of the linearized load: small at ε0 = 0.1
>>> [round(float(g), 1) for g in c.load_gap_percent]
[-0.1, 3.0]
"""
from __future__ import annotations

import math
from dataclasses import dataclass
from functools import lru_cache

import numpy as np

from ..theory import film
from ..theory.cache import disk_cached
from ..theory.checks import check_number, check_positive
from ..theory.reynolds import ReynoldsBearing, ReynoldsGrid, ReynoldsSolution, solve_reynolds

# --------------------------------------------------------------------------- against the linearized theory

#: grid of the comparison with the linearized ph theory: load converged to about 3 × 10⁻⁴ relative
COMPARISON_GRID = ReynoldsGrid(96, 24)
#: axial increments of the linearized theory in the comparison (the thesis used 10; 100 removes
#: the G-function discretisation from the gap, which is then the linearization alone)
COMPARISON_INCREMENTS = 100
#: eccentricities of the comparison table
COMPARISON_ECCENTRICITIES = (0.05, 0.1, 0.2, 0.3, 0.4, 0.5, 0.6)


@dataclass(frozen=True)
class LinearizedComparison:
    """Load and attitude of the full solution and of the linearized ph theory at several ε.

    Attributes
    ----------
    label : str
    bearing : ReynoldsBearing
    compressibility : float
        Λ.
    eccentricity : ndarray
        ε₀.
    load_full, load_linearized : ndarray
        W̄ of :func:`gbcore.theory.reynolds.solve_reynolds` and of :func:`gbcore.theory.film.steady_state`.
    attitude_full_deg, attitude_linearized_deg : ndarray
        φ₀ in degrees, both as atan2(:math:`−f_t`, :math:`f_r`).
    load_gap_percent : ndarray
        100 (linearized W̄ / full W̄ − 1): positive when the linearized theory overstates the load.
    attitude_gap_deg : ndarray
        φ₀,lin − φ₀,full in degrees.

    Examples
    --------
    >>> import numpy as np
    >>> from gbcore.theory.reynolds import ReynoldsBearing, ReynoldsGrid
    >>> c = compare_with_linearized(ReynoldsBearing(1.0, 5.0, 1.0), 1.0, [0.1, 0.3],
    ...                             grid=ReynoldsGrid(24, 6), increments=20, label="P̄s = 5, Λ = 1")
    >>> c.label, c.compressibility, c.eccentricity.tolist()
    ('P̄s = 5, Λ = 1', 1.0, [0.1, 0.3])
    >>> np.round(c.load_full, 4).tolist(), np.round(c.load_linearized, 4).tolist()
    ([0.163, 0.5265], [0.1635, 0.5224])
    """

    label: str
    bearing: ReynoldsBearing
    compressibility: float
    eccentricity: np.ndarray
    load_full: np.ndarray
    load_linearized: np.ndarray
    attitude_full_deg: np.ndarray
    attitude_linearized_deg: np.ndarray
    load_gap_percent: np.ndarray
    attitude_gap_deg: np.ndarray


def linearized_parameters(bearing: ReynoldsBearing, increments: int = COMPARISON_INCREMENTS) -> film.FilmParameters:
    """The :class:`gbcore.theory.film.FilmParameters` (clean theory) of the same bearing, m = ``increments``.

    Examples
    --------
    >>> from gbcore.theory.reynolds import ReynoldsBearing
    >>> p = linearized_parameters(ReynoldsBearing(1.0, 5.0, 1.0), increments=20)
    >>> p.supply_pressure, p.feed, p.increments, p.film_model.name
    (5.0, 'orifice', 20, 'reference')
    """
    return film.FilmParameters(bearing.supply_pressure, bearing.length_to_diameter,
                               bearing.feeding_parameter, bearing.feed,
                               bearing.line_feed_factor, bearing.discharge_coefficient,
                               increments=increments)


def reynolds_bearing(params):
    """Deprecated: the old name of :func:`gbcore.theory.reynolds_dynamic.bearing_of`, the one home of a film's
    full-equation counterpart (imported when called: the full film's module loads scipy's sparse solvers).

    Examples
    --------
    >>> import warnings
    >>> from gbcore.theory.film import FilmParameters
    >>> with warnings.catch_warnings(record=True) as caught:
    ...     warnings.simplefilter("always")
    ...     b = reynolds_bearing(FilmParameters(5.0, 1.0, 1.0))
    >>> b.supply_pressure, b.feed, caught[0].category.__name__
    (5.0, 'orifice', 'DeprecationWarning')
    """
    import warnings

    from ..theory.reynolds_dynamic import bearing_of

    warnings.warn("reynolds_bearing is deprecated: call gbcore.theory.reynolds_dynamic.bearing_of",
                  DeprecationWarning, stacklevel=2)
    return bearing_of(params)


@lru_cache(maxsize=4096)
def _full(bearing: ReynoldsBearing, lam: float, eps: float, grid: ReynoldsGrid) -> ReynoldsSolution:
    return solve_reynolds(bearing, lam, eps, grid)


def compare_with_linearized(bearing: ReynoldsBearing, compressibility: float, eccentricities,
                            grid: ReynoldsGrid = COMPARISON_GRID,
                            increments: int = COMPARISON_INCREMENTS,
                            label: str = "") -> LinearizedComparison:
    """Full-equation load and attitude against Lund's linearized ph theory (same bearing, same feed model).

    Parameters
    ----------
    bearing : ReynoldsBearing
        Dimensionless bearing; the linearized theory gets the identical
        :class:`gbcore.theory.film.FilmParameters` (the clean film model).
    compressibility : float
        Λ ≥ 0.
    eccentricities : sequence of float
        ε₀ values in (0, 1).
    grid : ReynoldsGrid
        Grid of the full solution (solutions are cached).
    increments : int
        m of the linearized G-function march.

    Returns
    -------
    LinearizedComparison

    Examples
    --------
    >>> import numpy as np
    >>> from gbcore.theory.reynolds import ReynoldsBearing, ReynoldsGrid
    >>> c = compare_with_linearized(ReynoldsBearing(1.0, 5.0, 1.0), 1.0, [0.1, 0.3, 0.5],
    ...                             grid=ReynoldsGrid(24, 6), increments=20)     # a coarse grid
    >>> # % gap of the linearized load: within 1 % up to ε0 = 0.3
    >>> np.round(c.load_gap_percent, 2).tolist()
    [0.35, -0.79, 3.49]
    >>> np.round(c.attitude_gap_deg, 3).tolist()
    [0.008, 0.085, -0.519]
    """
    eps = np.asarray(eccentricities, dtype=float)
    if eps.ndim != 1 or eps.size == 0 or np.any(~np.isfinite(eps)) or np.any(eps <= 0) or np.any(eps >= 1):
        raise ValueError(f"eccentricities must be a sequence of ε in (0, 1); got {eccentricities!r}")
    lam = check_number("compressibility Λ", compressibility)
    sols = [_full(bearing, lam, float(e), grid) for e in eps]
    wf = np.array([s.load for s in sols])
    af = np.degrees([s.attitude_angle for s in sols])
    st = film.steady_state(linearized_parameters(bearing, increments), lam, eps)
    wl = np.asarray(st.load, dtype=float)
    al = np.asarray(st.attitude_deg, dtype=float)
    return LinearizedComparison(label, bearing, lam, eps, wf, wl, af, al,
                                100.0 * (wl / wf - 1.0), al - af)


def comparison_cases(line_feed_factor: float = 1.0) -> dict[str, tuple[ReynoldsBearing, float]]:
    """The cases of the chapter-2 comparison: L/D = 1, hydrodynamic (Λ = 1, 5) and hybrid
    (P̄s = 2 and 5, Λ = 0, 1, 5) with an orifice line feed, :math:`Λ_s` = 1, :math:`C_D` = 1 (Fig. 3.3.2's
    bearing), and the given line-feed factor λ (1: the bare line source).

    Examples
    --------
    >>> cases = comparison_cases()
    >>> list(cases)[:3]
    ['hydrodynamic, Λ = 1', 'hydrodynamic, Λ = 5', 'P̄s = 2, Λ = 0']
    >>> b, lam = cases["P̄s = 5, Λ = 1"]
    >>> b.supply_pressure, b.feed, lam
    (5.0, 'orifice', 1.0)
    """
    out = {}
    hyd = ReynoldsBearing(1.0)
    for lam in (1.0, 5.0):
        out[f"hydrodynamic, Λ = {lam:g}"] = (hyd, lam)
    for ps in (2.0, 5.0):
        b = ReynoldsBearing(1.0, ps, 1.0, "orifice", 1.0, line_feed_factor)
        for lam in (0.0, 1.0, 5.0):
            out[f"P̄s = {ps:g}, Λ = {lam:g}"] = (b, lam)
    return out


@lru_cache(maxsize=8)
@disk_cached("linearization-comparison-table")
def comparison_table(line_feed_factor: float = 1.0,
                     eccentricities: tuple = COMPARISON_ECCENTRICITIES,
                     grid: ReynoldsGrid = COMPARISON_GRID) -> tuple[LinearizedComparison, ...]:
    """Every case of :func:`comparison_cases` at the given ε (cached, in memory and on disk): the chapter-2 table.

    Examples
    --------
    >>> from gbcore.theory.reynolds import ReynoldsGrid
    >>> table = comparison_table(1.0, (0.1,), ReynoldsGrid(24, 6))       # one ε, a coarse grid
    >>> [(c.label, round(float(c.load_gap_percent[0]), 2)) for c in table][:3]
    [('hydrodynamic, Λ = 1', 0.58), ('hydrodynamic, Λ = 5', 0.34), ('P̄s = 2, Λ = 0', 1.11)]
    """
    return tuple(compare_with_linearized(b, lam, eccentricities, grid, label=label)
                 for label, (b, lam) in comparison_cases(line_feed_factor).items())


@disk_cached("linearization-validity-limit")
def validity_limit(bearing: ReynoldsBearing, compressibility: float, threshold_percent: float = 10.0,
                   grid: ReynoldsGrid = COMPARISON_GRID, increments: int = COMPARISON_INCREMENTS,
                   eps_max: float = 0.8) -> float:
    """Smallest ε₀ at which the linearized load departs from the full one by ``threshold_percent`` (cached on disk).

    Scans ε₀ = 0.05, 0.10, ... up to ``eps_max`` for the first sign change of
    the absolute gap minus the threshold and refines it with :func:`scipy.optimize.brentq` (to 10⁻⁴ in ε).
    Returns ``math.inf`` when the gap stays below the threshold up to ``eps_max``.

    Examples
    --------
    >>> from gbcore.theory.reynolds import ReynoldsBearing, ReynoldsGrid
    >>> b, grid = ReynoldsBearing(1.0, 5.0, 1.0), ReynoldsGrid(24, 6)      # a coarse grid
    >>> round(validity_limit(b, 1.0, 2.0, grid=grid, increments=20, eps_max=0.6), 2)
    0.47
    >>> validity_limit(b, 1.0, 5.0, grid=grid, increments=20, eps_max=0.5)  # never 5 % up to ε0 = 0.5
    inf
    """
    from scipy.optimize import brentq

    thr = check_positive("threshold_percent", threshold_percent)
    emax = check_number("eps_max", eps_max, low=0.05, high=1.0, high_open=True)
    lam = check_number("compressibility Λ", compressibility)

    def excess(e: float) -> float:
        c = compare_with_linearized(bearing, lam, [e], grid, increments)
        return abs(float(c.load_gap_percent[0])) - thr

    scan = np.arange(0.05, emax + 1e-12, 0.05)
    prev_e = None
    for e in scan:
        f = excess(float(e))
        if f >= 0.0:
            if prev_e is None:
                return float(e)
            return float(brentq(excess, prev_e, float(e), xtol=1e-4))
        prev_e = float(e)
    return math.inf
