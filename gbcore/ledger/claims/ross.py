"""Ledger, verification: chapter 3's thresholds cross-checked with ROSS (identities, not thesis claims).

One ``identity`` row per case of :mod:`gbcore.verify.ross_cases`: the relative gap between
gbcore's determinant solver and ROSS's eigen-solver, with ROSS's root sought within ±0.1 %
of gbcore's (:func:`gbcore.verify.ross_cases.bracketed_gap`), against a tolerance of 10⁻⁴.
ROSS is imported only when a row is computed; if it cannot be, the row reports the
ImportError (status "differs"), never an agreement.  It checks the solver, not the thesis.

Examples
--------
>>> from gbcore.ledger.registry import declared
>>> [c.id for c in declared("verify") if c.id.startswith("ross.")][:2]
['ross.ps2_kp3_cp1_rotor_onset', 'ross.ps2_kp3_cp1_bearing_onset']
"""
from __future__ import annotations

from ...verify.ross_cases import AGREEMENT, CASES, LOAD, MASS_RATIO, ROTOR_MASS, bracketed_gap
from ..registry import declare, row

declare((
    row(f"ross.{c.id}", lambda model, i=c.id: bracketed_gap(i),
        source=f"gbcore's determinant solver against ROSS's state matrix: the design bearing at {c.label()}",
        note=f"relative gap max(|ΔΛ|/Λ, |Δγ|/γ) of the {c.mode}-mode {c.kind} at P̄s = {c.supply_pressure:g}, "
             f"K̄p = {c.support_stiffness:g}, C̄p = {c.support_damping:g} (Q = {ROTOR_MASS:g}, "
             f"W̄ = {LOAD:g}, m̄ = {MASS_RATIO:g}), the same clean film in both; a check of the solver, "
             "not of the thesis")
    for c in CASES),
    chapter="verify", kind="identity", thesis=None, tolerance=AGREEMENT, tolerance_kind="absolute", figures=(),
    why="1e-4 relative in Λ and γ; both solvers converge to ~1e-11, so a model mismatch of any size would show")
