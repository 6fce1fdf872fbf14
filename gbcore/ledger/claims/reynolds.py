"""Ledger: how far the linearized ph theory holds, against the full Reynolds equation (chapter 2).

The thesis (section 2.2.1) says the linearized ph solution "partially retains the
nonlinear influence of eccentricity ratio and is valid for the stability of a loaded
bearing (ε ≤ 0.4 say) over the entire range of Λ".  It gives no criterion; the book takes
"valid" to mean that the linearized steady load is within 10 % of the full nonlinear
solution (the size of gap the thesis itself calls notable: its loads were "about 10 per
cent below Lund's"), and reads the statement as "valid at least up to ε = 0.4".  The
cases are those of the chapter-2 comparison (:func:`gbcore.theory.reynolds.comparison_cases`):
L/D = 1, orifice line feed with Λ_s = 1, C_D = 1, λ = 1, and the hydrodynamic bearing.
"""
from __future__ import annotations

from functools import lru_cache

from ..registry import claim
from ...verify import linearization

_THRESHOLD = 10.0   # per cent load gap that ends "valid"
_SOURCE = "section 2.2.1 ('valid ... (ε ≤ 0.4 say) over the entire range of Λ')"


@lru_cache(maxsize=None)
def _limits() -> dict[str, float]:
    """ε at which the linearized load first departs by 10 % from the full solution, per case."""
    return {label: linearization.validity_limit(b, lam, _THRESHOLD)
            for label, (b, lam) in linearization.comparison_cases().items()}


def _group(prefix: str) -> dict[str, float]:
    return {k: v for k, v in _limits().items() if k.startswith(prefix)}


def _holds(prefix: str) -> tuple[str, bool]:
    g = _group(prefix)
    worst = min(g, key=g.get)
    text = (f"load within {_THRESHOLD:g} % up to ε = {g[worst]:.2f} (worst case {worst}); "
            + ", ".join(f"{k.split(', ')[-1]}: {v:.2f}" for k, v in g.items()))
    return text, g[worst] >= 0.4


@claim("reynolds.validity_eps_hydrodynamic", chapter="reynolds", source=_SOURCE, thesis=0.4,
       tolerance=0.1, tolerance_kind="absolute",
       why="'ε ≤ 0.4 say' is a round figure: ±0.1",
       note="smallest ε (over Λ = 1, 5) at which the linearized load is 10 % off the full "
            "solution, self-acting bearing, L/D = 1; the attitude gap there is already 7-12°")
def _limit_hydrodynamic() -> float:
    return min(_group("hydrodynamic").values())


@claim("reynolds.valid_to_0p4_hydrodynamic", chapter="reynolds", source=_SOURCE,
       thesis="valid for ε ≤ 0.4 (load within 10 %), self-acting, L/D = 1",
       note="linearized ph load against the full Reynolds equation, Λ = 1 and 5")
def _valid_hydrodynamic():
    return _holds("hydrodynamic")


@claim("reynolds.valid_to_0p4_hybrid_ps5", chapter="reynolds", source=_SOURCE,
       thesis="valid for ε ≤ 0.4 (load within 10 %), hybrid P̄s = 5, L/D = 1",
       note="choked in the concentric state (part of the feed line unchokes at large ε in the full "
            "solution); Λ = 0, 1, 5")
def _valid_ps5():
    return _holds("P̄s = 5")


@claim("reynolds.valid_to_0p4_hybrid_ps2", chapter="reynolds", source=_SOURCE,
       thesis="valid for ε ≤ 0.4 (load within 10 %), hybrid P̄s = 2, L/D = 1", expect="differs",
       note="at P̄s = 2 the orifice is not choked and (2.3.17) linearizes its flow as well as the "
            "film; the load gap reaches 10 % near ε = 0.3 at Λ = 0 and 1")
def _valid_ps2():
    return _holds("P̄s = 2")
