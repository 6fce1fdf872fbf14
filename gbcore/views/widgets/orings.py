"""Explorer of chapter 5: the O-ring resonance test and its two reductions (inch-lbf-s).

Examples
--------
>>> from gbcore.views.widgets.orings import oring_explorer
>>> e = oring_explorer()
>>> sorted(e.controls)
['loading_weight_lbf', 'material', 'noise', 'seed']
"""
from __future__ import annotations

import ipywidgets as w

from .. import explore
from ...model import supports as _orings
from ..plotting import orings as _plot
from . import Axis, Explorer, StaticExplorer, dropdown, for_page, slider

#: the line above the controls, in both forms
TITLE = "O-ring resonance test (chapter 5): readings, and k and c by both reductions"

#: the materials offered: the section 6.1 table and 60° Viton (section 6.3)
MATERIALS = tuple(sorted(_orings.ORING_TABLE)) + (_orings.VITON_60.material,)

#: the states of the static page: O-ring × loading weight (lbf)
STATIC_AXES = (Axis("material", "O-ring", MATERIALS, kind="dropdown"),
               Axis("loading_weight_lbf", "loading weight, lbf", (2.0, 4.0, 6.0, 8.0, 10.0, 14.0, 20.0), ".1f"))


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
                    TITLE)


def oring_explorer_static(material: str = "nitrile 60", loading_weight_lbf: float = 10.0, noise: float = 0.03,
                          seed: int = 0) -> StaticExplorer:
    """The precomputed form of :func:`oring_explorer`: O-ring × loading weight over :data:`STATIC_AXES`.

    ``material`` and ``loading_weight_lbf`` are the values it opens at (each
    must be one of the axis' values); the reading noise and the set of
    readings are held at the given values.  Every state is
    :func:`gbcore.views.explore.oring_test_view` drawn by
    :func:`gbcore.views.plotting.orings.plot_oring_test`.
    """
    fixed = {"noise": noise, "seed": seed}
    labels = {"noise": f"reading noise {noise:g} (relative)", "seed": f"set of readings {seed:d}"}
    return StaticExplorer(STATIC_AXES, explore.oring_test_view, _plot.plot_oring_test,
                          TITLE,
                          fixed=fixed, fixed_labels=labels,
                          start={"material": explore.support_name(material), "loading_weight_lbf": loading_weight_lbf},
                          live_hint="any value, of the noise and the set of readings too")


def oring_explorer_for_page(**kw):
    """:func:`oring_explorer` in a kernel with a reader behind it, else :func:`oring_explorer_static`
    (see :func:`gbcore.views.widgets.live_kernel`); keywords go to either."""
    return for_page(oring_explorer, oring_explorer_static, **kw)
