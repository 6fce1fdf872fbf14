"""Where does the thesis' linearized theory decide the answer?  The full film's first onset against the linearized one.

Over the supply pressures P̄s ∈ {2, 5, 10} and loads W̄ ∈ {0.1, 0.2, 0.4} of the design
bearing (section 3.4: L/D = 1, orifice, :math:`Λ_s` = 1, λ = 1.5, Q = 524.9, m̄ = 0.1) and four
supports inside the window and among the dampings of Figs 3.4.6-3.4.9 (:data:`SUPPORTS`), the
first onset of whirl of the full film (found by the full film's own search,
:func:`gbcore.theory.full_film_search.search_full_film`, on the book's grid and its half,
Richardson-extrapolated) is set against the first onset of Lund's linearized film (m = 100).
The relative gap, :math:`100 (Λ_{lin}/Λ_{full} − 1)`, is plotted against ε₀ at the full film's
threshold; :meth:`ValidityMap.crossing` says where it passes 5 % and 10 %.

Each bearing (P̄s, W̄) is one :class:`~gbcore.theory.full_film_search.FullFilmScan` shared by its
four supports, over Λ from 0.1 (the maps' lowest speed) to the highest linearized onset × 1.2, so
that the first onset of the full film is the lowest in the maps' window however far below the
linearized one it lies; the results are cached on disk.  Everything is dimensionless.

Examples
--------
>>> from gbcore.verify.validity_map import bearing_points
>>> # the design bearing, K̄p = C̄p = 10
>>> p, = bearing_points(5.0, 0.2, supports=((10.0, 10.0),))
>>> # % gap of the full film's first onset
>>> round(p.gap_percent, 1)
0.5
"""
from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from ..theory import reynolds_dynamic as rd
from ..theory import stability as st
from ..theory.cache import disk_cached
from ..theory.full_film_search import FullFilmScan, search_full_film
from ..theory.reynolds import ReynoldsGrid

__all__ = ["PRESSURES", "LOADS", "SUPPORTS", "ValidityPoint", "ValidityMap", "validity_map", "bearing_points",
           "figure_map"]

#: supply pressures P̄s of the map (Figs 3.4.7-3.4.9; the hydrodynamic 3.4.6 has no orifice feed to compare)
PRESSURES = (2.0, 5.0, 10.0)
#: loads W̄ (the design load is 0.2)
LOADS = (0.1, 0.2, 0.4)
#: supports (K̄p, C̄p): the printout's 10, 10, and three more of the maps' window (K̄p 0.1-100) and dampings
SUPPORTS = ((10.0, 10.0), (1.0, 1.0), (100.0, 100.0), (10.0, 1.0))
#: the full film is searched up to the highest linearized onset × this factor
WINDOW_FACTOR = 1.2
#: the linearized search window (that of the maps of section 3.4) and the γ window
LAMBDA_RANGE, GAMMA_RANGE = (0.1, 10.0), (0.02, 1.5)


@dataclass(frozen=True)
class ValidityPoint:
    """The first onset of one bearing on one support, full film against linearized.

    ``lambda_full`` etc. are NaN when that film has no onset in the window; ``complete`` is False
    when part of the full film's window could not be searched or resolved (``problems`` says where).

    Examples
    --------
    Returned by :func:`bearing_points`; a point whose full film has no onset in the window keeps NaN,
    which ``as_dict()`` writes as None:

    >>> nan = math.nan
    >>> p = ValidityPoint(5.0, 0.2, 10.0, 10.0, nan, 0.98, nan, 0.448, nan, 0.122, nan, True)
    >>> d = p.as_dict()
    >>> d["lambda_full"], d["lambda_linearized"], d["gap_percent"], d["complete"]
    (None, 0.98, None, True)
    """

    supply_pressure: float
    load: float
    support_stiffness: float
    support_damping: float
    lambda_full: float
    lambda_linearized: float
    gamma_full: float
    gamma_linearized: float
    eccentricity_full: float
    eccentricity_linearized: float
    gap_percent: float
    complete: bool
    problems: tuple = ()

    def as_dict(self) -> dict:
        def num(v):
            return float(v) if math.isfinite(v) else None

        return {"ps": self.supply_pressure, "load": self.load, "kp": self.support_stiffness,
                "cp": self.support_damping, "lambda_full": num(self.lambda_full),
                "lambda_linearized": num(self.lambda_linearized), "gamma_full": num(self.gamma_full),
                "gamma_linearized": num(self.gamma_linearized), "eps0_full": num(self.eccentricity_full),
                "eps0_linearized": num(self.eccentricity_linearized), "gap_percent": num(self.gap_percent),
                "complete": self.complete, "problems": list(self.problems)}


@dataclass(frozen=True)
class ValidityMap:
    """Every :class:`ValidityPoint` of the map, with where the gap passes a given size.

    Examples
    --------
    Returned by :func:`validity_map`; here three points (P̄s, W̄, :math:`Λ_{full}`, :math:`Λ_{lin}`, ε₀) of the
    design bearing on K̄p = C̄p = 10, as the full film's search finds them:

    >>> def point(ps, w, lam_full, lam_lin, eps):
    ...     return ValidityPoint(ps, w, 10.0, 10.0, lam_full, lam_lin, 0.45, 0.45, eps, eps,
    ...                          100.0 * (lam_lin / lam_full - 1.0), True)
    >>> m = ValidityMap((point(5.0, 0.2, 0.975, 0.980, 0.122), point(2.0, 0.1, 0.508, 0.531, 0.196),
    ...                  point(2.0, 0.2, 0.515, 0.613, 0.436)), (48, 12))
    >>> # ε₀ where the gap reaches 5 % and 10 % (linear between neighbours in ε₀)
    >>> round(m.crossing(5.0), 3), round(m.crossing(10.0), 3), round(m.largest_agreeing(5.0), 3)
    (0.204, 0.287, 0.196)
    """

    points: tuple
    grid: tuple

    def _sweep(self, supply_pressure=None) -> rd.ThresholdSweep:
        pts = [p for p in self.points if supply_pressure is None or p.supply_pressure == supply_pressure]
        a = np.array([(p.load, p.eccentricity_full, p.eccentricity_linearized, p.lambda_full, p.lambda_linearized,
                       p.gamma_full, p.gamma_linearized, p.gap_percent) for p in pts], float).T
        return rd.ThresholdSweep("validity map", *a, self.grid, True)

    def crossing(self, percent: float, supply_pressure: float | None = None) -> float:
        """ε₀ (full film, at its threshold) where ``|gap|`` first reaches ``percent``, the points ordered by ε₀
        (:func:`gbcore.theory.reynolds_dynamic.gap_crossing`, linear between neighbours); inf if never."""
        return rd.gap_crossing(self._sweep(supply_pressure), percent)

    def largest_agreeing(self, percent: float) -> float:
        """The largest ε₀ of a point whose ``|gap|`` is below ``percent`` (NaN if none)."""
        e = [p.eccentricity_full for p in self.points if abs(p.gap_percent) < percent]
        return max(e) if e else math.nan

    def orders_agree(self) -> dict:
        """{(P̄s, W̄): whether the two films rank the supports alike by their first onset} (bearings with an
        onset on every support on both films only)."""
        out = {}
        for key in sorted({(p.supply_pressure, p.load) for p in self.points}):
            pts = [p for p in self.points if (p.supply_pressure, p.load) == key]
            if all(math.isfinite(p.lambda_full) and math.isfinite(p.lambda_linearized) for p in pts):
                full = sorted(range(len(pts)), key=lambda i: pts[i].lambda_full)
                lin = sorted(range(len(pts)), key=lambda i: pts[i].lambda_linearized)
                out[key] = full == lin
        return out

    @property
    def complete(self) -> bool:
        return all(p.complete for p in self.points)

    def as_dict(self) -> dict:
        def num(v):
            return float(v) if math.isfinite(v) else None

        return {"points": [p.as_dict() for p in self.points], "grid": list(self.grid), "complete": self.complete,
                "crossing_eps0": {f"{pc:g}": num(self.crossing(pc)) for pc in (5.0, 10.0)},
                "crossing_eps0_by_ps": {f"{ps:g}": {f"{pc:g}": num(self.crossing(pc, ps)) for pc in (5.0, 10.0)}
                                        for ps in sorted({p.supply_pressure for p in self.points})},
                "largest_eps0_within": {f"{pc:g}": num(self.largest_agreeing(pc)) for pc in (5.0, 10.0)},
                "supports_ranked_alike": [{"ps": ps, "load": w, "alike": a} for (ps, w), a in self.orders_agree().items()]}


def _first_onset(found):
    return next((t for t in sorted(found, key=lambda t: t.compressibility) if t.kind == "onset"), None)


@disk_cached("validity-map-bearing")
def bearing_points(supply_pressure: float, load: float, supports: tuple = SUPPORTS,
                   grid: ReynoldsGrid = rd.BOOK_GRID) -> tuple:
    """The :class:`ValidityPoint` of each support for one bearing (P̄s, W̄): one full-film scan shared (cached on disk).

    Examples
    --------
    >>> p, = bearing_points(2.0, 0.2, supports=((1.0, 1.0),))   # P̄s = 2: a more eccentric film
    >>> round(p.lambda_full, 3), round(p.lambda_linearized, 3), round(p.eccentricity_full, 3)
    (0.471, 0.544, 0.443)
    >>> # the linearized onset is 16 % high at ε0 = 0.44
    >>> round(p.gap_percent, 1), p.complete
    (15.7, True)
    """
    from ..thesis.cases import DESIGN_MASS_RATIO, DESIGN_ROTOR_MASS, design_groups

    p = design_groups(float(supply_pressure)).film_parameters(increments=100)
    lf = st.LoadedFilm(p, load=float(load))
    lgrid = st.ImpedanceGrid.build(lf, LAMBDA_RANGE, GAMMA_RANGE)
    rotors = [st.SupportedRotor(DESIGN_ROTOR_MASS, DESIGN_MASS_RATIO, kp, cp) for kp, cp in supports]
    lin = [_first_onset(st.search_thresholds(lf, r, LAMBDA_RANGE, GAMMA_RANGE, grid=lgrid).thresholds)
           for r in rotors]
    lams = [t.compressibility for t in lin if t is not None]
    if not lams:
        raise ValueError(f"P̄s = {supply_pressure:g}, W̄ = {load:g}: no linearized onset on any support in Λ "
                         f"{LAMBDA_RANGE}")
    window = (LAMBDA_RANGE[0], max(lams) * WINDOW_FACTOR)
    scan = FullFilmScan.build(p, window, GAMMA_RANGE, load=float(load), grid=grid)
    out = []
    nan = math.nan
    for (kp, cp), r, tl in zip(supports, rotors, lin):
        s = search_full_film(p, r, scan=scan)
        tf = _first_onset(s.thresholds)
        lf_, gf, ef = (tf.compressibility, tf.gamma, tf.eccentricity) if tf is not None else (nan, nan, nan)
        ll, gl, el = (tl.compressibility, tl.gamma, tl.eccentricity) if tl is not None else (nan, nan, nan)
        gap = 100.0 * (ll / lf_ - 1.0) if tf is not None and tl is not None else nan
        out.append(ValidityPoint(float(supply_pressure), float(load), float(kp), float(cp), float(lf_), float(ll),
                                 float(gf), float(gl), float(ef), float(el), float(gap), s.complete,
                                 tuple(s.problems())))
    return tuple(out)


def validity_map(pressures=PRESSURES, loads=LOADS, supports=SUPPORTS, grid: ReynoldsGrid = rd.BOOK_GRID) -> ValidityMap:
    """The validity map over ``pressures`` × ``loads`` × ``supports`` (each bearing cached on disk).

    Examples
    --------
    >>> m = validity_map(pressures=(5.0,), loads=(0.2,), supports=((10.0, 10.0),))   # doctest: +SKIP
    >>> round(m.points[0].gap_percent, 2)                                            # doctest: +SKIP
    0.5
    """
    pts = []
    for ps in pressures:
        for w in loads:
            pts += bearing_points(float(ps), float(w), tuple(tuple(map(float, s)) for s in supports), grid)
    return ValidityMap(tuple(pts), (grid.n_theta, grid.n_zeta))


@disk_cached("full-film-figure-map")
def figure_map(supply_pressure: float = 5.0, dampings: tuple | None = None, kp_count: int = 12,
               grid: ReynoldsGrid = rd.BOOK_GRID) -> dict:
    """A map of section 3.4 on the full film, at its own inputs: {C̄p: FullFilmMap} (cached on disk).

    The design bearing at P̄s (Fig. 3.4.8 at 5), W̄ = 0.2, the maps' window (K̄p 0.1-100, Λ 0.1-10,
    γ 0.02-1.5) and dampings (:data:`gbcore.thesis.maps.MAP_DAMPINGS` by default), ``kp_count``
    speed lines log-spaced over K̄p; one scan of the full film serves every C̄p and K̄p
    (:func:`gbcore.theory.full_film_search.full_film_map`).

    Examples
    --------
    >>> maps = figure_map(5.0, dampings=(10.0,), kp_count=2)      # doctest: +SKIP
    >>> m = maps[10.0]                                             # doctest: +SKIP
    >>> m.support_stiffness.tolist(), m.complete, len(m.curves)    # doctest: +SKIP
    ([0.1, 100.0], True, 1)
    >>> c = m.curves[0]                                            # doctest: +SKIP
    >>> c["kp"], [round(v, 3) for v in c["lambda"]], c["kind"]     # doctest: +SKIP
    ([100.0], [0.951], ['onset'])
    """
    from ..theory.full_film_search import full_film_map
    from ..thesis import maps as ds
    from ..thesis.cases import DESIGN_LOAD, DESIGN_MASS_RATIO, DESIGN_ROTOR_MASS, design_groups

    p = design_groups(float(supply_pressure)).film_parameters(increments=100)
    window = ds.lambda_window(float(supply_pressure))
    scan = FullFilmScan.build(p, window, ds.GAMMA_RANGE, load=DESIGN_LOAD, grid=grid)
    kps = np.geomspace(ds.KP_RANGE[0], ds.KP_RANGE[1], int(kp_count))
    return {float(cp): full_film_map(p, DESIGN_ROTOR_MASS, DESIGN_MASS_RATIO, float(cp), kps, window, ds.GAMMA_RANGE,
                                     scan=scan)
            for cp in (ds.MAP_DAMPINGS if dampings is None else dampings)}
