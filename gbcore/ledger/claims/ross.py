"""Ledger, verification: chapter 3's thresholds cross-checked with ROSS (identities, not thesis claims).

Each entry is one threshold of the book's stability maps (the cases of Figs 3.4.7-3.4.9)
found twice: by gbcore's determinant solver (:func:`gbcore.theory.stability.thresholds`)
and by ROSS's eigen-solver on the SI model of :mod:`gbcore.verify.ross_bridge`, with the
same film, its coefficients at the mode's own whirl frequency.  It checks the solver, not
the thesis: the entry is an ``identity`` and shows the relative gap, against a tolerance
of 1e-4.  ROSS is imported only when an entry is computed; if it cannot be, the entry
reports the ImportError (status "differs"), never an agreement.

In the ledger ROSS looks for its root in a bracket of ±0.1 % about gbcore's threshold
(:func:`bracketed_gap`): a ROSS root outside it fails the entry, and inside it the
bracket costs ROSS a third of the iterations of the map-read bracket
(:func:`relative_gap`, which the ROSS chapter prints).
"""
from __future__ import annotations

from dataclasses import dataclass
from functools import lru_cache

import numpy as np

from ...theory import stability
from ...thesis.cases import DESIGN_LOAD, DESIGN_MASS_RATIO, DESIGN_ROTOR_MASS, design_groups
from ..registry import claim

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
    """The design bearing's film along a speed line (W̄ = 0.2) at a supply pressure ratio."""
    return design_groups(supply_pressure).loaded_film()


@lru_cache(maxsize=None)
def gbcore_threshold(case_id: str) -> stability.Threshold:
    """The case's threshold by gbcore's determinant solver (the forward whirl of its mode and kind in the bracket)."""
    c = CASES_BY_ID[case_id]
    found = [t for t in stability.thresholds(c.film(), c.rotor(), c.lambda_bracket)
             if t.whirl == "forward" and t.mode == c.mode and t.kind == c.kind]
    if len(found) != 1:
        raise ValueError(f"{case_id}: expected one forward {c.mode} {c.kind} in Λ {c.lambda_bracket}, "
                         f"found {len(found)}")
    return found[0]


@lru_cache(maxsize=None)
def ross_threshold(case_id: str):
    """The case's threshold by ROSS, film at the mode's own whirl frequency (:func:`gbcore.verify.ross_bridge.ross_threshold`)."""
    from ...verify import ross_bridge

    c = CASES_BY_ID[case_id]
    return ross_bridge.ross_threshold(c.film(), c.rotor(), c.lambda_bracket, gamma_guess=0.3, mode=c.mode)


def relative_gap(case_id: str) -> float:
    """max(|ΔΛ|/Λ, |Δγ|/γ) between ROSS and gbcore; infinite if ROSS finds the other kind of crossing."""
    g = gbcore_threshold(case_id)
    r = ross_threshold(case_id)
    if r.kind != g.kind:
        return float("inf")
    return max(abs(r.compressibility - g.compressibility) / g.compressibility, abs(r.gamma - g.gamma) / g.gamma)


@lru_cache(maxsize=None)
def bracketed_gap(case_id: str) -> float:
    """max(|ΔΛ|/Λ, |Δγ|/γ) with ROSS's threshold sought within ±:data:`BRACKET` of gbcore's.

    ROSS's own root finder (:func:`gbcore.verify.ross_bridge.ross_threshold`, Brent on its log
    decrement with the film at the mode's own whirl frequency) runs in the bracket
    Λ_g(1 ± 1e-3) from γ_g; if its log decrement does not change sign there (a gap above
    1e-3) the computation fails and the entry says so.  Infinite if ROSS finds the other kind
    of crossing.
    """
    from ...verify import ross_bridge

    c = CASES_BY_ID[case_id]
    g = gbcore_threshold(case_id)
    r = ross_bridge.ross_threshold(c.film(), c.rotor(), (g.compressibility * (1.0 - BRACKET),
                                                         g.compressibility * (1.0 + BRACKET)),
                                   gamma_guess=g.gamma, mode=c.mode)
    if r.kind != g.kind:
        return float("inf")
    return max(abs(r.compressibility - g.compressibility) / g.compressibility, abs(r.gamma - g.gamma) / g.gamma)


for _c in CASES:
    claim(f"ross.{_c.id}", chapter="verify", kind="identity",
          source=f"gbcore's determinant solver against ROSS run_modal: the design bearing at {_c.label()}",
          thesis=None, tolerance=AGREEMENT, tolerance_kind="absolute", figures=(),
          why="1e-4 relative in Λ and γ; both solvers converge to ~1e-11, so a model mismatch of any size would show",
          note=f"relative gap max(|ΔΛ|/Λ, |Δγ|/γ) of the {_c.mode}-mode {_c.kind} at P̄s = {_c.supply_pressure:g}, "
               f"K̄p = {_c.support_stiffness:g}, C̄p = {_c.support_damping:g} (Q = {ROTOR_MASS:g}, "
               f"W̄ = {LOAD:g}, m̄ = {MASS_RATIO:g}), the same clean film in both; a check of the solver, "
               "not of the thesis")(
        lambda model, i=_c.id: bracketed_gap(i))
