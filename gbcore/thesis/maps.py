"""The parameter studies of section 3.4 on the design bearing, cached so the book, the ledger and the CLI share them.

Design bearing (section 3.4): L = D = 1 in, C = 0.001 in, :math:`Λ_s` = 1, λ = 1.5,
:math:`C_D` = 1, orifice feed, 10 axial increments, W̄ = 0.2, Q = 524.9, m̄ = 0.1.
Everything is dimensionless.  Each function takes the film model (``film_model``, a
:class:`~gbcore.theory.film.FilmModel`; the clean reference theory by default) so the book can show both.

Examples
--------
>>> from gbcore.thesis.maps import first_onset
>>> # P̄s = 5, K̄p = 10, C̄p = 10
>>> t = first_onset(5.0, 10.0, 10.0)
>>> round(float(t.compressibility), 3), t.mode
(0.979, 'rotor')
"""
from __future__ import annotations

from dataclasses import dataclass
from functools import lru_cache

import numpy as np

from ..theory import film as _film
from ..theory import stability as _st
from ..model.analysis import ThresholdSpeed, analyse
from ..model.film_models import renamed_keyword
from .cases import DESIGN_MASS_RATIO, DESIGN_ROTOR_MASS, design_groups

#: supply pressures of Figs 3.4.6-3.4.9 (1 = hydrodynamic)
MAP_PRESSURES = (1.0, 2.0, 5.0, 10.0)
#: support damping values drawn on each map
MAP_DAMPINGS = (0.0, 0.1, 1.0, 10.0, 100.0)
#: the windows of the maps
KP_RANGE = (0.1, 100.0)
LAMBDA_RANGE = (0.1, 10.0)
#: the hydrodynamic bearing carries W̄ = 0.2 only at ε₀ > 0.95 below Λ ≈ 0.3, where the linearized theory
#: means nothing and the coefficients diverge like η⁻³: its map starts there
LAMBDA_RANGE_HYDRODYNAMIC = (0.3, 10.0)
GAMMA_RANGE = (0.02, 1.5)


def lambda_window(supply_pressure: float) -> tuple:
    """The Λ window of a map at this supply pressure.

    Examples
    --------
    >>> lambda_window(1.0), lambda_window(5.0)        # the hydrodynamic map starts at Λ = 0.3
    ((0.3, 10.0), (0.1, 10.0))
    """
    return LAMBDA_RANGE_HYDRODYNAMIC if supply_pressure == 1.0 else LAMBDA_RANGE


@lru_cache(maxsize=16)
@renamed_keyword("variant")
def loaded_film(supply_pressure: float, film_model: _film.FilmModel = _film.REFERENCE) -> _st.LoadedFilm:
    """The design bearing's film at W̄ = 0.2 (ε₀ from the load at each Λ).

    Examples
    --------
    >>> round(float(loaded_film(5.0).eccentricity(1.0)), 4)       # ε₀ at Λ = 1, P̄s = 5
    0.1219
    """
    return design_groups(supply_pressure).loaded_film(film_model)


@lru_cache(maxsize=16)
@renamed_keyword("variant")
def impedance_grid(supply_pressure: float, film_model: _film.FilmModel = _film.REFERENCE) -> _st.ImpedanceGrid:
    """The film impedance on the map's (Λ, γ) grid, computed once per pressure.

    Examples
    --------
    At P̄s = 5 the grid spans the map's window Λ = 0.1-10, γ = 0.02-1.5, with no undefined node:

    >>> g = impedance_grid(5.0)
    >>> g.compressibility[[0, -1]], g.gamma[[0, -1]], g.impedance.shape[-1], int(g.undefined.sum())
    (array([ 0.1, 10. ]), array([0.02, 1.5 ]), 2, 0)
    """
    return _st.ImpedanceGrid.build(loaded_film(supply_pressure, film_model), lambda_window(supply_pressure),
                                   GAMMA_RANGE)


def rotor(kp: float, cp: float, mass_ratio: float = DESIGN_MASS_RATIO) -> _st.SupportedRotor:
    """The design rotor (Q = 524.9) on a support.

    Examples
    --------
    >>> rotor(10.0, 1.0)
    SupportedRotor(rotor_mass=524.9, mass_ratio=0.1, support_stiffness=10.0, support_damping=1.0)
    """
    return design_groups(support_stiffness=kp, support_damping=cp, mass_ratio=mass_ratio).rotor()


@lru_cache(maxsize=128)
@renamed_keyword("variant")
def boundaries(supply_pressure: float, support_damping: float, mass_ratio: float = DESIGN_MASS_RATIO,
               film_model: _film.FilmModel = _film.REFERENCE) -> _st.BoundaryMap:
    """Traced stability boundaries at one C̄p (one curve family of Figs 3.4.6-3.4.10), with any unresolved places.

    Examples
    --------
    At P̄s = 5, C̄p = 1: the bearing mode's upper boundary and the rotor mode's lower one, which folds back
    at K̄p = 0.475, all resolved:

    >>> b = boundaries(5.0, 1.0)
    >>> [(c.label, str(c.mode[0]), round(float(c.support_stiffness.min()), 3)) for c in b], b.unresolved
    ([('upper', 'bearing', 0.093), ('lower', 'rotor', 0.475)], ())
    """
    lf = loaded_film(supply_pressure, film_model)
    return _st.trace_boundaries(lf, DESIGN_ROTOR_MASS, mass_ratio, support_damping, KP_RANGE,
                                lambda_window(supply_pressure), GAMMA_RANGE,
                                grid=impedance_grid(supply_pressure, film_model))


@lru_cache(maxsize=256)
@renamed_keyword("variant")
def speed_line(supply_pressure: float, kp: float, cp: float, mass_ratio: float = DESIGN_MASS_RATIO,
               film_model: _film.FilmModel = _film.REFERENCE) -> tuple:
    """Every threshold on the speed line of one support, Λ in the map window (through :func:`~gbcore.model.analysis.analyse`).

    Examples
    --------
    >>> [(float(round(t.compressibility, 3)), t.kind) for t in speed_line(5.0, 10.0, 10.0)]
    [(0.979, 'onset')]
    """
    g = design_groups(supply_pressure, kp, cp, mass_ratio)
    return analyse(g, film_model=film_model, lambda_range=lambda_window(supply_pressure), gamma_range=GAMMA_RANGE,
                   grid=impedance_grid(supply_pressure, film_model), synchronous=False).thresholds


@renamed_keyword("variant")
def first_onset(supply_pressure: float, kp: float, cp: float, mass_ratio: float = DESIGN_MASS_RATIO,
                mode: str | None = None, film_model: _film.FilmModel = _film.REFERENCE) -> ThresholdSpeed | None:
    """The lowest onset on a speed line (optionally of one mode, "rotor" or "bearing").

    Examples
    --------
    >>> t = first_onset(5.0, 10.0, 10.0)
    >>> float(round(t.compressibility, 4)), float(round(t.gamma, 3)), t.mode
    (0.9795, 0.448, 'rotor')
    """
    for t in speed_line(supply_pressure, kp, cp, mass_ratio, film_model):
        if t.kind == "onset" and (mode is None or t.mode == mode):
            return t
    return None


@renamed_keyword("variant")
def fold_stiffness(supply_pressure: float, support_damping: float, label: str = "lower",
                   mass_ratio: float = DESIGN_MASS_RATIO, film_model: _film.FilmModel = _film.REFERENCE):
    """Smallest K̄p reached by a boundary (where it folds back), or None if it leaves the window first.

    Examples
    --------
    >>> round(fold_stiffness(5.0, 1.0, "lower"), 3)           # the lower boundary at C̄p = 1 folds back here
    0.475
    """
    for c in boundaries(supply_pressure, support_damping, mass_ratio, film_model):
        if c.label == label:
            i = int(np.argmin(c.support_stiffness))
            if 0 < i < len(c.support_stiffness) - 1:
                return float(c.support_stiffness[i])
    return None


@dataclass(frozen=True)
class SynchronousCurves:
    """Rigid-body synchronous whirl speeds against K̄p (Figs 3.4.15-3.4.16).

    Examples
    --------
    :func:`synchronous_curves` returns one; at 3 K̄p from 0.1 to 100 (P̄s = 5):

    >>> s = synchronous_curves(5.0, n=3)
    >>> s.support_stiffness.round(2), s.lower.round(3), s.upper.round(2)
    (array([  0.1 ,   3.16, 100.  ]), array([0.109, 0.383, 0.473]), array([ 1.68,  2.66, 11.84]))
    """

    support_stiffness: np.ndarray
    lower: np.ndarray
    upper: np.ndarray


@lru_cache(maxsize=32)
@renamed_keyword("variant")
def synchronous_curves(supply_pressure: float, mass_ratio: float = DESIGN_MASS_RATIO, n: int = 25,
                       film_model: _film.FilmModel = _film.REFERENCE) -> SynchronousCurves:
    """Synchronous whirl speeds Λ of both modes at n log-spaced K̄p (NaN where a mode has none in range).

    Examples
    --------
    >>> [float(x) for x in synchronous_curves(5.0, n=5).lower.round(3)]   # Λ at 5 K̄p from 0.1 to 100
    [0.109, 0.233, 0.383, 0.456, 0.473]
    """
    lf = loaded_film(supply_pressure, film_model)
    kps = np.geomspace(*KP_RANGE, n)
    lo, up = [], []
    for kp in kps:
        sw = _st.synchronous_whirl_speeds(lf, rotor(float(kp), 0.0, mass_ratio),
                                          (lambda_window(supply_pressure)[0], 40.0), n=60)
        lo.append(np.nan if sw["lower"] is None else sw["lower"])
        up.append(np.nan if sw["upper"] is None else sw["upper"])
    return SynchronousCurves(kps, np.array(lo), np.array(up))


@lru_cache(maxsize=8)
@renamed_keyword("variant")
def lund_check(supply_pressure: float, eps0: float, n: int = 30,
               film_model: _film.FilmModel = _film.REFERENCE):
    """Fig. 3.3.3: Lund's threshold parameter M C ω²/((:math:`p_s − p_a`) LD) against Λ on a rigid support, fixed ε₀.

    Returns (Λ, γ, parameter) arrays; NaN where the rigid system has no threshold.

    Examples
    --------
    At P̄s = 2, ε₀ = 0.1 on 5 Λ from 0.25 to 10: half-frequency whirl, and a parameter near 2.05 throughout.

    >>> lam, gamma, parameter = lund_check(2.0, 0.1, n=5)
    >>> lam
    array([ 0.25  ,  2.6875,  5.125 ,  7.5625, 10.    ])
    >>> gamma.round(3), parameter.round(3)
    (array([0.499, 0.5  , 0.5  , 0.5  , 0.5  ]), array([2.046, 2.044, 2.057, 2.066, 2.072]))
    """
    lf = _st.LoadedFilm(design_groups(supply_pressure).film_parameters(film_model), eps0=eps0)
    lam = np.linspace(0.25, 10.0, n)
    g, m = _st.rigid_critical_mass(lf, lam)
    return lam, g, m / (g**2 * (supply_pressure - 1.0))
