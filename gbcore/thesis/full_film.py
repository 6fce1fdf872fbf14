"""The thesis' own cases on the full film: the onsets the ledger's ``full film`` judge compares with the thesis.

Section 3.4's design bearing (P̄s = 5, W̄ = 0.2, Q = 524.9, m̄ = 0.1; its maps' threshold curves and their
folds in K̄p traced on the full film, :func:`design_curves`) and the chapter-6 rig at the
thesis' own inputs (the groups section 6.1 prints, :math:`C_D` = 0.6) searched on the full Reynolds
equation's film by its own characteristic function
(:func:`gbcore.theory.full_film_search.search_full_film`: no linearization in ε₀, the book's
48 × 12 grid, Richardson-extrapolated from the 24 × 6 one), with no fitted parameter.  One scan
of a bearing's window serves every support (:class:`gbcore.theory.full_film_search.FullFilmScan`);
each first onset is kept in the results cache.

The first onset is the lowest threshold of the window; a window that opens unstable (its lowest
threshold a cessation), or a search that could not resolve part of it, is an error, never a
missing onset.

Examples
--------
>>> from gbcore.thesis.full_film import DESIGN_WINDOW, RIG_WINDOW
>>> from gbcore.thesis.full_film import design_first_onset
>>> # the Λ windows searched on the full film
>>> DESIGN_WINDOW, RIG_WINDOW
((0.2, 10.0), (0.05, 3.0))
"""
from __future__ import annotations

import math
from functools import lru_cache

import numpy as np

from ..model.bearing import Groups
from ..theory import full_film_search as ffs
from ..theory.cache import disk_cached
from .cases import RIG_GROUPS, design_groups
from . import rig

#: the Λ window of the design bearing's searches (the maps' window, Figs 3.4.6-3.4.9)
DESIGN_WINDOW = (0.2, 10.0)
#: the Λ window of the rig's searches (0.05 to 3: about 3,000 to 180,000 rpm at 45 psig)
RIG_WINDOW = (0.05, 3.0)
#: m of the linearized film whose thresholds seed the polish
INCREMENTS = 100


@lru_cache(maxsize=8)
def _scan(groups: Groups, window: tuple) -> ffs.FullFilmScan:
    return ffs.FullFilmScan.build(groups.film_parameters(increments=INCREMENTS), window, load=groups.load,
                                  increments=INCREMENTS)


def _search(groups: Groups, window: tuple) -> tuple:
    s = ffs.search_full_film(None, groups.rotor(), scan=_scan(groups.with_(support_stiffness=math.inf,
                                                                          support_damping=0.0, mass_ratio=0.1),
                                                              window))
    if not s.complete:
        raise ValueError("the full film's search could not resolve its window: " + "; ".join(s.problems()))
    return s.thresholds


def _first_onset(groups: Groups, window: tuple) -> tuple:
    thresholds = _search(groups, window)
    if not thresholds:
        raise ValueError(f"no threshold of the full film in Λ = {window}: the bearing is stable there")
    first = min(thresholds, key=lambda t: t.compressibility)
    if first.kind != "onset":
        raise ValueError(f"the full film is unstable from the window's start (its first threshold, at "
                         f"Λ = {first.compressibility:.4g}, is a cessation)")
    return float(first.compressibility), float(first.gamma), float(first.eccentricity)


@disk_cached("thesis-full-film-design")
def design_first_onset(support_stiffness: float, support_damping: float) -> tuple:
    """(Λ, γ, ε₀) of the first onset of the design bearing (P̄s = 5) on a support, on the full film.

    Examples
    --------
    >>> lam, gam, eps = design_first_onset(10.0, 10.0)        # doctest: +SKIP
    >>> round(lam, 3)                                           # doctest: +SKIP
    0.956
    """
    return _first_onset(design_groups(support_stiffness=float(support_stiffness),
                                      support_damping=float(support_damping)), DESIGN_WINDOW)


@disk_cached("thesis-full-film-rig")
def rig_first_onset(material: str, gauge_psi: float) -> tuple:
    """(speed in rpm, γ, ε₀) of the first onset of the rig at the thesis' own inputs on a support, full film.

    Examples
    --------
    >>> rpm, gam, eps = rig_first_onset("viton 60", 45.0)      # doctest: +SKIP
    >>> round(rpm), round(gam, 3), round(eps, 3)                # doctest: +SKIP
    (33614, 0.256, 0.314)
    """
    g = rig.case_groups(material, float(gauge_psi), RIG_GROUPS)
    lam, gam, eps = _first_onset(g, RIG_WINDOW)
    return g.speed_rpm_at(lam), gam, eps


@disk_cached("thesis-full-film-onsets")
def design_onsets(supply_pressure: float, support_stiffness: float, support_damping: float,
                  mass_ratio: float = 0.1) -> dict:
    """The first onset of each mode on one speed line of the design bearing, full film: ``{mode: (Λ, γ)}``.

    ``mode`` is ``"rotor"`` or ``"bearing"`` (:class:`gbcore.theory.stability.Threshold`); a mode with no onset
    in the window is absent.

    Examples
    --------
    >>> onsets = design_onsets(5.0, 10.0, 10.0)                 # doctest: +SKIP
    >>> {m: (round(lam, 4), round(gam, 4)) for m, (lam, gam) in onsets.items()}  # doctest: +SKIP
    {'rotor': (0.9747, 0.45)}
    """
    g = design_groups(supply_pressure=float(supply_pressure), support_stiffness=float(support_stiffness),
                      support_damping=float(support_damping), mass_ratio=float(mass_ratio))
    out = {}
    for t in sorted(_search(g, DESIGN_WINDOW), key=lambda t: t.compressibility):
        if t.kind == "onset" and t.mode not in out:
            out[t.mode] = (float(t.compressibility), float(t.gamma))
    return out


# --------------------------------------------------------------------------- the maps of section 3.4, traced

#: the K̄p window of the traced maps (Figs 3.4.6-3.4.9)
MAP_KP_RANGE = (0.1, 100.0)
#: speed lines whose search seeds the traced curves: the window's two ends (every curve of the design maps
#: crosses one of them, as the linearized maps show)
MAP_SEEDS = 2
#: K̄p (log-spaced over the window) at which each traced curve's thresholds are polished
MAP_KP_COUNT = 12
#: the Λ range searched for the full film's synchronous whirl speeds
SYNCHRONOUS_WINDOW = (0.02, 40.0)


def _design_scan(supply_pressure: float) -> ffs.FullFilmScan:
    g = design_groups(supply_pressure=float(supply_pressure))
    return _scan(g.with_(support_stiffness=math.inf, support_damping=0.0, mass_ratio=0.1), DESIGN_WINDOW)


@disk_cached("thesis-full-film-trace")
def design_curves(supply_pressure: float, support_damping: float, kp_count: int = MAP_KP_COUNT) -> tuple:
    """The full film's threshold curves of the design bearing at one C̄p, traced (a full-film Fig. 3.4.6-3.4.9).

    Each curve a dict: ``label`` ("lower" or "upper"), ``whirl``, the thresholds at ``kp_count`` K̄p log-spaced over
    :data:`MAP_KP_RANGE` where the curve passes (lists ``kp``, ``lambda``, ``gamma``, ``kind``, ``mode``, in order
    along the curve; ``eps0``, ε₀ there), ``folds``
    (:meth:`gbcore.theory.full_film_trace.FullFilmFold.as_dict`) and ``line``, the (K̄p, Λ) lists of both in
    order along the curve (:meth:`gbcore.theory.full_film_trace.FullFilmCurve.line`), traced by
    :func:`gbcore.theory.full_film_trace.trace_full_film` on the design window's scan (the one every full-film
    value of the design bearing shares); W̄ = 0.2, Q = 524.9, m̄ = 0.1.  An incomplete trace is an error.

    Examples
    --------
    >>> c = design_curves(5.0, 10.0)                            # doctest: +SKIP
    >>> [round(f["kp"], 3) for f in c[0]["folds"]]              # doctest: +SKIP
    [1.826]
    """
    from ..theory.full_film_trace import trace_full_film
    from .cases import DESIGN_MASS_RATIO, DESIGN_ROTOR_MASS

    tr = trace_full_film(_design_scan(supply_pressure), DESIGN_ROTOR_MASS, DESIGN_MASS_RATIO, float(support_damping),
                         MAP_KP_RANGE, np.geomspace(*MAP_KP_RANGE, int(kp_count)), n_seeds=MAP_SEEDS)
    if not tr.complete:
        raise ValueError("the full film's traced map is incomplete: " + "; ".join(tr.problems()))
    return tuple({"label": c.label, "whirl": c.whirl, "kp": [float(k) for k in c.support_stiffness],
                  "lambda": [float(t.compressibility) for t in c.thresholds],
                  "gamma": [float(t.gamma) for t in c.thresholds], "kind": [t.kind for t in c.thresholds],
                  "eps0": [float(t.eccentricity) for t in c.thresholds], "mode": [t.mode for t in c.thresholds],
                  "folds": [f.as_dict() for f in c.folds], "line": [[float(v) for v in x] for x in c.line()]}
                 for c in tr)


def fold_stiffness(supply_pressure: float, support_damping: float, label: str = "lower",
                   kp_count: int = MAP_KP_COUNT) -> float | None:
    """The smallest K̄p at which a full-film boundary folds back (the full film's :func:`gbcore.thesis.maps.fold_stiffness`).

    None when that boundary has no fold in the window.  ``kp_count`` = 0 traces the curves without polishing
    thresholds on them (the fold alone).

    Examples
    --------
    >>> round(fold_stiffness(5.0, 10.0, kp_count=0), 3)        # doctest: +SKIP
    1.826
    """
    folds = [f["kp"] for c in design_curves(supply_pressure, support_damping, kp_count) if c["label"] == label
             for f in c["folds"] if f["turn"] == "min"]
    return min(folds) if folds else None


@disk_cached("thesis-full-film-synchronous")
def synchronous_speeds(supply_pressure: float, support_stiffness: float) -> dict:
    """Λ of the rigid-body synchronous whirl of both modes on the full film (Fig. 3.4.15): ``{"lower": Λ, "upper": Λ}``.

    :func:`gbcore.theory.stability.synchronous_whirl_speeds` on the design bearing's full film (C̄p = 0,
    m̄ = 0.1), on both grids of the scan and Richardson-extrapolated, searched over
    :data:`SYNCHRONOUS_WINDOW` (below the maps' window: the lower mode of a soft support whirls synchronously
    below Λ = 0.1 at P̄s = 2); None for a mode with no synchronous whirl there.

    Examples
    --------
    >>> speeds = synchronous_speeds(5.0, 10.0)                  # doctest: +SKIP
    >>> {m: round(lam, 3) for m, lam in speeds.items()}         # doctest: +SKIP
    {'lower': 0.441, 'upper': 4.066}
    """
    from ..theory import stability as st
    from .maps import rotor

    scan = _design_scan(supply_pressure)
    r = rotor(float(support_stiffness), 0.0)
    fine, coarse = (st.synchronous_whirl_speeds(film, r, SYNCHRONOUS_WINDOW, n=48) for film in (scan.fine, scan.coarse))
    return {m: (None if fine[m] is None or coarse[m] is None else
                float(fine[m] + (fine[m] - coarse[m]) / 3.0) if scan.extrapolate else float(fine[m]))
            for m in ("lower", "upper")}
