"""Explorer of chapter 6: the rig's threshold speed against supply pressure for a chosen support (rpm, psig).

Examples
--------
>>> from gbcore.views.widgets.rig import static_axes
>>> # the static page's states: support × supply pressure
>>> [a.keyword for a in static_axes()]
['material', 'gauge_psi']
"""
from __future__ import annotations

import ipywidgets as w

from .. import explore
from ..plotting import rig as _plot
from . import Axis, Explorer, StaticExplorer, dropdown, for_page, slider

#: the line above the controls, in both forms
TITLE = "Rig threshold (chapter 6): threshold speed against supply pressure"

#: supply pressures of the static page, psig
STATIC_PRESSURES_PSIG = (20.0, 30.0, 40.0, 50.0, 60.0, 80.0, 100.0)


def rig_explorer(material: str = "nitrile 60", gauge_psi: float = 60.0, values: str = "thesis") -> Explorer:
    """Threshold speed of the rig (rpm) against supply pressure (psig) on a chosen O-ring, Viton or rigid support.

    Built on :func:`gbcore.views.explore.rig_view` and
    :func:`gbcore.views.plotting.rig.plot_rig_explorer`; prints the threshold speed,
    whirl frequency, γ and mode at the chosen pressure, and the lower
    synchronous speed.  ``values`` selects the thesis' printed K̄p, C̄p or those
    computed from the O-ring table.

    Examples
    --------
    >>> from gbcore.views import explore
    >>> ex = rig_explorer("viton 60", gauge_psi=45.0)
    >>> numbers = explore.parse_summary(ex.summary)
    >>> numbers["support (viton 60)"], numbers["threshold speed at 45 psig (rpm)"]
    ('K̄p = 2.8, C̄p = 156', '36658')
    """
    from ...thesis import rig as _rig

    controls = {
        "material": dropdown("support", _rig.FIG_631_SUPPORTS, material),
        "gauge_psi": slider("supply pressure, psig", gauge_psi, 20.0, 100.0, 5.0, ".0f"),
        "values": w.ToggleButtons(options=["thesis", "computed"], value=values, description="K̄p, C̄p",
                                  style={"description_width": "initial"}),
    }
    return Explorer(controls, explore.rig_view, _plot.plot_rig_explorer,
                    TITLE)


def static_axes() -> tuple:
    """The states of the static page: support (those of Fig. 6.3.1) × supply pressure (:data:`STATIC_PRESSURES_PSIG`).

    Examples
    --------
    >>> support, pressure = static_axes()
    >>> support.readouts(), pressure.values[:3]
    (('silicon 75', 'nitrile 60', 'nitrile 75', 'nitrile 90', 'Viton 60', 'rigid'), (20.0, 30.0, 40.0))
    """
    from ...thesis import rig as _rig

    return (Axis("material", "support", tuple(_rig.FIG_631_SUPPORTS), kind="dropdown"),
            Axis("gauge_psi", "supply pressure, psig", STATIC_PRESSURES_PSIG, ".0f"))


def rig_explorer_static(material: str = "nitrile 60", gauge_psi: float = 60.0, values: str = "thesis") -> StaticExplorer:
    """The precomputed form of :func:`rig_explorer`: support × supply pressure over :func:`static_axes`.

    ``material`` and ``gauge_psi`` are the values it opens at (each must be
    one of the axis' values); ``values`` (the thesis' printed K̄p, C̄p or the
    computed ones) is held.  Every state is :func:`gbcore.views.explore.rig_view`
    drawn by :func:`gbcore.views.plotting.rig.plot_rig_explorer`.

    Examples
    --------
    Its 42 states (6 supports × 7 supply pressures) are each computed and drawn by gbcore, which takes a while
    (the book's build does it once per code version; the disk cache keeps them):

    >>> ex = rig_explorer_static(values="computed")  # doctest: +SKIP
    >>> ex.n_states                                  # doctest: +SKIP
    42

    It opens only at a value it holds:

    >>> rig_explorer_static(gauge_psi=45.0)
    Traceback (most recent call last):
    ...
    ValueError: gauge_psi = 45.0 is not among the precomputed values (20.0, 30.0, 40.0, 50.0, 60.0, 80.0, 100.0)
    """
    return StaticExplorer(static_axes(), explore.rig_view, _plot.plot_rig_explorer,
                          TITLE,
                          fixed={"values": values}, fixed_labels={"values": f"K̄p, C̄p: the {values} values"},
                          start={"material": material, "gauge_psi": gauge_psi},
                          live_hint="any value of the pressure, and the computed K̄p, C̄p too")


def rig_explorer_for_page(**kw):
    """:func:`rig_explorer` in a kernel with a reader behind it, else :func:`rig_explorer_static`
    (see :func:`gbcore.views.widgets.live_kernel`); keywords go to either.

    Examples
    --------
    In a kernel with a reader behind it (here forced by ``$GBCORE_EXPLORERS``) it is the live form:

    >>> import os
    >>> from unittest import mock
    >>> with mock.patch.dict(os.environ, {"GBCORE_EXPLORERS": "live"}):
    ...     ex = rig_explorer_for_page(material="viton 60", gauge_psi=45.0)
    >>> type(ex).__name__, ex.values()["gauge_psi"]
    ('Explorer', 45.0)
    """
    return for_page(rig_explorer, rig_explorer_static, **kw)
