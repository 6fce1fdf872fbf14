"""Appendix II, the 1969 paper: its base case and the open calibrations of parameters the OCR lost.

The paper's computations fix F₀ = 0.2, Ω/H² = 0.454, m' = 0.1 and I' = 0.1
(its nomenclature page, as far as the OCR keeps it).  Two parameters the OCR
lost are *calibrated openly*, never typed in: the rigid-support conical
inertia parameter from "approximately H = 0.6"
(:func:`calibrate_rigid_conical_parameter`) and the conical support of Fig. 4
from the four numbers of its narrative (:func:`calibrate_conical_fig4`).
The physics is :mod:`gbcore.theory.ausman`.

Examples
--------
>>> from gbcore.thesis.appendix2 import fig4_system
>>> # the paper's Fig. 4 system
>>> s = fig4_system(stiffness=1.0, damping=0.5, inertia_parameter=0.5)
>>> s.mode, s.load_parameter, s.mass_ratio
('conical', 0.2, 0.1)
"""
from __future__ import annotations

import functools
import math
from dataclasses import dataclass

import numpy as np

from ..theory.ausman import DEFAULT_H_RANGE, WhirlSystem, classify_zones, rigid_onset, whirl_zones
from ..theory.checks import check_number

# --------------------------------------------------------------------------- the paper's base case
#: loading parameter F₀ of the paper's computations (OCR "• = O2", read as F₀ = 0.2)
PAPER_LOAD_PARAMETER = 0.2
#: Ω/H² of the paper's computations (OCR "Si/H2 = 0.454")
PAPER_CYLINDRICAL_PARAMETER = 0.454
#: mass ratio m' = :math:`m_B/m_R` of the paper's computations (OCR "Wi1 = 0.1")
PAPER_MASS_RATIO = 0.1
#: inertia ratio I' = :math:`I_B/I_R` of the paper's computations (OCR "7:' = 0.1")
PAPER_INERTIA_RATIO = 0.1

#: the four numbers of the Fig. 4 narrative: lower onset, lower cessation, upper onset, upper cessation
FIG4_TARGETS = (0.53, 6.0, 3.7, 10.0)
#: the rigid-support conical onset of the paper ("approximately H = 0.6")
RIGID_CONICAL_ONSET = 0.6

#: H range scanned for Fig. 4 and the maps (the locus is formal below it: ε₀ → 1 as H → 0)


# --------------------------------------------------------------------------- calibrations (open)

@dataclass(frozen=True)
class Calibration:
    """Result of an open calibration of parameters the OCR lost; dimensionless.

    Attributes
    ----------
    parameters : dict
        Fitted values by name.
    data : dict
        The paper's numbers used, by name.
    fitted : dict
        The model's values of those numbers at the fitted parameters.
    n_data, n_parameters : int
    method : str
        What was done, in one line.

    Examples
    --------
    >>> c = calibrate_rigid_conical_parameter()
    >>> c.n_data, c.n_parameters, list(c.parameters)
    (1, 1, ['Y_over_H2'])
    >>> c.method
    'Brent root of rigid-support conical onset(Y/H²) − target'
    """

    parameters: dict
    data: dict
    fitted: dict
    n_data: int
    n_parameters: int
    method: str


@functools.lru_cache(maxsize=8)
def calibrate_rigid_conical_parameter(load_parameter: float = PAPER_LOAD_PARAMETER,
                                      target_onset: float = RIGID_CONICAL_ONSET,
                                      gyroscopic_ratio: float = 0.0) -> Calibration:
    """Y/H² such that the rigid-support conical onset is ``target_onset`` (paper: "approximately H = 0.6").

    Y/H² is illegible in the OCR ("YIN2 = ", blank).  One number (the rigid onset) fixes one
    parameter: Brent's method on log(Y/H²) over [10⁻³, 10] (the onset falls monotonically as the
    rotor inertia grows).  Deterministic; cached.  Dimensionless.

    Examples
    --------
    >>> c = calibrate_rigid_conical_parameter()            # the paper's "approximately H = 0.6"
    >>> round(c.parameters["Y_over_H2"], 4), round(c.fitted["rigid_onset"], 6)
    (0.0858, 0.6)
    >>> # a later rigid onset needs a lighter rotor
    >>> round(calibrate_rigid_conical_parameter(target_onset=0.8).parameters["Y_over_H2"], 4)
    0.0439
    """
    F0 = check_number("load_parameter (F0)", load_parameter, low=0.0, low_open=True)
    tgt = check_number("target_onset", target_onset, low=DEFAULT_H_RANGE[0], low_open=True,
                  high=DEFAULT_H_RANGE[1])

    def f(ly):
        o = rigid_onset(WhirlSystem("conical", F0, math.exp(ly), gyroscopic_ratio=gyroscopic_ratio))
        return (o if o is not None else DEFAULT_H_RANGE[1]) - tgt

    from scipy.optimize import brentq             # imported where used: the command line starts without scipy

    try:
        ly = brentq(f, math.log(1e-3), math.log(10.0), xtol=1e-12)
    except ValueError as exc:
        raise ValueError(f"no Y/H² in [1e-3, 10] gives a rigid conical onset at H = {tgt:g} "
                         f"for F0 = {F0:g}: {exc}") from exc
    y = math.exp(ly)
    onset = rigid_onset(WhirlSystem("conical", F0, y, gyroscopic_ratio=gyroscopic_ratio))
    return Calibration({"Y_over_H2": y}, {"rigid_onset": tgt}, {"rigid_onset": onset}, 1, 1,
                       "Brent root of rigid-support conical onset(Y/H²) − target")


def fig4_system(stiffness: float | None = None, damping: float | None = None,
                inertia_parameter: float | None = None, **changes) -> WhirlSystem:
    """The conical system of Fig. 4: F₀ = 0.2, I' = 0.1, calibrated Y/H², fitted τ', ν' by default.

    Any field can be overridden (e.g. ``mass_ratio=0.05`` for Fig. 7, ``gyroscopic_ratio`` for
    Fig. 8).  Dimensionless (paper groups).

    Examples
    --------
    >>> s = fig4_system()                                  # the calibrated τ', ν' and Y/H²
    >>> s.mode, round(s.stiffness, 4), round(s.damping, 4), round(s.inertia_parameter, 4)
    ('conical', 0.0225, 0.0027, 0.0858)
    >>> fig4_system(mass_ratio=0.05).mass_ratio             # the lighter bush of Fig. 7
    0.05
    """
    if stiffness is None or damping is None or inertia_parameter is None:
        cal = calibrate_conical_fig4()
        stiffness = cal.parameters["tau"] if stiffness is None else stiffness
        damping = cal.parameters["nu"] if damping is None else damping
        inertia_parameter = (cal.parameters["Y_over_H2"] if inertia_parameter is None
                             else inertia_parameter)
    s = WhirlSystem("conical", PAPER_LOAD_PARAMETER, inertia_parameter, PAPER_INERTIA_RATIO,
                    stiffness=stiffness, damping=damping)
    return s.with_(**changes) if changes else s


def _fig4_numbers(system: WhirlSystem, n: int = 240):
    """(lower onset, lower cessation, upper onset, upper cessation) of a system, NaN if missing."""
    lower, upper = classify_zones(whirl_zones(system, DEFAULT_H_RANGE, n))
    vals = []
    for z in (lower, upper):
        vals += [np.nan, np.nan] if z is None else [
            np.nan if z.onset is None else z.onset, np.nan if z.cessation is None else z.cessation]
    return np.array(vals)


@functools.lru_cache(maxsize=4)
def calibrate_conical_fig4(load_parameter: float = PAPER_LOAD_PARAMETER,
                           targets: tuple = FIG4_TARGETS,
                           rigid_target: float = RIGID_CONICAL_ONSET) -> Calibration:
    """Fit τ' and ν' of Fig. 4 to the four numbers of its narrative; Y/H² from the rigid onset.

    The OCR lost Y/H² and the example's τ' and ν'.  Step 1
    (:func:`calibrate_rigid_conical_parameter`): Y/H² from the rigid onset H = 0.6 (1 datum,
    1 parameter).  Step 2: τ', ν' by least squares (:func:`scipy.optimize.least_squares`) on the
    log-ratios of the lower onset 0.53, lower cessation 6.0, upper onset 3.7 and upper
    cessation 10.0 ("just above H = 10.0"); 4 data, 2 parameters, so two are predictions.  The
    start is the best point of a fixed 7 × 7 log grid (τ' 0.005-0.1, ν' 0.001-0.03):
    deterministic.  Cached.  Dimensionless.

    Returns
    -------
    Calibration with parameters ``Y_over_H2``, ``tau``, ``nu`` (paper units) and ``tau12``,
    ``nu12`` (the translatory equivalents 12τ', 12ν').

    Examples
    --------
    >>> c = calibrate_conical_fig4()
    >>> round(c.parameters["tau"], 4), round(c.parameters["nu"], 4)
    (0.0225, 0.0027)
    >>> # the four numbers of the narrative against the fitted model
    >>> [(c.data[k], round(c.fitted[k], 2)) for k in c.data]
    [(0.53, 0.53), (6.0, 5.91), (3.7, 3.81), (10.0, 10.35)]
    """
    F0 = check_number("load_parameter (F0)", load_parameter, low=0.0, low_open=True)
    tg = np.asarray(targets, dtype=float)
    if tg.shape != (4,) or np.any(tg <= 0):
        raise ValueError(f"targets must be four positive values of H; got {targets!r}")
    y = calibrate_rigid_conical_parameter(F0, rigid_target).parameters["Y_over_H2"]

    def resid(p):
        s = WhirlSystem("conical", F0, y, PAPER_INERTIA_RATIO, stiffness=math.exp(p[0]),
                        damping=math.exp(p[1]))
        v = _fig4_numbers(s)
        r = np.log(v / tg)
        return np.where(np.isfinite(r), r, 3.0)   # a missing zone end: a large, finite residual

    grid = [(math.log(t), math.log(v)) for t in np.geomspace(0.005, 0.1, 7)
            for v in np.geomspace(0.001, 0.03, 7)]
    costs = [float(np.sum(resid(p) ** 2)) for p in grid]
    p0 = np.array(grid[int(np.argmin(costs))])
    from scipy.optimize import least_squares

    sol = least_squares(resid, p0, diff_step=1e-3, x_scale=1.0, xtol=1e-10, ftol=1e-12)
    if not sol.success:
        raise ValueError(f"Fig. 4 calibration did not converge: {sol.message}")
    tau, nu = (float(math.exp(v)) for v in sol.x)
    got = _fig4_numbers(WhirlSystem("conical", F0, y, PAPER_INERTIA_RATIO, stiffness=tau, damping=nu))
    names = ("lower_onset", "lower_cessation", "upper_onset", "upper_cessation")
    return Calibration(
        {"Y_over_H2": y, "tau": tau, "nu": nu, "tau12": 12 * tau, "nu12": 12 * nu},
        dict(zip(names, map(float, tg))), dict(zip(names, map(float, got))), 4, 2,
        "least squares on log(H_model/H_paper) over (log τ', log ν'), Y/H² from the rigid onset")


def fig4_sensitivity(rel: float = 0.1, n: int = 240) -> list[dict]:
    """How the Fig. 4 numbers move when each calibrated or read parameter moves by ±``rel``.

    Rows for Y/H², τ', ν' (calibrated) and F₀ (read from a blurred OCR) each give the four
    H values at (1 − rel) and (1 + rel) times the parameter, others at their calibrated values,
    and the logarithmic sensitivity d ln H / d ln p by central difference.  Dimensionless.

    Examples
    --------
    >>> rows = fig4_sensitivity(rel=0.1, n=40)               # a coarse H scan is enough here
    >>> [r["parameter"] for r in rows]
    ['Y/H²', "τ'", "ν'", 'F0']
    >>> # the lower cessation is the number most sensitive to τ'
    >>> {k: round(v, 2) for k, v in rows[1]["dlnH_dlnp"].items()}
    {'lower_onset': 0.1, 'lower_cessation': 0.92, 'upper_onset': 0.39, 'upper_cessation': 0.03}
    """
    rel = check_number("rel", rel, low=0.0, low_open=True, high=0.5)
    cal = calibrate_conical_fig4()
    base = fig4_system()
    names = ("lower_onset", "lower_cessation", "upper_onset", "upper_cessation")
    rows = []
    for pname, field_name in (("Y/H²", "inertia_parameter"), ("τ'", "stiffness"),
                              ("ν'", "damping"), ("F0", "load_parameter")):
        v0 = getattr(base, field_name)
        lo = _fig4_numbers(base.with_(**{field_name: v0 * (1 - rel)}), n)
        hi = _fig4_numbers(base.with_(**{field_name: v0 * (1 + rel)}), n)
        sens = (np.log(hi) - np.log(lo)) / (math.log(1 + rel) - math.log(1 - rel))
        rows.append({"parameter": pname, "value": v0,
                     "minus": dict(zip(names, map(float, lo))), "plus": dict(zip(names, map(float, hi))),
                     "dlnH_dlnp": dict(zip(names, map(float, sens)))})
    del cal
    return rows
