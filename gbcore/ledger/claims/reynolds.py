"""Ledger: how far the linearized ph theory holds, against the full Reynolds equation (chapter 2).

The thesis (section 2.2.1) says Ausman's linearized ph solution "partially retains the
nonlinear influence of eccentricity ratio and is valid for the stability of a loaded
bearing (ε ≤ 0.4 say) over the entire range of Λ".  It gives no criterion; the book takes
"valid" to mean that the linearized steady load is within 10 % of the full nonlinear
solution (the size of gap the thesis itself calls notable: its loads were "about 10 per
cent below Lund's"), and reads the statement as "valid at least up to ε = 0.4".  The
statement is about the self-acting bearing; the hybrid cases of the chapter-2 comparison
(:func:`gbcore.verify.linearization.comparison_cases`) are reported with it, not scored.

Examples
--------
>>> from gbcore.ledger.registry import declared
>>> [(c.id, c.source) for c in declared("reynolds")]
[('reynolds.valid_to_0p4', 'section 2.2.1')]
"""
from __future__ import annotations

from functools import lru_cache

from ..registry import Judge, claim
from ...verify import linearization

_THRESHOLD = 10.0   # per cent load gap that ends "valid"


@lru_cache(maxsize=None)
def _limits() -> dict[str, float]:
    """ε at which the linearized load first departs by 10 % from the full solution, per case."""
    return {label: linearization.validity_limit(b, lam, _THRESHOLD)
            for label, (b, lam) in linearization.comparison_cases().items()}


def _group(prefix: str) -> dict[str, float]:
    return {k: v for k, v in _limits().items() if k.startswith(prefix)}


def _valid(model) -> tuple[str, bool]:
    g = _group("hydrodynamic")
    worst = min(g, key=g.get)
    hy = {p: min(_group(p).values()) for p in ("P̄s = 5", "P̄s = 2")}
    text = (f"self-acting, L/D = 1: load within {_THRESHOLD:g} % up to ε = {g[worst]:.2f} (worst case {worst}); "
            f"hybrid (not stated by the thesis): P̄s = 5 to ε = {hy['P̄s = 5']:.2f}, P̄s = 2 to ε = {hy['P̄s = 2']:.2f}")
    return text, g[worst] >= 0.4


claim("reynolds.valid_to_0p4", chapter="reynolds", kind="method", source="section 2.2.1",
      quote="The 'linearized ph' equilibrium solution partially retains the nonlinear influence of eccentricity "
            "ratio and is valid for the stability of a loaded bearing (ε ≤ 0.4 say) over the entire range of Λ.",
      thesis="the linearized ph solution is valid up to ε = 0.4 over the range of Λ (self-acting bearing)",
      why="'valid' read as the linearized steady load within 10 % of the full Reynolds solution, and the "
          "statement as 'at least up to ε = 0.4', at Λ = 1 and 5, L/D = 1",
      note="linearized ph load against the full Reynolds equation; the attitude gap at ε = 0.4 is already 7-12°. "
           "On the hybrid bearing at P̄s = 2 (unchoked orifice, where 2.3.17 linearizes the flow too) the load gap "
           "reaches 10 % near ε = 0.3",
      models={"thesis program": Judge("agrees", "the same: the self-acting bearing has no orifice, and the "
                                                "steady load keeps its ε dependence in the program")},
      replaces=("reynolds.validity_eps_hydrodynamic", "reynolds.valid_to_0p4_hydrodynamic",
                "reynolds.valid_to_0p4_hybrid_ps5", "reynolds.valid_to_0p4_hybrid_ps2"))(_valid)
