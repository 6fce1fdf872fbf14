"""The test rig of chapter 4 and the comparison of theory with experiment of chapter 6.

Unit system: the rig's data (:data:`gbcore.thesis.cases.TABLE_I`) are in the
thesis' inch-lbf-s units; its physical bearing is a
:class:`gbcore.model.bearing.Bearing`; thresholds come from the one pipeline,
:func:`gbcore.model.analysis.analyse`, and are reported in rpm and Hz.

Contents
--------
* the rig's groups computed from Table I (:func:`table_groups`, against the
  printed :data:`gbcore.thesis.cases.RIG_GROUPS`) and the single assumptions
  that would close each gap (:func:`gap_closers`);
* the supports of Fig. 6.3.1 (:func:`support`, :data:`RIGID`): the O-ring
  table of section 6.1, 60° Viton of section 6.3, and the bearing fixed with
  Araldite;
* the hydrostatic film stiffness against supply pressure (Fig. 6.2.1,
  :func:`film_stiffness_lbf_in`), threshold speeds in rpm against supply
  pressure (Fig. 6.3.1, :func:`threshold_at`, :func:`threshold_curve`), the
  translational and conical synchronous whirl speeds (section 5.4,
  :func:`synchronous_speeds`, :func:`conical_rotor`);
* the drive turbine is :mod:`gbcore.thesis.turbine`.

Film model
----------
Every function takes ``film_model`` (a :class:`gbcore.theory.film.FilmModel`) and
defaults to :data:`gbcore.theory.film.REFERENCE`, the clean theory: isentropic
choked flow with √k, the ε₀-dependent coefficients 2.3.33-2.3.36 and the
Reynolds squeeze term 2γΛ, with **inherent** compensation (curtain area
π d h ∝ H, so the source term S cancels from the first-order feed
condition) and :math:`C_D` = 0.6 (section 6.2).  With the thesis' λ = 1.46 the
restrictors are choked over the whole range 30-80 psig, so λ has no effect on
the chapter-6 results (the source/sink λ = 1.556 just unchokes them at 30 psig).

Examples
--------
>>> from gbcore.thesis.rig import threshold_curve
>>> # rpm at 45 and 55 psig
>>> [round(t.speed_rpm) for t in threshold_curve("viton 60", [45.0, 55.0])]
[36658, 42190]
"""
from __future__ import annotations

import math
from dataclasses import dataclass, field
from functools import lru_cache

import numpy as np

from ..model import units
from ..model.analysis import ThresholdSpeed, analyse
from ..model.bearing import AIR, Gas, Groups
from ..model.supports import oring
from ..theory import film as _film
from ..theory import stability as _st
from ..theory.checks import check_non_negative, check_positive, check_range
from ..theory.feeding import line_feed_factor
from .cases import RIG_GROUPS, TABLE_I, RigTable


# =========================================================================== groups from Table I


def table_groups(table: RigTable = TABLE_I, gas: Gas = AIR, discharge_coefficient: float = 0.6) -> Groups:
    """The groups of section 6.1 computed from Table I and ``gas`` (the rig's :class:`~gbcore.model.bearing.Bearing`).

    :math:`Λ_s` for inherent feed (N holes of diameter d, mean clearance); W̄, Q and m̄
    with the rotor weight per bearing (half of 5.7 lb); λ by the source/sink
    formula :func:`gbcore.theory.feeding.line_feed_factor` with a = d/2.  The
    supply pressure and support are those of :data:`~gbcore.thesis.cases.RIG_GROUPS`
    (set them per case with :meth:`~gbcore.model.bearing.Groups.with_`).

    Examples
    --------
    >>> g = table_groups()                      # Table I, air at 20 °C, C_D = 0.6
    >>> round(g.feeding_parameter, 4), round(g.rotor_mass, 1)
    (0.7805, 1878.2)
    """
    g = table.bearing(gas, discharge_coefficient=discharge_coefficient).groups()
    return g.with_(supply_pressure=RIG_GROUPS.supply_pressure, support_stiffness=RIG_GROUPS.support_stiffness,
                   support_damping=RIG_GROUPS.support_damping, source=f"computed from Table I with {gas.name}")


@dataclass(frozen=True)
class GapClosers:
    """What would make Table I give the groups section 6.1 prints (each one assumption alone).

    Examples
    --------
    >>> from gbcore.thesis.cases import TABLE_I
    >>> g = gap_closers()
    >>> # Q = 1920 would need a rotor a little heavier than the 5.7 lb of Table I
    >>> TABLE_I.rotor_weight_lbf, round(g.rotor_weight_for_q_lbf, 2)
    (5.7, 5.83)
    """

    #: supply temperature (°C) giving :math:`Λ_s` = 0.82 with μ held at 2.62 × 10⁻⁹ reyn
    temperature_fixed_viscosity_c: float
    #: supply temperature (°C) giving :math:`Λ_s` = 0.82 with μ(T) by Sutherland's law
    temperature_sutherland_c: float
    #: viscosity (reyn) giving :math:`Λ_s` = 0.82 at 20 °C
    viscosity_for_feeding_reyn: float
    #: mean clearance (in) giving :math:`Λ_s` = 0.82
    clearance_for_feeding_in: float
    #: viscosity (reyn) giving Q = 1920 (Q ∝ 1/μ²)
    viscosity_for_q_reyn: float
    #: rotor weight (lbf, whole rotor) giving Q = 1920
    rotor_weight_for_q_lbf: float
    #: rotor weight (lbf, whole rotor) giving W̄ = 0.195
    rotor_weight_for_load_lbf: float
    #: rotor weight (lbf, whole rotor) giving m̄ = 0.385
    rotor_weight_for_mass_ratio_lbf: float
    #: feed-hole diameter (in) for which the source/sink λ is 1.46
    hole_diameter_for_line_feed_in: float


def gap_closers(table: RigTable = TABLE_I, thesis: Groups = RIG_GROUPS) -> GapClosers:
    """For each group that Table I does not reproduce, the single assumption that closes the gap.

    :math:`Λ_s` ∝ μ√T/C², Q ∝ :math:`m_r C^5/μ^2`, W̄ ∝ :math:`m_r` and m̄ ∝ :math:`1/m_r` are scaled in closed
    form; the Sutherland temperature and the hole diameter for λ are roots
    found by :func:`scipy.optimize.brentq`.

    Examples
    --------
    >>> g = gap_closers()
    >>> # supply air at about 31 °C (Sutherland viscosity) would give the printed Λ_s = 0.82
    >>> round(g.temperature_sutherland_c, 1), round(g.hole_diameter_for_line_feed_in, 4)
    (30.7, 0.0198)
    """
    from scipy.optimize import brentq

    g = table_groups(table, AIR)
    ratio = thesis.feeding_parameter / g.feeding_parameter
    t0 = AIR.temperature
    t_fixed = t0 * ratio**2 - units.ZERO_CELSIUS_K

    def feed_at(tc):
        return table.bearing(Gas.air(tc)).feeding_parameter_value() - thesis.feeding_parameter

    t_suth = brentq(feed_at, -50.0, 300.0, xtol=1e-10)
    R = table.bearing_diameter_in / 2.0
    delta = table.bearing_length_in / table.bearing_diameter_in

    def lam_at(d):
        return line_feed_factor(table.feed_holes, d / 2.0 / R, delta) - thesis.line_feed_factor

    d_lam = brentq(lam_at, 1e-4, 0.2, xtol=1e-12)
    mu_reyn = AIR.viscosity / units.PASCAL_SECOND_PER_REYN
    return GapClosers(
        temperature_fixed_viscosity_c=t_fixed,
        temperature_sutherland_c=t_suth,
        viscosity_for_feeding_reyn=mu_reyn * ratio,
        clearance_for_feeding_in=table.mean_clearance_in / math.sqrt(ratio),
        viscosity_for_q_reyn=mu_reyn * math.sqrt(g.rotor_mass / thesis.rotor_mass),
        rotor_weight_for_q_lbf=table.rotor_weight_lbf * thesis.rotor_mass / g.rotor_mass,
        rotor_weight_for_load_lbf=table.rotor_weight_lbf * thesis.load / g.load,
        rotor_weight_for_mass_ratio_lbf=table.rotor_weight_lbf * g.mass_ratio / thesis.mass_ratio,
        hole_diameter_for_line_feed_in=d_lam,
    )


# =========================================================================== supports


@dataclass(frozen=True)
class RigSupport:
    """The support of one rig bearing, dimensionless (K̄p = :math:`k_pC/(p_aLD)`, C̄p = :math:`2c_pC^3/(μR^2LD)`).

    ``support_stiffness`` is ``math.inf`` for the bearing fixed with Araldite.

    Examples
    --------
    >>> s = RigSupport("soft O-rings", 1.5, 80.0)          # K̄p, C̄p of a support of one's own
    >>> g = case_groups(s, 45.0)                            # usable wherever a material name is
    >>> g.support_stiffness, g.support_damping
    (1.5, 80.0)
    >>> RIGID.support_stiffness
    inf
    """

    name: str
    support_stiffness: float
    support_damping: float
    source: str = ""


#: the bushes "fixed" to the pedestals with Araldite (section 5.4): a rigid support
RIGID = RigSupport("rigid (Araldite)", math.inf, 0.0, "section 5.4: bushes fixed with Araldite")

#: the supports of Fig. 6.3.1, in the order of the section 6.1 table, then Viton (6.3) and the rigid bearing
FIG_631_SUPPORTS = ("silicon 75", "nitrile 60", "nitrile 75", "nitrile 90", "viton 60", "rigid")


def support(material: str, values: str = "thesis", table: RigTable = TABLE_I, gas: Gas = AIR) -> RigSupport:
    """The support of a rig bearing on the O-rings of ``material`` (or ``"rigid"``).

    Parameters
    ----------
    material : str
        A material of the section 6.1 table, ``"viton 60"`` (section 6.3) or ``"rigid"``.
    values : {"thesis", "computed"}
        ``"thesis"``: the K̄p, C̄p the thesis prints (the inputs of its own
        Fig. 6.3.1); ``"computed"``: from the tabulated k and c of one O-ring,
        times the O-rings per bearing, through :mod:`gbcore.model.units` with the
        rig's mean clearance and ``gas`` (they agree within 1 %, see the
        ``orings`` ledger).

    Examples
    --------
    >>> support("viton 60")
    RigSupport(name='viton 60', support_stiffness=2.8, support_damping=156.0, source='thesis section 6.3')
    """
    if values not in ("thesis", "computed"):
        raise ValueError(f"values must be 'thesis' or 'computed'; got {values!r}")
    if " ".join(str(material).lower().split()) == "rigid":
        return RIGID
    try:
        p = oring(material)
    except ValueError as exc:
        raise ValueError(f"{exc} (or 'rigid')") from None
    if values == "thesis":
        return RigSupport(p.material, p.thesis_kp, p.thesis_cp, p.source)
    b = table.bearing(gas)
    n = table.orings_per_bearing
    return RigSupport(p.material, p.support_stiffness(b, n), p.support_damping(b, n),
                      f"{p.source}, recomputed for {n} O-rings")


# =========================================================================== film stiffness (Fig. 6.2.1)


def film_stiffness_lbf_in(gauge_psi, discharge_coefficient: float = 0.6, groups: Groups = RIG_GROUPS,
                          film_model: _film.FilmModel = _film.REFERENCE, table: RigTable = TABLE_I, gas: Gas = AIR):
    """Hydrostatic film stiffness of one rig bearing in lbf/in against supply pressure (Fig. 6.2.1).

    K̄ = :math:`k C/(p_a L D)` at Λ = 0, ε₀ → 0 (:func:`gbcore.theory.film.hydrostatic_stiffness`),
    converted with the rig's mean clearance (the same normalisation as the
    support stiffness).

    Parameters
    ----------
    gauge_psi : float or array
        Supply pressure, psig.
    discharge_coefficient : float
        :math:`C_D` of the inherent restrictor (the thesis tries 1.0, 0.8 and 0.6).

    Returns
    -------
    float or ndarray
        The film stiffness, lbf/in.

    Examples
    --------
    >>> [round(k) for k in film_stiffness_lbf_in([45.0])]       # lbf/in at 45 psig
    [6234]
    """
    cd = check_positive("discharge_coefficient", discharge_coefficient)
    b = table.bearing(gas)
    pa_psi = gas.ambient_pressure / units.PASCAL_PER_PSI
    ps = np.atleast_1d(np.asarray(gauge_psi, dtype=float))
    out = np.array([units.lbf_per_in_from_si(b.support_stiffness_from_parameter(_film.hydrostatic_stiffness(
        groups.with_(supply_pressure=units.supply_pressure_ratio(float(p), pa_psi),
                     discharge_coefficient=cd).film_parameters(film_model)))) for p in ps])
    return out if np.ndim(gauge_psi) else float(out[0])


# =========================================================================== thresholds (Fig. 6.3.1)

#: Λ window of the threshold search: 0.05-2.5 is about 3,000-151,000 rpm for the rig
DEFAULT_LAMBDA_RANGE = (0.05, 2.5)
#: γ window of the threshold search
DEFAULT_GAMMA_RANGE = (0.02, 1.5)


def case_groups(rig_support, gauge_psi: float, groups: Groups = RIG_GROUPS, table: RigTable = TABLE_I,
                gas: Gas = AIR) -> Groups:
    """The groups of one case of Fig. 6.3.1: ``groups`` at a supply pressure (psig) on a support, with the
    speed scale of the rig bearing in ``gas``.

    Examples
    --------
    >>> g = case_groups("viton 60", 45.0)
    >>> round(g.supply_pressure, 4), g.support_stiffness, g.support_damping
    (4.0612, 2.8, 156.0)
    """
    s = _check_support(rig_support)
    p = check_non_negative("gauge_psi", gauge_psi, "psig")
    return groups.with_(supply_pressure=units.supply_pressure_ratio(p, gas.ambient_pressure / units.PASCAL_PER_PSI),
                        support_stiffness=s.support_stiffness, support_damping=s.support_damping,
                        rpm_per_compressibility=table.bearing(gas).speed_rpm_at(1.0))


@_st.composes("onset", ThresholdSpeed)
@dataclass(frozen=True)
class RigThreshold:
    """The threshold of whirl of one rig bearing at one supply pressure (one point of Fig. 6.3.1).

    Attributes
    ----------
    gauge_psi : float
        Supply pressure, psig.
    support : str
        Support name.
    film_model : str
        Name of the film model.
    onset : gbcore.model.analysis.ThresholdSpeed or None
        The first onset of instability (None: none up to ``max_speed_rpm``).  Its fields read as
        attributes, None without an onset: ``compressibility`` and ``gamma`` (Λ and γ = ν/ω),
        ``speed_rpm`` (the threshold speed, rpm), ``whirl_frequency_hz`` (γ × speed/60, Hz), ``whirl`` and
        ``mode`` (see :class:`gbcore.theory.stability.Threshold`), ...
    lambda_range : tuple
        The Λ window searched.
    max_speed_rpm : float
        The speed at the top of the window.
    thresholds : tuple of gbcore.model.analysis.ThresholdSpeed
        Every threshold in the window (onsets and cessations).
    synchronous_rpm : dict
        Translational synchronous whirl speeds {"lower", "upper"}, rpm (None if none).

    Examples
    --------
    >>> t = threshold_at("viton 60", 45.0)
    >>> t.gauge_psi, t.support, round(t.max_speed_rpm)
    (45.0, 'viton 60', 150912)
    >>> [(th.kind, th.mode, round(th.speed_rpm)) for th in t.thresholds]
    [('onset', 'rotor', 36658)]
    """

    gauge_psi: float
    support: str
    film_model: str
    onset: ThresholdSpeed | None
    lambda_range: tuple
    max_speed_rpm: float
    thresholds: tuple = field(repr=False)
    synchronous_rpm: dict = field(default_factory=dict)

    @property
    def whirl_ratio(self) -> float | None:
        """Threshold speed / lower synchronous whirl speed (Fig. 5.4.1's "whirl ratio")."""
        s = self.synchronous_rpm.get("lower")
        return None if self.speed_rpm is None or not s else self.speed_rpm / s

    def as_dict(self) -> dict:
        return {"gauge_psi": self.gauge_psi, "support": self.support, "film_model": self.film_model,
                "lambda": self.compressibility, "gamma": self.gamma, "speed_rpm": self.speed_rpm,
                "whirl_frequency_hz": self.whirl_frequency_hz, "whirl": self.whirl, "mode": self.mode,
                "max_speed_rpm": self.max_speed_rpm, "synchronous_rpm": dict(self.synchronous_rpm),
                "whirl_ratio": self.whirl_ratio,
                "thresholds": [t.as_dict() for t in self.thresholds]}


def _check_support(rig_support) -> RigSupport:
    if isinstance(rig_support, str):
        return support(rig_support)
    if not isinstance(rig_support, RigSupport):
        raise ValueError(f"support must be a RigSupport or a material name; got {rig_support!r}")
    return rig_support


@lru_cache(maxsize=512)
def _threshold_cached(rig_support: RigSupport, gauge_psi: float, groups: Groups, film_model: _film.FilmModel,
                      table: RigTable, gas: Gas, lambda_range: tuple, gamma_range: tuple) -> RigThreshold:
    g = case_groups(rig_support, gauge_psi, groups, table, gas)
    a = analyse(g, film_model=film_model, lambda_range=lambda_range, gamma_range=gamma_range)
    return RigThreshold(float(gauge_psi), rig_support.name, film_model.name, a.first_onset, lambda_range, g.speed_rpm_at(lambda_range[1]), a.thresholds, a.synchronous_rpm)


def threshold_at(rig_support, gauge_psi: float, groups: Groups = RIG_GROUPS,
                 film_model: _film.FilmModel = _film.REFERENCE, table: RigTable = TABLE_I,
                 gas: Gas = AIR, lambda_range=DEFAULT_LAMBDA_RANGE,
                 gamma_range=DEFAULT_GAMMA_RANGE) -> RigThreshold:
    """Threshold speed (rpm) of a rig bearing at one supply pressure (psig): one point of Fig. 6.3.1.

    The groups of the case (:func:`case_groups`) go through
    :func:`gbcore.model.analysis.analyse` (ε₀ from the load at each Λ, every
    threshold in the window; the film impedance on the (Λ, γ) grid is built
    once per pressure and reused for every support), and the first onset is
    reported in rpm with the rig's mean clearance and ``gas``.  Cached.

    Parameters
    ----------
    rig_support : RigSupport or str
        The support (a material name is passed to :func:`support`).
    gauge_psi : float
        Supply pressure, psig (≥ 0).
    groups : Groups
        :data:`gbcore.thesis.cases.RIG_GROUPS` (default) or :func:`table_groups`.
    film_model : gbcore.theory.film.FilmModel
        :data:`gbcore.theory.film.REFERENCE` (default) or a named hypothesis.

    Examples
    --------
    >>> t = threshold_at("viton 60", 45.0)                  # the section 6.1 groups, the clean theory
    >>> round(t.speed_rpm), round(t.whirl_frequency_hz, 1), t.mode, t.film_model, round(t.whirl_ratio, 2)
    (36658, 146.1, 'rotor', 'reference', 4.33)
    """
    s = _check_support(rig_support)
    p = check_non_negative("gauge_psi", gauge_psi, "psig")
    lr = _film.check_lambda_range(lambda_range)
    gr = check_range("gamma_range", gamma_range)
    return _threshold_cached(s, p, groups, film_model, table, gas, lr, gr)


def threshold_curve(rig_support, pressures_psig, **kw) -> list[RigThreshold]:
    """:func:`threshold_at` for each supply pressure (psig): one curve of Fig. 6.3.1.

    Examples
    --------
    >>> [round(t.speed_rpm) for t in threshold_curve("viton 60", [45.0, 55.0])]
    [36658, 42190]
    """
    return [threshold_at(rig_support, float(p), **kw) for p in np.atleast_1d(pressures_psig)]


def discharge_coefficient_for_speed(rig_support, gauge_psi: float, target_rpm: float,
                                    bracket=(0.4, 1.0), groups: Groups = RIG_GROUPS, **kw) -> float:
    """The :math:`C_D` at which the threshold speed equals ``target_rpm`` (to show what would close a gap).

    :func:`scipy.optimize.brentq` on :math:`C_D` within ``bracket``; raises ValueError
    if the target is not bracketed there or the root finder does not converge.

    Examples
    --------
    >>> # the C_D that would put the Viton threshold at 45 psig at 40,000 rpm (36,658 at C_D = 0.6)
    >>> round(discharge_coefficient_for_speed("viton 60", 45.0, 40000.0), 2)
    0.66
    >>> discharge_coefficient_for_speed("viton 60", 45.0, 90000.0, bracket=(0.6, 1.0))
    Traceback (most recent call last):
    ...
    ValueError: discharge_coefficient_for_speed: 90000 rpm is not reached for C_D in [0.6, 1] at 45 psig (threshold 36658 to 63603 rpm)
    """
    from scipy.optimize import brentq

    check_positive("target_rpm", target_rpm, "rpm")

    def f(cd):
        t = threshold_at(rig_support, gauge_psi, groups.with_(discharge_coefficient=float(cd)), **kw)
        top = t.max_speed_rpm if t.speed_rpm is None else t.speed_rpm
        return top - target_rpm

    lo, hi = bracket
    flo, fhi = f(lo), f(hi)
    if flo * fhi > 0:
        raise ValueError(f"discharge_coefficient_for_speed: {target_rpm:g} rpm is not reached for C_D in "
                         f"[{lo:g}, {hi:g}] at {gauge_psi:g} psig (threshold {flo + target_rpm:.0f} to "
                         f"{fhi + target_rpm:.0f} rpm)")
    root, info = brentq(f, lo, hi, xtol=1e-3, full_output=True)
    if not info.converged:
        raise ValueError(f"discharge_coefficient_for_speed: brentq did not converge ({info.flag})")
    return float(root)


# =========================================================================== synchronous whirl (section 5.4)


def conical_rotor(groups: Groups, rig_support, table: RigTable = TABLE_I,
                  polar_inertia_lb_in2: float = 0.0) -> _st.SupportedRotor:
    """The per-bearing system of the conical (rocking) mode: Q and m̄ scaled by the rotor's inertia.

    :math:`Q_c = Q · m_c/m_r` and, for m̄, :math:`m_b/m_c`, with :math:`m_c` from
    :meth:`RigTable.conical_weight_per_bearing_lbf` (translatory film and
    support per bearing are the same as in the cylindrical mode).

    Examples
    --------
    >>> from gbcore.thesis.cases import RIG_GROUPS
    >>> r = conical_rotor(RIG_GROUPS, "viton 60")
    >>> RIG_GROUPS.rotor_mass, round(r.rotor_mass, 1), round(r.mass_ratio, 3)
    (1920.0, 585.3, 1.263)
    """
    s = _check_support(rig_support)
    mc = table.conical_weight_per_bearing_lbf(polar_inertia_lb_in2)
    scale = mc / table.rotor_weight_per_bearing_lbf
    return _st.SupportedRotor(groups.rotor_mass * scale, groups.mass_ratio / scale, s.support_stiffness,
                              s.support_damping)


@lru_cache(maxsize=256)
def _sync_cached(s: RigSupport, gauge_psi: float, groups: Groups, film_model: _film.FilmModel,
                 table: RigTable, gas: Gas, polar: float) -> dict:
    g = case_groups(s, gauge_psi, groups, table, gas)
    lf = g.loaded_film(film_model)
    rng = (0.01, 3.0)
    tr = _st.synchronous_whirl_speeds(lf, g.rotor(), rng, n=80)
    co = _st.synchronous_whirl_speeds(lf, conical_rotor(g, s, table, polar), rng, n=80)
    rpm = {f"translational_{k}": (None if v is None else g.speed_rpm_at(v)) for k, v in tr.items()}
    rpm.update({f"conical_{k}": (None if v is None else g.speed_rpm_at(v)) for k, v in co.items()})
    return rpm


def synchronous_speeds(rig_support, gauge_psi: float, groups: Groups = RIG_GROUPS,
                       film_model: _film.FilmModel = _film.REFERENCE, table: RigTable = TABLE_I,
                       gas: Gas = AIR, polar_inertia_lb_in2: float = 0.0) -> dict:
    """Rigid-body synchronous whirl speeds of the rig in rpm, translational and conical (section 5.4).

    :func:`gbcore.theory.stability.synchronous_whirl_speeds` (γ = 1, no damping,
    isotropic film stiffness at γ = 1) for the per-bearing translational
    system and for the conical one (:func:`conical_rotor`).  Keys
    ``translational_lower``, ``translational_upper``, ``conical_lower``,
    ``conical_upper`` (rpm; None where a mode has no synchronous speed below
    Λ = 3).  The O-ring properties are held at their tabulated values (the
    thesis' "fixed mean values"), although rubber stiffens with frequency.

    Examples
    --------
    >>> {k: round(v) for k, v in synchronous_speeds("viton 60", 45.0).items()}
    {'translational_lower': 8464, 'translational_upper': 35696, 'conical_lower': 15113, 'conical_upper': 36577}
    """
    s = _check_support(rig_support)
    p = check_non_negative("gauge_psi", gauge_psi, "psig")
    ip = check_non_negative("polar_inertia_lb_in2", polar_inertia_lb_in2, "lb in²")
    return dict(_sync_cached(s, p, groups, film_model, table, gas, ip))


# =========================================================================== C_D calibrated on the synchronous whirl


#: supply pressure at which section 6.1 estimated the synchronous whirl frequencies of its table, psig
SYNCHRONOUS_TABLE_PSIG = 65.0


@dataclass(frozen=True)
class DischargeCalibration:
    """:math:`C_D` fitted to the synchronous whirl frequencies the section 6.1 table gives (measured, Fig. 5.4.1).

    Attributes
    ----------
    discharge_coefficient : float
        The fitted :math:`C_D`.
    rms_log_misfit : float
        Root mean square of ln(:math:`f_{model}/f_{measured}`) over the materials at the fit.
    measured_hz, computed_hz : dict
        Material -> translational synchronous whirl frequency (Hz), measured and at the fitted :math:`C_D`.
    film_model : str
        Name of the film model the fit was made with.
    groups : Groups
        The groups with the fitted :math:`C_D` (the calibrated rig).
    gauge_psi : float
        The supply pressure of the table, psig.

    Examples
    --------
    >>> c = calibrate_discharge_coefficient()
    >>> c.measured_hz["silicon 75"], round(c.computed_hz["silicon 75"], 1), c.gauge_psi
    (128.0, 125.7, 65.0)
    >>> round(c.rms_log_misfit, 4), c.film_model
    (0.0105, 'reference')
    """

    discharge_coefficient: float
    rms_log_misfit: float
    measured_hz: dict
    computed_hz: dict
    film_model: str
    groups: Groups = field(repr=False)
    gauge_psi: float = SYNCHRONOUS_TABLE_PSIG


def _table_synchronous_hz(groups: Groups, film_model: _film.FilmModel, table: RigTable, gas: Gas) -> dict:
    from ..model.supports import ORING_TABLE

    return {m: synchronous_speeds(m, SYNCHRONOUS_TABLE_PSIG, groups, film_model, table, gas)["translational_lower"]
            / 60.0 for m in ORING_TABLE}


@lru_cache(maxsize=16)
def calibrate_discharge_coefficient(film_model: _film.FilmModel = _film.REFERENCE, groups: Groups | None = None,
                                    table: RigTable = TABLE_I, gas: Gas = AIR,
                                    bounds: tuple = (0.3, 1.2)) -> DischargeCalibration:
    """The :math:`C_D` at which the rig's translational synchronous whirl matches the section 6.1 table (a calibration).

    Section 6.1 read the synchronous whirl frequencies of four O-ring materials off its
    measurements at 65 psig (128, 158, 155 and 167 c/s) to pick their k and c.  Those
    frequencies are set by the film stiffness in series with the O-rings, and so measure the
    film; this fits the one parameter of the film the thesis itself calibrated (section 6.2),
    :math:`C_D`, to them: :func:`scipy.optimize.minimize_scalar` (bounded) on the mean square of
    ln(:math:`f_{model}/f_{measured}`), each material on its printed support (:func:`support`).

    Parameters
    ----------
    film_model : gbcore.theory.film.FilmModel
        The film model the fit is made with.
    groups : Groups, optional
        The rig's groups; by default those computed from Table I with ``gas``
        (:func:`table_groups`), i.e. room-temperature air: section 4.3 says the supply air
        passes along 50 ft of pipe and is not cooled.
    bounds : (float, float)
        The :math:`C_D` interval searched.

    Returns
    -------
    DischargeCalibration

    Examples
    --------
    >>> round(calibrate_discharge_coefficient().discharge_coefficient, 3)
    0.728
    """
    from scipy.optimize import minimize_scalar

    lo, hi = check_range("bounds", bounds)
    base = table_groups(table, gas) if groups is None else groups
    from ..model.supports import ORING_TABLE

    measured = {m: p.frequency_hz for m, p in ORING_TABLE.items()}

    def misfit(cd):
        f = _table_synchronous_hz(base.with_(discharge_coefficient=float(cd)), film_model, table, gas)
        return float(np.mean([math.log(f[m] / measured[m]) ** 2 for m in measured]))

    res = minimize_scalar(misfit, bounds=(lo, hi), method="bounded", options={"xatol": 1e-5})
    cd = float(res.x)
    if not res.success or min(cd - lo, hi - cd) < 1e-3:
        raise ValueError(f"calibrate_discharge_coefficient: no interior best C_D in [{lo:g}, {hi:g}] "
                         f"({res.message}); the model {film_model.name!r} cannot match the table")
    g = base.with_(discharge_coefficient=cd, source=f"{base.source}; C_D fitted to the section 6.1 synchronous "
                                                     f"whirl ({film_model.name})")
    return DischargeCalibration(cd, math.sqrt(misfit(cd)), measured, _table_synchronous_hz(g, film_model, table, gas),
                                film_model.name, g)


def calibrated_groups(film_model: _film.FilmModel = _film.REFERENCE, table: RigTable = TABLE_I,
                      gas: Gas = AIR) -> Groups:
    """The rig's groups: Table I, room-temperature air and the :math:`C_D` of :func:`calibrate_discharge_coefficient`.

    Examples
    --------
    >>> round(calibrated_groups().discharge_coefficient, 3)
    0.728
    """
    return calibrate_discharge_coefficient(film_model, None, table, gas).groups


# =========================================================================== O-rings at the frequency they meet


@lru_cache(maxsize=256)
def frequency_dependent_support(material: str, gauge_psi: float, groups: Groups = RIG_GROUPS,
                                film_model: _film.FilmModel = _film.REFERENCE, table: RigTable = TABLE_I,
                                gas: Gas = AIR, iterations: int = 30) -> RigSupport:
    """The support of an O-ring material with k and c taken at the rig's own synchronous whirl frequency.

    Section 6.1 takes the unstable whirl near threshold to be at about the synchronous whirl
    frequency and reads k and c off Fig. 5.1.3 there, once, at 65 psig; section 6.3 suggests
    that allowing for their variation would steepen the threshold curves.  Here k(f) and c(f)
    follow :func:`gbcore.thesis.oring_tests.support_at` (the tabulated point with the 60°
    nitrile exponents) and f is the translational synchronous whirl frequency at
    ``gauge_psi`` with that support, found by fixed-point iteration (to 10⁻⁶ relative).
    Two O-rings per bearing, as :func:`support` with ``values="computed"``.

    Examples
    --------
    >>> s = frequency_dependent_support("viton 60", 45.0)
    >>> s.name, round(s.support_stiffness, 2), round(s.support_damping, 1)
    ('viton 60 at 136.5 c/s', 2.14, 191.0)
    """
    from ..model.supports import support_parameters
    from .oring_tests import support_at

    model = support_at(material)
    b = table.bearing(gas)
    n = table.orings_per_bearing
    f = oring_hz = float(model.stiffness_law.reference_hz)
    s = None
    for _ in range(int(iterations)):
        kp, cp = support_parameters(float(model.stiffness(f)), float(model.damping(f)), b, n)
        s = RigSupport(f"{material} at {f:.1f} c/s", kp, cp, f"k, c at the synchronous whirl ({gauge_psi:g} psig)")
        f_new = synchronous_speeds(s, gauge_psi, groups, film_model, table, gas)["translational_lower"] / 60.0
        if abs(f_new - f) <= 1e-6 * f:
            return s
        f = f_new
    raise ValueError(f"frequency_dependent_support: the synchronous frequency of {material!r} at {gauge_psi:g} "
                     f"psig did not settle in {iterations} iterations (from {oring_hz:g} c/s)")
