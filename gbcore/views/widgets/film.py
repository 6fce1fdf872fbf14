"""Explorer of chapter 3, part 1: the gas-film coefficients against Λ and γ (dimensionless).

Examples
--------
>>> from gbcore.views.widgets.film import film_explorer
>>> # the live form: sliders that recompute with gbcore
>>> e = film_explorer()
>>> sorted(e.controls)[:3]
['compressibility', 'eccentricity', 'feeding_parameter']
"""
from __future__ import annotations

from .. import explore
from ..plotting import film as _plot
from . import Axis, Explorer, StaticExplorer, for_page, slider

#: the line above the controls, in both forms
TITLE = "Gas-film coefficients (chapter 3): move a slider, the figure and the numbers follow"

#: the states of the static page: supply pressure × eccentricity (the design bearing's other groups)
STATIC_AXES = (Axis("supply_pressure", "supply pressure P̄s", (1.0, 2.0, 3.0, 4.0, 5.0, 7.0, 10.0), ".1f"),
               Axis("eccentricity", "eccentricity ε₀", (0.05, 0.1, 0.2, 0.4, 0.6), ".2f"))


def film_explorer(supply_pressure: float = 5.0, length_to_diameter: float = 1.0, feeding_parameter: float = 1.0,
                  eccentricity: float = 0.1, compressibility: float = 1.0) -> Explorer:
    """K̄ and C̄ of the design bearing's film against Λ (γ = 1) and γ, for chosen P̄s, L/D, :math:`Λ_s`, ε₀.

    Built on :func:`gbcore.views.explore.film_view` and
    :func:`gbcore.views.plotting.film.plot_film_explorer`; prints the eight
    coefficients, the load and attitude at (Λ, γ = 1) and the hydrostatic
    stiffness.  All inputs are the thesis' dimensionless groups.

    Examples
    --------
    >>> from gbcore.views import explore
    >>> ex = film_explorer(eccentricity=0.2)
    >>> ex.values()["eccentricity"], explore.parse_summary(ex.summary)["Kxx at Λ = 1.00, γ = 1"]
    (0.2, '1.8297')
    >>> ex.controls["compressibility"].value = 2.0          # the γ sweep and the printed point move to Λ = 2
    >>> explore.parse_summary(ex.summary)["Kxx at Λ = 2.00, γ = 1"]
    '1.9612'
    """
    controls = {
        "supply_pressure": slider("supply pressure P̄s", supply_pressure, 1.0, 10.0, 0.5, ".1f"),
        "length_to_diameter": slider("L/D", length_to_diameter, 0.5, 2.0, 0.25, ".2f"),
        "feeding_parameter": slider("feeding parameter Λs", feeding_parameter, 0.0, 5.0, 0.1, ".1f"),
        "eccentricity": slider("eccentricity ε₀", eccentricity, 0.05, 0.8, 0.05, ".2f"),
        "compressibility": slider("Λ of the γ sweep", compressibility, 0.1, 10.0, 0.1, ".1f"),
    }
    return Explorer(controls, explore.film_view, _plot.plot_film_explorer,
                    TITLE)


def film_explorer_static(supply_pressure: float = 5.0, length_to_diameter: float = 1.0,
                         feeding_parameter: float = 1.0, eccentricity: float = 0.1,
                         compressibility: float = 1.0) -> StaticExplorer:
    """The precomputed form of :func:`film_explorer`: P̄s × ε₀ over :data:`STATIC_AXES`, the rest held fixed.

    ``supply_pressure`` and ``eccentricity`` are the values it opens at (each
    must be one of the axis' values); the other parameters are held at the
    given values.  Every state is :func:`gbcore.views.explore.film_view` drawn by
    :func:`gbcore.views.plotting.film.plot_film_explorer`.

    Examples
    --------
    Its 35 states (7 values of P̄s × 5 of ε₀) are each computed and drawn by gbcore, which takes a while
    (the book's build does it once per code version; the disk cache keeps them):

    >>> ex = film_explorer_static(length_to_diameter=0.5)  # doctest: +SKIP
    >>> ex.n_states                                        # doctest: +SKIP
    35

    It opens only at a value it holds:

    >>> film_explorer_static(supply_pressure=6.0)
    Traceback (most recent call last):
    ...
    ValueError: supply_pressure = 6.0 is not among the precomputed values (1.0, 2.0, 3.0, 4.0, 5.0, 7.0, 10.0)
    """
    fixed = {"length_to_diameter": length_to_diameter, "feeding_parameter": feeding_parameter,
             "compressibility": compressibility}
    labels = {"length_to_diameter": f"L/D = {length_to_diameter:g}",
              "feeding_parameter": f"feeding parameter Λs = {feeding_parameter:g}",
              "compressibility": f"Λ of the γ sweep = {compressibility:g}"}
    return StaticExplorer(STATIC_AXES, explore.film_view, _plot.plot_film_explorer,
                          TITLE,
                          fixed=fixed, fixed_labels=labels,
                          start={"supply_pressure": supply_pressure, "eccentricity": eccentricity},
                          live_hint="any value, of L/D, Λs and Λ too")


def film_explorer_for_page(**kw):
    """:func:`film_explorer` in a kernel with a reader behind it, else :func:`film_explorer_static` (see
    :func:`gbcore.views.widgets.live_kernel`); keywords go to either.

    Examples
    --------
    In a kernel with a reader behind it (here forced by ``$GBCORE_EXPLORERS``) it is the live form:

    >>> import os
    >>> from unittest import mock
    >>> with mock.patch.dict(os.environ, {"GBCORE_EXPLORERS": "live"}):
    ...     ex = film_explorer_for_page(eccentricity=0.2)
    >>> type(ex).__name__, ex.values()["eccentricity"]
    ('Explorer', 0.2)
    """
    return for_page(film_explorer, film_explorer_static, **kw)
