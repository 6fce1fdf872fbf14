"""Figures of chapter 2: the full Reynolds solution and its comparison with the linearized ph theory.

Examples
--------
>>> import matplotlib.pyplot as plt
>>> from gbcore.theory.reynolds import ReynoldsBearing, ReynoldsGrid
>>> from gbcore.theory.reynolds import solve_reynolds
>>> from gbcore.views.plotting.reynolds import pressure_field
>>> s = solve_reynolds(ReynoldsBearing(1.0, 5.0, 1.0), 1.0, 0.2,
...                    grid=ReynoldsGrid(36, 12))
>>> fig = pressure_field(s)
>>> type(fig).__name__
'Figure'
>>> plt.close(fig)
"""
from __future__ import annotations

import numpy as np

from . import new_axes, proxy


def pressure_field(solution, ax=None):
    """Contour map of P(θ, ζ) of a :class:`gbcore.theory.reynolds.ReynoldsSolution` over the half bearing.

    Examples
    --------
    A bearing with P̄s = 5, L/D = 1, Λs = 1 at Λ = 1, ε = 0.2, on a coarse grid; the colour bar is an axes
    of its own:

    >>> import matplotlib.pyplot as plt
    >>> from gbcore.theory.reynolds import ReynoldsBearing, ReynoldsGrid, solve_reynolds
    >>> solution = solve_reynolds(ReynoldsBearing(1.0, 5.0, 1.0), 1.0, 0.2, grid=ReynoldsGrid(24, 6))
    >>> fig = pressure_field(solution)
    >>> len(fig.axes), fig.axes[0].get_title()
    (2, 'full Reynolds solution: P̄s = 5, Λ = 1, ε = 0.2')
    >>> plt.close(fig)
    """
    import matplotlib.pyplot as plt

    if ax is None:
        fig, ax = new_axes(height=3.4)
        ax.grid(False)
    else:
        fig = ax.figure
    th = np.degrees(np.append(solution.theta, 2 * np.pi))
    P = np.vstack([solution.pressure, solution.pressure[:1]])
    cs = ax.contourf(th, solution.zeta, P.T, levels=24, cmap="viridis")
    fig.colorbar(cs, ax=ax, label="P = p/$p_a$")
    ax.set_xlabel("θ from the maximum film, deg (direction of rotation →)")
    ax.set_ylabel("ζ = z/R (feed plane at 0)")
    b = solution.bearing
    ax.set_title(f"full Reynolds solution: P̄s = {b.supply_pressure:g}, Λ = {solution.compressibility:g}, "
                 f"ε = {solution.eccentricity:g}")
    ax.set_xticks(range(0, 361, 60))
    return fig


def comparison(table, axes=None):
    """Load and attitude against ε: full solution (solid, dots) and linearized ph (dashed), per case.

    ``table`` is the tuple of :class:`gbcore.verify.linearization.LinearizedComparison` of
    :func:`gbcore.verify.linearization.comparison_table`.  Top left: W̄; top right: the
    load gap in per cent (grey band ±10 %); bottom left: φ₀ in degrees; bottom right:
    the legend (colour: the case).

    Examples
    --------
    One case at two eccentricities, on a coarse grid:

    >>> import matplotlib.pyplot as plt
    >>> from gbcore.theory.reynolds import ReynoldsBearing, ReynoldsGrid
    >>> from gbcore.verify.linearization import compare_with_linearized
    >>> case = compare_with_linearized(ReynoldsBearing(1.0, 5.0, 1.0), 1.0, [0.1, 0.3], grid=ReynoldsGrid(24, 6),
    ...                                increments=20, label="P̄s = 5, Λ = 1")
    >>> fig = comparison([case])
    >>> fig.axes[0].get_ylabel(), fig.axes[2].get_ylabel()
    ('load W̄ = W/($p_a$ L D)', 'attitude φ₀, deg')
    >>> [t.get_text() for t in fig.axes[3].get_legend().get_texts()][:2]
    ['P̄s = 5, Λ = 1', 'solid, dots: full Reynolds equation']
    >>> plt.close(fig)
    """
    if axes is None:
        fig, grid = new_axes(ncols=2, nrows=2, height=6.2)
        axes = [grid[0, 0], grid[0, 1], grid[1, 0]]
        leg_ax = grid[1, 1]
    else:
        fig = axes[0].figure
        leg_ax = None
    colors = [f"C{k}" for k in range(len(table))]
    for c, col in zip(table, colors):
        axes[0].plot(c.eccentricity, c.load_full, "-o", color=col, ms=3, label=c.label)
        axes[0].plot(c.eccentricity, c.load_linearized, "--", color=col)
        axes[1].plot(c.eccentricity, c.load_gap_percent, "-o", color=col, ms=3)
        axes[2].plot(c.eccentricity, c.attitude_full_deg, "-o", color=col, ms=3)
        axes[2].plot(c.eccentricity, c.attitude_linearized_deg, "--", color=col)
    axes[0].set_ylabel("load W̄ = W/($p_a$ L D)")
    axes[1].set_ylabel(r"load gap 100 ($\bar W_\mathrm{lin}/\bar W_\mathrm{full}$ − 1), %")
    axes[2].set_ylabel("attitude φ₀, deg")
    for ax in axes:
        ax.set_xlabel("eccentricity ratio ε₀")
        ax.axvline(0.4, color="k", lw=0.8, ls=":")
    axes[1].axhspan(-10, 10, color="0.88", zorder=0)
    handles = [proxy(c.label, color=col, lw=2.5) for c, col in zip(table, colors)]
    handles += [proxy("solid, dots: full Reynolds equation", marker="o", ms=3),
                proxy("dashed: linearized ph", ls="--"), proxy("dotted: ε₀ = 0.4", ls=":", lw=0.8)]
    if leg_ax is not None:
        leg_ax.axis("off")
        leg_ax.legend(handles=handles, loc="center", frameon=False)
    else:
        axes[0].legend(handles=handles)
    return fig
