"""Figures of chapter 3, part 1: the gas film (Figs 3.3.2, 3.4.1-3.4.5 and the model variants).

Each function takes results already computed by :mod:`gbcore.theory.film` (all
dimensionless), draws them and returns the figure.  No physics here.

Examples
--------
>>> import matplotlib.pyplot as plt
>>> from gbcore.views.plotting.film import coefficient_rows, plot_film_explorer
>>> from gbcore.views.explore import film_view
>>> fig = plot_film_explorer(film_view())
>>> len(fig.axes) > 1
True
>>> plt.close(fig)
"""
from __future__ import annotations

import numpy as np

from . import PRESSURE_COLOURS, colour, new_axes, proxy

#: labels of the 2 × 2 coefficient entries, in [row, col] order (x along the line of centres)
ENTRY_LABELS = {(0, 0): "xx", (0, 1): "xy", (1, 0): "yx", (1, 1): "yy"}
_STYLES = {(0, 0): "-", (0, 1): "--", (1, 0): "-.", (1, 1): ":"}
#: one colour per coefficient entry, on every coefficient figure
_ENTRY_COLOURS = {(0, 0): "#1f77b4", (0, 1): "#d62728", (1, 0): "#ff7f0e", (1, 1): "#2ca02c"}


def plot_load_curves(compressibility, curves: dict, ax=None, title: str = "", colours: dict | None = None,
                     dashed=()):
    """Fig. 3.3.2: dimensionless load W̄ against Λ, one line per labelled curve.

    ``curves`` maps a label to an array of W̄ at ``compressibility``; ``colours`` maps
    labels to colours; the labels in ``dashed`` (another film model of the same
    case) are drawn dashed.
    """
    if ax is None:
        fig, ax = new_axes(height=4.2)
    else:
        fig = ax.figure
    for label, load in curves.items():
        ax.plot(compressibility, load, "--" if label in dashed else "-", label=label,
                color=(colours or {}).get(label))
    ax.set_xlabel("compressibility number Λ")
    ax.set_ylabel("dimensionless load W̄ = W/($p_a$ L D)")
    ax.set_xlim(left=0.0)
    ax.set_ylim(bottom=0.0)
    ax.legend()
    if title:
        ax.set_title(title)
    return fig


def plot_locus(compressibility: dict, eccentricity: dict, attitude_deg: dict, load: float,
               colours: dict | None = None):
    """Fig. 3.4.1: steady ε0 and attitude angle φ0 (deg) against Λ at a fixed load, one line per case.

    The three dicts map the same labels to arrays (Λ, ε0, φ0); ``colours`` maps labels to colours.
    """
    fig, axes = new_axes(ncols=2, height=3.4)
    ax1, ax2 = axes[0, 0], axes[0, 1]
    for label in eccentricity:
        col = (colours or {}).get(label)
        ax1.plot(compressibility[label], eccentricity[label], label=label, color=col)
        ax2.plot(compressibility[label], attitude_deg[label], label=label, color=col)
    ax1.set_xlabel("compressibility number Λ")
    ax1.set_ylabel(f"eccentricity ratio ε₀ at W̄ = {load:g}")
    ax1.set_ylim(bottom=0.0)
    ax2.set_xlabel("compressibility number Λ")
    ax2.set_ylabel("attitude angle φ₀, deg")
    ax2.set_ylim(bottom=0.0)
    fig.legend(*ax1.get_legend_handles_labels(), loc="outside upper center", ncol=len(eccentricity), frameon=False)
    return fig


def plot_coefficients(abscissa, stiffness, damping, xlabel: str, title: str, axes=None):
    """Figs 3.4.2-3.4.5: the four K̄ and four C̄ entries against Λ or γ.

    ``stiffness`` and ``damping`` have shape (n, 2, 2) along ``abscissa``.  One colour
    and line style per entry (xx, xy, yx, yy), the same in both panels and on every
    coefficient figure; x is along the steady line of centres, y 90° ahead.
    """
    if axes is None:
        fig, axs = new_axes(ncols=2, height=3.3)
        ax_k, ax_c = axs[0, 0], axs[0, 1]
        legend = True
    else:
        ax_k, ax_c = axes
        fig = ax_k.figure
        legend = False
    for idx, lab in ENTRY_LABELS.items():
        ax_k.plot(abscissa, stiffness[:, idx[0], idx[1]], _STYLES[idx], color=_ENTRY_COLOURS[idx], label=f"K̄{lab}")
        ax_c.plot(abscissa, damping[:, idx[0], idx[1]], _STYLES[idx], color=_ENTRY_COLOURS[idx], label=f"C̄{lab}")
    for ax, name in ((ax_k, "stiffness K̄ = kC/($p_a$ L D)"), (ax_c, "damping C̄ = cCω/($p_a$ L D)")):
        ax.set_xlabel(xlabel)
        ax.set_ylabel(name)
        ax.axhline(0.0, color="k", lw=0.6)
    if legend:
        entry_legend(fig)
    if title:
        fig.suptitle(title)
    return fig


def entry_legend(fig, where: str = "upper"):
    """One legend for all panels: the colour and line style of each entry (xx, xy, yx, yy), above the axes
    (``where="lower"``: below them, for a figure whose title is above)."""
    handles = [proxy(f"K̄{lab}, C̄{lab}", color=_ENTRY_COLOURS[idx], ls=_STYLES[idx]) for idx, lab in ENTRY_LABELS.items()]
    fig.legend(handles=handles, loc=f"outside {where} center", ncol=4, frameon=False, handlelength=2.6)


def plot_frequency_dependence(gamma, cases: dict, title: str):
    """Fig. 3.4.5: K̄ and C̄ against γ for several Λ; ``cases`` maps a label to (K, C) of shape (n, 2, 2).

    One row of two panels (K̄, C̄) per case, one legend for all.
    """
    fig, axs = new_axes(ncols=2, nrows=len(cases), height=3.0 * len(cases))
    for row, (label, (k, c)) in enumerate(cases.items()):
        plot_coefficients(gamma, k, c, "frequency ratio γ", "", axes=(axs[row, 0], axs[row, 1]))
        axs[row, 0].set_title(label)
        axs[row, 1].set_title(label)
    entry_legend(fig)
    if title:
        fig.suptitle(title)
    return fig


def plot_hydrostatic_stiffness(supply_pressure, curves: dict, thesis_point=None):
    """Hydrostatic film stiffness (Λ = 0, ε0 → 0) against P̄s, one line per labelled variant."""
    fig, ax = new_axes(height=4.0)
    for (label, k), ls in zip(curves.items(), ("-", "--", "-.", ":")):
        ax.plot(supply_pressure, k, ls, label=label)
    if thesis_point is not None:
        ax.plot(*thesis_point, "ko", ms=7, label=f"thesis, section 3.4.3 (P̄s = {thesis_point[0]:g}: {thesis_point[1]:g})")
    ax.set_xlabel("supply pressure ratio P̄s")
    ax.set_ylabel("hydrostatic film stiffness K̄ (Λ = 0, ε₀ → 0)")
    ax.set_xlim(left=1.0)
    ax.set_ylim(bottom=0.0)
    ax.legend()
    return fig


def plot_variant_eccentricity(compressibility, curves: dict, printout=None):
    """ε0 at the design load against Λ for each variant, with the printout's input ε0 as points."""
    fig, ax = new_axes(height=4.0)
    for (label, eps), ls in zip(curves.items(), ("-", "--", "-.", ":")):
        ax.plot(compressibility, eps, ls, label=label)
    if printout is not None:
        lam, eps = printout
        ax.plot(lam, eps, "ks", ms=5, label="ε₀ fed into the printout (Fig. 3.3.1)")
    ax.set_xlabel("compressibility number Λ")
    ax.set_ylabel("eccentricity ratio ε₀ at W̄ = 0.2")
    ax.legend()
    return fig


def coefficient_rows(abscissa, stiffness, damping, name: str = "Λ", digits: int = 4) -> str:
    """A fixed-format text table of K̄ and C̄ entries (for nbval-compared notebook output)."""
    head = f"{name:>6} " + " ".join(f"{'K' + lab:>9}" for lab in ENTRY_LABELS.values()) + " " + \
        " ".join(f"{'C' + lab:>9}" for lab in ENTRY_LABELS.values())
    lines = [head]
    for x, k, c in zip(np.atleast_1d(abscissa), stiffness, damping):
        vals = [float(np.round(k[i], digits)) + 0.0 for i in ENTRY_LABELS] + \
            [float(np.round(c[i], digits)) + 0.0 for i in ENTRY_LABELS]   # + 0.0: no "-0.0000"
        lines.append(f"{x:6.2f} " + " ".join(f"{v:9.{digits}f}" for v in vals))
    return "\n".join(lines)


def plot_film_explorer(view):
    """The gas-film explorer's figure: K̄, C̄ against Λ (γ = 1) above, against γ (at the view's Λ) below.

    ``view`` is a :class:`gbcore.views.explore.FilmView`; grey lines mark the point whose values it prints.
    """
    fig, axs = new_axes(ncols=2, nrows=2, height=5.8)
    p = view.params
    lam = f"{view.compressibility:.2f}"
    plot_coefficients(view.lambda_grid, view.stiffness_lambda, view.damping_lambda,
                      "compressibility number Λ (γ = 1)", "", axes=(axs[0, 0], axs[0, 1]))
    plot_coefficients(view.gamma_grid, view.stiffness_gamma, view.damping_gamma,
                      f"frequency ratio γ (Λ = {lam})", "", axes=(axs[1, 0], axs[1, 1]))
    for ax in axs[0]:
        ax.axvline(view.compressibility, color="0.5", lw=0.8, ls=":")
    for ax in axs[1]:
        ax.axvline(1.0, color="0.5", lw=0.8, ls=":")
    kind = "self-acting" if p.hydrodynamic else f"P̄s = {p.supply_pressure:g}, Λs = {p.feeding_parameter:g}"
    fig.suptitle(f"Gas-film coefficients: {kind}, L/D = {p.length_to_diameter:g}, ε₀ = {view.eccentricity:g}")
    entry_legend(fig, "lower")     # above the axes it would sit on the title
    return fig


def coefficient_table(abscissa, stiffness, damping, name: str = "Λ", digits: int = 4, caption: str = ""):
    """The eight K̄ and C̄ entries along ``abscissa`` as a :class:`~gbcore.views.plotting.tables.Table`."""
    from .tables import Table

    cols = [name] + [f"K̄{lab}" for lab in ENTRY_LABELS.values()] + [f"C̄{lab}" for lab in ENTRY_LABELS.values()]
    rows = []
    for x, k, c in zip(np.atleast_1d(abscissa), stiffness, damping):
        vals = [float(np.round(k[i], digits)) + 0.0 for i in ENTRY_LABELS] + \
            [float(np.round(c[i], digits)) + 0.0 for i in ENTRY_LABELS]   # + 0.0: no "-0.0000"
        rows.append([f"{x:.2f}"] + [f"{v:.{digits}f}" for v in vals])
    return Table(cols, rows, caption=caption)
