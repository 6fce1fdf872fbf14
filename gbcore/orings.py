"""Rubber O-ring supports: the measured properties of chapters 5 and 6 (inch-lbf units).

The table of section 6.1 lists, for each O-ring material, the synchronous whirl
frequency at which its dynamic properties were read off Fig. 5.1.3, and the
stiffness and damping of **one** O-ring; each rig bearing sits in **two**
O-rings, so the support of one bearing has twice these values.  The
dimensionless K̄_p, C̄_p of the table follow from them with the rig's mean
clearance (0.0013 in) through :mod:`gbcore.units`.
"""
from __future__ import annotations

from dataclasses import dataclass

from .cases import RIG_BEARING, BearingData

#: O-rings per bearing in the rig (chapter 4): the support is two in parallel.
ORINGS_PER_BEARING = 2


@dataclass(frozen=True)
class ORingProperties:
    """Dynamic properties of one O-ring at one frequency.

    Attributes
    ----------
    material : str
        Material and Shore hardness, e.g. ``"nitrile 60"``.
    frequency_hz : float
        Frequency (c/s) at which the properties hold.
    stiffness_lbf_in : float
        Radial stiffness of one O-ring, lbf/in.
    damping_lbf_s_in : float or None
        Equivalent viscous damping of one O-ring, lbf s/in.
    thesis_kp, thesis_cp : float or None
        The dimensionless support values the thesis prints for this material.
    source : str
        Where the thesis states the values.
    """

    material: str
    frequency_hz: float
    stiffness_lbf_in: float
    damping_lbf_s_in: float
    thesis_kp: float | None = None
    thesis_cp: float | None = None
    source: str = ""

    def support_stiffness(self, bearing: BearingData = RIG_BEARING,
                          n_rings: int = ORINGS_PER_BEARING) -> float:
        """Dimensionless support stiffness K̄_p of ``n_rings`` O-rings in parallel."""
        return bearing.support_stiffness_parameter(n_rings * self.stiffness_lbf_in)

    def support_damping(self, bearing: BearingData = RIG_BEARING,
                        n_rings: int = ORINGS_PER_BEARING) -> float:
        """Dimensionless support damping C̄_p of ``n_rings`` O-rings in parallel."""
        return bearing.support_damping_parameter(n_rings * self.damping_lbf_s_in)


#: The O-ring table of section 6.1 (properties at the synchronous whirl frequency, 65 psig).
ORING_TABLE: dict[str, ORingProperties] = {
    p.material: p for p in (
        ORingProperties("silicon 75", 128.0, 5400.0, 0.83, 0.95, 11.1, "thesis section 6.1 table"),
        ORingProperties("nitrile 60", 158.0, 17300.0, 5.40, 3.06, 72.4, "thesis section 6.1 table"),
        ORingProperties("nitrile 75", 155.0, 15800.0, 6.20, 2.80, 83.3, "thesis section 6.1 table"),
        ORingProperties("nitrile 90", 167.0, 29000.0, 6.40, 5.13, 86.0, "thesis section 6.1 table"),
    )
}

#: 60° Viton, section 6.3: stiffness "clearly comparable with that of the 75° Nitrile"
#: (so 15,800 lbf/in, K̄_p = 2.80), damping 11.6 lbf s/in at 250 c/s, C̄_p = 156.
VITON_60 = ORingProperties("viton 60", 250.0, 15800.0, 11.6, 2.80, 156.0, "thesis section 6.3")


def oring(material: str) -> ORingProperties:
    """Look up a material of the section 6.1 table, or ``"viton 60"`` (section 6.3)."""
    key = " ".join(material.lower().replace("°", " ").split())
    table = dict(ORING_TABLE)
    table[VITON_60.material] = VITON_60
    if key not in table:
        raise ValueError(f"material must be one of {sorted(table)}; got {material!r}")
    return table[key]
