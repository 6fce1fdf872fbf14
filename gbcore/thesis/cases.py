"""The thesis' cases, defined once: the design bearing of section 3.4 and the rig of chapters 4-6 (inch-lbf units).

The dimensional data of a bearing live in a frozen
:class:`gbcore.model.bearing.BearingData`; its dimensionless groups are
computed from them through :mod:`gbcore.model.units`, never typed in.
"""
from __future__ import annotations

from ..model.bearing import BearingData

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
