"""Figures of chapter 2: the full Reynolds solution and its comparison with the linearized ph theory."""
from __future__ import annotations

import numpy as np

from . import new_axes


def pressure_field(solution, ax=None):
    """Contour map of P(θ, ζ) of a :class:`gbcore.theory.reynolds.ReynoldsSolution` over the half bearing."""
    import matplotlib.pyplot as plt

    if ax is None:
        fig, ax = new_axes(width=7.0, height=3.6)
    else:
        fig = ax.figure
    th = np.degrees(np.append(solution.theta, 2 * np.pi))
    P = np.vstack([solution.pressure, solution.pressure[:1]])
    cs = ax.contourf(th, solution.zeta, P.T, levels=24, cmap="viridis")
    fig.colorbar(cs, ax=ax, label="P = p/p_a")
    ax.set_xlabel("θ from the maximum film, deg (direction of rotation →)")
    ax.set_ylabel("ζ = z/R (feed plane at 0)")
    b = solution.bearing
    ax.set_title(f"full Reynolds solution: P̄s = {b.supply_pressure:g}, Λ = {solution.compressibility:g}, "
                 f"ε = {solution.eccentricity:g}", fontsize=10)
    ax.set_xticks(range(0, 361, 60))
    plt.setp(ax.get_xticklabels(), fontsize=9)
    return fig


def comparison(table, axes=None):
    """Load and attitude against ε: full solution (lines) and linearized ph (dashed), per case.

    ``table`` is the tuple of :class:`gbcore.theory.reynolds.LinearizedComparison` of
    :func:`gbcore.theory.reynolds.comparison_table`.  Left: W̄; middle: the load gap in per cent;
    right: φ₀ in degrees.
    """
    if axes is None:
        fig, axes = new_axes(ncols=3, width=4.6, height=4.0)
        axes = axes[0]
    else:
        fig = axes[0].figure
    colors = [f"C{k}" for k in range(len(table))]
    for c, col in zip(table, colors):
        axes[0].plot(c.eccentricity, c.load_full, "-o", color=col, ms=3, label=c.label)
        axes[0].plot(c.eccentricity, c.load_linearized, "--", color=col)
        axes[1].plot(c.eccentricity, c.load_gap_percent, "-o", color=col, ms=3)
        axes[2].plot(c.eccentricity, c.attitude_full_deg, "-o", color=col, ms=3)
        axes[2].plot(c.eccentricity, c.attitude_linearized_deg, "--", color=col)
    axes[0].set_ylabel("load W̄ = W/(p_a L D)")
    axes[1].set_ylabel("load gap 100 (W̄_lin/W̄_full − 1), %")
    axes[2].set_ylabel("attitude φ₀, deg")
    for ax in axes:
        ax.set_xlabel("eccentricity ratio ε₀")
        ax.axvline(0.4, color="k", lw=0.8, ls=":")
    axes[1].axhspan(-10, 10, color="0.85", zorder=0)
    axes[0].legend(fontsize=7, title="solid: full; dashed: linearized", title_fontsize=7)
    return fig
