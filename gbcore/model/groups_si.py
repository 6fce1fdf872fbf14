"""The thesis' dimensionless groups from SI quantities: the one place they are computed.

:class:`gbcore.model.bearing.Bearing` forms its :class:`~gbcore.model.bearing.Groups`
with these functions; the inch-lbf functions of :mod:`gbcore.model.units` convert
their arguments to SI and call them (they compute nothing of their own).  Inputs
are SI (m, kg, N, Pa, Pa s, rad/s, N/m, N s/m) and already checked by the caller.

=================================  ================================================  ============
group (thesis symbol)              definition (SI)                                   source
=================================  ================================================  ============
compressibility number Λ           :math:`6 μ ω / p_a (R/C)^2`                       nomenclature
feeding parameter :math:`Λ_s`      orifice :math:`6 μ N a^2 √(ℜT)/(p_a C^3)`;        section 6.1
                                   inherent :math:`6 μ N d √(ℜT)/(p_a C^2)`
load W̄                             :math:`W / (p_a L D)`                             section 3.4
rotor mass Q                       :math:`2 m_r p_a C^5 / (μ^2 R^4 L D)`             section 3.4
support stiffness K̄p               :math:`k_p C / (p_a L D)`                         section 4.1
support damping C̄p                 :math:`2 c_p C^3 / (μ R^2 L D)`                   section 4.1
=================================  ================================================  ============

For example:

The thesis' rig (R = 0.5 in, C = 0.0013 in, μ = 2.62 × 10⁻⁹ reyn, :math:`p_a` = 14.7 psi) at 60,365 rpm is Λ = 1:

>>> import math
>>> R, C, mu, pa = 0.0127, 3.302e-5, 1.8064e-5, 101352.9
>>> round(compressibility(60365 * 2 * math.pi / 60, R, C, mu, pa), 3)
1.0

Examples
--------
>>> from gbcore.model.groups_si import compressibility, load
>>> # Λ of the rig at 60,365 rpm
>>> round(compressibility(6321.4, 0.0127, 3.302e-5, 1.8064e-5, 101352.9), 4)
1.0
>>> # W̄ of its 2.85 lbf
>>> round(load(12.677, 0.0254, 0.0254, 101352.9), 4)
0.1939
"""
from __future__ import annotations

import math

__all__ = ["compressibility", "angular_speed", "load", "rotor_mass", "rotor_mass_from_group", "support_stiffness",
           "support_stiffness_from_group", "support_damping", "support_damping_from_group",
           "damping_to_stiffness_time", "feeding_parameter", "film_stiffness", "film_damping"]


def compressibility(omega, radius, clearance, viscosity, ambient_pressure):
    """:math:`Λ = 6 μ ω/p_a (R/C)^2` (nomenclature) at the journal speed ω, rad/s.

    Examples
    --------
    >>> round(compressibility(6321.4, 0.0127, 3.302e-5, 1.8064e-5, 101352.9), 4)     # the rig at 60,365 rpm
    1.0
    """
    return 6.0 * viscosity * omega / ambient_pressure * (radius / clearance) ** 2


def angular_speed(lam, radius, clearance, viscosity, ambient_pressure):
    """ω in rad/s at Λ: :math:`ω = Λ p_a C^2/(6 μ R^2)`, the inverse of :func:`compressibility`.

    Examples
    --------
    >>> round(angular_speed(1.0, 0.0127, 3.302e-5, 1.8064e-5, 101352.9) * 60 / (2 * math.pi))   # rpm at Λ = 1
    60366
    """
    return lam * ambient_pressure * clearance**2 / (6.0 * viscosity * radius**2)


def load(force, length, diameter, ambient_pressure):
    """W̄ = :math:`W/(p_a L D)` (section 3.4).

    Examples
    --------
    >>> round(load(12.677, 0.0254, 0.0254, 101352.9), 4)          # the rig: 2.85 lbf on a 1 in × 1 in bearing
    0.1939
    """
    return force / (ambient_pressure * length * diameter)


def rotor_mass(mass, length, diameter, clearance, viscosity, ambient_pressure):
    """Q = :math:`2 m_r p_a C^5/(μ^2 R^4 L D)` (section 3.4); equivalently :math:`72 m_r C ω^2/(Λ^2 p_a L D)`, the
    mass term γ²Λ²Q/72 of eq. 3.2.4.

    Examples
    --------
    >>> round(rotor_mass(1.2927, 0.0254, 0.0254, 3.302e-5, 1.8064e-5, 101352.9), 1)   # the rig's Q
    1878.2
    """
    r = diameter / 2.0
    return 2.0 * mass * ambient_pressure * clearance**5 / (viscosity**2 * r**4 * length * diameter)


def rotor_mass_from_group(q, length, diameter, clearance, viscosity, ambient_pressure):
    """:math:`m_r` from Q, the inverse of :func:`rotor_mass`.

    Examples
    --------
    >>> round(rotor_mass_from_group(1878.2, 0.0254, 0.0254, 3.302e-5, 1.8064e-5, 101352.9), 4)   # kg
    1.2927
    """
    r = diameter / 2.0
    return q * viscosity**2 * r**4 * length * diameter / (2.0 * ambient_pressure * clearance**5)


def support_stiffness(stiffness, length, diameter, clearance, ambient_pressure):
    """K̄p = :math:`k_p C/(p_a L D)` (section 4.1); infinity (a rigid support) stays infinity.

    Examples
    --------
    >>> round(support_stiffness(5.534e6, 0.0254, 0.0254, 3.302e-5, 101352.9), 3)   # two Viton O-rings
    2.795
    >>> support_stiffness(math.inf, 0.0254, 0.0254, 3.302e-5, 101352.9)
    inf
    """
    return math.inf if math.isinf(stiffness) else stiffness * clearance / (ambient_pressure * length * diameter)


def support_stiffness_from_group(kp, length, diameter, clearance, ambient_pressure):
    """:math:`k_p` from K̄p, the inverse of :func:`support_stiffness`.

    Examples
    --------
    >>> round(support_stiffness_from_group(2.795, 0.0254, 0.0254, 3.302e-5, 101352.9) / 1e6, 3)   # MN/m
    5.535
    """
    return kp * ambient_pressure * length * diameter / clearance


def support_damping(damping, length, diameter, clearance, viscosity):
    """C̄p = :math:`2 c_p C^3/(μ R^2 L D)` (section 4.1); equivalently :math:`12 c_p C ω/(Λ p_a L D)`, the term
    jγΛC̄p/12 of eq. 3.2.4.

    Examples
    --------
    >>> round(support_damping(4062.9, 0.0254, 0.0254, 3.302e-5, 1.8064e-5), 1)   # two Viton O-rings
    155.6
    """
    r = diameter / 2.0
    return 2.0 * damping * clearance**3 / (viscosity * r**2 * length * diameter)


def support_damping_from_group(cp, length, diameter, clearance, viscosity):
    """:math:`c_p` from C̄p, the inverse of :func:`support_damping`.

    Examples
    --------
    >>> round(support_damping_from_group(155.6, 0.0254, 0.0254, 3.302e-5, 1.8064e-5))   # N s/m
    4062
    """
    r = diameter / 2.0
    return cp * viscosity * r**2 * length * diameter / (2.0 * clearance**3)


def damping_to_stiffness_time(cp_over_kp, radius, clearance, viscosity, ambient_pressure):
    """:math:`c_p/k_p` in seconds from C̄p/K̄p (section 4.1): (C̄p/K̄p) :math:`μ R^2/(2 C^2 p_a)`.

    Examples
    --------
    >>> round(damping_to_stiffness_time(155.6 / 2.795, 0.0127, 3.302e-5, 1.8064e-5, 101352.9) * 1e3, 3)   # ms
    0.734
    """
    return cp_over_kp * viscosity * radius**2 / (2.0 * clearance**2 * ambient_pressure)


def feeding_parameter(kind, holes, hole_diameter, clearance, viscosity, ambient_pressure, sqrt_rt):
    """:math:`Λ_s` (nomenclature, section 6.1): orifice :math:`6 μ N a^2 √(ℜT)/(p_a C^3)` (a the hole radius),
    inherent :math:`6 μ N d √(ℜT)/(p_a C^2)` (curtain area π d h); ``sqrt_rt`` is √(ℜT), m/s.

    Examples
    --------
    >>> round(feeding_parameter("inherent", 8, 3.429e-4, 3.302e-5, 1.8064e-5, 101352.9, math.sqrt(287.05 * 293.15)), 4)
    0.7805
    """
    if kind == "orifice":
        return 6.0 * viscosity * holes * (hole_diameter / 2.0) ** 2 * sqrt_rt / (ambient_pressure * clearance**3)
    return 6.0 * viscosity * holes * hole_diameter * sqrt_rt / (ambient_pressure * clearance**2)


def film_stiffness(coefficient, length, diameter, clearance, ambient_pressure):
    """Film stiffness k from the dimensionless K̄ = :math:`k C/(p_a L D)` (eqs 2.3.29-2.3.36).

    Examples
    --------
    >>> round(film_stiffness(1.0, 0.0254, 0.0254, 3.302e-5, 101352.9) / 1e6, 3)   # MN/m per unit K̄
    1.98
    """
    return coefficient * (ambient_pressure * length * diameter / clearance)


def film_damping(coefficient, lam, length, diameter, clearance, viscosity):
    """Film damping c from C̄ = :math:`c C ω/(p_a L D)` at Λ: c = 6 μ R² L D C̄/(Λ C³).

    Examples
    --------
    >>> round(film_damping(1.0, 1.0, 0.0254, 0.0254, 3.302e-5, 1.8064e-5))          # N s/m per unit C̄ at Λ = 1
    313
    """
    r = diameter / 2.0
    return coefficient * (6.0 * viscosity * r**2 * length * diameter / (lam * clearance**3))
