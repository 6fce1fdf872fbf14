"""Explorer of chapter 6: the rig's threshold speed against supply pressure for a chosen support (rpm, psig)."""
from __future__ import annotations

import ipywidgets as w

from .. import explore
from ..plotting import rig as _plot
from . import Explorer, dropdown, slider


def rig_explorer(material: str = "nitrile 60", gauge_psi: float = 60.0, values: str = "thesis") -> Explorer:
    """Threshold speed of the rig (rpm) against supply pressure (psig) on a chosen O-ring, Viton or rigid support.

    Built on :func:`gbcore.views.explore.rig_view` and
    :func:`gbcore.views.plotting.rig.plot_rig_explorer`; prints the threshold speed,
    whirl frequency, γ and mode at the chosen pressure, and the lower
    synchronous speed.  ``values`` selects the thesis' printed K̄p, C̄p or those
    computed from the O-ring table.
    """
    from ...thesis import rig as _rig

    controls = {
        "material": dropdown("support", _rig.FIG_631_SUPPORTS, material),
        "gauge_psi": slider("supply pressure, psig", gauge_psi, 20.0, 100.0, 5.0, ".0f"),
        "values": w.ToggleButtons(options=["thesis", "computed"], value=values, description="K̄p, C̄p",
                                  style={"description_width": "initial"}),
    }
    return Explorer(controls, explore.rig_view, _plot.plot_rig_explorer,
                    "Rig threshold (chapter 6): threshold speed against supply pressure")
