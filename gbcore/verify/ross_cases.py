"""The ROSS cross-check of chapter 3: its five cases, their thresholds by both solvers, and the chapter's studies.

Each case is one threshold of the book's stability maps (the cases of Figs 3.4.7-3.4.9)
found twice: by gbcore's determinant solver (:func:`gbcore.theory.stability.thresholds`)
and by ROSS's eigen-solver on the SI model of :mod:`gbcore.verify.ross_bridge`, with the
same film, its coefficients at the mode's own whirl frequency.  It checks the solver, not
the thesis: the ledger (``gbcore.ledger.claims.ross``) holds each case as an
``identity`` row with the relative gap, against a tolerance of 10⁻⁴.

In the ledger ROSS looks for its root in a bracket of ±0.1 % about gbcore's threshold
(:func:`bracketed_gap`): a ROSS root outside it fails the entry, and inside it the
bracket costs ROSS about half the rotors of the map-read bracket
(:func:`relative_gap`, which the ROSS chapter prints).

The chapter's studies (:func:`modes_at`, :func:`keyed_map_study`, :func:`keyed_thresholds`,
:func:`keying`, :func:`spline_check`) take plain arguments and return plain results, so that
they, like both solvers' thresholds, are computed once per code version
(:mod:`gbcore.theory.cache`); the tests turn the cache off and run everything in full.

Examples
--------
>>> from gbcore.verify.ross_cases import CASES_BY_ID
>>> c = CASES_BY_ID["ps2_kp3_cp1_rotor_onset"]
>>> c.figure, c.supply_pressure, c.support_stiffness, c.support_damping
('Fig. 3.4.7', 2.0, 3.0, 1.0)
"""
from __future__ import annotations

from dataclasses import dataclass
from functools import lru_cache

import numpy as np

from ..theory import stability
from ..theory.cache import disk_cached
from ..thesis.cases import DESIGN_LOAD, DESIGN_MASS_RATIO, DESIGN_ROTOR_MASS, design_groups

#: rotor mass parameter, load and mass ratio of the design case of section 3.4 (as printed, Fig. 3.3.1)
ROTOR_MASS, LOAD, MASS_RATIO = DESIGN_ROTOR_MASS, DESIGN_LOAD, DESIGN_MASS_RATIO
#: the speeds (as Λ) of the coefficient table a ROSS user would tabulate against shaft speed
SPEED_TABLE = np.geomspace(0.2, 10.0, 41)
#: relative agreement asked for, in Λ and in γ
AGREEMENT = 1e-4
#: half-width of the bracket about gbcore's threshold in which ROSS looks for its own (relative)
BRACKET = 1e-3


@dataclass(frozen=True)
class CrossCheckCase:
    """One threshold of Figs 3.4.7-3.4.9 recomputed in ROSS.

    ``lambda_bracket`` is an input — a Λ interval, read off the map, in which
    the log decrement of the chosen mode changes sign once — not an answer.

    Examples
    --------
    >>> c = CASES_BY_ID["ps10_kp5_cp1_rotor_onset"]
    >>> c.label()
    'P̄s = 10, K̄p = 5, C̄p = 1, rotor mode onset'
    >>> c.lambda_bracket, c.rotor().support_stiffness, c.film().load
    ((1.0, 1.3), 5.0, 0.2)
    """

    id: str
    figure: str
    supply_pressure: float
    support_stiffness: float
    support_damping: float
    mode: str
    kind: str
    lambda_bracket: tuple[float, float]

    def film(self) -> stability.LoadedFilm:
        return design_film(self.supply_pressure)

    def rotor(self) -> stability.SupportedRotor:
        return stability.SupportedRotor(ROTOR_MASS, MASS_RATIO, self.support_stiffness, self.support_damping)

    def label(self) -> str:
        return (f"P̄s = {self.supply_pressure:g}, K̄p = {self.support_stiffness:g}, "
                f"C̄p = {self.support_damping:g}, {self.mode} mode {self.kind}")


CASES = (
    CrossCheckCase("ps2_kp3_cp1_rotor_onset", "Fig. 3.4.7", 2.0, 3.0, 1.0, "rotor", "onset", (0.45, 0.75)),
    CrossCheckCase("ps2_kp3_cp1_bearing_onset", "Fig. 3.4.7", 2.0, 3.0, 1.0, "bearing", "onset", (4.5, 6.0)),
    CrossCheckCase("ps5_kp2_cp10_rotor_onset", "Fig. 3.4.8", 5.0, 2.0, 10.0, "rotor", "onset", (2.5, 4.0)),
    CrossCheckCase("ps5_kp2_cp10_rotor_cessation", "Fig. 3.4.8", 5.0, 2.0, 10.0, "rotor", "cessation",
                   (7.0, 9.5)),
    CrossCheckCase("ps10_kp5_cp1_rotor_onset", "Fig. 3.4.9", 10.0, 5.0, 1.0, "rotor", "onset", (1.0, 1.3)),
)
CASES_BY_ID = {c.id: c for c in CASES}


@lru_cache(maxsize=None)
def design_film(supply_pressure: float) -> stability.LoadedFilm:
    """The design bearing's film along a speed line (W̄ = 0.2) at a supply pressure ratio.

    Examples
    --------
    >>> film = design_film(5.0)
    >>> film.params.supply_pressure, film.load
    (5.0, 0.2)
    >>> round(float(film.eccentricity(1.0)), 4)       # ε₀ carrying W̄ = 0.2 at Λ = 1
    0.1219
    """
    return design_groups(supply_pressure).loaded_film()


@lru_cache(maxsize=None)
@disk_cached("ross-gbcore-threshold")
def gbcore_threshold(case_id: str) -> stability.Threshold:
    """The case's threshold by gbcore's determinant solver (the forward whirl of its mode and kind in the bracket).

    Examples
    --------
    >>> t = gbcore_threshold("ps10_kp5_cp1_rotor_onset")
    >>> round(float(t.compressibility), 4), round(float(t.gamma), 4), t.kind, t.mode, t.whirl
    (1.1421, 0.4171, 'onset', 'rotor', 'forward')
    """
    c = CASES_BY_ID[case_id]
    found = [t for t in stability.thresholds(c.film(), c.rotor(), c.lambda_bracket)
             if t.whirl == "forward" and t.mode == c.mode and t.kind == c.kind]
    if len(found) != 1:
        raise ValueError(f"{case_id}: expected one forward {c.mode} {c.kind} in Λ {c.lambda_bracket}, "
                         f"found {len(found)}")
    return found[0]


@lru_cache(maxsize=None)
@disk_cached("ross-threshold")
def ross_threshold(case_id: str):
    """The case's threshold by ROSS, film at the mode's own whirl frequency (:func:`gbcore.verify.ross_bridge.ross_threshold`).

    Examples
    --------
    >>> r = ross_threshold("ps10_kp5_cp1_rotor_onset")       # imports ROSS on first use
    >>> round(r.compressibility, 4), round(r.gamma, 4), r.kind, r.keyed, round(r.speed_rpm)
    (1.1421, 0.4171, 'onset', 'frequency', 40793)
    """
    from . import ross_bridge

    c = CASES_BY_ID[case_id]
    return ross_bridge.ross_threshold(c.film(), c.rotor(), c.lambda_bracket, gamma_guess=0.3, mode=c.mode)


def _gap(g, r) -> float:
    """``max(|ΔΛ|/Λ, |Δγ|/γ)`` between gbcore's threshold ``g`` and ROSS's ``r``; infinite if the kinds differ."""
    if r.kind != g.kind:
        return float("inf")
    return max(abs(r.compressibility - g.compressibility) / g.compressibility, abs(r.gamma - g.gamma) / g.gamma)


def relative_gap(case_id: str) -> float:
    """``max(|ΔΛ|/Λ, |Δγ|/γ)`` between ROSS and gbcore; infinite if ROSS finds the other kind of crossing.

    Examples
    --------
    >>> gap = relative_gap("ps10_kp5_cp1_rotor_onset")     # ROSS searches the map-read bracket
    >>> float(gap) < AGREEMENT                             # the two solvers agree to 1e-4
    True
    """
    return _gap(gbcore_threshold(case_id), ross_threshold(case_id))


@lru_cache(maxsize=None)
def bracketed_gap(case_id: str) -> float:
    """``max(|ΔΛ|/Λ, |Δγ|/γ)`` with ROSS's threshold sought within ±:data:`BRACKET` of gbcore's.

    ROSS's own root finder (:func:`gbcore.verify.ross_bridge.ross_threshold`, Brent on its log
    decrement with the film at the mode's own whirl frequency) runs in the bracket
    :math:`Λ_g(1 ± 10^{-3})` from :math:`γ_g`; if its log decrement does not change sign there (a gap above
    10⁻³) the computation fails and the entry says so.  Infinite if ROSS finds the other kind
    of crossing.

    Examples
    --------
    >>> BRACKET, AGREEMENT
    (0.001, 0.0001)
    >>> float(bracketed_gap("ps10_kp5_cp1_rotor_onset")) < AGREEMENT     # imports ROSS on first use
    True
    """
    from . import ross_bridge

    c = CASES_BY_ID[case_id]
    g = gbcore_threshold(case_id)
    r = ross_bridge.ross_threshold(c.film(), c.rotor(), (g.compressibility * (1.0 - BRACKET),
                                                         g.compressibility * (1.0 + BRACKET)),
                                   gamma_guess=g.gamma, mode=c.mode)
    return _gap(g, r)


# --------------------------------------------------------------------------- the chapter's studies, cached

@disk_cached("ross-modes")
def modes_at(case_id: str, compressibility: float, gamma: float) -> list:
    """ROSS's modes of a case with the film frozen at (Λ, γ) (:func:`gbcore.verify.ross_bridge.ross_modes`).

    Examples
    --------
    >>> t = gbcore_threshold("ps10_kp5_cp1_rotor_onset")
    >>> modes = modes_at("ps10_kp5_cp1_rotor_onset", t.compressibility, t.gamma)
    >>> fwd = next(m for m in modes if m.whirl == "forward" and m.mode == "rotor")
    >>> # at gbcore's threshold ROSS's forward rotor mode whirls at γ with zero log decrement
    >>> round(fwd.gamma, 4), abs(fwd.log_dec) < 1e-8
    (0.4171, True)
    """
    from . import ross_bridge

    c = CASES_BY_ID[case_id]
    return ross_bridge.ross_modes(c.film(), c.rotor(), compressibility, gamma)


#: K̄p of the speed-keyed map of the chapter, by gbcore (exact coefficients at γ = 1)
KEYED_MAP_KP = np.geomspace(0.5, 100.0, 40)
#: K̄p of ROSS's points on that map (ROSS's tabulated coefficients)
KEYED_MAP_KP_ROSS = np.geomspace(7.0, 100.0, 9)


@disk_cached("ross-keyed-map")
def keyed_map_study(supply_pressure: float = 5.0, support_damping: float = 10.0) -> dict:
    """The map at fixed C̄p with the film keyed to whirl frequency and to shaft speed, and ROSS's points on it.

    Returns a dict: ``boundaries`` (the forward-whirl curves of
    :func:`gbcore.theory.stability.trace_boundaries`, K̄p 0.5-100), ``exact`` (the speed-keyed
    map by gbcore, :data:`KEYED_MAP_KP`), ``in_ross`` (by ROSS with its coefficient table,
    :data:`KEYED_MAP_KP_ROSS`) and ``flat`` (ROSS's threshold at K̄p = 30).

    Examples
    --------
    >>> study = keyed_map_study(5.0, 10.0)                                # doctest: +SKIP
    >>> len(study["boundaries"]), len(study["exact"]), len(study["in_ross"])  # doctest: +SKIP
    (1, 36, 16)
    >>> round(study["flat"].compressibility, 3), study["flat"].keyed        # doctest: +SKIP
    (0.947, 'frequency')
    """
    from . import ross_bridge

    f = design_film(supply_pressure)
    boundaries = [b for b in stability.trace_boundaries(f, ROTOR_MASS, MASS_RATIO, support_damping,
                                                        kp_range=(0.5, 100.0), lambda_range=(0.2, 10.0))
                  if b.whirl == "forward"]
    exact = ross_bridge.speed_keyed_map(f, ROTOR_MASS, MASS_RATIO, support_damping, KEYED_MAP_KP, SPEED_TABLE,
                                        solver="gbcore")
    in_ross = ross_bridge.speed_keyed_map(f, ROTOR_MASS, MASS_RATIO, support_damping, KEYED_MAP_KP_ROSS,
                                          SPEED_TABLE, solver="ross")
    flat = ross_bridge.ross_threshold(f, stability.SupportedRotor(ROTOR_MASS, MASS_RATIO, 30.0, support_damping),
                                      (0.8, 1.1), 0.3)
    return {"boundaries": boundaries, "exact": exact, "in_ross": in_ross, "flat": flat}


@disk_cached("ross-keyed-thresholds")
def keyed_thresholds(case_id: str) -> tuple:
    """Every threshold of a case's speed line with the film keyed to shaft speed: (exact by gbcore, by ROSS's table).

    Examples
    --------
    >>> exact, in_ross = keyed_thresholds("ps10_kp5_cp1_rotor_onset")
    >>> [(round(lam, 3), kind) for lam, gamma, kind in exact]     # keyed to γ = 1: onset moved, a cessation
    [(1.417, 'onset'), (3.131, 'cessation')]
    >>> [(round(t.compressibility, 3), t.kind, t.keyed) for t in in_ross]
    [(1.381, 'onset', 'speed'), (3.071, 'cessation', 'speed')]
    """
    from . import ross_bridge

    c = CASES_BY_ID[case_id]
    return (ross_bridge.fixed_gamma_thresholds(c.film(), c.rotor(), SPEED_TABLE, 1.0, c.mode),
            ross_bridge.speed_keyed_thresholds(c.film(), c.rotor(), SPEED_TABLE, c.mode))


@disk_cached("ross-keying")
def keying(case_id: str):
    """The film the case's forward whirl meets at its threshold, at its own γ and keyed to γ = 1.

    Examples
    --------
    >>> k = keying("ps10_kp5_cp1_rotor_onset")
    >>> round(k.point.compressibility, 4), round(k.point.gamma, 4)
    (1.1421, 0.4171)
    >>> # the forward impedance at the whirl's own γ and keyed to shaft speed
    >>> round(k.forward_impedance_own.real, 4), round(k.forward_impedance_keyed.real, 4)
    (2.5147, 2.5423)
    """
    from . import ross_bridge

    c = CASES_BY_ID[case_id]
    t = gbcore_threshold(case_id)
    return ross_bridge.keying_comparison(c.film(), t.compressibility, t.gamma)


@disk_cached("ross-spline")
def spline_check(case_id: str, nodes: tuple = (0, 5, 10, 20, 30, 40)) -> list:
    """ROSS's smoothing spline against its own coefficient table at the table's ``nodes`` (indices of :data:`SPEED_TABLE`).

    Returns one ``(Λ, max |k_ROSS/k − 1|, max |c_ROSS/c − 1|)`` per node: the stiffness and damping ROSS
    evaluates at the node's speed against the table entry it was given.

    Examples
    --------
    >>> out = spline_check("ps10_kp5_cp1_rotor_onset", nodes=(0, 20))
    >>> # the spline keeps the stiffness but misses the damping at the lowest speed by 20 %
    >>> [(round(lam, 3), dk < 1e-4, round(dc, 3)) for lam, dk, dc in out]
    [(0.2, True, 0.198), (1.414, True, 0.06)]
    """
    from . import ross_bridge

    c = CASES_BY_ID[case_id]
    r, system = ross_bridge.speed_keyed_rotor(c.film(), c.rotor(), SPEED_TABLE)
    brg = next(e for e in r.bearing_elements if e.tag == "gas_film_0")
    K, C = ross_bridge.synchronous_table(c.film(), SPEED_TABLE)
    out = []
    for i in nodes:
        lam = float(SPEED_TABLE[i])
        k, cc = system.film_coefficients(K[i], C[i], lam)
        om = system.angular_speed(lam)
        out.append((lam, float(np.max(np.abs(brg.K(om)[:2, :2] / k - 1))),
                    float(np.max(np.abs(brg.C(om)[:2, :2] / cc - 1)))))
    return out
