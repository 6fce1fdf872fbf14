"""The full film checked, and its thresholds set against the linearized ones (the "Beyond the thesis" chapter).

Three identities that the full film's dynamics must satisfy, each as a function that
returns one number (for the reproducibility ledger):

* :func:`lund_limit_gap` — at ε₀ = 0 the full film's Z̄ is Lund's first-order film
  (:func:`gbcore.theory.film.film_impedance`), to the grid error;
* :func:`static_limit_gap` — at γ = 0 the full film's K̄ is the derivative of its own
  steady force :math:`(∂f_r/∂ε_0, ∂f_t/∂ε_0)` and the rotation of it :math:`(−f_t/ε_0, f_r/ε_0)`;
* :func:`growth_rate_gap` — the growth of a small orbit integrated in time
  (:mod:`gbcore.theory.transient`) is the eigenvalue of the linear system built on the
  full film (:func:`gbcore.theory.reynolds_dynamic.mode_eigenvalue`).

And the chapter's numbers: the design bearing's full-film threshold
(:func:`design_threshold`), the error maps (:func:`error_map`), the load at which the
linearized threshold is 5 % off (:func:`gap_eccentricity`), and grid convergence
(:func:`threshold_grid_convergence`, :func:`lund_limit_convergence`,
:func:`orbit_convergence`).

The two cases are the design bearing of section 3.4 on the printout's support (K̄p =
C̄p = 10) and the chapter-6 rig at 45 psig on 60° Viton O-rings, both with their own
loads; everything is dimensionless.

Examples
--------
>>> static_limit_gap() < 1e-8
True
"""
from __future__ import annotations

import math
from dataclasses import dataclass
from functools import lru_cache

import numpy as np

from ..theory import film as _film
from ..theory import reynolds_dynamic as rd
from ..theory import transient as tr
from ..theory.cache import disk_cached
from ..theory.reynolds import ReynoldsGrid
from ..theory.stability import LoadedFilm, SupportedRotor, thresholds

__all__ = ["Case", "design_case", "rig_case", "lund_limit_gap", "lund_limit_convergence", "LimitConvergence",
           "static_limit_gap", "attitude_identity_gap", "growth_rate_gap", "design_orbit", "design_threshold", "threshold_grid_convergence",
           "GridConvergence", "error_map", "gap_eccentricity", "GapCrossing", "orbit_convergence",
           "DESIGN_LOADS", "RIG_LOADS", "ORBIT_SPEEDS", "GrowthCurve", "growth_curve"]

#: loads of the design bearing's error map (W̄; the design load is 0.2)
DESIGN_LOADS = (0.05, 0.1, 0.2, 0.3, 0.4, 0.5, 0.65)
#: loads of the rig's error map (W̄; the rig's load is 0.195)
RIG_LOADS = (0.02, 0.05, 0.1, 0.15, 0.195, 0.3, 0.4)
#: the speeds of the design bearing's orbits: below (0.82) and above (1.14) the linearized threshold 0.979
ORBIT_SPEEDS = (0.82, 1.14)


# --------------------------------------------------------------------------- the cases

@dataclass(frozen=True)
class Case:
    """A bearing on its support, dimensionless: film (m = 100), rotor, load and the Λ window of its search.

    Examples
    --------
    The design bearing's case, its linearized onset and its full film on the coarsest grid:

    >>> from gbcore.theory.reynolds import ReynoldsGrid
    >>> case = design_case()
    >>> case.load, case.lambda_range
    (0.2, (0.4, 3.0))
    >>> onset = case.linearized_onset()
    >>> round(float(onset.compressibility), 3), round(float(onset.gamma), 3)
    (0.98, 0.448)
    >>> film = case.full_film(grid=ReynoldsGrid(24, 6))
    >>> round(float(film.eccentricity(1.0)), 2)
    0.12
    """

    label: str
    params: _film.FilmParameters
    rotor: SupportedRotor
    load: float
    lambda_range: tuple
    loads: tuple

    def linearized_onset(self, load: float | None = None):
        """The first linearized onset at ``load`` (default: the case's own); ValueError if there is none."""
        w = float(self.load if load is None else load)
        onset = _onset(self, w)
        if onset is None:
            raise ValueError(f"{self.label}: no linearized onset in Λ {self.lambda_range} at W̄ = {w:g}")
        return onset

    def full_film(self, load: float | None = None, grid: ReynoldsGrid = rd.BOOK_GRID) -> rd.FullFilm:
        """The :class:`~gbcore.theory.reynolds_dynamic.FullFilm` of the case at ``load``."""
        return rd.FullFilm(self.params, load=self.load if load is None else load, grid=grid)


@lru_cache(maxsize=512)
@disk_cached("full-film-linearized-onset")
def _onset(case: Case, load: float):
    found = [t for t in thresholds(LoadedFilm(case.params, load=load), case.rotor, case.lambda_range)
             if t.kind == "onset"]
    return found[0] if found else None


@lru_cache(maxsize=512)
@disk_cached("full-film-polished")
def _polished(case: Case, load: float, grid: ReynoldsGrid) -> rd.FullFilmThreshold:
    """The linearized onset at ``load`` polished onto the full film on ``grid`` (cached, in memory and on disk)."""
    return rd.polish_threshold(case.full_film(load, grid), case.rotor, case.linearized_onset(load))


@lru_cache(maxsize=512)
@disk_cached("full-film-converged")
def _converged(case: Case, load: float, grid: ReynoldsGrid) -> rd.FullFilmThreshold:
    """:func:`_polished` on ``grid``, then on its half grid from that root, Richardson-extrapolated (cached, in
    memory and on disk)."""
    w = float(load)
    fine = _polished(case, w, grid)
    coarse = rd.polish_threshold(case.full_film(w, rd.half_grid(grid)), case.rotor, fine,
                                 linearized=case.linearized_onset(w))
    return rd.extrapolate(fine, coarse)


def _groups_case(label, groups, lambda_range, loads) -> Case:
    return Case(label, groups.film_parameters(increments=100), groups.rotor(), float(groups.load),
                tuple(lambda_range), tuple(loads))


@lru_cache(maxsize=1)
def design_case() -> Case:
    """The design bearing (P̄s = 5, L/D = 1, orifice, :math:`Λ_s` = 1, λ = 1.5, :math:`C_D` = 1, W̄ = 0.2, Q = 524.9,
    m̄ = 0.1) on K̄p = C̄p = 10: the printout's first block (linearized threshold Λ = 0.979).

    Examples
    --------
    >>> case = design_case()
    >>> case.label
    'design bearing, K̄p = C̄p = 10'
    >>> case.params.supply_pressure, case.params.increments, case.rotor.support_stiffness
    (5.0, 100, 10.0)
    """
    from ..thesis.cases import design_groups

    return _groups_case("design bearing, K̄p = C̄p = 10", design_groups(support_stiffness=10.0,
                                                                      support_damping=10.0),
                        (0.4, 3.0), DESIGN_LOADS)


@lru_cache(maxsize=1)
def rig_case() -> Case:
    """The chapter-6 rig (inherent feed, the groups section 6.1 prints) at 45 psig on 60° Viton O-rings.

    Examples
    --------
    >>> case = rig_case()
    >>> case.label, case.load, case.params.feed
    ('rig, 45 psig, Viton 60', 0.195, 'inherent')
    >>> case.loads
    (0.02, 0.05, 0.1, 0.15, 0.195, 0.3, 0.4)
    """
    from ..thesis.rig import case_groups

    return _groups_case("rig, 45 psig, Viton 60", case_groups("viton 60", 45.0), (0.05, 3.0), RIG_LOADS)


# --------------------------------------------------------------------------- identity 1: ε₀ → 0

def _design_params(increments: int) -> _film.FilmParameters:
    import dataclasses

    return dataclasses.replace(design_case().params, increments=int(increments))


def _limit_gap(grid: ReynoldsGrid, increments: int, compressibility: float, gammas) -> float:
    p = _design_params(increments)
    lin = rd.linearize(p, compressibility, 0.0, grid)
    worst = 0.0
    for g in gammas:
        z_full = lin.impedance(1j * g)
        z_lund = _film.film_impedance(p, compressibility, 0.0, g)
        worst = max(worst, float(np.max(np.abs(z_full - z_lund)) / np.max(np.abs(z_lund))))
    return worst


def lund_limit_gap(grid: ReynoldsGrid = ReynoldsGrid(96, 24), compressibility: float = 1.0,
                   gammas=(0.0, 0.45, 1.0), increments: int = 100) -> float:
    r"""Largest :math:`|Z_{full} - Z_{Lund}| / \max |Z_{Lund}|` at ε₀ = 0 (design bearing, Λ = 1, γ = 0, 0.45, 1).

    Lund's linearized ph film is the exact first-order theory as ε₀ → 0, so the gap is the
    discretisation of the two codes alone: second order in the grid spacing of the full
    film (:func:`lund_limit_convergence`), with m = 100 axial increments for Lund's film.
    About 4 × 10⁻⁴ on the 96 × 24 grid.

    Examples
    --------
    On the coarsest grid, at one whirl ratio, the gap is a few parts in a thousand:

    >>> from gbcore.theory.reynolds import ReynoldsGrid
    >>> f"{lund_limit_gap(ReynoldsGrid(24, 6), gammas=(0.45,)):.1e}"
    '5.9e-03'
    """
    return _limit_gap(grid, increments, compressibility, gammas)


@dataclass(frozen=True)
class LimitConvergence:
    """The ε₀ → 0 gap on several grids and with two m of the linearized theory.

    Examples
    --------
    Gaps that fall fourfold with each halving of the grid spacing are second order:

    >>> import numpy as np
    >>> conv = LimitConvergence(((24, 6), (48, 12), (96, 24)), np.array([6e-3, 1.5e-3, 3.75e-4]),
    ...                         np.array([5e-3, 5e-4, 2e-4]))
    >>> np.round(conv.order, 3)
    array([2., 2.])
    """

    grids: tuple
    gap_m100: np.ndarray
    gap_m10: np.ndarray

    @property
    def order(self) -> np.ndarray:
        """Observed order of convergence between successive grids (m = 100): log₂ of the gap ratio."""
        g = self.gap_m100
        return np.log2(g[:-1] / g[1:])


def lund_limit_convergence(grids=((24, 6), (48, 12), (96, 24)), compressibility: float = 1.0,
                           gammas=(0.0, 0.45, 1.0)) -> LimitConvergence:
    """:func:`lund_limit_gap` on each grid, with Lund's film at m = 100 and at the thesis' m = 10.

    Examples
    --------
    Two grids at one whirl ratio: the gap with m = 100 falls at second order:

    >>> conv = lund_limit_convergence(grids=((24, 6), (48, 12)), gammas=(0.45,))
    >>> [f"{g:.1e}" for g in conv.gap_m100], np.round(conv.order, 1)
    (['5.9e-03', '1.5e-03'], array([2.]))
    """
    g100 = [_limit_gap(ReynoldsGrid(*g), 100, compressibility, gammas) for g in grids]
    g10 = [_limit_gap(ReynoldsGrid(*g), 10, compressibility, gammas) for g in grids]
    return LimitConvergence(tuple(tuple(g) for g in grids), np.array(g100), np.array(g10))


# --------------------------------------------------------------------------- identity 2: γ → 0

def static_limit_gap(eps0: float = 0.3, compressibility: float = 1.0, grid: ReynoldsGrid = rd.BOOK_GRID,
                     step: float = 1e-5) -> float:
    """Largest relative gap between the full film's K̄(γ = 0) and finite differences of its steady force.

    K̄(0) = −∂F/∂e with F the film force on the journal: the first column is
    :math:`(∂f_r/∂ε_0, ∂f_t/∂ε_0)`, the second the response to a displacement across the line of
    centres (the attitude terms).  Both columns are differenced (central, step ``step``)
    from steady solutions of the same discrete equations at e = (ε₀ ± step, 0) and
    (ε₀, ± step) (:func:`gbcore.theory.reynolds_dynamic.solve_general`, tolerance 10⁻¹³);
    design bearing at ε₀ = 0.3, Λ = 1.  About 10⁻¹⁰: the differencing error alone.
    The continuum form of the attitude terms, :math:`−f_t/ε_0` and :math:`f_r/ε_0`, is
    :func:`attitude_identity_gap`.

    Examples
    --------
    Even on the coarsest grid the gap is differencing error only:

    >>> from gbcore.theory.reynolds import ReynoldsGrid
    >>> static_limit_gap(grid=ReynoldsGrid(24, 6)) < 1e-8
    True
    """
    b = rd.bearing_of(design_case().params)
    lin = rd.linearize(b, compressibility, eps0, grid)
    K, _ = lin.coefficients(0.0)
    rows, end = rd.force_rows(rd.general_mesh(b, eps0, 0.0, grid))
    ref = np.empty((2, 2))
    for k in range(2):
        plus, minus = np.array([eps0, 0.0]), np.array([eps0, 0.0])
        plus[k] += step
        minus[k] -= step
        fp = rows @ rd.solve_general(b, compressibility, *plus, grid, lin.pressure, tol=1e-13) + end
        fm = rows @ rd.solve_general(b, compressibility, *minus, grid, lin.pressure, tol=1e-13) + end
        ref[:, k] = -(fp - fm) / (2 * step)
    return float(np.max(np.abs(K - ref)) / np.max(np.abs(ref)))


def attitude_identity_gap(eps0: float = 0.3, compressibility: float = 1.0,
                          grid: ReynoldsGrid = rd.BOOK_GRID) -> float:
    """Largest relative gap of the attitude terms K̄xy(0) = :math:`−f_t/ε_0`, K̄yy(0) = :math:`f_r/ε_0`.

    The attitude terms are a rotation of the steady force, exact in the continuum.  On the grid
    the rotation symmetry is broken only by aliasing, so for a smooth feed (unchoked or
    hydrodynamic) the identity holds to spectral accuracy in :math:`n_θ` (round-off from 48 × 12
    on); where the feed line crosses the choking pressure the source has a kink along θ and the
    gap is algebraic in the grid (the design bearing at ε₀ = 0.3: about 3 × 10⁻⁵ on the 48 × 12
    grid).

    Examples
    --------
    The design bearing's gap falls as the grid is refined:

    >>> from gbcore.theory.reynolds import ReynoldsGrid
    >>> [f"{attitude_identity_gap(grid=ReynoldsGrid(n, n // 4)):.0e}" for n in (24, 48)]
    ['2e-04', '3e-05']
    """
    b = rd.bearing_of(design_case().params)
    lin = rd.linearize(b, compressibility, eps0, grid)
    K, _ = lin.coefficients(0.0)
    s0 = lin.steady
    ref = np.array([-s0.tangential_force / eps0, s0.radial_force / eps0])
    return float(np.max(np.abs(K[:, 1] - ref)) / np.max(np.abs(K)))


# --------------------------------------------------------------------------- identity 3: orbit against eigenvalue

@lru_cache(maxsize=16)
@disk_cached("full-film-orbit")
def _orbit(compressibility: float, periods: float, amplitude: float, grid: ReynoldsGrid, rtol: float,
           contact_film: float) -> tr.Orbit:
    c = design_case()
    return tr.orbit(c.full_film(None, grid), c.rotor, compressibility, periods, amplitude, rtol=rtol,
                    contact_film=contact_film)


def design_orbit(compressibility: float, periods: float = 50.0, amplitude: float = 0.01,
                 grid: ReynoldsGrid = rd.BOOK_GRID, rtol: float = 1e-5, contact_film: float = 0.02) -> tr.Orbit:
    """An orbit of the design bearing (K̄p = C̄p = 10, W̄ = 0.2) started on its least stable mode (cached, in memory
    and on disk).

    Examples
    --------
    Four whirl periods above the threshold, on the coarsest grid: the orbit grows at the rate of the
    linear system's eigenvalue:

    >>> from gbcore.theory.reynolds import ReynoldsGrid
    >>> o = design_orbit(1.14, periods=4.0, grid=ReynoldsGrid(24, 6), rtol=1e-4)
    >>> o.outcome, round(o.growth_per_period, 3), round(o.linear_growth_per_period, 3)
    ('grows', 0.035, 0.035)
    """
    return _orbit(float(compressibility), float(periods), float(amplitude), grid, float(rtol), float(contact_film))


def growth_rate_gap(compressibility: float = ORBIT_SPEEDS[1], periods: float = 50.0, amplitude: float = 0.01,
                    grid: ReynoldsGrid = rd.BOOK_GRID, rtol: float = 1e-5) -> float:
    """:math:`|g_{orbit}/g_{linear} - 1|`: the orbit's growth per period against the eigenvalue of the linear system.

    The design bearing at Λ = 1.14 (above the threshold), 50 whirl periods from a 0.01
    clearance whirl on the least stable mode, BDF at ``rtol`` = 10⁻⁵: the integration error
    and the nonlinearity of a 0.01-0.05 whirl are what is left (a few parts in 10⁴).

    Examples
    --------
    A short run on the coarsest grid (the orbit of :func:`design_orbit`'s example) is about 1 % off:

    >>> from gbcore.theory.reynolds import ReynoldsGrid
    >>> round(growth_rate_gap(1.14, periods=4.0, grid=ReynoldsGrid(24, 6), rtol=1e-4), 2)
    0.01
    """
    o = design_orbit(compressibility, periods, amplitude, grid, rtol)
    return float(abs(o.growth_per_period / o.linear_growth_per_period - 1.0))


# --------------------------------------------------------------------------- the thresholds

def design_threshold(grid: ReynoldsGrid = rd.BOOK_GRID) -> rd.FullFilmThreshold:
    """The design bearing's full-film threshold (W̄ = 0.2, K̄p = C̄p = 10), extrapolated from ``grid`` and its half.

    Examples
    --------
    On the default 48 × 12 grid (the coarsest with a half grid), the full film puts the threshold
    half a percent below the linearized Λ = 0.980:

    >>> t = design_threshold()
    >>> round(t.compressibility, 3), round(t.gamma, 3), round(t.gap_percent, 1)
    (0.975, 0.45, 0.5)
    """
    c = design_case()
    return _converged(c, c.load, grid)


@dataclass(frozen=True)
class GridConvergence:
    """The full-film threshold Λ on successively finer grids, with the Richardson value of each pair.

    Examples
    --------
    Differences of Λ that fall fourfold from grid to grid are second order:

    >>> import numpy as np
    >>> conv = GridConvergence(((24, 6), (48, 12), (96, 24)), np.array([0.956, 0.968, 0.971]),
    ...                        np.array([0.458, 0.452, 0.450]), np.array([0.972, 0.972]), 0.980)
    >>> np.round(conv.order, 3)
    array([2.])
    """

    grids: tuple
    compressibility: np.ndarray
    gamma: np.ndarray
    extrapolated: np.ndarray
    linearized: float

    @property
    def order(self) -> np.ndarray:
        """Observed order from three successive grids: log₂((Λ₁ − Λ₂)/(Λ₂ − Λ₃))."""
        L = self.compressibility
        return np.log2((L[:-2] - L[1:-1]) / (L[1:-1] - L[2:]))


def threshold_grid_convergence(case: Case | None = None, grids=((24, 6), (48, 12), (96, 24))) -> GridConvergence:
    """The full-film threshold of ``case`` (default: the design bearing) on each grid.

    Examples
    --------
    The two coarsest grids and their Richardson value, against the linearized threshold:

    >>> conv = threshold_grid_convergence(grids=((24, 6), (48, 12)))
    >>> np.round(conv.compressibility, 3), np.round(conv.extrapolated, 3), round(conv.linearized, 3)
    (array([0.956, 0.97 ]), array([0.975]), 0.98)
    """
    c = design_case() if case is None else case
    start = c.linearized_onset()
    lams, gams = [], []
    for g in grids:
        r = _polished(c, float(c.load), ReynoldsGrid(*g))
        lams.append(r.compressibility)
        gams.append(r.gamma)
    lams = np.array(lams)
    ext = lams[1:] + (lams[1:] - lams[:-1]) / 3.0
    return GridConvergence(tuple(tuple(g) for g in grids), lams, np.array(gams), ext,
                           float(start.compressibility))


def error_map(case: Case, loads=None, grid: ReynoldsGrid = rd.BOOK_GRID) -> rd.ThresholdSweep:
    """Full-film against linearized onset over the load (default: the case's loads), extrapolated.

    The same as :func:`gbcore.theory.reynolds_dynamic.threshold_sweep`, with each point cached
    (the chapter reuses them).  Loads without a linearized onset in the case's Λ window are NaN.

    Examples
    --------
    The design bearing at two loads: the linearized threshold's error grows with the load:

    >>> sweep = error_map(design_case(), loads=(0.2, 0.3))
    >>> np.round(sweep.lambda_full, 2), np.round(sweep.lambda_linearized, 2)
    (array([0.97, 1.01]), array([0.98, 1.04]))
    >>> np.round(sweep.gap_percent, 1)
    array([0.5, 3.9])
    """
    rows = []
    for w in (case.loads if loads is None else loads):
        w = float(w)
        onset = _onset(case, w)
        if onset is None:
            rows.append((w,) + (math.nan,) * 7)
            continue
        r = _converged(case, w, grid)
        rows.append((w, r.eccentricity, onset.eccentricity, r.compressibility, onset.compressibility, r.gamma,
                     onset.gamma, r.gap_percent))
    a = np.array(rows, dtype=float).T
    return rd.ThresholdSweep(case.label, a[0], a[1], a[2], a[3], a[4], a[5], a[6], a[7],
                             (grid.n_theta, grid.n_zeta), True)


@dataclass(frozen=True)
class GapCrossing:
    """Where the linearized threshold is ``percent`` off the full film's, along the load.

    Examples
    --------
    The record :func:`gap_eccentricity` returns; the gap it marks is that of the two Λ:

    >>> crossing = GapCrossing(2.0, 0.258, 0.1564, 0.1563, 0.9906, 1.0104)
    >>> round(100 * (crossing.lambda_linearized / crossing.lambda_full - 1), 1)
    2.0
    """

    percent: float
    load: float
    eccentricity_full: float
    eccentricity_linearized: float
    lambda_full: float
    lambda_linearized: float


def gap_eccentricity(case: Case, percent: float = 5.0, sweep: rd.ThresholdSweep | None = None,
                     grid: ReynoldsGrid = rd.BOOK_GRID, xtol: float = 1e-4) -> GapCrossing:
    """The load (and ε₀) at which the absolute gap first reaches ``percent``, refined by :func:`scipy.optimize.brentq`.

    The sweep (:func:`error_map`) brackets the first crossing; brentq on log W̄ then solves
    log|100 (:math:`Λ_{lin}/Λ_{full}` − 1)| = log(percent) with the extrapolated full-film threshold
    (``xtol`` is on log W̄, i.e. relative in W̄).

    Examples
    --------
    The design bearing's 2 % crossing, bracketed by a two-load sweep; log|gap| is nearly straight
    in log W̄, so one refining step with a loose ``xtol`` gives the load to two figures:

    >>> case = design_case()
    >>> sweep = error_map(case, loads=(0.2, 0.3))
    >>> crossing = gap_eccentricity(case, 2.0, sweep=sweep, xtol=0.3)
    >>> round(crossing.load, 2), round(crossing.eccentricity_full, 2)
    (0.26, 0.16)

    A gap the sweep never reaches is an error:

    >>> gap_eccentricity(case, 10.0, sweep=sweep)
    Traceback (most recent call last):
    ...
    ValueError: design bearing, K̄p = C̄p = 10: the gap does not reach 10 % over W̄ in [0.2, 0.3]
    """
    from scipy.optimize import brentq

    sw = error_map(case, grid=grid) if sweep is None else sweep
    g = np.abs(sw.gap_percent)
    idx = [i for i in range(1, len(g)) if np.isfinite(g[i]) and np.isfinite(g[i - 1]) and g[i - 1] < percent <= g[i]]
    if not idx:
        raise ValueError(f"{case.label}: the gap does not reach {percent:g} % over W̄ in "
                         f"[{sw.load[0]:g}, {sw.load[-1]:g}]")
    i = idx[0]
    memo = {}

    def at(w):
        if w not in memo:
            memo[w] = (case.linearized_onset(w), _converged(case, w, grid))
        return memo[w]

    lo, hi = float(sw.load[i - 1]), float(sw.load[i])
    known = {math.log(lo): float(g[i - 1]), math.log(hi): float(g[i])}     # the bracket, from the sweep

    def f(u):          # log|gap| against log W̄ is nearly straight (the gap grows like a power of the load)
        gap = known[u] if u in known else abs(at(math.exp(u))[1].gap_percent)
        return math.log(gap / percent)

    u = brentq(f, math.log(lo), math.log(hi), xtol=xtol)
    w = math.exp(u)
    start, r = at(w)
    return GapCrossing(float(percent), float(w), r.eccentricity, float(start.eccentricity), r.compressibility,
                       float(start.compressibility))


# --------------------------------------------------------------------------- growth against speed

@dataclass(frozen=True)
class GrowthCurve:
    """The least stable whirl mode of the design bearing on the full film, against speed.

    Attributes
    ----------
    compressibility : ndarray
        Λ.
    growth_per_period : ndarray
        2π Re s / Im s of the least stable mode (:func:`gbcore.theory.reynolds_dynamic.least_stable_mode`).
    whirl_ratio : ndarray
        Im s = ν/ω.
    grid : tuple

    Examples
    --------
    >>> from gbcore.theory.reynolds import ReynoldsGrid
    >>> curve = growth_curve((0.8, 1.2), ReynoldsGrid(24, 6))
    >>> curve.grid, np.round(curve.growth_per_period, 3)
    ((24, 6), array([-0.03 ,  0.046]))
    """

    compressibility: np.ndarray
    growth_per_period: np.ndarray
    whirl_ratio: np.ndarray
    grid: tuple


def growth_curve(lambdas=tuple(np.linspace(0.7, 1.4, 11)), grid: ReynoldsGrid = rd.BOOK_GRID,
                 case: Case | None = None) -> GrowthCurve:
    """Growth per whirl period of the least stable mode against Λ, on the full film of ``case`` (design bearing).

    Examples
    --------
    Below the threshold the least stable mode decays, above it it grows, and its whirl ratio falls:

    >>> from gbcore.theory.reynolds import ReynoldsGrid
    >>> curve = growth_curve((0.8, 1.2), ReynoldsGrid(24, 6))
    >>> np.round(curve.growth_per_period, 3), np.round(curve.whirl_ratio, 2)
    (array([-0.03 ,  0.046]), array([0.55, 0.36]))
    """
    c = design_case() if case is None else case
    f = c.full_film(grid=grid)
    lam = np.asarray(lambdas, float)
    g, w = [], []
    for v in lam:
        me = rd.least_stable_mode(f.linearization(float(v)), c.rotor)
        g.append(math.nan if me is None else me.growth_per_period)
        w.append(math.nan if me is None else me.whirl_ratio)
    return GrowthCurve(lam, np.array(g), np.array(w), (grid.n_theta, grid.n_zeta))


# --------------------------------------------------------------------------- the orbits' convergence

@disk_cached("full-film-orbit-convergence")
def orbit_convergence(compressibility: float = ORBIT_SPEEDS[1], grids=((24, 6), (48, 12)),
                      rtols=(1e-4, 1e-5, 1e-6), periods: float = 20.0) -> tr.OrbitConvergence:
    """Grid and time-step convergence of the design bearing's orbit growth at Λ (default 1.14; cached on disk).

    Examples
    --------
    One grid and one tolerance, four whirl periods: the orbit's growth beside the eigenvalue's:

    >>> conv = orbit_convergence(1.14, grids=((24, 6),), rtols=(1e-4,), periods=4.0)
    >>> np.round(conv.grid_growth, 3), np.round(conv.grid_linear, 3)
    (array([0.035]), array([0.035]))
    """
    c = design_case()
    return tr.convergence(c.params, c.rotor, compressibility, c.load, grids, rtols, periods)
