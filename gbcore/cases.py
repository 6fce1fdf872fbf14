"""Named parameter sets of the thesis, with their source (inch-lbf units).

The dimensional data of a bearing live in a frozen :class:`BearingData`; its
dimensionless groups are computed from them through :mod:`gbcore.units`, never
typed in.
"""
from __future__ import annotations

from dataclasses import dataclass

from . import units


@dataclass(frozen=True)
class BearingData:
    """Dimensional description of one bearing of a symmetric two-bearing rotor.

    All lengths in inches, weights in lbf, viscosity in reyn, pressure in psi.

    Attributes
    ----------
    length_in, diameter_in : float
        Bearing length L and journal diameter D.
    clearance_in : float
        Radial clearance C.
    rotor_weight_lbf : float
        Rotor weight carried by this bearing (the thesis' "rotor weight per bearing").
    bearing_weight_lbf : float
        Weight of the bearing sleeve m_b g.
    viscosity_reyn : float
        Gas viscosity μ.
    ambient_psi : float
        Ambient pressure p_a.
    source : str
        Where in the thesis the data are stated.
    """

    length_in: float
    diameter_in: float
    clearance_in: float
    rotor_weight_lbf: float
    bearing_weight_lbf: float
    viscosity_reyn: float = units.AIR_VISCOSITY_REYN
    ambient_psi: float = units.AMBIENT_PSI
    source: str = ""

    @property
    def radius_in(self) -> float:
        """Journal radius R = D/2, in."""
        return self.diameter_in / 2.0

    @property
    def length_to_diameter(self) -> float:
        """δ = L/D (thesis δ), also the dimensionless half-length ζ_end = L/(2R)."""
        return self.length_in / self.diameter_in

    def load_parameter(self) -> float:
        """W̄ = W/(p_a L D) with W the rotor weight per bearing (section 3.4)."""
        return units.load_parameter(self.rotor_weight_lbf, self.length_in, self.diameter_in,
                                    self.ambient_psi)

    def rotor_mass_parameter(self) -> float:
        """Q = 2 m_r p_a C⁵/(μ² R⁴ L D) (section 3.4)."""
        return units.rotor_mass_parameter(self.rotor_weight_lbf, self.length_in, self.diameter_in,
                                          self.clearance_in, self.viscosity_reyn, self.ambient_psi)

    def mass_ratio(self) -> float:
        """m̄ = m_b/m_r (section 3.4)."""
        return units.mass_ratio(self.bearing_weight_lbf, self.rotor_weight_lbf)

    def support_stiffness_parameter(self, stiffness_lbf_in: float) -> float:
        """K̄_p for a total support stiffness in lbf/in."""
        return units.support_stiffness_parameter(stiffness_lbf_in, self.length_in, self.diameter_in,
                                                 self.clearance_in, self.ambient_psi)

    def support_damping_parameter(self, damping_lbf_s_in: float) -> float:
        """C̄_p for a total support damping in lbf s/in."""
        return units.support_damping_parameter(damping_lbf_s_in, self.length_in, self.diameter_in,
                                               self.clearance_in, self.viscosity_reyn)

    def speed_rpm(self, compressibility: float) -> float:
        """Journal speed in rpm at compressibility number Λ."""
        return units.speed_rpm_from_compressibility(compressibility, self.radius_in, self.clearance_in,
                                                    self.viscosity_reyn, self.ambient_psi)

    def compressibility(self, speed_rpm: float) -> float:
        """Compressibility number Λ at a speed in rpm."""
        return units.compressibility_number(speed_rpm, self.radius_in, self.clearance_in,
                                            self.viscosity_reyn, self.ambient_psi)


#: The design bearing of section 3.4 (and the printout of Fig. 3.3.1): L = D = 1 in,
#: C = 0.001 in, rotor weight 2.96 lbf per bearing, bearing weight 0.296 lbf.
DESIGN_BEARING = BearingData(
    length_in=1.0, diameter_in=1.0, clearance_in=0.001,
    rotor_weight_lbf=2.96, bearing_weight_lbf=0.296,
    source="thesis section 3.4",
)

#: Film and feeding data of the design bearing stated in section 3.4:
#: feeding parameter Λ_s = 1.0, line-feed correction factor λ = 1.5,
#: orifice discharge coefficient C_D = 1.0, 10 axial increments.
DESIGN_FEEDING_PARAMETER = 1.0
DESIGN_LINE_FEED_FACTOR = 1.5
DESIGN_DISCHARGE_COEFFICIENT = 1.0
DESIGN_AXIAL_INCREMENTS = 10

#: The test rig of chapter 4 (Table I) as far as the dimensionless groups need it:
#: L = D = 1 in, mean radial clearance 0.0013 in (0.00128 and 0.00132 in, section 6.1),
#: rotor 5.7 lb shared by two bearings, bearing sleeve 1.1 lb.
RIG_BEARING = BearingData(
    length_in=1.0, diameter_in=1.0, clearance_in=0.0013,
    rotor_weight_lbf=5.7 / 2.0, bearing_weight_lbf=1.1,
    source="thesis Table I and section 6.1",
)
