"""Figures of the book, one module per chapter (``gbcore.views.plotting.film`` and so on).

These modules, and :mod:`gbcore.views.widgets`, are the only ones that import matplotlib.
Each plotting function takes already-computed gbcore results (or computes them
through gbcore), draws on a given or new :class:`matplotlib.axes.Axes`, and
returns the figure, so that a notebook stays thin and a widget can redraw it.

The book's style is set here, in one place (:data:`~gbcore.views.plotting.style.BOOK_STYLE`, applied by
:func:`~gbcore.views.plotting.style.new_axes`): DejaVu Sans (shipped with matplotlib, so the figures are the
same on every machine), text of 9.5 pt or more, PNG at :data:`~gbcore.views.plotting.style.DPI` dots per inch,
and figures :data:`~gbcore.views.plotting.style.COLUMN_WIDTH_IN` inches wide, the width of the book's text
column at 1280 px, so that a figure is shown at its own size and its text at its
own point size.

Examples
--------
>>> import matplotlib.pyplot as plt
>>> from gbcore.views.plotting.film import plot_load_curves
>>> fig = plot_load_curves([0.5, 1.0, 2.0], {"P̄s = 5": [0.15, 0.16, 0.17]},
...                        title="load against Λ")
>>> [ax.get_title() for ax in fig.axes]
['load against Λ']
>>> plt.close(fig)
"""
from __future__ import annotations

from .style import (COLUMN_WIDTH_IN, DPI, MIN_FONT_PT, BOOK_STYLE, apply_style, new_axes, tick_label,
                    plain_log_axis, reader_label, proxy, DAMPING_COLOURS, PRESSURE_COLOURS,
                    MASS_COLOURS, MODE_STYLES, MODE_LABELS, colour, variant_label)  # noqa: F401
