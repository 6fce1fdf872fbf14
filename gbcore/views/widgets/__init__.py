"""Interactive explorers of the book, one module per chapter (the only widget code in gbcore).

Each explorer is a function returning an :class:`Explorer` (an
``ipywidgets.VBox``): controls, the figure as a PNG image, the key numbers as
fixed-format text, and a status line.  It is built on two plain functions
that the chapter notebook also calls on its own: a view function of
:mod:`gbcore.views.explore` (computes everything from gbcore) and a plotting
function of :mod:`gbcore.views.plotting` (draws the view).  So the figure and the
numbers are drawn and checked without a kernel, and the widget adds only the
wiring.

The explorers, each with its view and plotting functions and its chapter notebook:

* ``film.film_explorer`` — ``explore.film_view``, ``plotting.film.plot_film_explorer``; ``ch3a_gas_film``;
* ``stability.stability_explorer`` — ``explore.stability_view``,
  ``plotting.stability.plot_stability_explorer``; ``ch3b_stability``;
* ``orings.oring_explorer`` — ``explore.oring_test_view``, ``plotting.orings.plot_oring_test``; ``ch5_orings``;
* ``rig.rig_explorer`` — ``explore.rig_view``, ``plotting.rig.plot_rig_explorer``; ``ch6_rig``;
* ``ausman.zones_explorer`` — ``explore.zones_view``, ``plotting.ausman.plot_zones_explorer``;
  ``appendix2_ausman``.

Behaviour common to all (:class:`Explorer`):

* a recomputation runs when a control's value changes; sliders whose
  recomputation is costly are created with ``continuous_update=False`` (they
  recompute once, on release);
* while it runs the status line holds a busy indicator, made visible by CSS
  only once the recomputation has lasted 1 s (so quick updates do not flicker);
* a setting with no solution (the view's ``message``, or a ``ValueError``
  from gbcore, e.g. a threshold search that did not converge) is shown as a
  message in the status line, never as a traceback; the figure is kept or
  redrawn as the view allows.

Two forms of every explorer:

* **live** (:class:`Explorer`), under Voila (``make live``) or Jupyter: every
  control recomputes with gbcore, at any value;
* **precomputed** (:class:`StaticExplorer`), in the static book: two or three
  of the controls take a few values each, every combination is computed by
  gbcore when the notebook executes (through the disk cache of
  :mod:`gbcore.theory.cache`, so a rebuild with unchanged code recomputes
  nothing), and the page switches between them in the browser with no kernel:
  each control is linked client-side (``ipywidgets.jsdlink``) to the
  ``selected_index`` of nested ``ipywidgets.Stack`` widgets whose leaves are
  the precomputed figure (PNG) and numbers.  The book's widget renderer (the
  vendored ``@jupyter-widgets/html-manager``) runs those links in the page.

:func:`live_kernel` tells which form a kernel should show; each explorer
module's ``*_for_page`` function returns that one.

Examples
--------
>>> from gbcore.views.widgets import live_kernel, slider
>>> # no reader's kernel behind this process
>>> live_kernel()
False
>>> slider("Λ", 1.0, 0.1, 5.0, 0.1).value
1.0
"""
from .live import BUSY_AFTER_S, LIVE_NOTE, Explorer, dropdown, figure_png, log_slider, selection, slider
from .mode import MODE_ENV, for_page, live_kernel
from .static import STATIC_COLOURS, STATIC_DPI, Axis, State, StaticExplorer, compute_state, palette_png, quantised_png

__all__ = ["Explorer", "BUSY_AFTER_S", "figure_png", "slider", "log_slider", "selection", "dropdown",
           "LIVE_NOTE", "live_kernel", "for_page", "MODE_ENV", "Axis", "State", "compute_state", "quantised_png", "palette_png",
           "StaticExplorer", "STATIC_DPI", "STATIC_COLOURS"]
