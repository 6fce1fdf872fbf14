"""Explorer of Appendix II (the 1969 paper): conical whirl zones against support stiffness, damping, inertia ratio."""
from __future__ import annotations

from .. import explore
from ..plotting import ausman as _plot
from . import Explorer, log_slider
from ...thesis import appendix2 as _appendix2


def zones_explorer(stiffness: float | None = None, damping: float | None = None,
                   inertia_ratio: float = _appendix2.PAPER_INERTIA_RATIO) -> Explorer:
    """Whirl zones of the Fig. 4 conical system for chosen τ', ν' and I' (the paper's groups).

    Built on :func:`gbcore.views.explore.zones_view` and
    :func:`gbcore.views.plotting.ausman.plot_zones_explorer`; prints the onset and
    cessation H of the lower (rotor-mode) and upper (bearing-mode) zones.
    Defaults: τ', ν' fitted to Fig. 4, I' = 0.1.
    """
    base = _appendix2.fig4_system()
    controls = {
        "stiffness": log_slider("stiffness τ'", base.stiffness if stiffness is None else stiffness, -3.0, 0.0),
        "damping": log_slider("damping ν'", base.damping if damping is None else damping, -4.0, -1.0),
        "inertia_ratio": log_slider("inertia ratio I'", inertia_ratio, -2.0, 0.0, 0.05, ".3g"),
    }
    return Explorer(controls, explore.zones_view, _plot.plot_zones_explorer,
                    "Whirl zones (Appendix II): unstable ranges of H for a flexible, damped support")
