"""Explorer of chapter 5: the O-ring resonance test and its two reductions (inch-lbf-s)."""
from __future__ import annotations

import ipywidgets as w

from .. import explore
from ...model import supports as _orings
from ..plotting import orings as _plot
from . import Explorer, dropdown, slider

#: the materials offered: the section 6.1 table and 60° Viton (section 6.3)
MATERIALS = tuple(sorted(_orings.ORING_TABLE)) + (_orings.VITON_60.material,)


def oring_explorer(material: str = "nitrile 60", loading_weight_lbf: float = 10.0, noise: float = 0.03,
                   seed: int = 0) -> Explorer:
    """A simulated resonance test (section 5.1) of a chosen O-ring, loading weight and reading noise.

    Built on :func:`gbcore.views.explore.oring_test_view` and
    :func:`gbcore.views.plotting.orings.plot_oring_test`; prints f_n and the model's
    k, c there, and what the readings give by eq. 5.1.3 (k), 5.1.1 (bandwidth)
    and 5.1.2 (energy).  Readings with no clear peak give a message, not
    numbers.  Weights in lbf, k in lbf/in, c in lbf s/in.
    """
    controls = {
        "material": dropdown("O-ring", MATERIALS, explore.support_name(material)),
        "loading_weight_lbf": slider("loading weight, lbf", loading_weight_lbf, 2.0, 20.0, 0.5, ".1f"),
        "noise": slider("reading noise (relative)", noise, 0.0, 0.2, 0.01, ".2f"),
        "seed": w.IntSlider(value=seed, min=0, max=20, description="set of readings", continuous_update=False,
                            style={"description_width": "initial"}, layout=w.Layout(width="320px")),
    }
    return Explorer(controls, explore.oring_test_view, _plot.plot_oring_test,
                    "O-ring resonance test (chapter 5): readings, and k and c by both reductions")
