"""Ledger: the dimensionless groups of the design bearing (section 3.4) and of section 4.1."""
from __future__ import annotations

from ...model import units
from ...thesis.cases import DESIGN_BEARING
from ..registry import claim

_MU_WHY = ("μ = 2.62e-9 reyn is known to 3 significant figures (±0.2 %), and Q ∝ 1/μ², "
           "so ±0.5 % covers the viscosity the thesis used")


@claim("design.load", chapter="design", source="section 3.4; Fig. 3.3.1 (LOAD PARAM= 0.20)",
       thesis=0.20, tolerance=0.005, tolerance_kind="absolute",
       why="the printout gives 2 decimals", note="W̄ = 2.96 lbf / (14.7 psi × 1 in × 1 in)")
def _load() -> float:
    return DESIGN_BEARING.groups().load


@claim("design.Q", chapter="design", source="Fig. 3.3.1 (MASS PARAM 524.9000); section 3.4 (524)",
       thesis=524.9, tolerance=0.005, why=_MU_WHY,
       note="Q = 2 m_r p_a C⁵/(μ² R⁴ L D) with m_r = 2.96 lbf / g")
def _q() -> float:
    return DESIGN_BEARING.groups().rotor_mass


@claim("design.mass_ratio", chapter="design", source="section 3.4", thesis=0.1,
       tolerance=1e-12, tolerance_kind="absolute", why="exact: 0.296 lbf / 2.96 lbf",
       note="m̄ = m_b/m_r")
def _mass_ratio() -> float:
    return DESIGN_BEARING.groups().mass_ratio


@claim("design.damping_fraction_kp1_cp10", chapter="design", source="section 4.1",
       thesis=0.15, tolerance=0.01, tolerance_kind="absolute",
       why="the thesis says 'about 15 per cent'",
       note="ζ = (C̄p/12)/(2√(K̄p Q/72)) for K̄p = 1, C̄p = 10, Q = 524.9: the rotor on its support")
def _zeta() -> float:
    return units.support_damping_fraction_of_critical(1.0, 10.0, DESIGN_BEARING.groups().rotor_mass)


def _c_over_k(ratio: float) -> float:
    return DESIGN_BEARING.damping_to_stiffness_time(ratio)


for _ps, _ratio, _printed in ((2, 25.0, 5.6e-4), (5, 7.0, 1.6e-4), (10, 4.0, 0.9e-4)):
    claim(f"design.c_over_k_ps{_ps}", chapter="design", source="section 4.1",
          thesis=_printed, unit="s", tolerance=0.05e-4, tolerance_kind="absolute",
          why="printed to 2 significant figures (×1e-4 s)",
          note=f"c_p/k_p = (C̄p/K̄p) μR²/(2C²p_a) for C̄p/K̄p = {_ratio:g} (P̄s = {_ps})")(
        lambda r=_ratio: _c_over_k(r))
