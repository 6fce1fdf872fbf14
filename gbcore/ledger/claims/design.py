"""Ledger: the dimensionless groups of the design bearing (section 3.4) and the conversions of section 4.1.

The design bearing's load and mass ratio are inputs (the thesis chose the weights to give
them); Q, the damping fraction and the c/k times test the normalisations the book
reconstructed (none of them involves the film model).

Examples
--------
>>> from gbcore.ledger.registry import entry
>>> # the support's c/k times, s
>>> e = entry("design.c_over_k")
>>> e.thesis, [round(x, 5) for x in e.book], e.status
([0.00056, 0.00016, 9e-05], [0.00056, 0.00016, 9e-05], 'agrees')
"""
from __future__ import annotations

from ...model import units
from ...thesis.cases import DESIGN_BEARING
from ..registry import declare, row

_MU_WHY = ("μ = 2.62 × 10⁻⁹ reyn is known to 3 significant figures (±0.2 %), and Q ∝ 1/μ², "
           "so ±0.5 % covers the viscosity the thesis used")
_SRC = "section 3.4 ('Calculated from the above')"
#: the design bearing's dimensionless groups (section 3.4)
_GROUPS = DESIGN_BEARING.groups


def _c_over_k(ratio: float) -> float:
    return DESIGN_BEARING.damping_to_stiffness_time(ratio)


_RATIOS = ((2, 25.0, 5.6e-4), (5, 7.0, 1.6e-4), (10, 4.0, 0.9e-4))

declare((
    row("design.load", lambda model: _GROUPS().load, source="section 3.4; Fig. 3.3.1 (LOAD PARAM= 0.20)", kind="input",
        quote="Load parameter (W̄) = 0.2", thesis=0.20, tolerance=0.005, tolerance_kind="absolute",
        why="the printout gives 2 decimals",
        note="an input: W̄ = 2.96 lbf / (14.7 psi × 1 in × 1 in), the rotor weight chosen for it"),
    row("design.Q", lambda model: _GROUPS().rotor_mass, kind="arithmetic",
        source="Fig. 3.3.1 (MASS PARAM 524.9000); section 3.4 (524)",
        quote="Dimensionless rotor mass (Q) = 524", thesis=524.9, tolerance=0.005, why=_MU_WHY,
        note="tests the reconstructed normalisation Q = 2 m_r p_a C⁵/(μ² R⁴ L D) with m_r = 2.96 lbf / g and "
             "air's μ at 20 °C"),
    row("design.mass_ratio", lambda model: _GROUPS().mass_ratio, source=_SRC, kind="input",
        quote="Mass ratio (m̄) = 0.1", thesis=0.1, tolerance=1e-12, tolerance_kind="absolute",
        why="exact: 0.296 lbf / 2.96 lbf", note="an input: m̄ = m_b/m_r of the weights the thesis chose"),
    row("design.damping_fraction_kp1_cp10",
        lambda model: units.support_damping_fraction_of_critical(1.0, 10.0, _GROUPS().rotor_mass),
        kind="arithmetic", source="section 4.1",
        quote="Based on the rotor mass and K̄p = 1.0, C̄p = 10 corresponds to a damping rate of about 15 per cent "
              "of the critical rate",
        thesis=0.15, tolerance=0.01, tolerance_kind="absolute", why="the thesis says 'about 15 per cent'",
        note="ζ = (C̄p/12)/(2√(K̄p Q/72)) for K̄p = 1, C̄p = 10, Q = 524.9: the rotor on its support"),
    row("design.c_over_k", lambda model: [_c_over_k(r[1]) for r in _RATIOS], ocr="reconstructed",
        ocr_note="the OCR prints '5.6, 1.6 and 0.9 x 10 sec': the exponent is lost; read as × 10⁻⁴ s, the only "
                 "reading that makes c/k over C̄p/K̄p the same at the three pressures (0.224-0.229e-4 s)",
        kind="arithmetic", source="section 4.1",
        quote="taking C̄p = 10, C̄p/K̄p = 25, 7 and 4 at P̄s = 2, 5 and 10 respectively. Translated into actual "
              "coefficients these represent ratios of 5.6, 1.6 and 0.9 × 10⁻⁴ sec respectively.",
        thesis=[r[2] for r in _RATIOS], unit="s", tolerance=0.05e-4, tolerance_kind="absolute",
        why="printed to 2 significant figures (×1e-4 s)",
        note="c_p/k_p = (C̄p/K̄p) μR²/(2C²p_a) for the thesis' own C̄p/K̄p = 25, 7, 4: a test of the conversion, "
             "not of the maps (those are stability.s41.*)",
        replaces=tuple(f"design.c_over_k_ps{r[0]}" for r in _RATIOS)),
), chapter="design")
