"""Figures of the full film against the thesis' linearized theory: the validity map, a map of section 3.4, orbits.

Every function takes results already computed (:mod:`gbcore.verify.validity_map`,
:mod:`gbcore.verify.orbit_threshold`, :mod:`gbcore.thesis.maps`), draws them and returns the
figure.

Examples
--------
>>> import matplotlib.pyplot as plt
>>> from gbcore.theory.film import FilmParameters
>>> from gbcore.theory.stability import LoadedFilm, trace_boundaries
>>> from gbcore.views.plotting.full_film import map_against_linearized
>>> film = LoadedFilm(FilmParameters(5.0, 1.0, 1.0, line_feed_factor=1.5),
...                   load=0.2)
>>> curves = trace_boundaries(film, 524.9, 0.1, 10.0, kp_range=(5.0, 20.0),
...                           lambda_range=(0.5, 2.0), n_seeds=2)
>>> # no full-film map drawn here
>>> fig = map_against_linearized({10.0: curves}, {}, (5.0, 20.0), (0.5, 2.0))
>>> len(fig.axes)
2
>>> plt.close(fig)
"""
from __future__ import annotations

import math

import numpy as np

from . import DAMPING_COLOURS, MODE_STYLES, PRESSURE_COLOURS, colour, new_axes, plain_log_axis, proxy

_FS_SMALL = 9.5
_LOAD_MARKERS = {0.1: "o", 0.2: "s", 0.4: "^"}


def validity_map(vmap, percents=(5.0, 10.0)):
    """The gap :math:`100 (Λ_{lin}/Λ_{full} − 1)` of the first onset against ε₀ at the full film's threshold.

    Colour: P̄s; marker: W̄; each point one support.  Dotted lines at ``percents``, and a star where
    the gap first reaches each (:meth:`gbcore.verify.validity_map.ValidityMap.crossing`).

    Examples
    --------
    The design bearing on K̄p = C̄p = 10 at two loads, with the values
    :func:`gbcore.verify.validity_map.bearing_points` computes for them (rounded):

    >>> import matplotlib.pyplot as plt
    >>> from gbcore.verify.validity_map import ValidityMap, ValidityPoint
    >>> points = (ValidityPoint(5.0, 0.2, 10.0, 10.0, 0.975, 0.980, 0.450, 0.448, 0.122, 0.122, 0.5, True),
    ...           ValidityPoint(5.0, 0.4, 10.0, 10.0, 1.051, 1.181, 0.424, 0.381, 0.238, 0.235, 12.4, True))
    >>> fig = validity_map(ValidityMap(points, (48, 12)))
    >>> [t.get_text() for t in fig.axes[0].texts]
    ['5 %', 'ε₀ = 0.17', '10 %', 'ε₀ = 0.21']
    >>> [t.get_text() for t in fig.legends[0].get_texts()]
    ['P̄s = 5', 'W̄ = 0.2', 'W̄ = 0.4']
    >>> plt.close(fig)
    """
    fig, ax = new_axes(height=4.0)
    pressures = sorted({p.supply_pressure for p in vmap.points})
    loads = sorted({p.load for p in vmap.points})
    for p in vmap.points:
        if not math.isfinite(p.gap_percent):
            continue
        ax.plot(p.eccentricity_full, p.gap_percent, _LOAD_MARKERS.get(p.load, "D"),
                color=colour(PRESSURE_COLOURS, p.supply_pressure), ms=7, mfc="none" if not p.complete else None)
    for pc in percents:
        ax.axhline(pc, color="k", lw=0.8, ls=":")
        ax.text(0.01, pc, f"{pc:g} %", transform=ax.get_yaxis_transform(), ha="left", va="bottom",
                fontsize=_FS_SMALL)
        e = vmap.crossing(pc)
        if math.isfinite(e):
            ax.plot([e], [pc], "*", color="k", ms=13, zorder=5)
            ax.annotate(f"ε₀ = {e:.2f}", (e, pc), xytext=(8, -14), textcoords="offset points", fontsize=_FS_SMALL)
    ax.axhline(0.0, color="k", lw=0.6)
    ax.set_xlabel("steady eccentricity ratio ε₀ at the full film's threshold")
    ax.set_ylabel(r"gap 100 ($\Lambda_\mathrm{lin}/\Lambda_\mathrm{full}$ − 1), %")
    handles = [proxy(f"P̄s = {ps:g}", color=colour(PRESSURE_COLOURS, ps), lw=2.5) for ps in pressures]
    handles += [proxy(f"W̄ = {w:g}", ls="none", marker=_LOAD_MARKERS.get(w, "D"), ms=7) for w in loads]
    fig.legend(handles=handles, loc="outside lower center", ncol=len(handles), frameon=False, fontsize=_FS_SMALL)
    return fig


def _full_curves(ax, full_curves):
    for cp, curves in full_curves.items():
        col = colour(DAMPING_COLOURS, cp)
        for c in curves:
            mode = "bearing" if np.mean([md.startswith("bearing") for md in c["mode"]]) > 0.5 else "rotor"
            kp, lam = c["line"]
            ax.plot(kp, lam, MODE_STYLES[mode], color=col, lw=1.5)
            ax.plot(c["kp"], c["lambda"], "o", ms=4, color=col)
            for f in c["folds"]:
                ax.plot([f["kp"]], [f["lambda"]], "D", ms=7, mfc="white", mec=col, mew=1.5, zorder=5)


def map_against_linearized(linearized_maps: dict, full_curves: dict, kp_range, lambda_range):
    """A map of section 3.4 on the linearized film (left) and on the full film (right), both traced through folds.

    ``linearized_maps``: {C̄p: BoundaryMap} (:func:`gbcore.thesis.maps.boundaries`); ``full_curves``:
    {C̄p: traced curves} (:func:`gbcore.thesis.full_film.design_curves`): circles are the thresholds
    polished on the full film, open diamonds its folds in K̄p.  On the right the linearized curves are
    repeated in thin grey for comparison.

    Examples
    --------
    The design bearing's linearized boundaries at C̄p = 10 over a small window, beside a full-film curve
    of two polished thresholds (typed in here; :func:`gbcore.thesis.full_film.design_curves` traces them):

    >>> import matplotlib.pyplot as plt
    >>> from gbcore.theory.film import FilmParameters
    >>> from gbcore.theory.stability import LoadedFilm, trace_boundaries
    >>> film = LoadedFilm(FilmParameters(5.0, 1.0, 1.0, line_feed_factor=1.5), load=0.2)
    >>> curves = trace_boundaries(film, 524.9, 0.1, 10.0, kp_range=(5.0, 20.0), lambda_range=(0.5, 2.0),
    ...                           n_seeds=2)
    >>> full = [{"mode": ["rotor", "rotor"], "kp": [5.0, 20.0], "lambda": [0.93, 1.0], "folds": [],
    ...          "line": [[5.0, 20.0], [0.93, 1.0]]}]
    >>> fig = map_against_linearized({10.0: curves}, {10.0: full}, (5.0, 20.0), (0.5, 2.0))
    >>> [ax.get_title() for ax in fig.axes]
    ['linearized film', 'full film (grey: linearized)']
    >>> plt.close(fig)
    """
    from .stability import plot_stability_map

    fig, axes = new_axes(ncols=2, height=4.2)
    a0, a1 = axes[0]
    plot_stability_map(linearized_maps, ax=a0, kp_range=kp_range, lambda_range=lambda_range, legend=None)
    for curves in linearized_maps.values():
        for c in curves:
            a1.plot(c.support_stiffness, c.compressibility, "-", color="0.75", lw=1.0, zorder=1)
    _full_curves(a1, full_curves)
    a1.set_xscale("log")
    a1.set_xlim(*kp_range)
    a1.set_ylim(0.0, lambda_range[1])
    plain_log_axis(a1, "x")
    a1.set_xlabel("support stiffness K̄p")
    a0.set_title("linearized film", fontsize=10)
    a1.set_title("full film (grey: linearized)", fontsize=10)
    handles = [proxy(f"C̄p = {cp:g}", color=colour(DAMPING_COLOURS, cp), lw=2.5) for cp in full_curves]
    handles += [proxy("solid: rotor mode"), proxy("dashed: bearing mode", ls="--"),
                proxy("fold in K̄p", ls="none", marker="D", ms=7, mfc="white")]
    fig.legend(handles=handles, loc="outside lower center", ncol=3, frameon=False, fontsize=_FS_SMALL)
    return fig


def orbit_cross_check(results):
    """Growth per whirl period of each orbit against Λ, one panel per case, with the three thresholds marked.

    ``results``: :class:`gbcore.verify.orbit_threshold.OrbitThreshold` objects.

    Examples
    --------
    The design bearing's orbit threshold from three orbits of eight whirl periods, as
    :func:`gbcore.verify.orbit_threshold.orbit_threshold` finds it (rounded):

    >>> import matplotlib.pyplot as plt
    >>> from gbcore.verify.orbit_threshold import OrbitThreshold
    >>> orbits = ((0.882, -0.0143), (1.029, 0.0139), (0.952, -0.0007))      # (Λ, growth per whirl period)
    >>> r = OrbitThreshold("design bearing", 0.956, (0.952, 1.029), orbits, 0.956, 0.980, 0.123, 0.01, -2.42,
    ...                    (24, 6), 8.0)
    >>> fig = orbit_cross_check([r])
    >>> ax = fig.axes[0]
    >>> ax.get_title(), len(ax.lines[0].get_xdata())
    ('design bearing (ε₀ = 0.12)', 3)
    >>> plt.close(fig)
    """
    fig, axes = new_axes(ncols=len(results), height=3.6)
    axes = np.atleast_2d(axes)
    for ax, r in zip(axes[0], results):
        lam, g = np.array(r.orbits).T
        order = np.argsort(lam)
        ax.plot(lam[order], g[order], "o-", color="C0", ms=5, label="orbits (growth per whirl period)")
        ax.axhline(0.0, color="k", lw=0.6)
        ax.axvline(r.full_film, color="C1", lw=1.6, label="full film's threshold")
        ax.axvline(r.linearized, color="C2", lw=1.6, ls="--", label="linearized threshold")
        ax.plot([r.compressibility], [0.0], "*", color="k", ms=13, zorder=5, label="orbit threshold")
        ax.set_title(f"{r.label} (ε₀ = {r.eccentricity:.2f})", fontsize=10)
        ax.set_xlabel("compressibility number Λ")
        ax.tick_params(labelsize=_FS_SMALL)
    axes[0][0].set_ylabel("growth per whirl period")
    fig.legend(*axes[0][0].get_legend_handles_labels(), loc="outside lower center", ncol=2, frameon=False,
               fontsize=_FS_SMALL)
    return fig
