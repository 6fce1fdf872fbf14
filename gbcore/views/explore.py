"""What the book's interactive explorers show, computed from gbcore (no plotting, no widgets).

Each explorer of :mod:`gbcore.views.widgets` is three layers:

1. a *view* function here, ``<name>_view(**parameters)``, which computes
   everything the explorer shows from gbcore and returns a frozen dataclass
   (curves to draw, the key numbers, and ``message``: why a setting has no
   solution, or ``""``);
2. a plain plotting function in :mod:`gbcore.views.plotting` that draws a view
   (called on its own in each chapter notebook, so the figure is always drawn
   and its numbers checked by the book's checks without a kernel);
3. the widget, which maps its sliders to the parameters of the view function.

Every view has ``key_numbers()`` (ordered ``label -> formatted value``) and
``summary()``, the same numbers as fixed-format lines ``label: value`` that
the widget prints and the tests read back.  The numbers come from the gbcore
functions named in each docstring; nothing here is new physics.

Unit systems: the gas-film and stability views are dimensionless (thesis
groups, as :mod:`gbcore.theory.film` and :mod:`gbcore.theory.stability`); the O-ring view
is in inch-lbf-s (as :mod:`gbcore.thesis.oring_tests`); the rig view takes psig and
returns rpm and Hz (as :mod:`gbcore.thesis.rig`); the Appendix II view uses the
paper's groups (as :mod:`gbcore.theory.ausman`).

Examples
--------
>>> from gbcore.views.explore import film_view
>>> v = film_view(supply_pressure=5.0, eccentricity=0.1, compressibility=1.0)
>>> v.eccentricity, v.compressibility, type(v.params).__name__
(0.1, 1.0, 'FilmParameters')
"""
from __future__ import annotations

import math
from dataclasses import dataclass, field
from functools import lru_cache

import numpy as np

from ..theory import ausman as _ausman
from ..thesis import maps as _ds
from ..theory import film as _film
from ..model import supports as _supports
from ..thesis import oring_tests as _orings
from ..theory import stability as _st
from ..model.analysis import analyse
from ..theory.checks import check_number
from ..thesis.cases import (DESIGN_AXIAL_INCREMENTS, DESIGN_FEEDING_PARAMETER, DESIGN_MASS_RATIO, DESIGN_ROTOR_MASS,
                            design_groups)
from ..thesis import appendix2 as _appendix2

__all__ = ["FilmView", "film_view", "StabilityView", "stability_view", "ORingTestView", "oring_test_view",
           "ZonesView", "zones_view", "RigView", "rig_view", "parse_summary"]


def _fmt(x, spec: str, none: str = "none") -> str:
    """``format(x, spec)``, with ``none`` for None/NaN and no "-0.0000"."""
    if x is None or (isinstance(x, float) and math.isnan(x)):
        return none
    v = float(x)
    out = format(v, spec)
    if out.lstrip("-").strip("0.") == "" and out.startswith("-"):
        out = out[1:]
    return out


class _View:
    """Shared behaviour of the views: the fixed-format summary."""

    def key_numbers(self) -> dict:  # pragma: no cover - every view overrides it
        raise NotImplementedError

    def summary(self) -> str:
        """The key numbers as ``label: value`` lines (what the widget prints, what the tests parse)."""
        return "\n".join(f"{k}: {v}" for k, v in self.key_numbers().items())


def parse_summary(text: str) -> dict:
    """Inverse of ``summary()``: ``{label: value text}`` (for tests and the browser checks).

    Examples
    --------
    >>> parse_summary("Kxx at Λ = 1.00, γ = 1: 1.7111")
    {'Kxx at Λ = 1.00, γ = 1': '1.7111'}
    >>> numbers = parse_summary(film_view(compressibility=1.0).summary())
    >>> numbers["load W at Λ = 1.00"], len(numbers)
    ('0.1634', 11)
    """
    out = {}
    for line in text.strip().splitlines():
        if ": " in line:
            k, v = line.split(": ", 1)
            out[k.strip()] = v.strip()
    return out


def _check_range(name: str, value, lo: float, hi: float, lo_open: bool = False) -> float:
    """An explorer control: a number in [lo, hi] ((lo, hi] with ``lo_open``), by :func:`gbcore.theory.checks.check_number`."""
    return check_number(name, value, low=lo, high=hi, low_open=lo_open)


# =========================================================================== chapter 3a: the gas film

@dataclass(frozen=True)
class FilmView(_View):
    """The gas-film coefficients of one bearing against Λ (γ = 1) and against γ (at Λ = ``compressibility``).

    Dimensionless (thesis groups, see :mod:`gbcore.theory.film`).  ``stiffness_*`` and
    ``damping_*`` have shape (n, 2, 2); the point values are at
    (``compressibility``, γ = 1).

    Examples
    --------
    >>> v = film_view(supply_pressure=5.0, eccentricity=0.1, compressibility=1.0)
    >>> v.stiffness_lambda.shape, v.damping_gamma.shape
    ((51, 2, 2), (41, 2, 2))
    >>> v.key_numbers()["Kxx at Λ = 1.00, γ = 1"], v.message
    ('1.7111', '')
    """

    params: _film.FilmParameters
    eccentricity: float
    compressibility: float
    lambda_grid: np.ndarray = field(repr=False)
    stiffness_lambda: np.ndarray = field(repr=False)
    damping_lambda: np.ndarray = field(repr=False)
    gamma_grid: np.ndarray = field(repr=False)
    stiffness_gamma: np.ndarray = field(repr=False)
    damping_gamma: np.ndarray = field(repr=False)
    stiffness_point: np.ndarray = field(repr=False)
    damping_point: np.ndarray = field(repr=False)
    load: float
    attitude_deg: float
    hydrostatic_stiffness: float | None
    message: str = ""

    def key_numbers(self) -> dict:
        lam = _fmt(self.compressibility, ".2f")
        out = {f"load W at Λ = {lam}": _fmt(self.load, ".4f"),
               f"attitude angle φ0 (deg) at Λ = {lam}": _fmt(self.attitude_deg, ".2f")}
        for (i, j), lab in (((0, 0), "xx"), ((0, 1), "xy"), ((1, 0), "yx"), ((1, 1), "yy")):
            out[f"K{lab} at Λ = {lam}, γ = 1"] = _fmt(self.stiffness_point[i, j], ".4f")
        for (i, j), lab in (((0, 0), "xx"), ((0, 1), "xy"), ((1, 0), "yx"), ((1, 1), "yy")):
            out[f"C{lab} at Λ = {lam}, γ = 1"] = _fmt(self.damping_point[i, j], ".4f")
        out["hydrostatic stiffness K(Λ = 0, ε0 → 0)"] = _fmt(self.hydrostatic_stiffness, ".4f",
                                                             none="none (self-acting)")
        return out


def design_bearing_film(supply_pressure: float = 5.0, length_to_diameter: float = 1.0,
                    feeding_parameter: float = DESIGN_FEEDING_PARAMETER) -> _film.FilmParameters:
    """The design bearing of section 3.4 (orifice, λ = 1.5, :math:`C_D` = 1, m = 10) with three of its groups changed.

    Examples
    --------
    >>> p = design_bearing_film(supply_pressure=2.0)
    >>> p.supply_pressure, p.length_to_diameter, p.feed, p.line_feed_factor, p.increments
    (2.0, 1.0, 'orifice', 1.5, 10)
    """
    g = design_groups().with_(supply_pressure=supply_pressure, length_to_diameter=length_to_diameter,
                              feeding_parameter=feeding_parameter)
    return g.film_parameters(increments=DESIGN_AXIAL_INCREMENTS)


def film_view(supply_pressure: float = 5.0, length_to_diameter: float = 1.0,
              feeding_parameter: float = DESIGN_FEEDING_PARAMETER, eccentricity: float = 0.1,
              compressibility: float = 1.0, lambda_max: float = 5.0, gamma_max: float = 2.0) -> FilmView:
    """Coefficients K̄, C̄ of the design bearing's film (Figs 3.4.2-3.4.5) at the given groups.

    All parameters are dimensionless.

    Parameters
    ----------
    supply_pressure : float
        P̄s = :math:`p_s/p_a` (1 = self-acting, up to 20).
    length_to_diameter : float
        L/D, in [0.25, 4].
    feeding_parameter : float
        :math:`Λ_s`, in [0, 20].
    eccentricity : float
        ε₀, in (0, 0.9] (the linearized theory's coefficients at the steady eccentricity).
    compressibility : float
        Λ of the frequency sweep and of the printed point values, in (0, 50].

    Notes
    -----
    Every number is :func:`gbcore.theory.film.dynamic_coefficients`,
    :func:`gbcore.theory.film.steady_state` and :func:`gbcore.theory.film.hydrostatic_stiffness`.

    Examples
    --------
    The design bearing at ε₀ = 0.1 and Λ = 1, and the self-acting bearing (no hydrostatic stiffness):

    >>> v = film_view(supply_pressure=5.0, eccentricity=0.1, compressibility=1.0)
    >>> round(v.load, 4), round(v.attitude_deg, 2)
    (0.1634, 3.9)
    >>> film_view(supply_pressure=1.0).key_numbers()["hydrostatic stiffness K(Λ = 0, ε0 → 0)"]
    'none (self-acting)'
    >>> film_view(eccentricity=0.95)
    Traceback (most recent call last):
    ...
    ValueError: eccentricity ε0 must be a number in (0, 0.9]; got 0.95
    """
    ps = _check_range("supply_pressure P̄s", supply_pressure, 1.0, 20.0)
    ld = _check_range("length_to_diameter L/D", length_to_diameter, 0.25, 4.0)
    fp = _check_range("feeding_parameter Λs", feeding_parameter, 0.0, 20.0)
    eps = _check_range("eccentricity ε0", eccentricity, 0.0, 0.9, lo_open=True)
    lam = _check_range("compressibility Λ", compressibility, 0.0, 50.0, lo_open=True)
    p = design_bearing_film(ps, ld, fp)
    lam_grid = np.linspace(0.0, float(lambda_max), 51)
    k_l, c_l = _film.dynamic_coefficients(p, lam_grid, eps, 1.0)
    gam_grid = np.linspace(0.0, float(gamma_max), 41)
    k_g, c_g = _film.dynamic_coefficients(p, lam, eps, gam_grid)
    k_p, c_p = _film.dynamic_coefficients(p, lam, eps, 1.0)
    s = _film.steady_state(p, lam, eps)
    hs = None if p.hydrodynamic else _film.hydrostatic_stiffness(p)
    return FilmView(p, eps, lam, lam_grid, k_l, c_l, gam_grid, k_g, c_g, np.asarray(k_p), np.asarray(c_p),
                    float(s.load), float(s.attitude_deg), hs)


# =========================================================================== chapter 3b: stability map

@lru_cache(maxsize=64)
def _boundaries(supply_pressure: float, support_damping: float, mass_ratio: float, rotor_mass: float):
    if rotor_mass == DESIGN_ROTOR_MASS:
        return _ds.boundaries(supply_pressure, support_damping, mass_ratio)
    return _st.trace_boundaries(_ds.loaded_film(supply_pressure), rotor_mass, mass_ratio, support_damping,
                                _ds.KP_RANGE, _ds.lambda_window(supply_pressure), _ds.GAMMA_RANGE,
                                grid=_ds.impedance_grid(supply_pressure))


@lru_cache(maxsize=64)
def _synchronous(supply_pressure: float, mass_ratio: float, rotor_mass: float, n: int = 25):
    if rotor_mass == DESIGN_ROTOR_MASS:
        return _ds.synchronous_curves(supply_pressure, mass_ratio, n)
    lf = _ds.loaded_film(supply_pressure)
    kps = np.geomspace(*_ds.KP_RANGE, n)
    lo, up = [], []
    for kp in kps:
        sw = _st.synchronous_whirl_speeds(lf, _st.SupportedRotor(rotor_mass, mass_ratio, float(kp), 0.0),
                                          (_ds.lambda_window(supply_pressure)[0], 40.0), n=60)
        lo.append(np.nan if sw["lower"] is None else sw["lower"])
        up.append(np.nan if sw["upper"] is None else sw["upper"])
    return _ds.SynchronousCurves(kps, np.array(lo), np.array(up))


@dataclass(frozen=True)
class StabilityView(_View):
    """A stability map at one C̄p (threshold Λ against K̄p) with an operating point (dimensionless).

    ``boundaries`` is the :class:`gbcore.theory.stability.BoundaryMap`, ``synchronous``
    the rigid-body synchronous speeds (:class:`gbcore.thesis.maps.SynchronousCurves`,
    drawn doubled); ``onset`` the first onset on the speed line of the
    operating support (None: stable over the window), ``stable`` whether the
    operating point (K̄p, Λ) is stable.

    Examples
    --------
    The design bearing on K̄p = C̄p = 10, run at Λ = 2, above its onset:

    >>> v = stability_view(support_damping=10.0, support_stiffness=10.0, compressibility=2.0)
    >>> v.lambda_window, round(float(v.onset.compressibility), 4), v.stable
    ((0.1, 10.0), 0.9795, False)
    """

    supply_pressure: float
    support_damping: float
    mass_ratio: float
    rotor_mass: float
    support_stiffness: float
    compressibility: float
    lambda_window: tuple
    boundaries: object = field(repr=False)
    synchronous: object = field(repr=False)
    onset: _st.Threshold | None
    stable: bool | None
    synchronous_point: dict
    message: str = ""

    def key_numbers(self) -> dict:
        kp = _fmt(self.support_stiffness, ".4g")
        lo, hi = self.lambda_window
        if self.onset is None and not self.message:
            onset = f"none (stable for {lo:g} <= Λ <= {hi:g})"
        elif self.onset is None:
            onset = "not found"
        else:
            onset = f"{self.onset.compressibility:.4f}"
        out = {f"threshold Λ at K̄p = {kp}": onset,
               f"threshold γ at K̄p = {kp}": "none" if self.onset is None else f"{self.onset.gamma:.4f}",
               f"threshold mode at K̄p = {kp}": "none" if self.onset is None else
               f"{self.onset.mode} ({self.onset.whirl} whirl)",
               f"operating point (K̄p = {kp}, Λ = {self.compressibility:.3f})":
                   "unknown" if self.stable is None else ("stable" if self.stable else "UNSTABLE"),
               f"2 × lower synchronous Λ at K̄p = {kp}": _fmt(
                   None if self.synchronous_point.get("lower") is None else 2 * self.synchronous_point["lower"],
                   ".4f"),
               f"2 × upper synchronous Λ at K̄p = {kp}": _fmt(
                   None if self.synchronous_point.get("upper") is None else 2 * self.synchronous_point["upper"],
                   ".4f"),
               "places the threshold search did not resolve": str(len(getattr(self.boundaries, "unresolved", ())))}
        return out


def stability_view(supply_pressure: float = 5.0, support_damping: float = 1.0,
                   mass_ratio: float = DESIGN_MASS_RATIO, rotor_mass: float = DESIGN_ROTOR_MASS,
                   support_stiffness: float = 1.0, compressibility: float = 2.0) -> StabilityView:
    """The stability map of the design bearing (Figs 3.4.6-3.4.10) at one C̄p, and one operating point.

    All parameters are dimensionless, in the thesis' groups.

    Parameters
    ----------
    supply_pressure : float
        P̄s in [1, 10] (1: the self-acting bearing).
    support_damping : float
        C̄p in [0, 1000].
    mass_ratio : float
        m̄ = :math:`m_b/m_r` in [0.01, 1].
    rotor_mass : float
        Q in [10, 20000] (the design rotor: 524.9).
    support_stiffness, compressibility : float
        The operating point: K̄p in [0.1, 100] and Λ inside the map's window.

    Notes
    -----
    The boundaries are :func:`gbcore.theory.stability.trace_boundaries` (cached per
    (P̄s, C̄p, m̄, Q)); the threshold at the operating support is
    :func:`gbcore.theory.stability.thresholds` on its speed line, its stability
    :func:`gbcore.theory.stability.is_stable`, and the synchronous speeds
    :func:`gbcore.theory.stability.synchronous_whirl_speeds`.  When the threshold
    search does not converge at the operating support, the view carries the
    solver's message (where it failed) instead of a threshold.

    Examples
    --------
    >>> v = stability_view(support_damping=10.0, support_stiffness=10.0, compressibility=2.0)
    >>> numbers = v.key_numbers()
    >>> numbers["threshold Λ at K̄p = 10"], numbers["threshold mode at K̄p = 10"]
    ('0.9795', 'rotor (forward whirl)')
    >>> numbers["operating point (K̄p = 10, Λ = 2.000)"]
    'UNSTABLE'
    """
    ps = _check_range("supply_pressure P̄s", supply_pressure, 1.0, 10.0)
    cp = _check_range("support_damping C̄p", support_damping, 0.0, 1000.0)
    mb = _check_range("mass_ratio m̄", mass_ratio, 0.01, 1.0)
    q = _check_range("rotor_mass Q", rotor_mass, 10.0, 20000.0)
    kp = _check_range("support_stiffness K̄p", support_stiffness, *_ds.KP_RANGE)
    window = _ds.lambda_window(ps)
    lam = _check_range("compressibility Λ", compressibility, *window)
    bmap = _boundaries(ps, cp, mb, q)
    sync = _synchronous(ps, mb, q)
    lf = _ds.loaded_film(ps)
    groups = design_groups(ps, kp, cp, mb).with_(rotor_mass=q)
    message = ""
    try:
        a = analyse(groups, compressibility=lam, lambda_range=window, gamma_range=_ds.GAMMA_RANGE,
                    grid=_ds.impedance_grid(ps), synchronous=False)
    except _st.ThresholdSearchError as exc:
        a, message = None, f"no threshold at this support: {exc}"
    onset, stable = (None, None) if a is None else (a.first_onset, a.verdict.stable)
    sw = _st.synchronous_whirl_speeds(lf, _st.SupportedRotor(q, mb, kp, 0.0), (window[0], 40.0), n=60)
    return StabilityView(ps, cp, mb, q, kp, lam, window, bmap, sync, onset, stable, sw, message)


# =========================================================================== chapter 5: the O-ring test

#: the drive force of the worked example of section 5.1.3, lbf
ORING_TEST_FORCE_LBF = 0.915


@dataclass(frozen=True)
class ORingTestView(_View):
    """One simulated resonance test of section 5.1 and its two reductions (inch-lbf-s).

    ``frequency_hz``/``readings_in`` are the noisy readings at the pickup;
    ``curve_frequency_hz``/``curve_in`` the noise-free response; ``reduction``
    is the :class:`gbcore.thesis.oring_tests.ResonanceReduction` of the readings (None,
    with ``message``, when the curve cannot honestly be reduced).

    Examples
    --------
    >>> v = oring_test_view("nitrile 60", loading_weight_lbf=10.0, noise=0.03, seed=0)
    >>> v.frequency_hz.shape, v.curve_in.shape, round(v.natural_frequency_hz, 2)
    ((15,), (400,), 80.11)
    >>> round(v.reduction.resonance_hz, 2)
    77.92
    """

    material: str
    loading_weight_lbf: float
    noise: float
    seed: int
    natural_frequency_hz: float
    true_stiffness_lbf_in: float
    true_damping_lbf_s_in: float
    frequency_hz: np.ndarray = field(repr=False)
    readings_in: np.ndarray = field(repr=False)
    curve_frequency_hz: np.ndarray = field(repr=False)
    curve_in: np.ndarray = field(repr=False)
    reduction: _orings.ResonanceReduction | None
    message: str = ""

    def key_numbers(self) -> dict:
        r = self.reduction
        return {"natural frequency fₙ (c/s)": _fmt(self.natural_frequency_hz, ".2f"),
                "model k at fₙ (lbf/in)": _fmt(self.true_stiffness_lbf_in, ".0f"),
                "model c at fₙ (lbf s/in)": _fmt(self.true_damping_lbf_s_in, ".3f"),
                "peak frequency f0 (c/s)": "not reduced" if r is None else _fmt(r.resonance_hz, ".2f"),
                "k by eq. 5.1.3 (lbf/in)": "not reduced" if r is None else _fmt(r.stiffness_lbf_in, ".0f"),
                "c by bandwidth, eq. 5.1.1 (lbf s/in)": "not reduced" if r is None else
                _fmt(r.damping_bandwidth_lbf_s_in, ".3f"),
                "c by energy, eq. 5.1.2 (lbf s/in)": "not reduced" if r is None else
                _fmt(r.damping_energy_lbf_s_in, ".3f"),
                "energy / bandwidth": "not reduced" if r is None else _fmt(r.energy_to_bandwidth, ".3f")}


def oring_test_view(material: str = "nitrile 60", loading_weight_lbf: float = 10.0, noise: float = 0.03,
                    seed: int = 0, n_points: int = 15, span: float = 0.4,
                    force_lbf: float = ORING_TEST_FORCE_LBF) -> ORingTestView:
    """A resonance test of one O-ring on the lever apparatus of section 5.1.2, with reading errors (inch-lbf-s).

    The O-ring is :func:`gbcore.thesis.oring_tests.support_at` (rubber: k and c through the
    tabulated point with 60° nitrile's frequency exponents); the apparatus is
    :data:`gbcore.thesis.oring_tests.THESIS_APPARATUS` with ``loading_weight_lbf`` (lbf, in
    [1, 50]) and drive force ``force_lbf``.  ``n_points`` readings are taken at
    equal steps over (1 ± ``span``) :math:`f_n`, each amplitude with an independent
    relative error N(0, ``noise``) (``noise`` in [0, 0.5]; the meter-reading
    error of :func:`gbcore.thesis.oring_tests.reduction_error_study`), drawn from
    ``numpy.random.default_rng(seed)``.  The readings are reduced by
    :func:`gbcore.thesis.oring_tests.reduce_resonance_curve` (eqs 5.1.1-5.1.3); a curve
    with no clear peak is reported in ``message``, as the thesis reported
    Viton's.

    Examples
    --------
    Nitrile's stiffness recovered from 3 % reading errors, and Viton's curve, which has no peak:

    >>> v = oring_test_view("nitrile 60", loading_weight_lbf=10.0, noise=0.03, seed=0)
    >>> round(v.true_stiffness_lbf_in), round(v.reduction.stiffness_lbf_in)
    (12807, 12118)
    >>> viton = oring_test_view("viton 60")
    >>> viton.reduction is None, viton.key_numbers()["k by eq. 5.1.3 (lbf/in)"]
    (True, 'not reduced')
    """
    support = _orings.support_at(material)
    w = _check_range("loading_weight_lbf", loading_weight_lbf, 1.0, 50.0)
    nz = _check_range("noise", noise, 0.0, 0.5)
    if isinstance(seed, bool) or int(seed) != seed or seed < 0:
        raise ValueError(f"seed must be a whole number >= 0; got {seed!r}")
    ap = _orings.THESIS_APPARATUS.with_weight(w, _check_range("force_lbf", force_lbf, 0.01, 100.0))
    fn = _orings.resonance_frequency(support, ap.equivalent_mass())
    f = fn * np.linspace(1.0 - span, 1.0 + span, int(n_points))
    base = _orings.apparatus_response(f, support, ap).amplitude_in
    rng = np.random.default_rng(int(seed))
    readings = np.abs(base * (1.0 + nz * rng.standard_normal(base.size)))
    f_curve = fn * np.linspace(1.0 - span, 1.0 + span, 400)
    curve = _orings.apparatus_response(f_curve, support, ap).amplitude_in
    try:
        red, message = _orings.reduce_resonance_curve(f, readings, ap), ""
    except _orings.ResonanceCurveError as exc:
        red, message = None, f"these readings cannot be reduced: {exc}"
    return ORingTestView(support_name(material), w, nz, int(seed), float(fn), float(support.stiffness(np.asarray(fn))),
                         float(support.damping(np.asarray(fn))), f, readings, f_curve, curve, red, message)


def support_name(material: str) -> str:
    """The table's spelling of an O-ring material (``"Nitrile 60"`` -> ``"nitrile 60"``).

    Examples
    --------
    >>> support_name("Nitrile 60"), support_name("VITON 60")
    ('nitrile 60', 'viton 60')
    """
    return _supports.oring(material).material


# =========================================================================== Appendix II: whirl zones

@dataclass(frozen=True)
class ZonesView(_View):
    """Whirl zones of the conical system of Fig. 4 at one support (the paper's groups).

    ``h_grid``/``growth`` are Re σ of every tracked root branch with Im σ ≥ 0
    (shape (n, branches)); ``lower``/``upper`` the rotor- and bearing-mode
    zones of :func:`gbcore.theory.ausman.classify_zones`; ``map_stiffness`` and
    ``map_boundaries`` the four zone ends against τ' at the same ν', I'.

    Examples
    --------
    The fitted Fig. 4 system (its first use fits τ' and ν', a few seconds): two zones, the rotor
    mode's first:

    >>> v = zones_view(n_map=5)
    >>> len(v.zones), v.h_grid.shape, v.map_stiffness.shape
    (2, (240,), (5,))
    >>> round(v.lower.onset, 2), round(v.lower.cessation, 2)
    (0.53, 5.91)
    """

    system: _ausman.WhirlSystem
    h_grid: np.ndarray = field(repr=False)
    growth: np.ndarray = field(repr=False)
    zones: tuple = field(repr=False)
    lower: _ausman.WhirlZone | None
    upper: _ausman.WhirlZone | None
    map_stiffness: np.ndarray = field(repr=False)
    map_boundaries: tuple = field(repr=False)
    rigid_onset: float | None
    message: str = ""

    def key_numbers(self) -> dict:
        def end(z, attr):
            if z is None:
                return "no zone"
            v = getattr(z, attr)
            lo, hi = _ausman.DEFAULT_H_RANGE
            return (f"below {lo:g}" if attr == "onset" else f"above {hi:g}") if v is None else f"{v:.4f}"
        return {"lower (rotor-mode) zone onset H": end(self.lower, "onset"),
                "lower (rotor-mode) zone cessation H": end(self.lower, "cessation"),
                "upper (bearing-mode) zone onset H": end(self.upper, "onset"),
                "upper (bearing-mode) zone cessation H": end(self.upper, "cessation"),
                "unstable zones in 0.2 <= H <= 16": str(len(self.zones)),
                "rigid-support onset H": _fmt(self.rigid_onset, ".4f", none="none")}


def zones_view(stiffness: float | None = None, damping: float | None = None,
               inertia_ratio: float = _appendix2.PAPER_INERTIA_RATIO, n_map: int = 25) -> ZonesView:
    """Conical whirl zones of Appendix II's Fig. 4 system at support stiffness τ', damping ν', inertia ratio I'.

    All parameters are the paper's dimensionless groups.

    Parameters
    ----------
    stiffness : float, optional
        τ' in [10⁻⁴, 10]; default the value fitted to Fig. 4 (:func:`gbcore.thesis.appendix2.calibrate_conical_fig4`).
    damping : float, optional
        ν' in [0, 1]; default the fitted value.
    inertia_ratio : float
        I' = :math:`I_B/I_R` in [0.005, 2] (paper: 0.1).

    Notes
    -----
    Zones are :func:`gbcore.theory.ausman.whirl_zones` over 0.2 ≤ H ≤ 16, split by
    :func:`gbcore.theory.ausman.classify_zones`; the map beside them is
    :func:`gbcore.theory.ausman.stability_map` over ``n_map`` log-spaced τ' in
    [10⁻³, 1].

    Examples
    --------
    >>> numbers = zones_view(n_map=5).key_numbers()
    >>> numbers["upper (bearing-mode) zone onset H"], numbers["rigid-support onset H"]
    ('3.8136', '0.6000')
    >>> zones_view(inertia_ratio=0.0)
    Traceback (most recent call last):
    ...
    ValueError: inertia_ratio I' must be a number in [0.005, 2]; got 0.0
    """
    base = _appendix2.fig4_system()
    tau = base.stiffness if stiffness is None else _check_range("stiffness τ'", stiffness, 1e-4, 10.0)
    nu = base.damping if damping is None else _check_range("damping ν'", damping, 0.0, 1.0)
    ir = _check_range("inertia_ratio I'", inertia_ratio, 0.005, 2.0)
    system = base.with_(stiffness=tau, damping=nu, mass_ratio=ir)
    h = np.geomspace(*_ausman.DEFAULT_H_RANGE, 240)
    tr = _ausman.track_roots(system, h)
    keep = np.array([np.median(tr[:, j].imag) >= 0 for j in range(tr.shape[1])])
    zones = tuple(_ausman.whirl_zones(system))
    lower, upper = _ausman.classify_zones(list(zones))
    kmap = np.geomspace(1e-3, 1.0, int(n_map))
    m = _zones_map(float(nu), float(ir), float(system.inertia_parameter), int(n_map))
    return ZonesView(system, h, tr[:, keep].real, zones, lower, upper, kmap, m,
                     _ausman.rigid_onset(system))


@lru_cache(maxsize=64)
def _zones_map(damping: float, inertia_ratio: float, inertia_parameter: float, n: int):
    base = _appendix2.fig4_system(inertia_parameter=inertia_parameter, stiffness=0.01, damping=damping,
                               mass_ratio=inertia_ratio)
    m = _ausman.stability_map(base, np.geomspace(1e-3, 1.0, n), [damping], n=120)
    return m.boundaries(0)


# =========================================================================== chapter 6: the rig

#: supply pressures of the rig explorer's curve, psig (Fig. 6.3.1 covers 30-80)
RIG_PRESSURES_PSIG = tuple(float(p) for p in np.arange(20.0, 100.1, 5.0))


@dataclass(frozen=True)
class RigView(_View):
    """Threshold speed of the rig against supply pressure for one support (rpm, psig; cf. Fig. 6.3.1).

    ``curve`` and ``rigid_curve`` are lists of :class:`gbcore.thesis.rig.RigThreshold`
    at ``RIG_PRESSURES_PSIG``; ``point`` the threshold at ``gauge_psi``.

    Examples
    --------
    >>> v = rig_view("rigid", 30.0)
    >>> v.support.name, len(v.curve), round(v.point.speed_rpm)
    ('rigid (Araldite)', 17, 21511)
    """

    support: object
    gauge_psi: float
    curve: tuple = field(repr=False)
    rigid_curve: tuple = field(repr=False)
    point: object = None
    message: str = ""

    def key_numbers(self) -> dict:
        t = self.point
        p = f"{self.gauge_psi:.0f} psig"
        if t.speed_rpm is None:
            speed = f"none (stable up to {t.max_speed_rpm:.0f} rpm)"
        else:
            speed = f"{t.speed_rpm:.0f}"
        sync = t.synchronous_rpm.get("lower")
        return {f"support ({self.support.name})": f"K̄p = {self.support.support_stiffness:.3g}, "
                                                  f"C̄p = {self.support.support_damping:.3g}",
                f"threshold speed at {p} (rpm)": speed,
                f"whirl frequency at {p} (Hz)": _fmt(t.whirl_frequency_hz, ".1f"),
                f"threshold γ at {p}": _fmt(t.gamma, ".4f"),
                f"unstable mode at {p}": "none" if t.mode is None else f"{t.mode} ({t.whirl} whirl)",
                f"lower synchronous speed at {p} (rpm)": _fmt(sync, ".0f"),
                f"threshold / synchronous at {p}": _fmt(t.whirl_ratio, ".3f")}


def rig_view(material: str = "nitrile 60", gauge_psi: float = 60.0, values: str = "thesis") -> RigView:
    """Threshold speed (rpm) against supply pressure (psig) of the rig on one support (chapter 6).

    ``material`` is one of :data:`gbcore.thesis.rig.FIG_631_SUPPORTS` (an O-ring of
    the section 6.1 table, ``"viton 60"`` or ``"rigid"``); ``values`` selects
    the thesis' printed K̄p, C̄p or those computed from the O-ring table
    (:func:`gbcore.thesis.rig.support`); ``gauge_psi`` in [20, 100] psig is the
    operating pressure whose threshold is printed.  Every threshold is
    :func:`gbcore.thesis.rig.threshold_at` (reference theory, :math:`C_D` = 0.6, the thesis'
    groups; cached).

    Examples
    --------
    >>> numbers = rig_view("rigid", 30.0).key_numbers()
    >>> numbers["threshold speed at 30 psig (rpm)"], numbers["unstable mode at 30 psig"]
    ('21511', 'rotor (forward whirl)')
    >>> rig_view(gauge_psi=5.0)
    Traceback (most recent call last):
    ...
    ValueError: gauge_psi must be a number in [20, 100]; got 5.0
    """
    from ..thesis import rig as _rig

    p = _check_range("gauge_psi", gauge_psi, 20.0, 100.0)
    s = _rig.support(material, values)
    curve = tuple(_rig.threshold_curve(s, RIG_PRESSURES_PSIG))
    rigid = tuple(_rig.threshold_curve(_rig.RIGID, RIG_PRESSURES_PSIG))
    return RigView(s, p, curve, rigid, _rig.threshold_at(s, p))
