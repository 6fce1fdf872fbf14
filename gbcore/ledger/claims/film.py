"""Ledger: the gas film (chapter 3, sections 3.3-3.4; Fig. 3.3.1's input ε0).

Each number is computed live from :mod:`gbcore.theory.film`.  Where the clean
reference theory and the thesis differ, the ledger carries both the reference
entry (``differs``, with the gap) and the entry of the documented model switch
that explains it (:data:`gbcore.theory.film.CHOKED_WITHOUT_SQRT_K`, hypothesis 1).
"""
from __future__ import annotations

from functools import lru_cache

import numpy as np

from ...theory import film
from ...thesis.cases import DESIGN_FEEDING_PARAMETER, DESIGN_LINE_FEED_FACTOR, design_groups
from ..registry import claim

#: the printout's λ grid for K̄p = 10 (Fig. 3.3.1), where ε0 = 0.136 ... 0.135 is fed in
_PRINTOUT_LAMBDA = np.round(np.arange(0.60, 1.0001, 0.05), 2)
#: compressibility numbers over which Fig. 3.3.2's load comparison is averaged
_LUND_LAMBDA = np.linspace(0.25, 5.0, 20)


def design(supply_pressure: float = 5.0, variant: film.ModelVariant = film.REFERENCE,
           line_feed_factor: float = DESIGN_LINE_FEED_FACTOR) -> film.FilmParameters:
    """The film of the design bearing (section 3.4) at a supply pressure ratio."""
    g = design_groups(line_feed_factor=line_feed_factor).with_(supply_pressure=supply_pressure,
                                                               feeding_parameter=DESIGN_FEEDING_PARAMETER)
    return g.film_parameters(variant)


@lru_cache(maxsize=None)
def hydrostatic(supply_pressure: float, variant_key: str = "reference") -> float:
    """Hydrostatic film stiffness of the design bearing (cached)."""
    return film.hydrostatic_stiffness(design(supply_pressure, film.VARIANTS[variant_key]))


@lru_cache(maxsize=None)
def printout_eccentricity(variant_key: str) -> tuple[float, float]:
    """(lowest, highest) ε0 at W̄ = 0.2, P̄s = 5 over Λ = 0.60 ... 1.00 (Fig. 3.3.1's input)."""
    eps = film.eccentricity_for_load(design(5.0, film.VARIANTS[variant_key]), _PRINTOUT_LAMBDA, 0.2).eccentricity
    return float(eps.min()), float(eps.max())


@lru_cache(maxsize=None)
def load_shortfall(supply_pressure: float, eps0: float, cause: str) -> float:
    """Mean fractional load shortfall 1 − W̄(thesis guess)/W̄(clean) over Λ = 0.25 ... 5 (Fig. 3.3.2).

    ``cause`` is ``"choked-without-sqrt-k"`` (hypothesis 1 against the reference,
    both with λ = 1.5) or ``"line-feed"`` (the reference with λ = 1.5 against
    the same without a line-feed correction, λ = 1).
    """
    if cause == "choked-without-sqrt-k":
        clean, guess = design(supply_pressure), design(supply_pressure, film.CHOKED_WITHOUT_SQRT_K)
    elif cause == "line-feed":
        clean, guess = design(supply_pressure, line_feed_factor=1.0), design(supply_pressure)
    else:
        raise ValueError(f"cause must be 'choked-without-sqrt-k' or 'line-feed'; got {cause!r}")
    w_clean = film.steady_state(clean, _LUND_LAMBDA, eps0).load
    w_guess = film.steady_state(guess, _LUND_LAMBDA, eps0).load
    return float(np.mean(1.0 - w_guess / w_clean))


_KP_WHY = "the thesis prints 1.43 (2 decimals)"

claim("film.hydrostatic_stiffness_ps5", chapter="film", source="section 3.4.3 ('corresponds to Kp = 1.43')",
      thesis=1.43, tolerance=0.005, tolerance_kind="absolute", why=_KP_WHY, expect="differs",
      note="clean theory (isentropic choked flow 0.6847 CD) gives a film about 12 % stiffer; "
           "hypothesis 1 (choked flow without √k) recovers 1.43")(lambda: hydrostatic(5.0))

claim("film.hydrostatic_stiffness_ps5.choked_without_sqrt_k", chapter="film",
      source="section 3.4.3 ('corresponds to Kp = 1.43')", thesis=1.43, tolerance=0.005,
      tolerance_kind="absolute", why=_KP_WHY,
      note="model switch choked_flow_without_sqrt_k (M* = 0.5787 CD): the thesis' number")(
    lambda: hydrostatic(5.0, "choked-without-sqrt-k"))

_EPS_WHY = ("printed to 3 decimals and, by section 3.3 ('new values of ε0 and Λ are fed in'), "
            "read off a plotted load curve: ±0.0015 (about 1 % of ε0)")

claim("film.printout_eps0", chapter="film", source="Fig. 3.3.1 (ECC RATIO 0.136 ... 0.135, Λ = 0.60-1.00)",
      thesis=[0.135, 0.136], tolerance=0.0015, tolerance_kind="absolute", why=_EPS_WHY, expect="differs",
      note="range of ε0 at W̄ = 0.2, P̄s = 5 over Λ = 0.6-1.0: the clean film is stiffer, so ε0 is "
           "about 0.013 smaller than the printout's input")(
    lambda: list(printout_eccentricity("reference")))

claim("film.printout_eps0.choked_without_sqrt_k", chapter="film",
      source="Fig. 3.3.1 (ECC RATIO 0.136 ... 0.135, Λ = 0.60-1.00)", thesis=[0.135, 0.136],
      tolerance=0.0015, tolerance_kind="absolute", why=_EPS_WHY,
      note="with hypothesis 1 the locus runs through the printout's ε0 to about 0.001")(
    lambda: list(printout_eccentricity("choked-without-sqrt-k")))

_LUND_WHY = "the thesis says 'about 10 per cent': ±3 per cent"
_LUND_SRC = "section 3.3, Fig. 3.3.2 ('consistently about 10 per cent below Lund's values')"

claim("film.below_lund.ps5_eps0.1.choked_without_sqrt_k", chapter="film", source=_LUND_SRC, thesis=0.10,
      tolerance=0.03, tolerance_kind="absolute", why=_LUND_WHY,
      note="mean load shortfall of hypothesis 1 against the clean theory (a stand-in for Lund's "
           "curves, which are not available) over Λ = 0.25-5; it ranges from 7 to 11 %")(
    lambda: load_shortfall(5.0, 0.1, "choked-without-sqrt-k"))

claim("film.below_lund.ps2_eps0.1.choked_without_sqrt_k", chapter="film", source=_LUND_SRC, thesis=0.10,
      tolerance=0.03, tolerance_kind="absolute", why=_LUND_WHY, expect="differs",
      note="at P̄s = 2 the orifice is not choked, so hypothesis 1 changes nothing: it cannot explain "
           "the shortfall there")(lambda: load_shortfall(2.0, 0.1, "choked-without-sqrt-k"))

claim("film.below_lund.ps2_eps0.1.line_feed", chapter="film", source=_LUND_SRC, thesis=0.10,
      tolerance=0.03, tolerance_kind="absolute", why=_LUND_WHY,
      note="if Lund's curves had no line-feed correction (λ = 1) and the thesis used λ = 1.5: mean "
           "shortfall 13 %, but falling from 21 % to 7 % over Λ = 0.25-5 (not 'consistently'); a guess")(
    lambda: load_shortfall(2.0, 0.1, "line-feed"))

claim("film.below_lund.ps2_eps0.5.line_feed", chapter="film", source=_LUND_SRC, thesis=0.10,
      tolerance=0.03, tolerance_kind="absolute", why=_LUND_WHY, expect="differs",
      note="the same guess at ε0 = 0.5: mean shortfall 13.4 %, just outside 'about 10 per cent'")(
    lambda: load_shortfall(2.0, 0.5, "line-feed"))


def _linearity(variant_key: str) -> tuple[str, bool]:
    """'Fairly linear above P̄s ≈ 5, falling progressively faster below' (section 3.4.1)."""
    ps_hi = np.linspace(5.0, 10.0, 11)
    k_hi = np.array([hydrostatic(float(p), variant_key) for p in ps_hi])
    chord = k_hi[0] + (k_hi[-1] - k_hi[0]) * (ps_hi - 5.0) / 5.0
    dev = float(np.max(np.abs(k_hi - chord) / k_hi))
    ps_lo = np.array([2.0, 2.5, 3.0, 3.5, 4.0, 4.5, 5.0])
    k_lo = np.array([hydrostatic(float(p), variant_key) for p in ps_lo])
    slopes = np.diff(k_lo) / np.diff(ps_lo)
    slope_hi = (k_hi[-1] - k_hi[0]) / 5.0
    steeper = bool(np.all(np.diff(slopes) < 0.0)) and slopes[0] > 1.5 * slope_hi
    holds = dev < 0.03 and steeper
    text = (f"5-10: within {100 * dev:.1f} % of a straight line (slope {slope_hi:.3f}); "
            f"2-5: slope rises from {slopes[-1]:.3f} to {slopes[0]:.3f} as P̄s falls")
    return text, holds


claim("film.hydrostatic_stiffness_linear_above_ps5", chapter="film", source="section 3.4.1",
      thesis="hydrostatic stiffness fairly linear in P̄s above about 5; below, it falls progressively "
             "faster as P̄s is reduced",
      why="'fairly linear' read as within 3 % of the 5-10 chord; 'progressively faster' as a slope that "
          "rises monotonically as P̄s falls from 5 to 2 and ends above 1.5 times the 5-10 slope",
      note="clean theory, design bearing (Λs = 1, λ = 1.5, CD = 1), Λ = 0, ε0 → 0")(
    lambda: _linearity("reference"))
