"""Ledger: O-ring supports (sections 5.1, 6.1, 6.3)."""
from __future__ import annotations

from ..ledger import claim
from ..orings import ORING_TABLE, VITON_60

_WHY = ("k and c were read off the curves of Fig. 5.1.3 to 2-3 significant figures; "
        "1 % covers that reading and the thesis' rounding of K̄p and C̄p")

for _p in (*ORING_TABLE.values(), VITON_60):
    _slug = _p.material.replace(" ", "_")
    claim(f"orings.{_slug}.kp", chapter="orings", source=_p.source, thesis=_p.thesis_kp,
          tolerance=0.01, why=_WHY,
          note=f"K̄p = 2 × {_p.stiffness_lbf_in:,.0f} lbf/in × 0.0013 in / (14.7 psi × 1 in²)")(
        lambda p=_p: p.support_stiffness())
    claim(f"orings.{_slug}.cp", chapter="orings", source=_p.source, thesis=_p.thesis_cp,
          tolerance=0.01, why=_WHY,
          note=f"C̄p = 2 × 2 × {_p.damping_lbf_s_in:g} lbf s/in × C³/(μ R² L D), C = 0.0013 in")(
        lambda p=_p: p.support_damping())
