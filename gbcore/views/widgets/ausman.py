"""Explorer of Appendix II (the 1969 paper): conical whirl zones against support stiffness, damping, inertia ratio.

Examples
--------
>>> from gbcore.views.widgets.ausman import static_axes
>>> # the static page's states: τ' × ν'
>>> [(a.keyword, len(a.values)) for a in static_axes()]
[('stiffness', 6), ('damping', 4)]
"""
from __future__ import annotations

from .. import explore
from ..plotting import ausman as _plot
from . import Axis, Explorer, StaticExplorer, for_page, log_slider
from ...thesis import appendix2 as _appendix2

#: the line above the controls, in both forms
TITLE = "Whirl zones (Appendix II): unstable ranges of H for a flexible, damped support"


def zones_explorer(stiffness: float | None = None, damping: float | None = None,
                   inertia_ratio: float = _appendix2.PAPER_INERTIA_RATIO) -> Explorer:
    """Whirl zones of the Fig. 4 conical system for chosen τ', ν' and I' (the paper's groups).

    Built on :func:`gbcore.views.explore.zones_view` and
    :func:`gbcore.views.plotting.ausman.plot_zones_explorer`; prints the onset and
    cessation H of the lower (rotor-mode) and upper (bearing-mode) zones.
    Defaults: τ', ν' fitted to Fig. 4, I' = 0.1.

    Examples
    --------
    The Fig. 4 system: a lower (rotor-mode) and an upper (bearing-mode) zone:

    >>> from gbcore.views import explore
    >>> ex = zones_explorer()
    >>> numbers = explore.parse_summary(ex.summary)
    >>> numbers["lower (rotor-mode) zone onset H"], numbers["unstable zones in 0.2 <= H <= 16"]
    ('0.5319', '2')

    On a stiffer support the lower zone no longer ends inside the range of H:

    >>> ex.controls["stiffness"].value = 0.2
    >>> explore.parse_summary(ex.summary)["lower (rotor-mode) zone cessation H"]
    'above 16'
    """
    base = _appendix2.fig4_system()
    controls = {
        "stiffness": log_slider("stiffness τ'", base.stiffness if stiffness is None else stiffness, -3.0, 0.0),
        "damping": log_slider("damping ν'", base.damping if damping is None else damping, -4.0, -1.0),
        "inertia_ratio": log_slider("inertia ratio I'", inertia_ratio, -2.0, 0.0, 0.05, ".3g"),
    }
    return Explorer(controls, explore.zones_view, _plot.plot_zones_explorer,
                    TITLE)


def static_axes() -> tuple:
    """The states of the static page: τ' × ν', log-spaced values with the Fig. 4 fit among them.

    Examples
    --------
    >>> stiffness, damping = static_axes()
    >>> stiffness.readouts()
    ('0.001', '0.005', '0.0225 (fit)', '0.05', '0.2', '1')
    """
    base = _appendix2.fig4_system()
    taus = (0.001, 0.005, base.stiffness, 0.05, 0.2, 1.0)
    nus = (0.0003, base.damping, 0.01, 0.03)
    return (Axis("stiffness", "stiffness τ'", taus, labels=tuple(
                f"{t:.3g} (fit)" if t == base.stiffness else f"{t:g}" for t in taus)),
            Axis("damping", "damping ν'", nus, labels=tuple(
                f"{n:.3g} (fit)" if n == base.damping else f"{n:g}" for n in nus)))


def zones_explorer_static(stiffness: float | None = None, damping: float | None = None,
                          inertia_ratio: float = _appendix2.PAPER_INERTIA_RATIO) -> StaticExplorer:
    """The precomputed form of :func:`zones_explorer`: τ' × ν' over :func:`static_axes`, I' held.

    ``stiffness`` and ``damping`` are the values it opens at (default: the
    Fig. 4 fit; each must be one of the axis' values).  Every state is
    :func:`gbcore.views.explore.zones_view` drawn by
    :func:`gbcore.views.plotting.ausman.plot_zones_explorer`.

    Examples
    --------
    Its 24 states (6 values of τ' × 4 of ν') are each computed and drawn by gbcore, which takes a while
    (the book's build does it once per code version; the disk cache keeps them):

    >>> ex = zones_explorer_static(inertia_ratio=0.05)  # doctest: +SKIP
    >>> ex.n_states                                     # doctest: +SKIP
    24

    It opens only at a value it holds:

    >>> zones_explorer_static(stiffness=0.3)  # doctest: +ELLIPSIS
    Traceback (most recent call last):
    ...
    ValueError: stiffness = 0.3 is not among the precomputed values (0.001, 0.005, ...)
    """
    base = _appendix2.fig4_system()
    return StaticExplorer(static_axes(), explore.zones_view, _plot.plot_zones_explorer,
                          TITLE,
                          fixed={"inertia_ratio": inertia_ratio},
                          fixed_labels={"inertia_ratio": f"inertia ratio I' = {inertia_ratio:g}"},
                          start={"stiffness": base.stiffness if stiffness is None else stiffness,
                                 "damping": base.damping if damping is None else damping},
                          live_hint="any value, of I' too")


def zones_explorer_for_page(**kw):
    """:func:`zones_explorer` in a kernel with a reader behind it, else :func:`zones_explorer_static`
    (see :func:`gbcore.views.widgets.live_kernel`); keywords go to either.

    Examples
    --------
    In a kernel with a reader behind it (here forced by ``$GBCORE_EXPLORERS``) it is the live form:

    >>> import os
    >>> from unittest import mock
    >>> with mock.patch.dict(os.environ, {"GBCORE_EXPLORERS": "live"}):
    ...     ex = zones_explorer_for_page(stiffness=0.05)
    >>> type(ex).__name__, round(ex.values()["stiffness"], 4)
    ('Explorer', 0.05)
    """
    return for_page(zones_explorer, zones_explorer_static, **kw)
