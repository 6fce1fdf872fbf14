"""The thesis' inch-lbf-s units: conversions to SI, and the groups from inch data (through SI).

The groups are computed in one place, in SI (:mod:`gbcore.model.groups_si`); the
functions here check their inch arguments, convert them and call it.  Everything else
in ``gbcore`` is dimensionless.  The thesis works in the
inch-pound-force-second system, and so do the functions here unless their name
ends in ``_si``: lengths in inches (in), forces in pound-force (lbf), masses
given as *weights* in lbf (converted with standard gravity), pressures in
lbf/in² (psi), viscosity in reyn (lbf s/in²), speeds in rev/min (rpm).

The groups and their normalisations are reconstructed from the numbers the
thesis prints (see the book's chapter 2 and the nomenclature page):

================================  ======================================================
group (thesis symbol)             definition
================================  ======================================================
compressibility number (Λ)        Λ = 6 μ ω / :math:`p_a` · (R/C)²                (nomenclature)
rotor mass parameter (Q)          Q = 2 :math:`m_r p_a` C⁵ / (μ² R⁴ L D)          (section 3.4)
load parameter (W̄)                W̄ = W / (:math:`p_a` L D)                       (section 3.4)
support stiffness (K̄p)            K̄p = :math:`k_p` C / (:math:`p_a` L D)          (section 4.1)
support damping (C̄p)              C̄p = 2 :math:`c_p` C³ / (μ R² L D)              (section 4.1)
supply pressure ratio (P̄s)        P̄s = :math:`p_s/p_a = (p_{gauge} + p_a)/p_a`    (section 6)
feeding parameter (:math:`Λ_s`)   orifice: 6 μ N a² √(ℜT) / (:math:`p_a` C³);
                                  inherent: 6 μ N d √(ℜT) / (:math:`p_a` C²)      (section 6.1)
================================  ======================================================

Four independent thesis numbers (Q = 524.9 of the printout, the O-ring table,
"15 per cent of critical" and the c/k ratios of section 4.1) agree on one air
viscosity, :data:`AIR_VISCOSITY_REYN` = 2.62 × 10⁻⁹ reyn, which is the default.

Examples
--------
>>> from gbcore.model.units import compressibility_number
>>> from gbcore.model.units import speed_rpm_from_compressibility
>>> # the rig at 60,365 rpm
>>> round(compressibility_number(60365.0, radius_in=0.5, clearance_in=0.0013), 4)
1.0
>>> round(speed_rpm_from_compressibility(0.5, radius_in=0.5, clearance_in=0.0013))
30182
"""
from __future__ import annotations

import math


from ..theory.checks import check_array, check_non_negative, check_positive
from . import groups_si as _si

#: metres per inch
METRE_PER_INCH = 0.0254
#: standard gravity, m/s² (exact; the pound-force is the weight of a pound under it)
STANDARD_GRAVITY_SI = 9.80665
#: standard gravity, in/s² (converts a weight in lbf to a mass in lbf s²/in): 386.0886 in/s²
GRAVITY_IN_S2 = STANDARD_GRAVITY_SI / METRE_PER_INCH
#: ambient pressure used throughout the thesis, psi
AMBIENT_PSI = 14.7
#: air viscosity that reproduces the thesis' own numbers, reyn (lbf s/in²); about 20 °C
AIR_VISCOSITY_REYN = 2.62e-9
#: specific gas constant of air, J/(kg K)
AIR_GAS_CONSTANT_SI = 287.05
#: adiabatic exponent of air
AIR_ADIABATIC_EXPONENT = 1.4

#: newtons per pound-force
NEWTON_PER_LBF = 4.4482216152605
#: pascals per psi
PASCAL_PER_PSI = NEWTON_PER_LBF / METRE_PER_INCH**2
#: pascal-seconds per reyn
PASCAL_SECOND_PER_REYN = PASCAL_PER_PSI
#: pascals per bar
PASCAL_PER_BAR = 1.0e5
#: gravity in m/s² (a weight in lbf is a mass in lb)
GRAVITY_SI = STANDARD_GRAVITY_SI
#: kilograms per pound (mass), 0.45359237: the mass whose weight is 1 lbf under standard gravity
KG_PER_LB = NEWTON_PER_LBF / GRAVITY_SI
#: 0 °C in kelvin
ZERO_CELSIUS_K = 273.15
#: N/m per lbf/in (also N s/m per lbf s/in) and kg per lbf s²/in: the inch layer's conversions to SI
_N_M_PER_LBF_IN = NEWTON_PER_LBF / METRE_PER_INCH
_KG_PER_LBF_S2_IN = NEWTON_PER_LBF / METRE_PER_INCH


def _finite_values(name: str, value):
    """A finite real number, or an array of them (as an array), through :func:`gbcore.theory.checks.check_array`."""
    return check_array(name, value, low=None)


# --------------------------------------------------------------------------- speed

def angular_speed_from_rpm(speed_rpm: float) -> float:
    """Angular speed ω in rad/s from a speed in rev/min (rpm ≥ 0).

    Examples
    --------
    >>> round(angular_speed_from_rpm(60.0), 6)
    6.283185
    """
    return check_non_negative("speed_rpm", speed_rpm, "rpm") * 2.0 * math.pi / 60.0


def compressibility_number(speed_rpm: float, radius_in: float, clearance_in: float,
                           viscosity_reyn: float = AIR_VISCOSITY_REYN,
                           ambient_psi: float = AMBIENT_PSI) -> float:
    """Compressibility (bearing) number Λ = 6 μ ω / :math:`p_a` (R/C)² (thesis nomenclature).

    Parameters
    ----------
    speed_rpm : float
        Journal speed, rpm (≥ 0).
    radius_in, clearance_in : float
        Journal radius R and radial clearance C, in.
    viscosity_reyn : float
        Gas viscosity μ, reyn (lbf s/in²).
    ambient_psi : float
        Ambient pressure :math:`p_a`, psi (absolute).

    Examples
    --------
    >>> round(compressibility_number(60365.0, 0.5, 0.0013), 4)
    1.0
    """
    omega = angular_speed_from_rpm(speed_rpm)
    R = check_positive("radius_in", radius_in, "in")
    C = check_positive("clearance_in", clearance_in, "in")
    mu = check_positive("viscosity_reyn", viscosity_reyn, "reyn")
    pa = check_positive("ambient_psi", ambient_psi, "psi")
    return _si.compressibility(omega, R * METRE_PER_INCH, C * METRE_PER_INCH, mu * PASCAL_SECOND_PER_REYN,
                               pa * PASCAL_PER_PSI)


def speed_rpm_from_compressibility(compressibility: float, radius_in: float, clearance_in: float,
                                   viscosity_reyn: float = AIR_VISCOSITY_REYN,
                                   ambient_psi: float = AMBIENT_PSI) -> float:
    """Speed in rpm at compressibility number Λ; the inverse of :func:`compressibility_number`.

    N = (60 / 2π) Λ :math:`p_a` C² / (6 μ R²)   (thesis chapter 6).

    Examples
    --------
    >>> round(speed_rpm_from_compressibility(1.0, 0.5, 0.0013))
    60365
    """
    lam = check_non_negative("compressibility", compressibility)
    R = check_positive("radius_in", radius_in, "in")
    C = check_positive("clearance_in", clearance_in, "in")
    mu = check_positive("viscosity_reyn", viscosity_reyn, "reyn")
    pa = check_positive("ambient_psi", ambient_psi, "psi")
    omega = _si.angular_speed(lam, R * METRE_PER_INCH, C * METRE_PER_INCH, mu * PASCAL_SECOND_PER_REYN,
                              pa * PASCAL_PER_PSI)
    return omega * 60.0 / (2.0 * math.pi)


# --------------------------------------------------------------------------- masses and loads

def mass_from_weight(weight_lbf: float) -> float:
    """Mass in lbf s²/in from a weight in lbf (standard gravity).

    Examples
    --------
    >>> round(mass_from_weight(386.0885826771654), 6)
    1.0
    """
    return check_positive("weight_lbf", weight_lbf, "lbf") / GRAVITY_IN_S2


def rotor_mass_parameter(rotor_weight_lbf: float, length_in: float, diameter_in: float,
                         clearance_in: float, viscosity_reyn: float = AIR_VISCOSITY_REYN,
                         ambient_psi: float = AMBIENT_PSI) -> float:
    """Dimensionless rotor mass per bearing, Q = 2 :math:`m_r p_a` C⁵ / (μ² R⁴ L D) (thesis Q, section 3.4).

    Equivalently Q = 72 :math:`m_r` C ω² / (Λ² :math:`p_a` L D), which is how the mass term
    γ²Λ²Q/72 of eq. 3.2.4 arises.  ``rotor_weight_lbf`` is the rotor weight
    carried by one bearing, lbf; lengths in in; viscosity in reyn; :math:`p_a` in psi.

    Examples
    --------
    >>> round(rotor_mass_parameter(2.85, 1.0, 1.0, 0.0013), 2)
    1878.19
    """
    m = mass_from_weight(rotor_weight_lbf)
    L = check_positive("length_in", length_in, "in")
    D = check_positive("diameter_in", diameter_in, "in")
    C = check_positive("clearance_in", clearance_in, "in")
    mu = check_positive("viscosity_reyn", viscosity_reyn, "reyn")
    pa = check_positive("ambient_psi", ambient_psi, "psi")
    return _si.rotor_mass(m * _KG_PER_LBF_S2_IN, L * METRE_PER_INCH, D * METRE_PER_INCH, C * METRE_PER_INCH,
                          mu * PASCAL_SECOND_PER_REYN, pa * PASCAL_PER_PSI)


def load_parameter(load_lbf: float, length_in: float, diameter_in: float,
                   ambient_psi: float = AMBIENT_PSI) -> float:
    """Dimensionless load per bearing W̄ = W / (:math:`p_a` L D) (thesis W̄, section 3.4). Load in lbf, lengths in in.

    Examples
    --------
    >>> round(load_parameter(2.85, 1.0, 1.0), 4)
    0.1939
    """
    W = check_non_negative("load_lbf", load_lbf, "lbf")
    L = check_positive("length_in", length_in, "in")
    D = check_positive("diameter_in", diameter_in, "in")
    pa = check_positive("ambient_psi", ambient_psi, "psi")
    return _si.load(W * NEWTON_PER_LBF, L * METRE_PER_INCH, D * METRE_PER_INCH, pa * PASCAL_PER_PSI)


def mass_ratio(bearing_weight_lbf: float, rotor_weight_lbf: float) -> float:
    """Mass ratio :math:`m_b/m_r` (thesis m̄), both weights per bearing in lbf.

    Examples
    --------
    >>> round(mass_ratio(1.1, 2.85), 4)
    0.386
    """
    return check_positive("bearing_weight_lbf", bearing_weight_lbf, "lbf") / check_positive(
        "rotor_weight_lbf", rotor_weight_lbf, "lbf")


# --------------------------------------------------------------------------- support

def support_stiffness_parameter(stiffness_lbf_in: float, length_in: float, diameter_in: float,
                                clearance_in: float, ambient_psi: float = AMBIENT_PSI) -> float:
    """Dimensionless support stiffness K̄p = :math:`k_p` C / (:math:`p_a` L D) (thesis K̄p, section 4.1).

    ``stiffness_lbf_in`` is the total radial stiffness of the support of one
    bearing (both O-rings), lbf/in.

    Examples
    --------
    >>> round(support_stiffness_parameter(31600.0, 1.0, 1.0, 0.0013), 3)
    2.795
    """
    k = check_non_negative("stiffness_lbf_in", stiffness_lbf_in, "lbf/in")
    L = check_positive("length_in", length_in, "in")
    D = check_positive("diameter_in", diameter_in, "in")
    C = check_positive("clearance_in", clearance_in, "in")
    pa = check_positive("ambient_psi", ambient_psi, "psi")
    return _si.support_stiffness(k * _N_M_PER_LBF_IN, L * METRE_PER_INCH, D * METRE_PER_INCH, C * METRE_PER_INCH,
                                 pa * PASCAL_PER_PSI)


def support_damping_parameter(damping_lbf_s_in: float, length_in: float, diameter_in: float,
                              clearance_in: float, viscosity_reyn: float = AIR_VISCOSITY_REYN) -> float:
    """Dimensionless support damping C̄p = 2 :math:`c_p` C³ / (μ R² L D) (thesis C̄p, section 4.1).

    Equivalently C̄p = 12 :math:`c_p` C ω / (Λ :math:`p_a` L D), which gives the term
    jγΛC̄p/12 of eq. 3.2.4.  ``damping_lbf_s_in`` is the total viscous damping of
    the support of one bearing, lbf s/in.

    Examples
    --------
    >>> round(support_damping_parameter(23.2, 1.0, 1.0, 0.0013), 1)
    155.6
    """
    c = check_non_negative("damping_lbf_s_in", damping_lbf_s_in, "lbf s/in")
    L = check_positive("length_in", length_in, "in")
    D = check_positive("diameter_in", diameter_in, "in")
    C = check_positive("clearance_in", clearance_in, "in")
    mu = check_positive("viscosity_reyn", viscosity_reyn, "reyn")
    return _si.support_damping(c * _N_M_PER_LBF_IN, L * METRE_PER_INCH, D * METRE_PER_INCH, C * METRE_PER_INCH,
                               mu * PASCAL_SECOND_PER_REYN)


def support_stiffness_from_parameter(kp: float, length_in: float, diameter_in: float,
                                     clearance_in: float, ambient_psi: float = AMBIENT_PSI) -> float:
    """Support stiffness in lbf/in from K̄p; inverse of :func:`support_stiffness_parameter`.

    Examples
    --------
    >>> round(support_stiffness_from_parameter(2.7946, 1.0, 1.0, 0.0013))
    31600
    """
    k = check_non_negative("kp", kp)
    L = check_positive("length_in", length_in, "in")
    D = check_positive("diameter_in", diameter_in, "in")
    C = check_positive("clearance_in", clearance_in, "in")
    pa = check_positive("ambient_psi", ambient_psi, "psi")
    return _si.support_stiffness_from_group(k, L * METRE_PER_INCH, D * METRE_PER_INCH, C * METRE_PER_INCH,
                                            pa * PASCAL_PER_PSI) / _N_M_PER_LBF_IN


def support_damping_from_parameter(cp: float, length_in: float, diameter_in: float,
                                   clearance_in: float, viscosity_reyn: float = AIR_VISCOSITY_REYN) -> float:
    """Support damping in lbf s/in from C̄p; inverse of :func:`support_damping_parameter`.

    Examples
    --------
    >>> round(support_damping_from_parameter(155.63, 1.0, 1.0, 0.0013), 2)
    23.2
    """
    c = check_non_negative("cp", cp)
    L = check_positive("length_in", length_in, "in")
    D = check_positive("diameter_in", diameter_in, "in")
    C = check_positive("clearance_in", clearance_in, "in")
    mu = check_positive("viscosity_reyn", viscosity_reyn, "reyn")
    return _si.support_damping_from_group(c, L * METRE_PER_INCH, D * METRE_PER_INCH, C * METRE_PER_INCH,
                                          mu * PASCAL_SECOND_PER_REYN) / _N_M_PER_LBF_IN


def damping_to_stiffness_time(cp_over_kp: float, radius_in: float, clearance_in: float,
                              viscosity_reyn: float = AIR_VISCOSITY_REYN,
                              ambient_psi: float = AMBIENT_PSI) -> float:
    """Dimensional ratio :math:`c_p/k_p` in seconds from the dimensionless ratio C̄p/K̄p (section 4.1).

    c/k = (C̄p/K̄p) μ R² / (2 C² :math:`p_a`).

    Examples
    --------
    >>> round(damping_to_stiffness_time(155.63 / 2.7946, 0.5, 0.0013) * 1e3, 4)
    0.7341
    """
    r = check_non_negative("cp_over_kp", cp_over_kp)
    R = check_positive("radius_in", radius_in, "in")
    C = check_positive("clearance_in", clearance_in, "in")
    mu = check_positive("viscosity_reyn", viscosity_reyn, "reyn")
    pa = check_positive("ambient_psi", ambient_psi, "psi")
    return _si.damping_to_stiffness_time(r, R * METRE_PER_INCH, C * METRE_PER_INCH, mu * PASCAL_SECOND_PER_REYN,
                                         pa * PASCAL_PER_PSI)


def support_damping_fraction_of_critical(kp: float, cp: float, rotor_mass_param: float) -> float:
    """Support damping as a fraction of the critical rate of the rotor mass on the support (section 4.1).

    In the dimensionless equations of motion (3.2.4) the support contributes
    K̄p + jγΛC̄p/12 and the rotor inertia γ²Λ²Q/72; the critical damping of
    that oscillator gives ζ = (C̄p/12) / (2 √(K̄p Q / 72)).

    Examples
    --------
    >>> round(support_damping_fraction_of_critical(2.7946, 155.63, 1878.19), 3)
    0.759
    """
    k = check_positive("kp", kp)
    c = check_non_negative("cp", cp)
    q = check_positive("rotor_mass_param", rotor_mass_param)
    return (c / 12.0) / (2.0 * math.sqrt(k * q / 72.0))


# --------------------------------------------------------------------------- inverse groups, film coefficients, SI (ROSS cross-check)

def angular_speed_from_compressibility(compressibility: float, radius_in: float, clearance_in: float,
                                       viscosity_reyn: float = AIR_VISCOSITY_REYN,
                                       ambient_psi: float = AMBIENT_PSI) -> float:
    """Journal angular speed ω in rad/s at compressibility number Λ: ω = Λ :math:`p_a` C² / (6 μ R²).

    The inverse of :func:`compressibility_number` in rad/s (not rpm).  This is the
    time scale of Λ: the dimensionless time of eq. 3.2.4 is τ = ωt.  Lengths in in,
    viscosity in reyn, :math:`p_a` in psi.

    Examples
    --------
    >>> round(angular_speed_from_compressibility(1.0, 0.5, 0.0013), 1)
    6321.4
    """
    lam = check_non_negative("compressibility", compressibility)
    R = check_positive("radius_in", radius_in, "in")
    C = check_positive("clearance_in", clearance_in, "in")
    mu = check_positive("viscosity_reyn", viscosity_reyn, "reyn")
    pa = check_positive("ambient_psi", ambient_psi, "psi")
    return _si.angular_speed(lam, R * METRE_PER_INCH, C * METRE_PER_INCH, mu * PASCAL_SECOND_PER_REYN,
                             pa * PASCAL_PER_PSI)


def rotor_mass_from_parameter(rotor_mass_param: float, length_in: float, diameter_in: float,
                              clearance_in: float, viscosity_reyn: float = AIR_VISCOSITY_REYN,
                              ambient_psi: float = AMBIENT_PSI) -> float:
    """Rotor mass per bearing :math:`m_r` in lbf s²/in from Q; inverse of :func:`rotor_mass_parameter`.

    :math:`m_r` = Q μ² R⁴ L D / (2 :math:`p_a` C⁵)  (section 3.4).  Lengths in in, viscosity in
    reyn, :math:`p_a` in psi.

    Examples
    --------
    >>> round(rotor_mass_from_parameter(1878.19, 1.0, 1.0, 0.0013) * GRAVITY_IN_S2, 3)
    2.85
    """
    q = check_positive("rotor_mass_param", rotor_mass_param)
    L = check_positive("length_in", length_in, "in")
    D = check_positive("diameter_in", diameter_in, "in")
    C = check_positive("clearance_in", clearance_in, "in")
    mu = check_positive("viscosity_reyn", viscosity_reyn, "reyn")
    pa = check_positive("ambient_psi", ambient_psi, "psi")
    return _si.rotor_mass_from_group(q, L * METRE_PER_INCH, D * METRE_PER_INCH, C * METRE_PER_INCH,
                                     mu * PASCAL_SECOND_PER_REYN, pa * PASCAL_PER_PSI) / _KG_PER_LBF_S2_IN


def film_stiffness_from_coefficient(stiffness_coefficient, length_in: float, diameter_in: float,
                                    clearance_in: float, ambient_psi: float = AMBIENT_PSI):
    """Film stiffness k in lbf/in from the dimensionless K̄ = k C/(:math:`p_a` L D) (eqs 2.3.29-2.3.36).

    Any sign (cross-coupled terms are negative as often as not); a float or a
    numpy array (e.g. the 2×2 matrix of :func:`gbcore.theory.film.dynamic_coefficients`).
    Lengths in in, :math:`p_a` in psi.

    Examples
    --------
    >>> round(film_stiffness_from_coefficient(1.0, 1.0, 1.0, 0.0013))
    11308
    """
    k = _finite_values("stiffness_coefficient", stiffness_coefficient)
    L = check_positive("length_in", length_in, "in")
    D = check_positive("diameter_in", diameter_in, "in")
    C = check_positive("clearance_in", clearance_in, "in")
    pa = check_positive("ambient_psi", ambient_psi, "psi")
    return _si.film_stiffness(k, L * METRE_PER_INCH, D * METRE_PER_INCH, C * METRE_PER_INCH,
                              pa * PASCAL_PER_PSI) / _N_M_PER_LBF_IN


def film_damping_from_coefficient(damping_coefficient, compressibility: float, length_in: float,
                                  diameter_in: float, clearance_in: float,
                                  viscosity_reyn: float = AIR_VISCOSITY_REYN):
    """Film damping c in lbf s/in from the dimensionless C̄ = c C ω/(:math:`p_a` L D) at compressibility number Λ.

    With ω from :func:`angular_speed_from_compressibility`,
    c = C̄ :math:`p_a` L D/(C ω) = 6 μ R² L D C̄ / (Λ C³): the same C̄ means less damping
    at a higher speed.  (The support's C̄p is normalised without ω; a film C̄
    acts like a support C̄p = 12 C̄/Λ, cf. eq. 3.2.4.)  Any sign; a float or a
    numpy array.  Lengths in in, viscosity in reyn; Λ > 0.

    Examples
    --------
    >>> float(round(film_damping_from_coefficient(1.0, 1.0, 1.0, 1.0, 0.0013), 4))
    1.7888
    """
    c = _finite_values("damping_coefficient", damping_coefficient)
    lam = check_positive("compressibility", compressibility)
    L = check_positive("length_in", length_in, "in")
    D = check_positive("diameter_in", diameter_in, "in")
    C = check_positive("clearance_in", clearance_in, "in")
    mu = check_positive("viscosity_reyn", viscosity_reyn, "reyn")
    return _si.film_damping(c, lam, L * METRE_PER_INCH, D * METRE_PER_INCH, C * METRE_PER_INCH,
                            mu * PASCAL_SECOND_PER_REYN) / _N_M_PER_LBF_IN


def si_from_lbf_per_in(stiffness_lbf_in):
    """Stiffness in N/m from lbf/in (float or array); inverse of :func:`lbf_per_in_from_si`.

    Examples
    --------
    >>> float(round(si_from_lbf_per_in(1.0), 3))
    175.127
    """
    return _finite_values("stiffness_lbf_in", stiffness_lbf_in) * (NEWTON_PER_LBF / METRE_PER_INCH)


def si_from_lbf_s_per_in(damping_lbf_s_in):
    """Damping in N s/m from lbf s/in (float or array); inverse of :func:`lbf_s_per_in_from_si`.

    Examples
    --------
    >>> float(round(si_from_lbf_s_per_in(1.0), 3))
    175.127
    """
    return _finite_values("damping_lbf_s_in", damping_lbf_s_in) * (NEWTON_PER_LBF / METRE_PER_INCH)


def kg_from_lbf_s2_per_in(mass_lbf_s2_in: float) -> float:
    """Mass in kg from lbf s²/in (1 lbf s²/in = 175.1 kg).

    Examples
    --------
    >>> round(kg_from_lbf_s2_per_in(1.0), 2)
    175.13
    """
    return check_positive("mass_lbf_s2_in", mass_lbf_s2_in, "lbf s²/in") * (NEWTON_PER_LBF / METRE_PER_INCH)


# --------------------------------------------------------------------------- pressures and feeding

def supply_pressure_ratio(gauge_psi: float, ambient_psi: float = AMBIENT_PSI) -> float:
    """Supply pressure ratio P̄s = :math:`(p_{gauge} + p_a)/p_a` from a gauge pressure in psig (chapter 6).

    Examples
    --------
    >>> round(supply_pressure_ratio(45.0), 4)
    4.0612
    """
    g = check_non_negative("gauge_psi", gauge_psi, "psig")
    pa = check_positive("ambient_psi", ambient_psi, "psi")
    return (g + pa) / pa


def gauge_psi_from_ratio(ratio: float, ambient_psi: float = AMBIENT_PSI) -> float:
    """Gauge pressure in psig from the supply pressure ratio P̄s (≥ 1).

    Examples
    --------
    >>> round(gauge_psi_from_ratio(supply_pressure_ratio(45.0)), 10)
    45.0
    """
    r = check_positive("ratio", ratio)
    if r < 1.0:
        raise ValueError(f"ratio must be >= 1 (supply at or above ambient); got {ratio!r}")
    return (r - 1.0) * check_positive("ambient_psi", ambient_psi, "psi")


def sqrt_gas_constant_temperature(temperature_c: float = 20.0,
                                  gas_constant_si: float = AIR_GAS_CONSTANT_SI) -> float:
    """√(ℜT) in in/s for a gas at ``temperature_c`` °C (ℜ in J/(kg K)).

    Examples
    --------
    >>> round(sqrt_gas_constant_temperature(20.0), 1)
    11420.6
    """
    t = float(temperature_c) + 273.15
    check_positive("absolute temperature", t, "K")
    return math.sqrt(check_positive("gas_constant_si", gas_constant_si, "J/(kg K)") * t) / METRE_PER_INCH


def feeding_parameter(kind: str, n_holes: int, hole_diameter_in: float, clearance_in: float,
                      temperature_c: float = 20.0, viscosity_reyn: float = AIR_VISCOSITY_REYN,
                      ambient_psi: float = AMBIENT_PSI) -> float:
    """Feeding parameter :math:`Λ_s` of the restrictors (thesis nomenclature and section 6.1).

    orifice:  :math:`Λ_s` = 6 μ N a² √(ℜT) / (:math:`p_a` C³), a = hole radius;
    inherent: :math:`Λ_s` = 6 μ N d √(ℜT) / (:math:`p_a` C²), d = hole diameter (curtain area π d h).

    ``kind`` is ``"orifice"`` or ``"inherent"``; lengths in in, viscosity in reyn, :math:`p_a` in psi.

    Examples
    --------
    >>> round(feeding_parameter('inherent', 8, 0.0135, 0.0013), 4)
    0.7805
    """
    if kind not in ("orifice", "inherent"):
        raise ValueError(f"kind must be 'orifice' or 'inherent'; got {kind!r}")
    if isinstance(n_holes, bool) or int(n_holes) != n_holes or n_holes < 1:
        raise ValueError(f"n_holes must be a whole number >= 1; got {n_holes!r}")
    d = check_positive("hole_diameter_in", hole_diameter_in, "in")
    C = check_positive("clearance_in", clearance_in, "in")
    mu = check_positive("viscosity_reyn", viscosity_reyn, "reyn")
    pa = check_positive("ambient_psi", ambient_psi, "psi")
    srt = sqrt_gas_constant_temperature(temperature_c) * METRE_PER_INCH
    return _si.feeding_parameter(kind, n_holes, d * METRE_PER_INCH, C * METRE_PER_INCH, mu * PASCAL_SECOND_PER_REYN,
                                 pa * PASCAL_PER_PSI, srt)


# --------------------------------------------------------------------------- SI helpers

def si_from_inch(length_in: float) -> float:
    """Length in metres from inches.

    Examples
    --------
    >>> si_from_inch(1.0)
    0.0254
    """
    return float(length_in) * METRE_PER_INCH


def inch_from_si(length_m: float) -> float:
    """Length in inches from metres.

    Examples
    --------
    >>> inch_from_si(0.0254)
    1.0
    """
    return float(length_m) / METRE_PER_INCH


def psi_from_pascal(pressure_pa: float) -> float:
    """Pressure in psi from Pa.

    Examples
    --------
    >>> round(psi_from_pascal(101352.9322), 4)
    14.7
    """
    return float(pressure_pa) / PASCAL_PER_PSI


def reyn_from_pascal_second(viscosity_pa_s: float) -> float:
    """Viscosity in reyn (lbf s/in²) from Pa s.

    Examples
    --------
    >>> round(reyn_from_pascal_second(1.8064e-5) * 1e9, 3)
    2.62
    """
    return float(viscosity_pa_s) / PASCAL_SECOND_PER_REYN


def lbf_from_newton(force_n: float) -> float:
    """Force in lbf from N.

    Examples
    --------
    >>> round(lbf_from_newton(4.4482216152605), 12)
    1.0
    """
    return float(force_n) / NEWTON_PER_LBF


def lbf_per_in_from_si(stiffness_n_m: float) -> float:
    """Stiffness in lbf/in from N/m.

    Examples
    --------
    >>> round(lbf_per_in_from_si(si_from_lbf_per_in(31600.0)), 9)
    31600.0
    """
    return float(stiffness_n_m) * METRE_PER_INCH / NEWTON_PER_LBF


def lbf_s_per_in_from_si(damping_n_s_m: float) -> float:
    """Damping in lbf s/in from N s/m.

    Examples
    --------
    >>> round(lbf_s_per_in_from_si(4062.94), 3)
    23.2
    """
    return float(damping_n_s_m) * METRE_PER_INCH / NEWTON_PER_LBF


def weight_lbf_from_kg(mass_kg: float) -> float:
    """Weight in lbf of a mass in kg under standard gravity.

    Examples
    --------
    >>> round(weight_lbf_from_kg(1.0), 4)
    2.2046
    """
    return float(mass_kg) * STANDARD_GRAVITY_SI / NEWTON_PER_LBF


# --------------------------------------------------------------------------- added for chapters 4 and 6 (rig, design)

#: Sutherland's law for air: reference viscosity (Pa s) at the reference temperature (K), and Sutherland's constant (K)
SUTHERLAND_AIR_REFERENCE_PA_S = 1.716e-5
SUTHERLAND_AIR_REFERENCE_K = 273.15
SUTHERLAND_AIR_CONSTANT_K = 110.4
#: cubic inches per cubic foot
CUBIC_INCH_PER_CUBIC_FOOT = 1728.0
#: watts per in lbf/s
WATT_PER_IN_LBF_PER_S = NEWTON_PER_LBF * METRE_PER_INCH


def air_viscosity_reyn(temperature_c: float) -> float:
    """Viscosity of air in reyn (lbf s/in²) at ``temperature_c`` °C, by Sutherland's law.

    :math:`μ = μ_{ref} (T/T_{ref})^{3/2} (T_{ref} + S)/(T + S)` with :math:`μ_{ref}` = 1.716 × 10⁻⁵ Pa s
    at :math:`T_{ref}` = 273.15 K and S = 110.4 K.  At 20 °C this gives 2.63 × 10⁻⁹ reyn, within
    0.4 % of :data:`AIR_VISCOSITY_REYN`, the value the thesis' own numbers imply.

    Examples
    --------
    >>> round(air_viscosity_reyn(20.0) * 1e9, 3)
    2.63
    """
    t = float(temperature_c) + 273.15
    check_positive("absolute temperature", t, "K")
    tr, s = SUTHERLAND_AIR_REFERENCE_K, SUTHERLAND_AIR_CONSTANT_K
    mu = SUTHERLAND_AIR_REFERENCE_PA_S * (t / tr) ** 1.5 * (tr + s) / (t + s)
    return reyn_from_pascal_second(mu)


def frequency_hz_from_rpm(speed_rpm: float) -> float:
    """Frequency in Hz (c/s) of a speed in rev/min (≥ 0).

    Examples
    --------
    >>> frequency_hz_from_rpm(60000.0)
    1000.0
    """
    return check_non_negative("speed_rpm", speed_rpm, "rpm") / 60.0


def gauge_psi_from_bar(gauge_bar: float) -> float:
    """Gauge pressure in psig from a gauge pressure in bar (≥ 0).

    Examples
    --------
    >>> round(gauge_psi_from_bar(3.0), 3)
    43.511
    """
    return check_non_negative("gauge_bar", gauge_bar, "bar") * PASCAL_PER_BAR / PASCAL_PER_PSI


def cubic_in_per_s_from_cfm(flow_cfm: float) -> float:
    """Volumetric flow in in³/s from cubic feet per minute (≥ 0).

    Examples
    --------
    >>> round(cubic_in_per_s_from_cfm(1.0), 4)
    28.8
    """
    return check_non_negative("flow_cfm", flow_cfm, "ft³/min") * CUBIC_INCH_PER_CUBIC_FOOT / 60.0


def watt_from_in_lbf_per_s(power_in_lbf_s: float) -> float:
    """Power in W from in lbf/s.

    Examples
    --------
    >>> round(watt_from_in_lbf_per_s(1.0), 4)
    0.113
    """
    return float(power_in_lbf_s) * WATT_PER_IN_LBF_PER_S


def gas_density(pressure_psi: float, temperature_c: float = 20.0,
                gas_constant_si: float = AIR_GAS_CONSTANT_SI) -> float:
    """Density ρ = p/(ℜT) of a perfect gas, in lbf s²/in⁴ (the inch-lbf-s mass unit per in³).

    ``pressure_psi`` absolute; ℜT from :func:`sqrt_gas_constant_temperature` (in²/s²).

    Examples
    --------
    >>> round(gas_density(14.7) * 1e8, 3)
    11.27
    """
    p = check_positive("pressure_psi", pressure_psi, "psi")
    return p / sqrt_gas_constant_temperature(temperature_c, gas_constant_si) ** 2


def mass_lbf_s2_in_from_kg(mass_kg: float) -> float:
    """Mass in lbf s²/in from kg (1 lbf s²/in = 175.1 kg).

    Examples
    --------
    >>> round(mass_lbf_s2_in_from_kg(175.12683524647636), 6)
    1.0
    """
    return float(mass_kg) * METRE_PER_INCH / NEWTON_PER_LBF
