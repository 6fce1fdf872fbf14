"""The rig's drive turbine and its bearing friction (section 4.2.2), in inch-lbf-s units.

Petroff's friction of the concentric bearings (:func:`petroff_power_loss`)
against the power of the impulse air turbine (:class:`DriveTurbine`), the speed
at which they balance (:func:`turbine_balance_speed`) and the turbine efficiency
the rig's 42,500 rpm implies (:func:`efficiency_for_speed`).

Examples
--------
>>> from gbcore.thesis.turbine import petroff_power_loss, turbine_balance_speed
>>> # in lbf/s of one bearing at 30,000 rpm
>>> round(petroff_power_loss(30000.0, 1.0, 1.0, 0.0013), 2)
15.62
>>> round(turbine_balance_speed())                                # rpm
171020
"""
from __future__ import annotations

import math
from dataclasses import dataclass, replace

import numpy as np

from ..model import units
from ..model.bearing import AIR, Gas
from ..theory.checks import check_positive
from .cases import TABLE_I, RigTable


def petroff_power_loss(speed_rpm, diameter_in: float, length_in: float, clearance_in: float,
                       viscosity_reyn: float = units.AIR_VISCOSITY_REYN):
    """Friction power of one concentric (lightly loaded) bearing by Petroff's law, in lbf/s (section 4.2.2).

    E = μπ³D³LN²/C with N in rev/s: the shear stress μωR/C on the area πDL
    at the surface speed ωR.  Inch-lbf-s units in (rpm, in, reyn); in lbf/s
    out (1 in lbf/s = 0.113 W, :func:`gbcore.model.units.watt_from_in_lbf_per_s`).

    Examples
    --------
    A 1 in × 1 in bearing with the rig's 0.0013 in clearance: the loss grows as the speed squared.

    >>> import numpy as np
    >>> np.round(petroff_power_loss(np.array([10000.0, 20000.0]), 1.0, 1.0, 0.0013), 3)
    array([1.736, 6.943])
    >>> petroff_power_loss(-1.0, 1.0, 1.0, 0.0013)
    Traceback (most recent call last):
        ...
    ValueError: speed_rpm must be >= 0; got -1.0
    """
    n = np.asarray(speed_rpm, dtype=float) / 60.0
    if np.any(~np.isfinite(n)) or np.any(n < 0):
        raise ValueError(f"speed_rpm must be >= 0; got {speed_rpm!r}")
    D = check_positive("diameter_in", diameter_in, "in")
    L = check_positive("length_in", length_in, "in")
    C = check_positive("clearance_in", clearance_in, "in")
    mu = check_positive("viscosity_reyn", viscosity_reyn, "reyn")
    out = mu * math.pi**3 * D**3 * L * n**2 / C
    return out if out.ndim else float(out)


@dataclass(frozen=True)
class DriveTurbine:
    """The impulse air turbine of section 4.2.2 (inch-lbf-s units).

    Three convergent-divergent nozzles direct air tangentially into 180°
    buckets milled in the rotor's surface.  The ideal power of an impulse
    turbine with 180° buckets is P = 2ηṁu(:math:`V_j` − u): the relative velocity
    :math:`V_j` − u is turned back, so the force is 2ṁ(:math:`V_j` − u) at the bucket speed u;
    P vanishes at rest and at the "runaway" speed u = :math:`V_j`.

    Attributes
    ----------
    nozzles : int
        3 (section 4.2.2).
    free_air_cfm : float
        Total flow the nozzles were designed for, ft³ of free air per minute (6.8).
    nozzle_pressure_ratio : float
        Supply-to-exhaust pressure ratio of the nozzles (6.1).
    bucket_diameter_in : float
        Diameter at the buckets.  **Assumption**: the rotor's maximum diameter
        (2.0 in, Table I); the thesis does not state it.
    supply_temperature_c : float
        Stagnation temperature of the turbine air, °C.  **Assumption**: 20 °C.
    efficiency : float
        η.  **Assumption**: 1 (the thesis does not print the efficiency it
        assumed; section 5.4 says it was much higher than the rig achieved).
    source : str

    Examples
    --------
    The turbine as designed runs away where the buckets reach the jet's speed; at 30,000 rpm it delivers:

    >>> t = DriveTurbine()
    >>> round(t.runaway_speed_rpm()), round(t.power(30000.0))           # rpm, in lbf/s
    (183284, 2226)
    >>> round(DriveTurbine(efficiency=0.5).power(30000.0))                # half the efficiency, half the power
    1113
    """

    nozzles: int = 3
    free_air_cfm: float = 6.8
    nozzle_pressure_ratio: float = 6.1
    bucket_diameter_in: float = 2.0
    supply_temperature_c: float = 20.0
    efficiency: float = 1.0
    ambient_psi: float = units.AMBIENT_PSI
    source: str = ("section 4.2.2 (3 nozzles, 6.8 cu ft of free air per minute, pressure ratio 6.1); "
                   "bucket diameter, air temperature and efficiency are the book's assumptions")

    def __post_init__(self):
        if isinstance(self.nozzles, bool) or not isinstance(self.nozzles, int) or self.nozzles < 1:
            raise ValueError(f"DriveTurbine.nozzles must be a whole number >= 1; got {self.nozzles!r}")
        check_positive("DriveTurbine.free_air_cfm", self.free_air_cfm, "ft³/min")
        if not (isinstance(self.nozzle_pressure_ratio, (int, float)) and self.nozzle_pressure_ratio > 1.0):
            raise ValueError(f"DriveTurbine.nozzle_pressure_ratio must be > 1; got {self.nozzle_pressure_ratio!r}")
        check_positive("DriveTurbine.bucket_diameter_in", self.bucket_diameter_in, "in")
        check_positive("DriveTurbine.efficiency", self.efficiency)
        if self.efficiency > 1.0:
            raise ValueError(f"DriveTurbine.efficiency must be in (0, 1]; got {self.efficiency!r}")

    def jet_velocity_in_s(self, adiabatic_exponent: float = units.AIR_ADIABATIC_EXPONENT) -> float:
        """Fully expanded isentropic jet velocity :math:`V_j` = √(2k/(k−1) ℜT₀ (1 − :math:`r^{−(k−1)/k}`)), in/s."""
        k = adiabatic_exponent
        rt = units.sqrt_gas_constant_temperature(self.supply_temperature_c) ** 2
        return math.sqrt(2.0 * k / (k - 1.0) * rt * (1.0 - self.nozzle_pressure_ratio ** (-(k - 1.0) / k)))

    def mass_flow(self) -> float:
        """Total mass flow ṁ = :math:`ρ_a Q_{free}`, lbf s/in (the inch-lbf-s mass flow unit)."""
        rho = units.gas_density(self.ambient_psi, 20.0)
        return rho * units.cubic_in_per_s_from_cfm(self.free_air_cfm)

    def bucket_speed_in_s(self, speed_rpm):
        """Peripheral speed of the buckets u = πD_b N, in/s."""
        return math.pi * self.bucket_diameter_in * np.asarray(speed_rpm, dtype=float) / 60.0

    def power(self, speed_rpm):
        """Power delivered to the rotor, in lbf/s: P = 2ηṁu(:math:`V_j` − u), zero at and beyond runaway."""
        u = self.bucket_speed_in_s(speed_rpm)
        v = self.jet_velocity_in_s()
        out = np.maximum(2.0 * self.efficiency * self.mass_flow() * u * (v - u), 0.0)
        return out if out.ndim else float(out)

    def runaway_speed_rpm(self) -> float:
        """Speed at which the bucket speed equals the jet velocity (u = :math:`V_j`), rpm."""
        return self.jet_velocity_in_s() * 60.0 / (math.pi * self.bucket_diameter_in)


#: the drive turbine as designed (section 4.2.2), with the book's stated assumptions
DRIVE_TURBINE = DriveTurbine()

#: the maximum speed reached on the rig, rpm (section 5.4)
RIG_MAXIMUM_SPEED_RPM = 42500.0


def bearing_friction_power(speed_rpm, table: RigTable = TABLE_I, gas: Gas = AIR, n_bearings: int = 2):
    """Petroff friction of the rig's ``n_bearings`` bearings (mean clearance), in lbf/s.

    Examples
    --------
    The rig's two bearings (Table I) at its highest speed, 42,500 rpm, and one bearing alone:

    >>> round(bearing_friction_power(42500.0), 2), round(bearing_friction_power(42500.0, n_bearings=1), 2)
    (62.71, 31.35)
    """
    return n_bearings * petroff_power_loss(speed_rpm, table.bearing_diameter_in, table.bearing_length_in,
                                           table.mean_clearance_in, gas.viscosity / units.PASCAL_SECOND_PER_REYN)


def turbine_balance_speed(turbine: DriveTurbine = DRIVE_TURBINE, table: RigTable = TABLE_I,
                          gas: Gas = AIR, n_bearings: int = 2) -> float:
    """The speed (rpm) at which the turbine's power equals the bearings' Petroff friction (section 4.2.2).

    Above u = :math:`V_j`/2 the turbine's power falls to zero at runaway while the
    friction rises as N², so there is one balance between the speed of peak
    power and runaway; found by :func:`scipy.optimize.brentq`.

    Examples
    --------
    With the ideal turbine as designed, and with one of half its efficiency (rpm):

    >>> round(turbine_balance_speed()), round(turbine_balance_speed(DriveTurbine(efficiency=0.5)))
    (171020, 160293)
    """
    from scipy.optimize import brentq

    n_run = turbine.runaway_speed_rpm()

    def f(n):
        return turbine.power(n) - bearing_friction_power(n, table, gas, n_bearings)

    lo = n_run / 2.0
    if f(lo) <= 0:
        raise ValueError("turbine_balance_speed: the bearings' friction exceeds the turbine's peak power")
    root, info = brentq(f, lo, n_run, xtol=1e-6, full_output=True)
    if not info.converged:
        raise ValueError(f"turbine_balance_speed: brentq did not converge ({info.flag})")
    return float(root)


def efficiency_for_speed(speed_rpm: float, turbine: DriveTurbine = DRIVE_TURBINE, table: RigTable = TABLE_I,
                         gas: Gas = AIR, n_bearings: int = 2) -> float:
    """The turbine efficiency η for which the rotor would balance at ``speed_rpm`` on Petroff friction alone.

    η = n E(N) / (2ṁu(:math:`V_j` − u)), the thesis' argument of section 5.4 ("the
    Petroff equation ... implies a much lower turbine efficiency than that
    assumed in the design").

    Examples
    --------
    The rig's 42,500 rpm on Petroff friction alone implies an efficiency of about 2 %:

    >>> round(efficiency_for_speed(RIG_MAXIMUM_SPEED_RPM), 4)
    0.0216
    >>> efficiency_for_speed(1e6)
    Traceback (most recent call last):
        ...
    ValueError: speed_rpm 1e+06 is at or beyond the turbine's runaway speed 183284 rpm
    """
    n = check_positive("speed_rpm", speed_rpm, "rpm")
    ideal = replace(turbine, efficiency=1.0).power(n)
    if ideal <= 0:
        raise ValueError(f"speed_rpm {n:g} is at or beyond the turbine's runaway speed "
                         f"{turbine.runaway_speed_rpm():.0f} rpm")
    return float(bearing_friction_power(n, table, gas, n_bearings) / ideal)
