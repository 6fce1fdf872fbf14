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
    :func:`gbcore.views.plotting.orings.plot_oring_test`; prints :math:`f_n` and the model's
    k, c there, and what the readings give by eq. 5.1.3 (k), 5.1.1 (bandwidth)
    and 5.1.2 (energy).  Readings with no clear peak give a message, not
    numbers.  Weights in lbf, k in lbf/in, c in lbf s/in.

    Examples
    --------
    >>> from gbcore.views import explore
    >>> ex = oring_explorer("nitrile 60", loading_weight_lbf=10.0)
    >>> numbers = explore.parse_summary(ex.summary)
    >>> numbers["model c at fₙ (lbf s/in)"], numbers["c by energy, eq. 5.1.2 (lbf s/in)"]
    ('6.797', '6.693')

    Viton's curve has no clear peak in the range read: a message, not numbers:

    >>> ex.controls["material"].value = "viton 60"
    >>> ex.message.split(":")[0], explore.parse_summary(ex.summary)["c by energy, eq. 5.1.2 (lbf s/in)"]
    ('these readings cannot be reduced', 'not reduced')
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

    Examples
    --------
    Its 35 states (5 O-rings × 7 loading weights) are each computed and drawn by gbcore, which takes a while
    (the book's build does it once per code version; the disk cache keeps them):

    >>> ex = oring_explorer_static(noise=0.05)  # doctest: +SKIP
    >>> ex.n_states                             # doctest: +SKIP
    35

    It opens only at a value it holds:

    >>> oring_explorer_static(loading_weight_lbf=12.0)
    Traceback (most recent call last):
    ...
    ValueError: loading_weight_lbf = 12.0 is not among the precomputed values (2.0, 4.0, 6.0, 8.0, 10.0, 14.0, 20.0)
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
    (see :func:`gbcore.views.widgets.live_kernel`); keywords go to either.

    Examples
    --------
    In a kernel with a reader behind it (here forced by ``$GBCORE_EXPLORERS``) it is the live form:

    >>> import os
    >>> from unittest import mock
    >>> with mock.patch.dict(os.environ, {"GBCORE_EXPLORERS": "live"}):
    ...     ex = oring_explorer_for_page(material="silicon 75")
    >>> type(ex).__name__, ex.values()["material"]
    ('Explorer', 'silicon 75')
    """
    return for_page(oring_explorer, oring_explorer_static, **kw)
