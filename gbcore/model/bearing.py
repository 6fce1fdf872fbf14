"""A bearing in physical units (inch-lbf-s) and its dimensionless groups."""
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
