"""Figures of the book, one module per chapter (``gbcore.views.plotting.film`` and so on).

These modules, and :mod:`gbcore.views.widgets`, are the only ones that import matplotlib.
Each plotting function takes already-computed gbcore results (or computes them
through gbcore), draws on a given or new :class:`matplotlib.axes.Axes`, and
returns the figure, so that a notebook stays thin and a widget can redraw it.
"""
from __future__ import annotations


def new_axes(ncols: int = 1, nrows: int = 1, width: float = 6.4, height: float = 4.2, **kw):
    """A figure with ``nrows × ncols`` axes in the book's style; returns ``(fig, axes)``."""
    import matplotlib.pyplot as plt

    fig, axes = plt.subplots(nrows, ncols, figsize=(width * ncols, height * nrows),
                             constrained_layout=True, squeeze=False, **kw)
    for ax in axes.flat:
        ax.grid(True, which="both", alpha=0.3)
    if nrows * ncols == 1:
        return fig, axes[0, 0]
    return fig, axes
