"""Explorer of chapter 3, part 2: the stability map at one support damping, with an operating point.

Examples
--------
>>> from gbcore.views.widgets.stability import stability_explorer
>>> e = stability_explorer()
>>> sorted(e.controls)[:3]
['compressibility', 'mass_ratio', 'rotor_mass']
"""
from __future__ import annotations

from .. import explore
from ..plotting import stability as _plot
from ...thesis.cases import DESIGN_MASS_RATIO, DESIGN_ROTOR_MASS
from . import Axis, Explorer, StaticExplorer, for_page, log_slider, selection, slider

#: the line above the controls, in both forms
TITLE = "Stability map (chapter 3): threshold of whirl against support stiffness"

#: supply pressures offered (each builds its film grid once, about 0.1-1 s)
PRESSURES = (1.0, 1.5, 2.0, 3.0, 5.0, 7.5, 10.0)
#: support damping values offered
DAMPINGS = (0.0, 0.1, 0.3, 1.0, 3.0, 10.0, 30.0, 100.0)

#: the states of the static page: support damping (a new map each) × operating support stiffness
STATIC_AXES = (Axis("support_damping", "support damping C̄p", (0.0, 0.3, 1.0, 10.0, 100.0), "g"),
               Axis("support_stiffness", "operating K̄p", (0.1, 0.3, 1.0, 3.0, 10.0, 30.0, 100.0), "g"))


def stability_explorer(supply_pressure: float = 5.0, support_damping: float = 1.0,
                       mass_ratio: float = DESIGN_MASS_RATIO, rotor_mass: float = DESIGN_ROTOR_MASS,
                       support_stiffness: float = 1.0, compressibility: float = 2.0) -> Explorer:
    """Threshold Λ against K̄p for chosen P̄s, C̄p, m̄ and Q, with 2 × the synchronous speeds and an operating point.

    Built on :func:`gbcore.views.explore.stability_view` and
    :func:`gbcore.views.plotting.stability.plot_stability_explorer`; prints the first
    onset on the operating support's speed line (Λ, γ, mode), whether the
    operating point is stable, and twice its synchronous speeds.  A new
    (P̄s, C̄p, m̄, Q) retraces the map (1-3 s: the busy indicator shows);
    moving only the operating point reuses it.  Dimensionless groups.

    Examples
    --------
    The design bearing at C̄p = 1, operated at K̄p = 1 and Λ = 2:

    >>> from gbcore.views import explore
    >>> ex = stability_explorer(support_damping=1.0, support_stiffness=1.0, compressibility=2.0)
    >>> numbers = explore.parse_summary(ex.summary)
    >>> numbers["threshold Λ at K̄p = 1"], numbers["operating point (K̄p = 1, Λ = 2.000)"]
    ('1.2312', 'UNSTABLE')

    A stiffer operating support moves along the same map (not retraced):

    >>> ex.controls["support_stiffness"].value = 10.0
    >>> explore.parse_summary(ex.summary)["threshold Λ at K̄p = 10"]
    '0.9012'
    """
    controls = {
        "supply_pressure": selection("supply pressure P̄s", PRESSURES, supply_pressure),
        "support_damping": selection("support damping C̄p", DAMPINGS, support_damping),
        "mass_ratio": slider("mass ratio m̄", mass_ratio, 0.02, 0.5, 0.01, ".2f"),
        "rotor_mass": log_slider("rotor mass Q", rotor_mass, 1.7, 3.7, 0.05, ".1f"),
        "support_stiffness": log_slider("operating K̄p", support_stiffness, -1.0, 2.0, 0.05, ".3g"),
        "compressibility": slider("operating Λ", compressibility, 0.3, 10.0, 0.1, ".1f"),
    }
    return Explorer(controls, explore.stability_view, _plot.plot_stability_explorer,
                    TITLE)


def stability_explorer_static(supply_pressure: float = 5.0, support_damping: float = 1.0,
                              mass_ratio: float = DESIGN_MASS_RATIO, rotor_mass: float = DESIGN_ROTOR_MASS,
                              support_stiffness: float = 1.0, compressibility: float = 2.0) -> StaticExplorer:
    """The precomputed form of :func:`stability_explorer`: C̄p × operating K̄p over :data:`STATIC_AXES`.

    ``support_damping`` and ``support_stiffness`` are the values it opens at
    (each must be one of the axis' values); P̄s, m̄, Q and the operating Λ are
    held at the given values.  Every state is
    :func:`gbcore.views.explore.stability_view` drawn by
    :func:`gbcore.views.plotting.stability.plot_stability_explorer`.

    Examples
    --------
    Its 35 states (5 support dampings × 7 operating K̄p) are each computed and drawn by gbcore, which takes
    a while (the book's build does it once per code version; the disk cache keeps them):

    >>> ex = stability_explorer_static(supply_pressure=2.0)  # doctest: +SKIP
    >>> ex.n_states                                          # doctest: +SKIP
    35

    It opens only at a value it holds:

    >>> stability_explorer_static(support_stiffness=2.0)
    Traceback (most recent call last):
    ...
    ValueError: support_stiffness = 2.0 is not among the precomputed values (0.1, 0.3, 1.0, 3.0, 10.0, 30.0, 100.0)
    """
    fixed = {"supply_pressure": supply_pressure, "mass_ratio": mass_ratio, "rotor_mass": rotor_mass,
             "compressibility": compressibility}
    labels = {"supply_pressure": f"supply pressure P̄s = {supply_pressure:g}", "mass_ratio": f"mass ratio m̄ = {mass_ratio:g}",
              "rotor_mass": f"rotor mass Q = {rotor_mass:g}", "compressibility": f"operating Λ = {compressibility:g}"}
    return StaticExplorer(STATIC_AXES, explore.stability_view, _plot.plot_stability_explorer,
                          TITLE,
                          fixed=fixed, fixed_labels=labels,
                          start={"support_damping": support_damping, "support_stiffness": support_stiffness},
                          live_hint="any value, of P̄s, m̄, Q and Λ too")


def stability_explorer_for_page(**kw):
    """:func:`stability_explorer` in a kernel with a reader behind it, else :func:`stability_explorer_static`
    (see :func:`gbcore.views.widgets.live_kernel`); keywords go to either.

    Examples
    --------
    In a kernel with a reader behind it (here forced by ``$GBCORE_EXPLORERS``) it is the live form:

    >>> import os
    >>> from unittest import mock
    >>> with mock.patch.dict(os.environ, {"GBCORE_EXPLORERS": "live"}):
    ...     ex = stability_explorer_for_page(support_stiffness=10.0)
    >>> type(ex).__name__, ex.values()["support_stiffness"]
    ('Explorer', 10.0)
    """
    return for_page(stability_explorer, stability_explorer_static, **kw)
