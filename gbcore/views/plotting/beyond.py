"""Figures of the "Beyond the thesis" chapter: the full film's thresholds and whirl orbits in time.

Every function takes results already computed by :mod:`gbcore.verify.full_film` (or
:mod:`gbcore.theory.transient`), draws them and returns the figure.  Text is 9 pt or
larger.

Examples
--------
>>> import matplotlib.pyplot as plt
>>> from gbcore.theory.film import FilmParameters
>>> from gbcore.theory.reynolds import ReynoldsGrid
>>> from gbcore.theory.reynolds_dynamic import FullFilm
>>> from gbcore.theory.stability import SupportedRotor
>>> from gbcore.theory.transient import orbit
>>> from gbcore.views.plotting.beyond import contact
>>> film = FullFilm(FilmParameters(5.0, 1.0, 1.0, line_feed_factor=1.5),
...                 load=0.2, grid=ReynoldsGrid(24, 6))
>>> o = orbit(film, SupportedRotor(524.9, 0.1, 10.0, 10.0), compressibility=1.2,
...           periods=6.0)
>>> # where the growing whirl goes
>>> fig = contact(o)
>>> type(fig).__name__
'Figure'
>>> plt.close(fig)
"""
from __future__ import annotations

import numpy as np

from . import new_axes, plain_log_axis

_FS = 10          # label size, points
_FS_SMALL = 9.5   # legend, tick and annotation size, points (never below 9)


def _style(ax, xlabel: str, ylabel: str) -> None:
    ax.set_xlabel(xlabel, fontsize=_FS)
    ax.set_ylabel(ylabel, fontsize=_FS)
    ax.tick_params(labelsize=_FS_SMALL)


def error_map(sweeps, crossings=(), percent: float = 5.0):
    """Threshold Λ (full film solid, linearized dashed) and the gap in per cent against the full film's ε₀.

    ``sweeps`` are :class:`gbcore.theory.reynolds_dynamic.ThresholdSweep`; ``crossings`` the
    matching :class:`gbcore.verify.full_film.GapCrossing` (marked where the gap reaches
    ``percent``).

    Examples
    --------
    The design bearing at two loads, and where its gap reaches 2 % (as
    :func:`gbcore.verify.full_film.gap_eccentricity` finds it, typed in):

    >>> import matplotlib.pyplot as plt
    >>> from gbcore.verify import full_film
    >>> case = full_film.design_case()
    >>> sweep = full_film.error_map(case, loads=(0.2, 0.3))
    >>> crossing = full_film.GapCrossing(2.0, 0.258, 0.1564, 0.1563, 0.9906, 1.0104)
    >>> fig = error_map([sweep], [crossing], percent=2.0)
    >>> left, right = fig.axes
    >>> len(left.lines), [t.get_text() for t in right.texts]
    (2, ['ε₀ = 0.16', '2 %'])
    >>> plt.close(fig)
    """
    fig, axes = new_axes(ncols=2, height=3.7)
    a0, a1 = axes[0]
    for k, sw in enumerate(sweeps):
        col = f"C{k}"
        ok = np.isfinite(sw.lambda_full)
        a0.plot(sw.eccentricity_full[ok], sw.lambda_full[ok], "-o", color=col, ms=4, label=f"{sw.label}: full film")
        a0.plot(sw.eccentricity_linearized[ok], sw.lambda_linearized[ok], "--s", color=col, ms=4, mfc="none",
                label=f"{sw.label}: linearized")
        a1.plot(sw.eccentricity_full[ok], sw.gap_percent[ok], "-o", color=col, ms=4, label=sw.label)
    offsets = ((-62, 10), (8, -16))
    for k, c in enumerate(crossings):
        a1.plot([c.eccentricity_full], [c.percent], "*", color=f"C{k}", ms=13, zorder=5)
        a1.annotate(f"ε₀ = {c.eccentricity_full:.2f}", (c.eccentricity_full, c.percent), fontsize=_FS_SMALL,
                    xytext=offsets[k % 2], textcoords="offset points", color=f"C{k}")
    a1.axhline(percent, color="k", lw=0.8, ls=":")
    a1.text(0.99, percent, f"{percent:g} %", transform=a1.get_yaxis_transform(), ha="right", va="bottom",
            fontsize=_FS_SMALL)
    a1.axhline(0.0, color="k", lw=0.6)
    _style(a0, "steady eccentricity ratio ε₀ at the threshold", "threshold Λ (first onset)")
    _style(a1, "steady eccentricity ratio ε₀ (full film)", r"gap 100 ($\Lambda_\mathrm{lin}/\Lambda_\mathrm{full}$ − 1), %")
    fig.legend(*a0.get_legend_handles_labels(), loc="outside lower center", ncol=2, frameon=False,
               fontsize=_FS_SMALL)
    return fig


def _span_bottom(fig, axes):
    """Replace the bottom row of a 2 × 2 grid by one axes spanning it; returns (top left, top right, bottom)."""
    gs = axes[1, 0].get_gridspec()
    for a in axes[1]:
        a.remove()
    bottom = fig.add_subplot(gs[1, :])
    bottom.grid(True, alpha=0.3)
    return axes[0, 0], axes[0, 1], bottom


def _orbit_panel(ax, o, title: str):
    from matplotlib.ticker import MaxNLocator

    ax.plot(o.journal[:, 0], o.journal[:, 1], "-", color="C0", lw=0.8, label="journal")
    ax.plot(o.sleeve[:, 0], o.sleeve[:, 1], "-", color="C3", lw=0.8, label="sleeve")
    ax.plot(o.journal[0, 0], o.journal[0, 1], "o", color="C0", ms=5)
    ax.set_aspect("equal", adjustable="datalim")
    ax.xaxis.set_major_locator(MaxNLocator(5))
    ax.yaxis.set_major_locator(MaxNLocator(5))
    ax.set_title(title, fontsize=_FS)
    _style(ax, "x (along the line of centres), clearances", "y (90° ahead), clearances")


def orbits(below, above):
    """Journal and sleeve orbits below and above the threshold, and the amplitude per whirl period.

    ``below`` and ``above`` are :class:`gbcore.theory.transient.Orbit`; the right panel shows
    the RMS amplitude over each whirl period (log scale) with the slope of the linear
    eigenvalue drawn through the first period.

    Examples
    --------
    The design bearing's whirl decaying at Λ = 0.8 and growing at Λ = 1.2 (four whirl periods each,
    a coarse grid):

    >>> import matplotlib.pyplot as plt
    >>> from gbcore.theory.film import FilmParameters
    >>> from gbcore.theory.reynolds import ReynoldsGrid
    >>> from gbcore.theory.reynolds_dynamic import FullFilm
    >>> from gbcore.theory.stability import SupportedRotor
    >>> from gbcore.theory.transient import orbit
    >>> film = FullFilm(FilmParameters(5.0, 1.0, 1.0, line_feed_factor=1.5), load=0.2, grid=ReynoldsGrid(24, 6))
    >>> rotor = SupportedRotor(524.9, 0.1, 10.0, 10.0)
    >>> below, above = (orbit(film, rotor, lam, periods=4.0, rtol=1e-4) for lam in (0.8, 1.2))
    >>> fig = orbits(below, above)
    >>> [ax.get_title() for ax in fig.axes[:2]]
    ['Λ = 0.8: decays', 'Λ = 1.2: grows']
    >>> plt.close(fig)
    """
    fig, axes = new_axes(ncols=2, nrows=2, height=7.0)
    a0, a1, a2 = _span_bottom(fig, axes)
    _orbit_panel(a0, below, f"Λ = {below.compressibility:g}: {below.outcome}")
    _orbit_panel(a1, above, f"Λ = {above.compressibility:g}: {above.outcome}")
    # (one legend for both orbits, above them: inside a panel it covered the journal's spiral)
    fig.legend(*a0.get_legend_handles_labels(), loc="outside upper center", ncol=2, frameon=False, fontsize=_FS_SMALL)
    for k, o in enumerate((below, above)):
        n = np.arange(len(o.amplitude_history))
        a2.semilogy(n, o.amplitude_history, "o", ms=3, color=f"C{k + 1}",
                    label=f"Λ = {o.compressibility:g}: {o.growth_per_period:+.4f}/period")
        if o.linear is not None and len(n):
            a2.semilogy(n, o.amplitude_history[0] * np.exp(o.linear.growth_per_period * n), "-", lw=1.0,
                        color=f"C{k + 1}")
    a2.set_title("amplitude per whirl period (lines: eigenvalue)", fontsize=_FS)
    _style(a2, "whirl periods", "RMS amplitude, clearances")
    plain_log_axis(a2, "y")
    a2.legend(fontsize=_FS_SMALL)
    return fig


def growth_against_speed(curve, orbit_points=(), linearized_threshold=None, full_threshold=None):
    """Growth per whirl period of the least stable mode against Λ, with the orbits' fitted growth marked.

    ``curve`` is a :class:`gbcore.verify.full_film.GrowthCurve`; ``orbit_points`` are
    :class:`gbcore.theory.transient.Orbit`; the thresholds are drawn as vertical lines.

    Examples
    --------
    The least stable mode at two speeds on a coarse grid, with the linearized threshold:

    >>> import matplotlib.pyplot as plt
    >>> from gbcore.theory.reynolds import ReynoldsGrid
    >>> from gbcore.verify.full_film import growth_curve
    >>> curve = growth_curve((0.8, 1.2), ReynoldsGrid(24, 6))
    >>> fig = growth_against_speed(curve, linearized_threshold=0.9796)
    >>> [t.get_text() for t in fig.axes[0].get_legend().get_texts()]
    ['eigenvalue, full film (24×6)', 'linearized threshold Λ = 0.9796']
    >>> plt.close(fig)
    """
    fig, ax = new_axes(height=4.2)
    ax.plot(curve.compressibility, curve.growth_per_period, "-", color="C0",
            label=f"eigenvalue, full film ({curve.grid[0]}×{curve.grid[1]})")
    for k, o in enumerate(orbit_points):
        ax.plot([o.compressibility], [o.growth_per_period], "o", ms=8, mfc="none", mew=1.6, color="C1",
                label="orbits integrated in time" if k == 0 else None)
    ax.axhline(0.0, color="k", lw=0.7)
    if linearized_threshold is not None:
        ax.axvline(linearized_threshold, color="C3", ls="--", lw=1.0,
                   label=f"linearized threshold Λ = {linearized_threshold:.4f}")
    if full_threshold is not None:
        ax.axvline(full_threshold, color="C2", ls=":", lw=1.4, label=f"full-film threshold Λ = {full_threshold:.4f}")
    _style(ax, "compressibility number Λ (speed)", "growth per whirl period, ln(Aₖ₊₁/Aₖ)")
    ax.legend(fontsize=_FS_SMALL)
    return fig


def contact(o, eps0: float | None = None):
    """Where a whirl above the threshold goes: the journal centre relative to the bearing, and its amplitude.

    Left: the journal centre relative to the sleeve, e = (ε₀ + X₂ − X₁, Y₂ − Y₁), inside
    the clearance circle :math:`|e| = 1`; right: the RMS amplitude per whirl period (log scale).

    Examples
    --------
    A whirl growing above the threshold, over four whirl periods on a coarse grid:

    >>> import matplotlib.pyplot as plt
    >>> from gbcore.theory.film import FilmParameters
    >>> from gbcore.theory.reynolds import ReynoldsGrid
    >>> from gbcore.theory.reynolds_dynamic import FullFilm
    >>> from gbcore.theory.stability import SupportedRotor
    >>> from gbcore.theory.transient import orbit
    >>> film = FullFilm(FilmParameters(5.0, 1.0, 1.0, line_feed_factor=1.5), load=0.2, grid=ReynoldsGrid(24, 6))
    >>> o = orbit(film, SupportedRotor(524.9, 0.1, 10.0, 10.0), 1.2, periods=4.0, rtol=1e-4)
    >>> fig = contact(o)
    >>> [t.get_text() for t in fig.legends[0].get_texts()]
    ['|e| = 1', 'journal centre', 'steady, ε₀ = 0.122', 'orbit', 'linear: +0.046/period']
    >>> plt.close(fig)
    """
    fig, axes = new_axes(ncols=2, height=4.0)
    a0, a1 = axes[0]
    e0 = o.eccentricity if eps0 is None else eps0
    ex = e0 + o.journal[:, 0] - o.sleeve[:, 0]
    ey = o.journal[:, 1] - o.sleeve[:, 1]
    t = np.linspace(0, 2 * np.pi, 361)
    a0.plot(np.cos(t), np.sin(t), "k-", lw=1.0, label="|e| = 1")
    a0.plot(ex, ey, "-", color="C0", lw=0.8, label="journal centre")
    a0.plot([e0], [0.0], "k+", ms=10, label=f"steady, ε₀ = {e0:.3f}")
    a0.set_aspect("equal")
    a0.set_xlim(-1.15, 1.15)
    a0.set_ylim(-1.15, 1.15)
    a0.set_title(rf"Λ = {o.compressibility:g}: {o.outcome}, $H_\mathrm{{min}}$ = {o.min_film:.2f}", fontsize=_FS)
    _style(a0, "$e_x$, clearances", "$e_y$, clearances")
    n = np.arange(len(o.amplitude_history))
    a1.semilogy(n, o.amplitude_history, "o-", ms=3, color="C1", label="orbit")
    if o.linear is not None and len(n):
        a1.semilogy(n, o.amplitude_history[0] * np.exp(o.linear.growth_per_period * n), "--", color="C0",
                    label=f"linear: {o.linear.growth_per_period:+.3f}/period")
    _style(a1, "whirl periods", "RMS amplitude of journal and sleeve, clearances")
    plain_log_axis(a1, "y")
    # (below both panels: inside the left one it covered the clearance circle and the orbit)
    handles = a0.get_legend_handles_labels()[0] + a1.get_legend_handles_labels()[0]
    fig.legend(handles=handles, loc="outside lower center", ncol=3, frameon=False, fontsize=_FS_SMALL)
    return fig


def convergence(grid_conv, limit_conv, rtols, rtol_growth, linear_growth):
    """Convergence: the threshold against the grid, the ε₀ → 0 gap to Lund's film, and the orbit against rtol.

    ``grid_conv`` is :class:`gbcore.verify.full_film.GridConvergence`, ``limit_conv``
    :class:`gbcore.verify.full_film.LimitConvergence`; ``rtols``/``rtol_growth`` the
    integrator tolerances and the fitted growth, ``linear_growth`` the eigenvalue's.

    Examples
    --------
    The three studies' results, typed in here (:func:`gbcore.verify.full_film.threshold_grid_convergence`,
    :func:`gbcore.verify.full_film.lund_limit_convergence` and
    :func:`gbcore.verify.full_film.orbit_convergence` compute them):

    >>> import numpy as np
    >>> import matplotlib.pyplot as plt
    >>> from gbcore.verify.full_film import GridConvergence, LimitConvergence
    >>> grids = ((24, 6), (48, 12), (96, 24))
    >>> grid_conv = GridConvergence(grids, np.array([0.956, 0.970, 0.974]), np.array([0.458, 0.451, 0.450]),
    ...                             np.array([0.975, 0.975]), 0.980)
    >>> limit_conv = LimitConvergence(grids, np.array([5.9e-3, 1.5e-3, 3.7e-4]), np.array([6e-3, 2e-3, 1e-3]))
    >>> fig = convergence(grid_conv, limit_conv, [1e-4, 1e-5, 1e-6], [0.0351, 0.0352, 0.0352], 0.0352)
    >>> [ax.get_ylabel() for ax in (fig.axes[0], fig.axes[2])]
    ['threshold Λ', 'growth per whirl period']
    >>> plt.close(fig)
    """
    fig, axes = new_axes(ncols=2, nrows=2, height=6.6)
    a0, a1, a2 = _span_bottom(fig, axes)
    h2 = np.array([(48.0 / g[0]) ** 2 for g in grid_conv.grids])
    a0.plot(h2, grid_conv.compressibility, "o-", color="C0", label="full film on the grid")
    a0.plot([0.0], [grid_conv.extrapolated[-1]], "*", ms=12, color="C2", label="extrapolated (h → 0)")
    a0.axhline(grid_conv.linearized, color="C3", ls="--", label="linearized, m = 100")
    a0.set_xlim(left=-0.2)
    _style(a0, "(grid spacing / spacing of 48 × 12)²", "threshold Λ")
    # (head room above the data for the legend: inside the data's range it covered the linearized threshold)
    lo, hi = a0.get_ylim()
    a0.set_ylim(lo, hi + 0.7 * (hi - lo))
    a0.legend(fontsize=_FS_SMALL, loc="upper right")
    n = np.array([g[0] for g in limit_conv.grids], float)
    a1.loglog(n, limit_conv.gap_m100, "o-", color="C0", label="Lund with m = 100")
    a1.loglog(n, limit_conv.gap_m10, "s--", color="C1", mfc="none", label="Lund with m = 10")
    a1.loglog(n, 0.5 * limit_conv.gap_m100[0] * (n / n[0]) ** -2, "k:", lw=1.0, label="slope −2")
    _style(a1, r"circumferential nodes $n_\theta$ ($n_\zeta = n_\theta/4$)",
           r"ε₀ → 0 gap, max|$\bar Z_\mathrm{full} - \bar Z_\mathrm{Lund}$|/max|$\bar Z$|")
    plain_log_axis(a1, "x")
    lo, hi = a1.get_ylim()
    a1.set_ylim(lo, hi * (hi / lo) ** 0.7)
    plain_log_axis(a1, "y")
    a1.legend(fontsize=_FS_SMALL, loc="upper right")
    a2.semilogx(rtols, rtol_growth, "o-", color="C0", label="orbit")
    a2.axhline(linear_growth, color="C3", ls="--", label="eigenvalue")
    _style(a2, "integrator relative tolerance", "growth per whirl period")
    a2.legend(fontsize=_FS_SMALL)
    return fig
