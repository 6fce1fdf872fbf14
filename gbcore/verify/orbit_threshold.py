"""The full film's threshold checked in time: bisect the growth sign of transient whirl orbits in Λ.

The full-film threshold (:func:`gbcore.theory.reynolds_dynamic.full_film_thresholds`) is a root
of the linear system's characteristic function; an orbit of the nonlinear, transient film
(:func:`gbcore.theory.transient.orbit`) knows nothing of it.  Here the speed at which a small
whirl orbit turns from decaying to growing is found by bisection in Λ, each step one orbit
started on the least stable mode, and set against the full film's threshold on the same grid:
they agree to the integration error, and both lie away from the linearized threshold where
the linearization is weak (the rig at 45 psig, ε₀ ≈ 0.31).

Everything is dimensionless.

Examples
--------
>>> from gbcore.verify.full_film import design_case
>>> from gbcore.verify.orbit_threshold import orbit_threshold
>>> t = orbit_threshold(design_case(), periods=8.0, bracket=(0.9, 1.05),
...                     width=0.1)
>>> round(t.compressibility, 2), len(t.orbits)
(0.96, 3)
"""
from __future__ import annotations

import math
from dataclasses import dataclass

from ..theory import reynolds_dynamic as rd
from ..theory import transient as tr
from ..theory.cache import disk_cached
from ..theory.checks import check_number
from ..theory.reynolds import ReynoldsGrid
from .full_film import Case, design_case, rig_case

__all__ = ["ORBIT_GRID", "OrbitThreshold", "orbit_threshold", "orbit_cross_check"]

#: the grid of the orbits and of the full-film threshold they are compared with (the same discrete film)
ORBIT_GRID = ReynoldsGrid(24, 6)


@dataclass(frozen=True)
class OrbitThreshold:
    """Where small whirl orbits turn from decaying to growing, against the full film's threshold.

    Attributes
    ----------
    label : str
        The case.
    compressibility : float
        Λ of the orbit threshold: the zero of the growth per period, interpolated linearly between
        the two ends of the last bisection bracket.
    bracket : (float, float)
        The last bracket (decaying, growing).
    orbits : tuple of (float, float)
        (Λ, growth per whirl period) of every orbit run, in the order run.
    full_film : float
        The full film's threshold Λ on the same grid.
    linearized : float
        The linearized threshold Λ (Lund's film, m = 100).
    eccentricity : float
        ε₀ of the full film at its threshold.
    gap_percent : float
        100 (:math:`Λ_{orbit}/Λ_{full}` − 1).
    linearized_gap_percent : float
        100 (:math:`Λ_{orbit}/Λ_{linearized}` − 1).
    grid : tuple
        (:math:`n_θ`, :math:`n_ζ`).
    periods : float
        Whirl periods per orbit.

    Examples
    --------
    Returned by :func:`orbit_threshold`; here from one decaying and one growing orbit:

    >>> t = orbit_threshold(design_case(), bracket=(0.95, 1.02), width=0.5)
    >>> t.grid, t.periods, len(t.orbits)
    ((24, 6), 8.0, 2)
    >>> d = t.as_dict()
    >>> round(d["lambda_full_film"], 4), round(d["lambda_linearized"], 4), round(d["eps0"], 3)
    (0.9558, 0.9796, 0.123)
    """

    label: str
    compressibility: float
    bracket: tuple
    orbits: tuple
    full_film: float
    linearized: float
    eccentricity: float
    gap_percent: float
    linearized_gap_percent: float
    grid: tuple
    periods: float

    def as_dict(self) -> dict:
        return {"case": self.label, "lambda_orbit": self.compressibility, "bracket": list(self.bracket),
                "orbits": [{"lambda": a, "growth_per_period": b} for a, b in self.orbits],
                "lambda_full_film": self.full_film, "lambda_linearized": self.linearized, "eps0": self.eccentricity,
                "gap_percent": self.gap_percent, "linearized_gap_percent": self.linearized_gap_percent,
                "grid": list(self.grid), "periods": self.periods}


def _growth(case: Case, film: rd.FullFilm, lam: float, periods: float, rtol: float) -> float:
    """Growth per whirl period of the orbit at Λ; a run the integrator fails is repeated at a tenth of ``rtol``
    (a rejected step can overflow under the orbit's strict floating-point checks), then with Radau."""
    messages = []
    for method, tol in (("BDF", rtol), ("BDF", 0.1 * rtol), ("Radau", rtol)):
        o = tr.orbit(film, case.rotor, lam, periods, 0.01, rtol=tol, method=method)
        if o.valid:
            return float(o.growth_per_period)
        messages.append(f"{method} at rtol {tol:g}: {o.message}")
    raise ValueError(f"{case.label}: the orbit at Λ = {lam:.6g} did not give a growth rate ({'; '.join(messages)})")


@disk_cached("orbit-threshold")
def _orbit_threshold(case: Case, grid: ReynoldsGrid, periods: float, rtol: float, bracket: tuple,
                     width: float) -> OrbitThreshold:
    start = case.linearized_onset()
    film = case.full_film(grid=grid)
    full = rd.polish_threshold(film, case.rotor, start)
    lo, hi = bracket[0] * start.compressibility, bracket[1] * start.compressibility
    runs = [(lo, _growth(case, film, lo, periods, rtol)), (hi, _growth(case, film, hi, periods, rtol))]
    (a, ga), (b, gb) = runs
    if not (ga < 0 < gb):
        raise ValueError(f"{case.label}: the orbits do not change from decaying to growing over Λ [{lo:.4g}, "
                         f"{hi:.4g}] (growth {ga:+.3g} and {gb:+.3g} per period)")
    while b / a > 1.0 + width:
        m = math.sqrt(a * b)
        gm = _growth(case, film, m, periods, rtol)
        runs.append((m, gm))
        if gm < 0:
            a, ga = m, gm
        else:
            b, gb = m, gm
    lam = a + (b - a) * (-ga) / (gb - ga)
    return OrbitThreshold(case.label, float(lam), (float(a), float(b)), tuple((float(x), float(y)) for x, y in runs),
                          float(full.compressibility), float(start.compressibility), float(full.eccentricity),
                          100.0 * (lam / full.compressibility - 1.0), 100.0 * (lam / start.compressibility - 1.0),
                          (grid.n_theta, grid.n_zeta), float(periods))


def orbit_threshold(case: Case, grid: ReynoldsGrid = ORBIT_GRID, periods: float = 8.0, rtol: float = 1e-5,
                    bracket=(0.8, 1.05), width: float = 0.02) -> OrbitThreshold:
    """The orbit threshold of ``case``: bisect the sign of the orbits' growth per period in Λ (cached on disk).

    Parameters
    ----------
    case : gbcore.verify.full_film.Case
    grid : ReynoldsGrid
        Grid of the orbits and of the full-film threshold (the same discrete film for both).
    periods : float
        Whirl periods per orbit (the growth is fitted over the second half: at least 8 periods).
    rtol : float
        The integrator's relative tolerance.
    bracket : (float, float)
        The first bracket, as multiples of the linearized threshold: the orbit must decay at the
        lower end and grow at the upper one (ValueError otherwise).
    width : float
        Bisection (geometric) stops when the bracket's ratio is below 1 + ``width``.

    Examples
    --------
    >>> t = orbit_threshold(design_case(), bracket=(0.95, 1.02), width=0.5)   # two orbits, no bisection
    >>> [(round(lam, 3), growth > 0) for lam, growth in t.orbits]              # decaying, then growing
    [(0.931, False), (0.999, True)]
    >>> # the orbits' threshold is the full film's, 2.4 % below the linearized one
    >>> round(t.compressibility, 3), round(t.full_film, 3), round(float(t.linearized_gap_percent), 1)
    (0.956, 0.956, -2.4)
    >>> orbit_threshold(design_case(), bracket=(1.1, 1.2))
    Traceback (most recent call last):
    ...
    ValueError: bracket = (1.1, 1.2): must hold the linearized threshold (valid: lo < 1 < hi)
    """
    per = check_number("periods", periods, low=8.0, high=float(tr.MAX_PERIODS))
    w = check_number("width", width, low=1e-4, high=0.5)
    lo, hi = (check_number("bracket", v, low_open=True) for v in bracket)
    if not lo < 1.0 < hi:
        raise ValueError(f"bracket = {tuple(bracket)}: must hold the linearized threshold (valid: lo < 1 < hi)")
    return _orbit_threshold(case, grid, float(per), float(rtol), (float(lo), float(hi)), float(w))


def orbit_cross_check(grid: ReynoldsGrid = ORBIT_GRID, periods: float = 8.0) -> tuple:
    """:func:`orbit_threshold` of the design bearing (ε₀ ≈ 0.12) and of the rig at 45 psig (ε₀ ≈ 0.31).

    Examples
    --------
    >>> design, rig = orbit_cross_check()                                   # doctest: +SKIP
    >>> [(round(t.compressibility, 3), round(t.full_film, 3)) for t in (design, rig)]  # doctest: +SKIP
    [(0.956, 0.956), (0.555, 0.555)]
    >>> # the linearized threshold is 2.4 % high for the design bearing, 8.4 % for the rig
    >>> [round(float(t.linearized_gap_percent), 1) for t in (design, rig)]  # doctest: +SKIP
    [-2.4, -8.4]
    """
    return tuple(orbit_threshold(c, grid, periods) for c in (design_case(), rig_case()))
