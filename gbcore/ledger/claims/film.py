"""Ledger: the gas film (chapter 3, sections 3.3-3.4; Fig. 3.3.1's input ε₀).

Each number is computed live from :mod:`gbcore.theory.film` for each model: the clean
theory, and the reconstructed thesis program (:mod:`gbcore.thesis.program`: choked flow
without √k, P1, and coefficients at ε₀ → 0, P2).  The hydrostatic stiffness 1.43 and
the printout's ε₀ are the evidence P1 was built on: the program's verdicts on them are
marked in-sample.  Lund's 1967 curves (Figs 3.3.2-3.3.3) are not in the thesis: the
clean theory, which is Lund's theory as the book rebuilds it, stands in for them.

Examples
--------
>>> from gbcore.ledger.registry import entry
>>> e = entry("film.below_lund")
>>> e.thesis, e.book, e.status
(0.1, 0.0, 'differs')
"""
from __future__ import annotations

from functools import lru_cache

import numpy as np

from ...theory import film
from ...thesis import program
from ...thesis.cases import DESIGN_FEEDING_PARAMETER, DESIGN_LINE_FEED_FACTOR, design_groups
from ..registry import Judge, declare, row

#: the printout's λ grid for K̄p = 10 (Fig. 3.3.1), where ε₀ = 0.136 ... 0.135 is fed in
_PRINTOUT_LAMBDA = np.round(np.arange(0.60, 1.0001, 0.05), 2)
#: compressibility numbers over which Fig. 3.3.2's load comparison is made
_LUND_LAMBDA = np.linspace(0.25, 5.0, 20)
#: the three curves of Fig. 3.3.2 (and 3.3.3): (P̄s, ε₀)
LUND_CURVES = ((2.0, 0.1), (2.0, 0.5), (5.0, 0.1))


def design(supply_pressure: float = 5.0, film_model: film.FilmModel = film.REFERENCE,
           line_feed_factor: float = DESIGN_LINE_FEED_FACTOR, increments: int = 10) -> film.FilmParameters:
    """The film of the design bearing (section 3.4) at a supply pressure ratio.

    Examples
    --------
    >>> p = design()
    >>> p.supply_pressure, p.feeding_parameter, p.line_feed_factor, p.film_model.name
    (5.0, 1.0, 1.5, 'reference')
    >>> design(2.0, film.CHOKED_WITHOUT_SQRT_K).film_model.name
    'choked M* without √k (H1)'
    """
    g = design_groups(line_feed_factor=line_feed_factor).with_(supply_pressure=supply_pressure,
                                                               feeding_parameter=DESIGN_FEEDING_PARAMETER)
    return g.film_parameters(film_model, increments)


@lru_cache(maxsize=None)
def hydrostatic(supply_pressure: float, film_model: str = "reference") -> float:
    """Hydrostatic film stiffness of the design bearing (cached); ``film_model`` a key of :data:`gbcore.theory.film.FILM_MODELS`.

    Examples
    --------
    At P̄s = 5 the clean theory's film is stiffer than the thesis' 1.43, which the printout's film model gives:

    >>> round(hydrostatic(5.0), 3), round(hydrostatic(5.0, "printout"), 3)
    (1.601, 1.428)
    """
    return film.hydrostatic_stiffness(design(supply_pressure, film.FILM_MODELS[film_model]))


@lru_cache(maxsize=None)
def printout_eccentricity(film_model: str) -> tuple[float, float]:
    """(lowest, highest) ε₀ at W̄ = 0.2, P̄s = 5 over Λ = 0.60 ... 1.00 (Fig. 3.3.1's input).

    Examples
    --------
    The printout fed in ε₀ = 0.135-0.136; the clean film, stiffer, carries the load nearer the centre:

    >>> [round(e, 4) for e in printout_eccentricity("reference")]
    [0.1219, 0.1229]
    >>> [round(e, 4) for e in printout_eccentricity("printout")]
    [0.1357, 0.1372]
    """
    eps = film.eccentricity_for_load(design(5.0, film.FILM_MODELS[film_model]), _PRINTOUT_LAMBDA, 0.2).eccentricity
    return float(eps.min()), float(eps.max())


def _key(model: str) -> str:
    return {"reference": "reference", "thesis program": "printout"}[model]


@lru_cache(maxsize=None)
def load_shortfall(supply_pressure: float, eps0: float, cause: str) -> float:
    """Mean fractional load shortfall 1 − W̄(thesis guess)/W̄(clean) over Λ = 0.25 ... 5 (Fig. 3.3.2).

    ``cause`` is ``"choked-without-sqrt-k"`` (hypothesis P1 against the reference, both with
    λ = 1.5) or ``"line-feed"`` (the reference with λ = 1.5 against the same without a
    line-feed correction, λ = 1).

    Examples
    --------
    Choked flow without √k at P̄s = 5, and the line-feed correction at P̄s = 2, both at ε₀ = 0.1:

    >>> round(load_shortfall(5.0, 0.1, "choked-without-sqrt-k"), 3), round(load_shortfall(2.0, 0.1, "line-feed"), 3)
    (0.087, 0.126)
    """
    return float(np.mean(shortfall_curve(supply_pressure, eps0, cause)))


@lru_cache(maxsize=None)
def shortfall_curve(supply_pressure: float, eps0: float, cause: str) -> np.ndarray:
    """1 − W̄(guess)/W̄(Lund's stand-in) at each Λ of Fig. 3.3.2's comparison.

    Examples
    --------
    Without the line-feed correction the load at P̄s = 2, ε₀ = 0.1 falls short by 21 % at Λ = 0.25, but
    only 7 % at Λ = 5:

    >>> s = shortfall_curve(2.0, 0.1, "line-feed")
    >>> len(s), s[[0, -1]].round(3)
    (20, array([0.208, 0.07 ]))
    >>> shortfall_curve(2.0, 0.1, "lund")
    Traceback (most recent call last):
        ...
    ValueError: cause must be 'choked-without-sqrt-k', 'thesis program', 'reference' or 'line-feed'; got 'lund'
    """
    if cause == "choked-without-sqrt-k":
        clean, guess = design(supply_pressure), design(supply_pressure, film.CHOKED_WITHOUT_SQRT_K)
    elif cause == "thesis program":
        clean, guess = design(supply_pressure), design(supply_pressure, program.PROGRAM)
    elif cause == "reference":
        clean = guess = design(supply_pressure)
    elif cause == "line-feed":
        clean, guess = design(supply_pressure, line_feed_factor=1.0), design(supply_pressure)
    else:
        raise ValueError(f"cause must be 'choked-without-sqrt-k', 'thesis program', 'reference' or 'line-feed'; "
                         f"got {cause!r}")
    w_clean = film.steady_state(clean, _LUND_LAMBDA, eps0).load
    w_guess = film.steady_state(guess, _LUND_LAMBDA, eps0).load
    return 1.0 - w_guess / w_clean


# --------------------------------------------------------------------------- section 3.4.3: K̄ = 1.43

_KP_WHY = "the thesis prints 1.43 (2 decimals)"
_P1_IN = ("the evidence P1 was built on: choked flow without √k gives the thesis' 1.43 (the clean value is "
          "1.60); not a test")


# --------------------------------------------------------------------------- Fig. 3.3.1: ε0 fed in

_EPS_WHY = ("printed to 3 decimals and, by section 3.3 ('new values of ε0 and Λ are fed in'), "
            "read off a plotted load curve: ±0.0015 (about 1 % of ε0)")


def _eps_kp4(model: str) -> list:
    eps = film.eccentricity_for_load(design(5.0, film.FILM_MODELS[_key(model)]), np.array([1.1, 1.2]), 0.2).eccentricity
    return [float(e) for e in eps]


# --------------------------------------------------------------------------- Fig. 3.3.2: Lund's loads


def _lund_shortfall(model: str) -> float:
    """The load shortfall farthest from 10 % over Fig. 3.3.2's three curves and Λ = 0.25-5."""
    cause = "reference" if model == "reference" else "thesis program"
    s = np.concatenate([shortfall_curve(ps, e, cause) for ps, e in LUND_CURVES])
    return float(s[np.argmax(np.abs(s - 0.10))])


def _axial_steps(model: str) -> tuple[str, bool]:
    """Largest change of the steady load from m = 10 to m = 100 axial steps, Fig. 3.3.2's conditions."""
    v = program.film_model_of(model)
    gaps = []
    for ps, e in LUND_CURVES:
        w10 = film.steady_state(design(ps, v, increments=10), _LUND_LAMBDA, e).load
        w100 = film.steady_state(design(ps, v, increments=100), _LUND_LAMBDA, e).load
        gaps.append(float(np.max(np.abs(w10 / w100 - 1.0))))
    worst = max(gaps)
    return (f"largest load change {100 * worst:.2f} % (P̄s = 2, ε0 = 0.1: {100 * gaps[0]:.2f} %; "
            f"P̄s = 2, ε0 = 0.5: {100 * gaps[1]:.2f} %; P̄s = 5, ε0 = 0.1: {100 * gaps[2]:.2f} %)", worst < 0.01)


# --------------------------------------------------------------------------- section 3.4.1: hydrostatic stiffness

def _linearity(model: str) -> tuple[str, bool]:
    """'Fairly linear above P̄s ≈ 5, falling progressively faster below' (section 3.4.1)."""
    key = _key(model)
    ps_hi = np.linspace(5.0, 10.0, 11)
    k_hi = np.array([hydrostatic(float(p), key) for p in ps_hi])
    chord = k_hi[0] + (k_hi[-1] - k_hi[0]) * (ps_hi - 5.0) / 5.0
    dev = float(np.max(np.abs(k_hi - chord) / k_hi))
    ps_lo = np.array([2.0, 2.5, 3.0, 3.5, 4.0, 4.5, 5.0])
    k_lo = np.array([hydrostatic(float(p), key) for p in ps_lo])
    slopes = np.diff(k_lo) / np.diff(ps_lo)
    slope_hi = (k_hi[-1] - k_hi[0]) / 5.0
    steeper = bool(np.all(np.diff(slopes) < 0.0)) and slopes[0] > 1.5 * slope_hi
    holds = dev < 0.03 and steeper
    text = (f"5-10: within {100 * dev:.1f} % of a straight line (slope {slope_hi:.3f}); "
            f"2-5: slope rises from {slopes[-1]:.3f} to {slopes[0]:.3f} as P̄s falls")
    return text, holds


def _closing(model: str) -> tuple[str, bool]:
    """Spread of ε₀ at W̄ = 0.2 across the hydrodynamic bearing and P̄s = 2, 5, 10 against Λ (Fig. 3.4.1)."""
    v = program.film_model_of(model)
    lam = np.linspace(0.3, 10.0, 40)
    curves = [film.eccentricity_for_load(design_groups(1.0).film_parameters(v), lam, 0.2).eccentricity]
    curves += [film.eccentricity_for_load(design(ps, v), lam, 0.2).eccentricity for ps in (2.0, 5.0, 10.0)]
    spread = np.max(curves, axis=0) - np.min(curves, axis=0)
    holds = bool(np.all(np.diff(spread) < 0.0)) and spread[-1] < spread[0] / 3.0
    return (f"spread of ε0 across the four curves falls from {spread[0]:.3f} at Λ = 0.3 to {spread[-1]:.3f} "
            f"at Λ = 10{' without a rise' if np.all(np.diff(spread) < 0) else ', not monotonically'}", holds)


def _frequency_dependence(model: str) -> tuple[str, bool]:
    """Change of the direct coefficients over 0 ≤ γ ≤ 2 at P̄s = 2, ε₀ = 0.2, Λ = 5 and 10 (Fig. 3.4.5)."""
    p = design(2.0, program.film_model_of(model))
    g = np.linspace(0.0, 2.0, 41)
    parts, worst = [], np.inf
    for lam in (5.0, 10.0):
        K, C = film.dynamic_coefficients(p, lam, 0.2, g)
        ch = {}
        for name, arr in (("Kxx", K[:, 0, 0]), ("Kyy", K[:, 1, 1]), ("Cxx", C[:, 0, 0]), ("Cyy", C[:, 1, 1])):
            ch[name] = float((arr.max() - arr.min()) / np.max(np.abs(arr)))
        worst = min(worst, min(ch.values()))
        parts.append(f"Λ = {lam:g}: " + ", ".join(f"{k} {100 * v:.0f} %" for k, v in ch.items()))
    return "; ".join(parts), worst > 0.10


def _nti(model) -> tuple[str, None]:
    return ("the NTI curves are not available", None)


declare((
    row("film.hydrostatic_stiffness_ps5", lambda model: hydrostatic(5.0, _key(model)), source="section 3.4.3",
        quote="it may be unacceptable to have K̄p value which is below the hydrostatic film stiffness. In the "
              "example cited this corresponds to K̄p = 1.43",
        thesis=1.43, tolerance=0.005, tolerance_kind="absolute", why=_KP_WHY, expect="differs",
        note="the clean theory (isentropic choked flow 0.6847 CD) gives a film about 12 % stiffer",
        models={"thesis program": Judge("agrees", _P1_IN, "in")},
        replaces=("film.hydrostatic_stiffness_ps5.choked_without_sqrt_k",)),
    row("film.printout_eps0", lambda model: list(printout_eccentricity(_key(model))),
        source="Fig. 3.3.1 (ECC RATIO, Λ = 0.60-1.00, K̄p = 10)", quote="ECC RATIO 0.136 ... 0.135",
        thesis=[0.135, 0.136], tolerance=0.0015, tolerance_kind="absolute", why=_EPS_WHY, expect="differs",
        note="range of ε0 at W̄ = 0.2, P̄s = 5 over Λ = 0.6-1.0: the clean film is stiffer, so ε0 is about 0.013 "
             "smaller than the printout's input",
        models={"thesis program": Judge("agrees", "part of P1's evidence: with choked flow without √k the locus "
                                                  "runs through the printout's ε0 to about 0.001; not a test", "in")},
        replaces=("film.printout_eps0.choked_without_sqrt_k",)),
    row("film.printout_eps0_kp4", _eps_kp4, source="Fig. 3.3.1 (ECC RATIO, Λ = 1.10-1.20, K̄p = 4)",
        quote="ECC RATIO ... 1.10 0.134 ... 1.20 0.134", thesis=[0.134, 0.134], within=True, tolerance=0.0015,
        tolerance_kind="absolute",
        why=_EPS_WHY + "; only the two values the K̄p = 10 block does not print (at "
                       "Λ = 0.90-1.00 the K̄p = 4 block repeats it: ε0 does not depend on the support)",
        expect="differs",
        note="ε0 at W̄ = 0.2, P̄s = 5 at Λ = 1.1 and 1.2: the clean film is stiffer, ε0 about 0.013 below the "
             "printout's",
        models={"thesis program": Judge("agrees", "part of P1's evidence (the printout's ε0 column): with choked flow "
                                                  "without √k the locus runs through it; not a test", "in")}),
    row("film.below_lund", _lund_shortfall, source="section 3.3, Fig. 3.3.2",
        quote="The load is seen to be consistently about 10 per cent below Lund's values. A careful scrutiny of the "
              "analysis and programme was made, but the discrepancy could not be accounted for.",
        thesis=0.10, tolerance=0.03, tolerance_kind="absolute",
        why="'consistently about 10 per cent' read strictly: every point of the three curves (P̄s = 2 at ε0 = 0.1 "
            "and 0.5, P̄s = 5 at 0.1; Λ = 0.25-5) within 7-13 %; the book value is the shortfall farthest from 10 %",
        expect="differs",
        note="Lund's curves are not in the thesis; the clean theory is Lund's theory rebuilt and stands in for "
             "them, so it has no shortfall by construction",
        models={"thesis program": Judge(
            "differs", "choked flow without √k lowers the load by 7-11 % at P̄s = 5 (mean 10 %), as the thesis "
                       "found, but changes nothing at P̄s = 2, where the orifice is not choked: it explains one curve "
                       "of three. A line-feed difference (Lund without the correction, λ = 1) would give P̄s = 2 a "
                       "mean 13 % shortfall, falling from 21 % to 7 % over Λ (not 'consistently')")},
        replaces=("film.below_lund.ps5_eps0.1.choked_without_sqrt_k",
                  "film.below_lund.ps2_eps0.1.choked_without_sqrt_k", "film.below_lund.ps2_eps0.1.line_feed",
                  "film.below_lund.ps2_eps0.5.line_feed")),
    row("film.axial_steps_10_to_100", _axial_steps, kind="method", source="section 3.3",
        quote="The division of bearing length in the numerical computation was increased from 10 to 100 with no "
              "significant effect.",
        thesis="going from 10 to 100 axial steps has no significant effect on the load",
        why="'no significant effect' read as a load change below 1 % (a tenth of the 10 % gap it was looking for), "
            "at the three conditions of Fig. 3.3.2, Λ = 0.25-5",
        note="the trapezoidal G-function march converges fast: m = 10 is within 0.2 % of m = 100",
        models={"thesis program": Judge("agrees", "the same with the program's film (P1, P2 do not change the "
                                                  "convergence)")}),
    row("film.hydrostatic_stiffness_linear_above_ps5", _linearity, source="section 3.4.1, Fig. 3.4.1",
        quote="At Λ = 0, the hydrostatic stiffness is found to be fairly linear with P̄s above a value of about 5, "
              "but below this the stiffness falls progressively faster as P̄s is reduced.",
        thesis="the hydrostatic stiffness is fairly linear in P̄s above about 5, and below it falls "
               "progressively faster as P̄s is reduced",
        why="'fairly linear' read as within 3 % of the 5-10 chord; 'progressively faster' as a slope that "
            "rises monotonically as P̄s falls from 5 to 2 and ends above 1.5 times the 5-10 slope",
        note="clean theory, design bearing (Λs = 1, λ = 1.5, CD = 1), Λ = 0, ε0 → 0",
        models={"thesis program": Judge(
            "differs", "out of sample: choked flow without √k passes 15 % less air than the largest unchoked flow, "
                       "so the film softens where the orifice chokes (P̄s ≈ 4.2) and the stiffness dips between "
                       "P̄s = 4 and 4.5 instead of falling progressively; a curve drawn through P̄s = 2, 5 and 10 "
                       "alone would not show it")}),
    row("film.eps0_curves_close_together", _closing, source="section 3.4.1, Fig. 3.4.1",
        quote="As Λ increases the hydrodynamic effects begin to assert themselves, which is apparent from the "
              "closing together of the ε0 curves.",
        thesis="the ε0 curves of the hydrodynamic bearing and of P̄s = 2, 5 and 10 close together as Λ rises",
        why="'closing together' read as a spread (largest minus smallest ε0 at W̄ = 0.2) that falls at every step "
            "from Λ = 0.3 to 10 and ends below a third of its start",
        note="the steady locus of the design bearing at W̄ = 0.2",
        models={"thesis program": Judge("agrees", "the same with choked flow without √k (the coefficient change "
                                                  "P2 leaves the steady locus alone)")}),
    row("film.frequency_dependence_fig345", _frequency_dependence, source="section 3.4.2, Fig. 3.4.5",
        quote="The frequency dependence of the dynamic coefficients is demonstrated in Fig. 3.4.5 for the case "
              "P̄s = 2 and ε0 = 0.2 at Λ = 5 and 10.",
        thesis="the film coefficients depend on the whirl frequency (P̄s = 2, ε0 = 0.2, Λ = 5 and 10)",
        why="'frequency dependence' read as every direct coefficient (K̄xx, K̄yy, C̄xx, C̄yy) changing by more "
            "than 10 % of its largest value over 0 ≤ γ ≤ 2 at both Λ",
        note="the squeeze term 2γΛ makes the film strongly frequency dependent at these Λ",
        models={"thesis program": Judge("agrees", "with the coefficients at ε0 → 0 as well")}),
    row("film.nti_design_manual", _nti, source="section 3.4.2",
        quote="agreement between the direct stiffness and damping coefficients was generally to within 10 percent "
              "over the range of Λ from 0 to 5. However, major discrepancies were found to exist between the cross "
              "stiffness and damping coefficients, which could not be accounted for",
        thesis="against the 1969 NTI design manual (γ = 1, ε0 = 0.1, L/D = 1, self-acting) the direct "
               "coefficients agree within 10 % and the cross coefficients are discrepant",
        expect="not checkable", note="the manual's curves are not in the thesis, so neither half can be checked",
        models={"thesis program": Judge("not checkable", "the manual's curves are not in the thesis")}),
), chapter="film", kind="prediction")
