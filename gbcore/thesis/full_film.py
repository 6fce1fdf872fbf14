"""The thesis' own cases on the full film: the onsets the ledger's ``full film`` judge compares with the thesis.

Section 3.4's design bearing (P̄s = 5, W̄ = 0.2, Q = 524.9, m̄ = 0.1) and the chapter-6 rig at the
thesis' own inputs (the groups section 6.1 prints, C_D = 0.6) searched on the full Reynolds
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
    """(speed in rpm, γ, ε₀) of the first onset of the rig at the thesis' own inputs on a support, full film."""
    g = rig.case_groups(material, float(gauge_psi), RIG_GROUPS)
    lam, gam, eps = _first_onset(g, RIG_WINDOW)
    return g.speed_rpm_at(lam), gam, eps


@disk_cached("thesis-full-film-onsets")
def design_onsets(supply_pressure: float, support_stiffness: float, support_damping: float,
                  mass_ratio: float = 0.1) -> dict:
    """The first onset of each mode on one speed line of the design bearing, full film: ``{mode: (Λ, γ)}``.

    ``mode`` is ``"rotor"`` or ``"bearing"`` (:class:`gbcore.theory.stability.Threshold`); a mode with no onset
    in the window is absent.
    """
    g = design_groups(supply_pressure=float(supply_pressure), support_stiffness=float(support_stiffness),
                      support_damping=float(support_damping), mass_ratio=float(mass_ratio))
    out = {}
    for t in sorted(_search(g, DESIGN_WINDOW), key=lambda t: t.compressibility):
        if t.kind == "onset" and t.mode not in out:
            out[t.mode] = (float(t.compressibility), float(t.gamma))
    return out
