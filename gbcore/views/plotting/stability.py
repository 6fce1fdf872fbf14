"""Figures of chapter 3's stability analysis (Figs 3.3.1, 3.3.3, 3.4.6-3.4.16).

One figure per thesis figure.  On every map the colour is the support damping C̄p
(:data:`~gbcore.views.plotting.style.DAMPING_COLOURS`), the line style the whirl mode
(solid: the lower boundary, a rotor mode; dashed: the upper boundary, a bearing
mode), and every end of a curve that is not on the frame of the window is marked
with the reason it ends.

Examples
--------
>>> from gbcore.views.plotting.stability import mass_colours, pressure_label
>>> pressure_label(1.0), pressure_label(5.0), list(mass_colours([0.1, 0.5]))
('hydrodynamic', 'P̄s = 5', ['m̄ = 0.1', 'm̄ = 0.5'])
"""
from __future__ import annotations

import numpy as np

from . import (DAMPING_COLOURS, MASS_COLOURS, MODE_LABELS, MODE_STYLES, PRESSURE_COLOURS, colour, new_axes,
               plain_log_axis, proxy, film_model_label)

#: why a traced curve ends, as the legends say it (the frame itself needs no mark)
END_MARKS = {
    "gamma": ("o", "end: γ leaves the searched 0.02-1.5"),
    "lambda": ("^", "end: Λ leaves the window"),
    "gap": ("x", "end: continuation failed"),
}


#: the 2 × synchronous whirl speed lines of the maps: black dotted with a small dot every few points, on top
SYNC_STYLE = dict(ls=":", color="k", lw=1.6, marker="o", ms=2.5, markevery=0.08, zorder=5)

def _colour(cp):
    return colour(DAMPING_COLOURS, cp)


def _mode(c) -> str:
    return "rotor" if c.label == "lower" else "bearing"


def _windows(kp_range, lambda_range, gamma_range):
    from ...thesis import maps as ds

    return (kp_range or ds.KP_RANGE, lambda_range or ds.LAMBDA_RANGE, gamma_range or ds.GAMMA_RANGE)


def end_reasons(curve, kp_range, lambda_range, gamma_range) -> list:
    """Why each end of a traced :class:`~gbcore.theory.stability.BoundaryCurve` stops: (index, reason).

    ``reason`` is "kp" (the K̄p edge of the window), "lambda" (the Λ edge), "gamma"
    (the whirl ratio left the searched γ range) or "gap" (the tracer's corrector failed).

    Examples
    --------
    The design bearing's lower boundary at C̄p = 10 crosses the whole K̄p window: both ends are on its edges:

    >>> from gbcore.theory.film import FilmParameters
    >>> from gbcore.theory.stability import LoadedFilm, trace_boundaries
    >>> film = LoadedFilm(FilmParameters(5.0, 1.0, 1.0, line_feed_factor=1.5), load=0.2)
    >>> (curve,) = trace_boundaries(film, 524.9, 0.1, 10.0, kp_range=(5.0, 20.0), lambda_range=(0.5, 2.0),
    ...                             n_seeds=2)
    >>> end_reasons(curve, (5.0, 20.0), (0.5, 2.0), (0.02, 1.5))
    [(0, 'kp'), (-1, 'kp')]
    """
    out = []
    for end, i in zip(curve.ends, (0, -1)):
        k, lam, g = curve.support_stiffness[i], curve.compressibility[i], curve.gamma[i]
        if end == "gap":
            out.append((i, "gap"))
        elif k <= kp_range[0] * 1.1 or k >= kp_range[1] / 1.1:
            out.append((i, "kp"))
        elif lam <= lambda_range[0] * 1.03 or lam >= lambda_range[1] * 0.97:
            out.append((i, "lambda"))
        elif g <= gamma_range[0] * 1.1 or g >= gamma_range[1] * 0.95:
            out.append((i, "gamma"))
        else:
            out.append((i, "gap"))
    return out


def plot_stability_map(curves_by_cp: dict, ax=None, synchronous=None, title: str = "",
                       quantity: str = "compressibility", kp_range=None, lambda_range=None, gamma_range=None,
                       legend: str | None = "outside"):
    """Threshold Λ (or γ, with ``quantity="gamma"``) against K̄p for several C̄p (Figs 3.4.6-3.4.14).

    ``curves_by_cp`` maps C̄p to a sequence of :class:`gbcore.theory.stability.BoundaryCurve`
    (a :class:`gbcore.theory.stability.BoundaryMap`).  Colour: C̄p; solid: lower
    boundary (rotor mode); dashed: upper boundary (bearing mode).  The axes are the
    computed window (``kp_range``, ``lambda_range``; by default those of
    :mod:`gbcore.thesis.maps`); an end inside the window is marked with its reason
    (:data:`END_MARKS`), a place where the threshold search did not converge
    (``BoundaryMap.unresolved``) with a filled X.  ``synchronous`` (a
    :class:`gbcore.thesis.maps.SynchronousCurves`) adds twice the rigid-body
    synchronous whirl speeds, black, dotted with dots (the thesis' correlation).  ``legend`` is
    "outside" (colours above the axes, line styles below), "inside" or None.

    Examples
    --------
    The design bearing at C̄p = 10 over a small window:

    >>> import matplotlib.pyplot as plt
    >>> from gbcore.theory.film import FilmParameters
    >>> from gbcore.theory.stability import LoadedFilm, trace_boundaries
    >>> film = LoadedFilm(FilmParameters(5.0, 1.0, 1.0, line_feed_factor=1.5), load=0.2)
    >>> curves = trace_boundaries(film, 524.9, 0.1, 10.0, kp_range=(5.0, 20.0), lambda_range=(0.5, 2.0),
    ...                           n_seeds=2)
    >>> fig = plot_stability_map({10.0: curves}, kp_range=(5.0, 20.0), lambda_range=(0.5, 2.0))
    >>> [[t.get_text() for t in legend.get_texts()] for legend in fig.legends]
    [['C̄p = 10'], ['solid: lower boundary, rotor mode']]
    >>> plt.close(fig)
    """
    kp_range, lambda_range, gamma_range = _windows(kp_range, lambda_range, gamma_range)
    if ax is None:
        fig, ax = new_axes(height=4.3)
    fig = ax.figure
    is_lambda = quantity == "compressibility"
    used_modes, used_ends, unresolved = set(), set(), False
    for cp, curves in curves_by_cp.items():
        col = _colour(cp)
        for c in curves:
            y = c.compressibility if is_lambda else c.gamma
            mode = _mode(c)
            used_modes.add(mode)
            ax.plot(c.support_stiffness, y, MODE_STYLES[mode], color=col, lw=1.7)
            for i, why in end_reasons(c, kp_range, lambda_range, gamma_range):
                if why == "kp" or (why == "lambda" and is_lambda):
                    continue
                m = END_MARKS[why][0]
                ax.plot(c.support_stiffness[i], y[i], m, color=col, ms=7, mfc="white" if m != "x" else col,
                        mew=1.6, zorder=5)
                used_ends.add(why)
        for u in getattr(curves, "unresolved", ()):
            y = u.compressibility if is_lambda else u.gamma
            ax.plot(u.support_stiffness, y, "X", color=col, ms=9, mec="k", zorder=6)
            unresolved = True
    if synchronous is not None and is_lambda:
        # (black, with a sparse marker, on top: distinguishable from the dashed boundaries they run beside)
        for line in (synchronous.lower, synchronous.upper):
            ax.plot(synchronous.support_stiffness, 2 * line, **SYNC_STYLE)
    ax.set_xscale("log")
    ax.set_xlim(*kp_range)
    plain_log_axis(ax, "x")
    ax.set_xlabel("support stiffness K̄p")
    if is_lambda:
        ax.set_ylim(0.0, lambda_range[1])
        ax.set_ylabel("threshold compressibility number Λ")
    else:
        ax.set_ylabel("whirl frequency ratio γ at the threshold")
    if title:
        ax.set_title(title)
    if legend:
        handles = [proxy(f"C̄p = {cp:g}", color=_colour(cp), lw=2.5) for cp in curves_by_cp]
        handles += [proxy(MODE_LABELS[m], ls=MODE_STYLES[m]) for m in ("rotor", "bearing") if m in used_modes]
        if synchronous is not None and is_lambda:
            handles.append(proxy("dotted with dots: 2 × synchronous whirl speed", **SYNC_STYLE))
        for why in ("gamma", "lambda", "gap"):
            if why in used_ends:
                handles.append(proxy(END_MARKS[why][1], ls="none", marker=END_MARKS[why][0], mfc="white",
                                     ms=7, mew=1.6))
        if unresolved:
            handles.append(proxy("threshold search did not converge", ls="none", marker="X", mec="k", ms=9))
        _legend(ax, handles, legend)
    return fig


def _legend(ax, handles, where):
    """Colour entries above the axes in one row, line-style and end-mark entries below (``where="outside"``)."""
    if where != "outside":
        ax.legend(handles=handles, loc="best", handlelength=2.2)
        return
    fig = ax.figure
    solid = [h for h in handles if h.get_linewidth() >= 2.4]
    rest = [h for h in handles if h.get_linewidth() < 2.4]
    if solid:
        fig.legend(handles=solid, loc="outside upper center", ncol=len(solid), frameon=False, handlelength=1.8,
                   columnspacing=1.2)
    if rest:
        fig.legend(handles=rest, loc="outside lower center", ncol=2, frameon=False, handlelength=2.4,
                   columnspacing=1.5)


def plot_mass_effect(boundaries_by_mass: dict, ax=None, kp_range=None, lambda_range=None):
    """Fig. 3.4.10: the boundaries at one P̄s and C̄p for several mass ratios m̄ (colour: m̄; style: mode).

    Examples
    --------
    The design bearing at C̄p = 10 with two bearing-to-rotor mass ratios:

    >>> import matplotlib.pyplot as plt
    >>> from gbcore.theory.film import FilmParameters
    >>> from gbcore.theory.stability import LoadedFilm, trace_boundaries
    >>> film = LoadedFilm(FilmParameters(5.0, 1.0, 1.0, line_feed_factor=1.5), load=0.2)
    >>> maps = {mb: trace_boundaries(film, 524.9, mb, 10.0, kp_range=(5.0, 20.0), lambda_range=(0.5, 2.0),
    ...                              n_seeds=2) for mb in (0.1, 0.2)}
    >>> fig = plot_mass_effect(maps, kp_range=(5.0, 20.0), lambda_range=(0.5, 2.0))
    >>> [t.get_text() for t in fig.legends[0].get_texts()]
    ['m̄ = 0.1', 'm̄ = 0.2']
    >>> plt.close(fig)
    """
    kp_range, lambda_range, gamma_range = _windows(kp_range, lambda_range, None)
    if ax is None:
        fig, ax = new_axes(height=4.3)
    fig = ax.figure
    used = set()
    for mb, curves in boundaries_by_mass.items():
        col = colour(MASS_COLOURS, mb)
        for c in curves:
            mode = _mode(c)
            used.add(mode)
            ax.plot(c.support_stiffness, c.compressibility, MODE_STYLES[mode], color=col, lw=1.7)
            for i, why in end_reasons(c, kp_range, lambda_range, gamma_range):
                if why in ("gamma", "gap"):
                    ax.plot(c.support_stiffness[i], c.compressibility[i], END_MARKS[why][0], color=col, ms=7,
                            mfc="white", mew=1.6, zorder=5)
                    used.add(why)
    ax.set_xscale("log")
    ax.set_xlim(*kp_range)
    plain_log_axis(ax, "x")
    ax.set_ylim(0.0, lambda_range[1])
    ax.set_xlabel("support stiffness K̄p")
    ax.set_ylabel("threshold compressibility number Λ")
    handles = [proxy(f"m̄ = {mb:g}", color=colour(MASS_COLOURS, mb), lw=2.5) for mb in boundaries_by_mass]
    handles += [proxy(MODE_LABELS[m], ls=MODE_STYLES[m]) for m in ("rotor", "bearing") if m in used]
    for why in ("gamma", "gap"):
        if why in used:
            handles.append(proxy(END_MARKS[why][1], ls="none", marker=END_MARKS[why][0], mfc="white", ms=7))
    _legend(ax, handles, "outside")
    return fig


#: line colours of the film models on the printout figure
_VARIANT_COLOURS = {"clean theory": "#1f77b4", "thesis program": "#2ca02c", "choked flow without √k": "#ff7f0e"}


def plot_printout(comparisons, ax=None):
    """ERROR = Re Δ against Λ: the printout's rows and each model's, both support stiffnesses (Fig. 3.3.1).

    ``comparisons`` are :class:`gbcore.thesis.printout.PrintoutComparison`; the printout's
    rows are open markers (circles K̄p = 10, squares K̄p = 4), each model a line
    (colour: the model; solid K̄p = 10, dashed K̄p = 4).

    Examples
    --------
    The clean theory on both printout blocks, the printed ε₀ fed in:

    >>> import matplotlib.pyplot as plt
    >>> from gbcore.thesis.printout import compare
    >>> fig = plot_printout([compare(block_index=0), compare(block_index=1)])
    >>> [t.get_text() for t in fig.legends[0].get_texts()]
    ['printout, K̄p = 10', 'clean theory, K̄p = 10', 'printout, K̄p = 4', 'clean theory, K̄p = 4']
    >>> plt.close(fig)
    """
    if ax is None:
        fig, ax = new_axes(height=4.2)
    fig = ax.figure
    markers = {10.0: "o", 4.0: "s"}
    styles = {10.0: "-", 4.0: "--"}
    done, names = set(), []
    for comp in comparisons:
        b = comp.block
        if b.support_stiffness not in done:
            ax.plot(b.compressibility, b.error, markers.get(b.support_stiffness, "D"), color="k", mfc="none",
                    ms=6, ls="none", label=f"printout, K̄p = {b.support_stiffness:g}")
            done.add(b.support_stiffness)
        name = film_model_label(comp.film_model)
        col = _VARIANT_COLOURS.get(name, "#9467bd" if name.startswith("printout fit") else None)
        ax.plot(b.compressibility, comp.error, styles.get(b.support_stiffness, "-"), lw=1.5, color=col,
                label=f"{name}, K̄p = {b.support_stiffness:g}")
        names.append(name)
    ax.axhline(0.0, color="0.5", lw=0.8)
    ax.set_xlabel("compressibility number Λ")
    ax.set_ylabel("ERROR = Re Δ (negative: stable)")
    fig.legend(*ax.get_legend_handles_labels(), loc="outside lower center", ncol=2, frameon=False)
    return fig


def plot_lund_check(cases, ax=None, colours=None):
    """Lund's threshold parameter :math:`M C ω^2/((p_s − p_a) LD)` against Λ (Fig. 3.3.3); NaN points are gaps.

    ``cases`` maps a label to the (Λ, γ, parameter) arrays of
    :func:`gbcore.thesis.maps.lund_check`; ``colours`` optionally maps the labels to colours.

    Examples
    --------
    >>> import matplotlib.pyplot as plt
    >>> from gbcore.thesis.maps import lund_check
    >>> fig = plot_lund_check({"P̄s = 2, ε₀ = 0.1": lund_check(2.0, 0.1, n=5)})
    >>> ax = fig.axes[0]
    >>> ax.get_yscale(), [round(float(y), 2) for y in ax.lines[0].get_ydata()]
    ('log', [2.05, 2.04, 2.06, 2.07, 2.07])
    >>> plt.close(fig)
    """
    if ax is None:
        fig, ax = new_axes(height=4.0)
    fig = ax.figure
    for label, (lam, _g, par) in cases.items():
        ax.plot(lam, par, "-", label=label, color=(colours or {}).get(label))
    ax.set_yscale("log")
    plain_log_axis(ax, "y")
    ax.set_xlabel("compressibility number Λ")
    ax.set_ylabel("M C ω² / (($p_s - p_a$) L D)")
    ax.legend()
    return fig


def plot_synchronous(curves_by_label: dict, ax=None, colours: dict | None = None):
    """Rigid-body synchronous whirl speeds Λ against K̄p (Figs 3.4.15-3.4.16).

    ``curves_by_label`` maps a label to :class:`gbcore.thesis.maps.SynchronousCurves`;
    ``colours`` maps the same labels to colours (the chapter's palette).  Solid: the
    lower synchronous whirl (journal and sleeve in phase); dashed: the upper one
    (anti-phase).

    Examples
    --------
    Two supply pressures, each at three support stiffnesses, in the chapter's colours:

    >>> import matplotlib.pyplot as plt
    >>> from gbcore.thesis.maps import synchronous_curves
    >>> curves = {pressure_label(ps): synchronous_curves(ps, n=3) for ps in (2.0, 5.0)}
    >>> fig = plot_synchronous(curves, colours=pressure_colours([2.0, 5.0]))
    >>> [t.get_text() for t in fig.legends[0].get_texts()]
    ['P̄s = 2', 'P̄s = 5']
    >>> plt.close(fig)
    """
    if ax is None:
        fig, ax = new_axes(height=4.2)
    fig = ax.figure
    handles = []
    for label, sc in curves_by_label.items():
        col = (colours or {}).get(label)
        line, = ax.plot(sc.support_stiffness, sc.lower, "-", color=col)
        ax.plot(sc.support_stiffness, sc.upper, "--", color=line.get_color())
        handles.append(proxy(label, color=line.get_color(), lw=2.5))
    handles += [proxy("solid: lower (in-phase) whirl"), proxy("dashed: upper (anti-phase) whirl", ls="--")]
    ax.set_xscale("log")
    ax.set_yscale("log")
    ax.set_xlim(sc.support_stiffness[0], sc.support_stiffness[-1])
    plain_log_axis(ax, "x")
    plain_log_axis(ax, "y")
    ax.set_xlabel("support stiffness K̄p")
    ax.set_ylabel("synchronous whirl speed Λ")
    _legend(ax, handles, "outside")
    return fig


def pressure_colours(pressures) -> dict:
    """``{"P̄s = 2": colour, ...}`` in the chapter's palette (1 is the hydrodynamic bearing).

    Examples
    --------
    >>> list(pressure_colours([1.0, 5.0]))
    ['hydrodynamic', 'P̄s = 5']
    """
    return {pressure_label(p): colour(PRESSURE_COLOURS, p) for p in pressures}


def pressure_label(ps: float) -> str:
    """"hydrodynamic" for P̄s = 1, else "P̄s = 2" and so on.

    Examples
    --------
    >>> pressure_label(1.0), pressure_label(2.5)
    ('hydrodynamic', 'P̄s = 2.5')
    """
    return "hydrodynamic" if float(ps) == 1.0 else f"P̄s = {ps:g}"


def mass_colours(masses) -> dict:
    """``{"m̄ = 0.1": colour, ...}`` in the chapter's palette.

    Examples
    --------
    >>> from gbcore.views.plotting import MASS_COLOURS
    >>> colours = mass_colours([0.1, 0.5])
    >>> list(colours), colours["m̄ = 0.1"] == MASS_COLOURS[0.1]
    (['m̄ = 0.1', 'm̄ = 0.5'], True)
    """
    return {f"m̄ = {m:g}": colour(MASS_COLOURS, m) for m in masses}


def plot_stability_explorer(view, ax=None):
    """The stability explorer's figure: the map at one C̄p, 2 × synchronous speeds and the operating point.

    ``view`` is a :class:`gbcore.views.explore.StabilityView`.  The operating point is a
    filled circle (green: stable, red: unstable), the first onset on its speed line
    a diamond on the vertical line of its support.

    Examples
    --------
    The design bearing's map at C̄p = 1, operated at K̄p = 1 and Λ = 2 (above the first onset):

    >>> import matplotlib.pyplot as plt
    >>> from gbcore.views.explore import stability_view
    >>> view = stability_view(support_damping=1.0, support_stiffness=1.0, compressibility=2.0)
    >>> fig = plot_stability_explorer(view)
    >>> fig.axes[0].get_title()
    'P̄s = 5, C̄p = 1, m̄ = 0.1, Q = 524.9'
    >>> [t.get_text() for t in fig.legends[0].get_texts()][-2:]
    ['first onset at K̄p = 1', 'operating point (unstable)']
    >>> plt.close(fig)
    """
    if ax is None:
        fig, ax = new_axes(height=4.6)
    fig = ax.figure
    plot_stability_map({view.support_damping: view.boundaries}, ax=ax, synchronous=view.synchronous,
                       title=(f"P̄s = {view.supply_pressure:g}, C̄p = {view.support_damping:g}, "
                              f"m̄ = {view.mass_ratio:g}, Q = {view.rotor_mass:g}"),
                       kp_range=(0.1, 100.0), lambda_range=tuple(view.lambda_window), legend=None)
    ax.axvline(view.support_stiffness, color="0.6", lw=0.8, ls="-.")
    handles = [proxy(MODE_LABELS["rotor"]), proxy(MODE_LABELS["bearing"], ls="--"),
               proxy("dotted with dots: 2 × synchronous whirl speed", **SYNC_STYLE)]
    if view.onset is not None:
        ax.plot(view.support_stiffness, view.onset.compressibility, "D", color="k", ms=7)
        handles.append(proxy(f"first onset at K̄p = {view.support_stiffness:.3g}", ls="none", marker="D", ms=7))
    c = "0.5" if view.stable is None else ("tab:green" if view.stable else "tab:red")
    ax.plot(view.support_stiffness, view.compressibility, "o", color=c, ms=10, mec="k")
    handles.append(proxy("operating point (" + ("unknown" if view.stable is None else
                                                "stable" if view.stable else "unstable") + ")",
                         ls="none", marker="o", color=c, mec="k", ms=10))
    # (below the axes: inside, it covered the threshold curve wherever the sliders put it)
    fig.legend(handles=handles, loc="outside lower center", ncol=2, frameon=False)
    return fig
