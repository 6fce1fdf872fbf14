"""Figures of chapter 3, part 3: the thresholds cross-checked with ROSS.

Each function takes results already computed by :mod:`gbcore.theory.stability` and
:mod:`gbcore.verify.ross_bridge` (dimensionless), draws them and returns the figure.
No physics here.

Examples
--------
>>> import matplotlib.pyplot as plt
>>> from gbcore.theory.film import FilmParameters
>>> from gbcore.theory.stability import LoadedFilm, trace_boundaries
>>> from gbcore.views.plotting.ross import plot_keyed_thresholds
>>> film = LoadedFilm(FilmParameters(5.0, 1.0, 1.0, line_feed_factor=1.5),
...                   load=0.2)
>>> curves = trace_boundaries(film, 524.9, 0.1, 10.0, kp_range=(5.0, 20.0),
...                           lambda_range=(0.5, 2.0), n_seeds=2)
>>> fig = plot_keyed_thresholds(curves, {}, [],
...                             title="the film at the whirl frequency alone")
>>> type(fig).__name__
'Figure'
>>> plt.close(fig)
"""
from __future__ import annotations

import numpy as np

from . import new_axes, plain_log_axis


def _boundary_polyline(points):
    """Onset points by falling K̄p, then cessation points by rising K̄p: one line round a fold's nose."""
    on = sorted((p for p in points if p.kind == "onset"), key=lambda p: -p.support_stiffness)
    off = sorted((p for p in points if p.kind == "cessation"), key=lambda p: p.support_stiffness)
    seq = on + off
    return (np.array([p.support_stiffness for p in seq]), np.array([p.compressibility for p in seq]),
            np.array([p.gamma for p in seq]))


def plot_keyed_thresholds(boundaries, speed_keyed: dict, ross_points, title: str = ""):
    """Threshold Λ and whirl ratio γ against K̄p: the film at the whirl frequency against the film keyed to speed.

    Parameters
    ----------
    boundaries : list of gbcore.theory.stability.BoundaryCurve
        The right map (film at the mode's own frequency), solid lines.
    speed_keyed : dict
        Label → list of :class:`gbcore.verify.ross_bridge.MapPoint` of a speed-keyed
        (γ = 1) map; drawn dashed, onset and cessation joined round the fold.
    ross_points : list of (K̄p, RossThreshold)
        ROSS's frequency-keyed thresholds, drawn as markers.

    Examples
    --------
    The design film at C̄p = 10 over 10 ≤ K̄p ≤ 20: the traced map beside the map keyed to speed
    (gbcore's solver, no ROSS needed):

    >>> import numpy as np
    >>> import matplotlib.pyplot as plt
    >>> from gbcore.theory.stability import trace_boundaries
    >>> from gbcore.thesis.cases import design_groups
    >>> from gbcore.verify.ross_bridge import speed_keyed_map
    >>> film = design_groups().loaded_film()
    >>> curves = trace_boundaries(film, 524.9, 0.1, 10.0, kp_range=(10.0, 20.0), lambda_range=(0.5, 4.0),
    ...                           n_seeds=2)
    >>> keyed = speed_keyed_map(film, 524.9, 0.1, 10.0, [10.0, 20.0], np.geomspace(0.5, 4.0, 6), solver="gbcore")
    >>> fig = plot_keyed_thresholds(curves, {"film keyed to speed (γ = 1)": keyed}, [])
    >>> [t.get_text() for t in fig.legends[0].get_texts()]
    ['film at the whirl frequency (gbcore)', 'film keyed to speed (γ = 1)']
    >>> plt.close(fig)
    """
    fig, axes = new_axes(ncols=2, height=3.8)
    ax1, ax2 = axes[0, 0], axes[0, 1]
    for i, c in enumerate(boundaries):
        label = "film at the whirl frequency (gbcore)" if i == 0 else None
        ax1.plot(c.support_stiffness, c.compressibility, "k-", lw=1.6, label=label)
        ax2.plot(c.support_stiffness, c.gamma, "k-", lw=1.6, label=label)
    styles = ["--", ":", "-."]
    colours = ["tab:red", "tab:orange", "tab:purple"]
    for (label, pts), ls, col in zip(speed_keyed.items(), styles, colours):
        kp, lam, gam = _boundary_polyline(pts)
        ax1.plot(kp, lam, ls, color=col, lw=1.4, label=label)
        ax2.plot(kp, gam, ls, color=col, lw=1.4, label=label)
    if ross_points:
        kp = [k for k, _ in ross_points]
        lam = [t.compressibility for _, t in ross_points]
        gam = [t.gamma for _, t in ross_points]
        for ax, y in ((ax1, lam), (ax2, gam)):
            ax.plot(kp, y, "o", mfc="none", mec="tab:blue", ms=8, mew=1.5,
                    label="ROSS, film at the whirl frequency")
    for ax in (ax1, ax2):
        ax.set_xscale("log")
        plain_log_axis(ax, "x")
        ax.set_xlabel("support stiffness K̄p")
    ax1.set_ylabel("threshold compressibility number Λ")
    ax2.set_ylabel("whirl frequency ratio γ at the threshold")
    ax1.set_ylim(bottom=0.0)
    ax2.set_ylim(bottom=0.0)
    fig.legend(*ax1.get_legend_handles_labels(), loc="outside lower center", ncol=2, frameon=False)
    if title:
        fig.suptitle(title)
    return fig


def show(fig) -> None:
    """Display ``fig`` once in a notebook and close it, whatever the matplotlib backend.

    Examples
    --------
    Outside a notebook the figure is displayed as its text form; either way it is closed:

    >>> import matplotlib.pyplot as plt
    >>> from gbcore.views.plotting import new_axes
    >>> fig, ax = new_axes()
    >>> show(fig)  # doctest: +ELLIPSIS
    Figure(...)
    >>> plt.fignum_exists(fig.number)
    False
    """
    import matplotlib.pyplot as plt
    from IPython.display import display

    display(fig)
    plt.close(fig)
