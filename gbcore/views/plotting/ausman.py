"""Figures of Appendix II (the 1969 paper): Figs 3-10, drawn from :mod:`gbcore.theory.ausman` results.

Examples
--------
>>> import matplotlib.pyplot as plt
>>> from gbcore.views.plotting.ausman import plot_locus
>>> # Fig. 3: the journal's locus as H rises
>>> fig = plot_locus(load_parameters=(0.1, 0.2))
>>> type(fig).__name__
'Figure'
>>> plt.close(fig)
"""
from __future__ import annotations

import numpy as np

from ...theory import ausman as a
from . import new_axes, plain_log_axis


def plot_locus(load_parameters=(0.05, 0.1, 0.2, 0.4, 0.8), h_values=None, ax=None):
    """Fig. 3: steady locus of the journal centre, (ε₀ sin φ₀, ε₀ cos φ₀) as H varies, per F₀.

    Examples
    --------
    One load parameter over three values of H: the clearance circle, the locus and its three dots:

    >>> import matplotlib.pyplot as plt
    >>> fig = plot_locus(load_parameters=(0.2,), h_values=[0.1, 1.0, 10.0])
    >>> ax = fig.axes[0]
    >>> len(ax.lines), [t.get_text() for t in ax.get_legend().get_texts()]
    (5, ['$F_0$ = 0.2'])
    >>> plt.close(fig)
    """
    if ax is None:
        fig, ax = new_axes(height=4.6)
    fig = ax.figure
    h = np.geomspace(0.02, 100, 400) if h_values is None else np.asarray(h_values)
    th = np.linspace(0, np.pi / 2, 100)
    ax.plot(np.sin(th), np.cos(th), "k-", lw=0.8)
    for F0 in load_parameters:
        s = a.journal_position(F0, h)
        ax.plot(s.eccentricity * np.sin(s.attitude), s.eccentricity * np.cos(s.attitude),
                label=f"$F_0$ = {F0:g}")
        for hm in (0.1, 1.0, 10.0):
            sm = a.journal_position(F0, hm)
            ax.plot(sm.eccentricity * np.sin(sm.attitude), sm.eccentricity * np.cos(sm.attitude), "k.", ms=4)
    ax.set_xlabel("ε₀ sin φ₀ (towards rotation)")
    ax.set_ylabel("ε₀ cos φ₀ (along the load)")
    ax.set_aspect("equal")
    ax.set_xlim(0, 1.02)
    ax.set_ylim(0, 1.02)
    ax.legend(title="dots: H = 0.1, 1, 10", loc="upper left", bbox_to_anchor=(1.02, 1.0), borderaxespad=0.0,
              frameon=False)
    return fig


def plot_zone_boundaries(curves, ax=None, title="", xlabel="stiffness ratio τ'", colours=None):
    """Onset/cessation H against support stiffness for one or more maps (Figs 4, 6-10).

    Parameters
    ----------
    curves : list of (label, StabilityMap, damping index)
        One family per entry; colour: the family (``colours`` may fix it per label).
    colours : dict, optional
        Label -> colour, so that one parameter value keeps its colour across figures.

    Notes
    -----
    Solid lines bound the lower zone (a rotor mode), dashed ones the upper zone (a
    bearing mode); each zone is unstable between its onset and its cessation.  Squares
    at the bottom mark supports stable at every H scanned.  A zone whose boundary
    leaves the H window simply stops at the frame.

    Examples
    --------
    The zone ends of a conical system at three support stiffnesses (a coarse H grid):

    >>> import matplotlib.pyplot as plt
    >>> from gbcore.theory.ausman import WhirlSystem, stability_map
    >>> base = WhirlSystem("conical", 0.2, 0.0858, mass_ratio=0.1, stiffness=0.0225, damping=0.0027)
    >>> m = stability_map.uncached(base, [0.005, 0.02, 0.1], [0.0027], n=40)
    >>> fig = plot_zone_boundaries([("ν′ = 0.0027", m, 0)])
    >>> ax = fig.axes[0]
    >>> len(ax.lines), ax.get_ylabel()
    (4, 'compressibility number H')
    >>> [t.get_text() for t in ax.get_legend().get_texts()]
    ['ν′ = 0.0027', 'solid: lower zone (rotor mode)', 'dashed: upper zone (bearing mode)']
    >>> plt.close(fig)
    """
    from . import proxy

    if ax is None:
        fig, ax = new_axes(height=4.6)
    fig = ax.figure
    handles, stable = [], False
    for n, (label, m, i) in enumerate(curves):
        lo_on, lo_ce, up_on, up_ce = m.boundaries(i)
        c = (colours or {}).get(label, f"C{n % 10}")
        ax.plot(m.stiffness, lo_on, "-", color=c)
        ax.plot(m.stiffness, lo_ce, "-", color=c)
        ax.plot(m.stiffness, up_on, "--", color=c)
        ax.plot(m.stiffness, up_ce, "--", color=c)
        handles.append(proxy(label, color=c, lw=2.5))
        st = m.stable_everywhere[i]
        if st.any():
            ax.plot(m.stiffness[st], np.full(st.sum(), m.h_range[0] * 1.07), "s", color=c, ms=5)
            stable = True
    ax.set_xscale("log")
    ax.set_yscale("log")
    ax.set_xlabel(xlabel)
    ax.set_ylabel("compressibility number H")
    ax.set_ylim(m.h_range[0], m.h_range[1])
    ax.set_xlim(min(m.stiffness[0] for _, m, _ in curves), max(m.stiffness[-1] for _, m, _ in curves))
    plain_log_axis(ax, "x")
    plain_log_axis(ax, "y")
    handles += [proxy("solid: lower zone (rotor mode)"), proxy("dashed: upper zone (bearing mode)", ls="--")]
    if stable:
        handles.append(proxy("stable at every H scanned", ls="none", marker="s", ms=5))
    ax.legend(handles=handles, loc="upper left", bbox_to_anchor=(1.02, 1.0), borderaxespad=0.0, frameon=False)
    if title:
        ax.set_title(title)
    return fig


def plot_argand(system, h_grid, branches, ax=None, marks=(0.53, 1.0, 2.0, 3.7, 6.0, 10.0), xlim=None, ylim=None):
    """Fig. 5: Argand diagram of the critical roots σ along H (tracked branches), each branch's points labelled
    by their H in ``marks``; ``xlim``/``ylim`` the window (set before the labels are kept apart).

    Examples
    --------
    The roots of the two zones of a conical system, each marked at H = 1 and 10:

    >>> import numpy as np
    >>> import matplotlib.pyplot as plt
    >>> from gbcore.theory.ausman import WhirlSystem, classify_zones, whirl_zones
    >>> base = WhirlSystem("conical", 0.2, 0.0858, mass_ratio=0.1, stiffness=0.0225, damping=0.0027)
    >>> lower, upper = classify_zones(whirl_zones(base, n=40))
    >>> fig = plot_argand(base, np.geomspace(0.2, 16, 40), [(lower.branch, "rotor"), (upper.branch, "bearing")],
    ...                   marks=(1.0, 10.0))
    >>> [t.get_text() for t in fig.axes[0].texts]
    ['1', '10', '1', '10']
    >>> plt.close(fig)
    """
    if ax is None:
        fig, ax = new_axes(height=4.6)
    fig = ax.figure
    tr = a.track_roots(system, h_grid)
    labels = []
    for j, label in branches:
        ax.plot(tr[:, j].real, tr[:, j].imag, "-", label=label)
        for hm in marks:
            k = int(np.argmin(np.abs(np.log(np.asarray(h_grid) / hm))))
            ax.plot(tr[k, j].real, tr[k, j].imag, "k.", ms=4)
            labels.append(ax.annotate(f"{hm:g}", (tr[k, j].real, tr[k, j].imag), fontsize=9.5,
                                      textcoords="offset points", xytext=(3, 3)))
    ax.axvline(0, color="k", lw=0.8)
    ax.set_xlabel("Re σ (growth rate / ω)")
    ax.set_ylabel("Im σ (whirl ratio)")
    ax.legend(title="labels: H", loc="upper left")
    if xlim is not None:
        ax.set_xlim(*xlim)
    if ylim is not None:
        ax.set_ylim(*ylim)
    _separate_labels(fig, labels)
    return fig


def _separate_labels(fig, labels) -> None:
    """Move each point label that would overlap one placed before it to the lower left of its point
    (where two branches pass close together, their labels would print over each other)."""
    fig.canvas.draw()
    renderer = fig.canvas.get_renderer()
    placed = []

    def ax_contains(t):
        # (matplotlib draws no annotation of a point outside its axes)
        return bool(t.axes.bbox.contains(*t.axes.transData.transform(t.xy)))

    for t in labels:
        if not ax_contains(t):
            continue
        box = t.get_window_extent(renderer)
        if any(box.overlaps(b) for b in placed):
            t.set_position((-3, -3))
            t.set_horizontalalignment("right")
            t.set_verticalalignment("top")
            box = t.get_window_extent(renderer)
        placed.append(box)


def plot_zones_explorer(view):
    """The Appendix II explorer's figure: growth rates against H with the zones shaded, and the zone map.

    ``view`` is a :class:`gbcore.views.explore.ZonesView`.  Left: Re σ of every root branch
    (unstable where > 0), the lower (rotor-mode) zone shaded blue, the upper
    (bearing-mode) zone orange.  Right: the zone ends against τ' at the same ν'
    and I', the chosen τ' as a vertical line.

    Examples
    --------
    The Fig. 4 system on a stiffer, more damped support, its zone map on three values of τ':

    >>> import matplotlib.pyplot as plt
    >>> from gbcore.views.explore import zones_view
    >>> fig = plot_zones_explorer(zones_view(stiffness=0.05, damping=0.003, n_map=3))
    >>> [ax.get_xlabel() for ax in fig.axes]
    ['compressibility number H', "stiffness ratio τ'"]
    >>> fig.axes[0].get_title()
    "τ' = 0.05, ν' = 0.003, I' = 0.1"
    >>> plt.close(fig)
    """
    fig, axs = new_axes(ncols=2, height=3.8)
    ax, axm = axs[0, 0], axs[0, 1]
    lo, hi = a.DEFAULT_H_RANGE
    for j in range(view.growth.shape[1]):
        ax.plot(view.h_grid, view.growth[:, j], "-", lw=1.0, color="0.35")
    for z, colour, name in ((view.lower, "tab:blue", "lower (rotor mode)"),
                            (view.upper, "tab:orange", "upper (bearing mode)")):
        if z is not None:
            ax.axvspan(lo if z.onset is None else z.onset, hi if z.cessation is None else z.cessation,
                       color=colour, alpha=0.25, label=f"{name} zone")
    ax.axhline(0.0, color="k", lw=0.8)
    ax.set_xscale("log")
    ax.set_xlim(lo, hi)
    g = view.growth
    top = float(np.nanmax(np.abs(g))) if g.size else 1.0
    ax.set_ylim(-min(top, 0.3), max(0.02, min(top, 0.3)))
    ax.set_xlabel("compressibility number H")
    ax.set_ylabel("Re σ (growth rate / ω)")
    if view.lower is None and view.upper is None:
        ax.text(0.02, 0.04, "no whirl zone in this range of H", transform=ax.transAxes, fontsize=9)
    s = view.system
    ax.set_title(f"τ' = {s.stiffness:.4g}, ν' = {s.damping:.4g}, I' = {s.mass_ratio:g}")
    lo_on, lo_ce, up_on, up_ce = view.map_boundaries
    axm.plot(view.map_stiffness, lo_on, "-", color="tab:blue", label="lower zone")
    axm.plot(view.map_stiffness, lo_ce, "-", color="tab:blue")
    axm.plot(view.map_stiffness, up_on, "--", color="tab:orange", label="upper zone")
    axm.plot(view.map_stiffness, up_ce, "--", color="tab:orange")
    axm.axvline(s.stiffness, color="0.4", lw=1, ls=":", label="chosen τ'")
    axm.set_xscale("log")
    axm.set_yscale("log")
    axm.set_ylim(lo, hi)
    axm.set_xlabel("stiffness ratio τ'")
    axm.set_ylabel("compressibility number H")
    plain_log_axis(axm, "x")
    plain_log_axis(axm, "y")
    plain_log_axis(ax, "x")
    # (one legend below both panels: inside, it covered the growth rates and the zone ends)
    handles = ax.get_legend_handles_labels()[0] + axm.get_legend_handles_labels()[0]
    fig.legend(handles=handles, loc="outside lower center", ncol=4, frameon=False)
    axm.set_title(f"zone ends (ν' = {s.damping:.4g}, I' = {s.mass_ratio:g})")
    return fig
