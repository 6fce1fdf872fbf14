"""Figures of chapter 3, part 1: the gas film (Figs 3.3.2, 3.4.1-3.4.5 and the model variants).

Each function takes results already computed by :mod:`gbcore.theory.film` (all
dimensionless), draws them and returns the figure.  No physics here.
"""
from __future__ import annotations

import numpy as np

from . import new_axes

#: labels of the 2 × 2 coefficient entries, in [row, col] order (x along the line of centres)
ENTRY_LABELS = {(0, 0): "xx", (0, 1): "xy", (1, 0): "yx", (1, 1): "yy"}
_STYLES = {(0, 0): "-", (0, 1): "--", (1, 0): "-.", (1, 1): ":"}


def plot_load_curves(compressibility, curves: dict, ax=None, title: str | None = None):
    """Fig. 3.3.2: dimensionless load W̄ against Λ, one line per labelled curve.

    ``curves`` maps a label to an array of W̄ at ``compressibility``; a label
    ending in "(H1)" or similar is drawn dashed when its base label is also present.
    """
    if ax is None:
        fig, ax = new_axes()
    else:
        fig = ax.figure
    for label, load in curves.items():
        dashed = "(" in label
        ax.plot(compressibility, load, "--" if dashed else "-", label=label)
    ax.set_xlabel("compressibility number Λ")
    ax.set_ylabel("dimensionless load W̄ = W/(p_a L D)")
    ax.set_xlim(left=0.0)
    ax.set_ylim(bottom=0.0)
    ax.legend(fontsize="small")
    ax.set_title(title or "Fig. 3.3.2: load against compressibility number (L/D = 1, Λs = 1)")
    return fig


def plot_locus(compressibility: dict, eccentricity: dict, attitude_deg: dict, load: float):
    """Fig. 3.4.1: steady ε0 and attitude angle φ0 (deg) against Λ at a fixed load, one line per case.

    The three dicts map the same labels to arrays (Λ, ε0, φ0).
    """
    fig, axes = new_axes(ncols=2, width=5.2)
    ax1, ax2 = axes[0, 0], axes[0, 1]
    for label in eccentricity:
        ax1.plot(compressibility[label], eccentricity[label], label=label)
        ax2.plot(compressibility[label], attitude_deg[label], label=label)
    ax1.set_xlabel("compressibility number Λ")
    ax1.set_ylabel("eccentricity ratio ε0")
    ax1.set_ylim(bottom=0.0)
    ax2.set_xlabel("compressibility number Λ")
    ax2.set_ylabel("attitude angle φ0 (deg)")
    ax2.set_ylim(bottom=0.0)
    ax1.legend(fontsize="small")
    fig.suptitle(f"Fig. 3.4.1: steady journal-centre locus at W̄ = {load:g}")
    return fig


def plot_coefficients(abscissa, stiffness, damping, xlabel: str, title: str, axes=None):
    """Figs 3.4.2-3.4.5: the four K̄ and four C̄ entries against Λ or γ.

    ``stiffness`` and ``damping`` have shape (n, 2, 2) along ``abscissa``.
    """
    if axes is None:
        fig, axs = new_axes(ncols=2, width=5.2)
        ax_k, ax_c = axs[0, 0], axs[0, 1]
    else:
        ax_k, ax_c = axes
        fig = ax_k.figure
    for idx, lab in ENTRY_LABELS.items():
        ax_k.plot(abscissa, stiffness[:, idx[0], idx[1]], _STYLES[idx], label=f"K̄{lab}")
        ax_c.plot(abscissa, damping[:, idx[0], idx[1]], _STYLES[idx], label=f"C̄{lab}")
    for ax, name in ((ax_k, "stiffness K̄ = kC/(p_a L D)"), (ax_c, "damping C̄ = cCω/(p_a L D)")):
        ax.set_xlabel(xlabel)
        ax.set_ylabel(name)
        ax.axhline(0.0, color="k", lw=0.6)
        ax.legend(fontsize="small", ncol=2)
    fig.suptitle(title)
    return fig


def plot_frequency_dependence(gamma, cases: dict, title: str):
    """Fig. 3.4.5: K̄ and C̄ against γ for several Λ; ``cases`` maps a label to (K, C) of shape (n, 2, 2)."""
    fig, axs = new_axes(ncols=2, nrows=len(cases), width=5.2, height=3.6)
    for row, (label, (k, c)) in enumerate(cases.items()):
        plot_coefficients(gamma, k, c, "frequency ratio γ", title, axes=(axs[row, 0], axs[row, 1]))
        axs[row, 0].set_title(label, fontsize="medium")
        axs[row, 1].set_title(label, fontsize="medium")
    return fig


def plot_hydrostatic_stiffness(supply_pressure, curves: dict, thesis_point=None):
    """Hydrostatic film stiffness (Λ = 0, ε0 → 0) against P̄s, one line per labelled variant."""
    fig, ax = new_axes()
    for label, k in curves.items():
        ax.plot(supply_pressure, k, label=label)
    if thesis_point is not None:
        ax.plot(*thesis_point, "ko", label="thesis, section 3.4.3 (P̄s = 5: 1.43)")
    ax.set_xlabel("supply pressure ratio P̄s")
    ax.set_ylabel("hydrostatic film stiffness K̄")
    ax.set_xlim(left=1.0)
    ax.set_ylim(bottom=0.0)
    ax.legend(fontsize="small")
    ax.set_title("Hydrostatic film stiffness of the design bearing (Λs = 1, λ = 1.5, CD = 1)")
    return fig


def plot_variant_eccentricity(compressibility, curves: dict, printout=None):
    """ε0 at the design load against Λ for each variant, with the printout's input ε0 as points."""
    fig, ax = new_axes()
    for label, eps in curves.items():
        ax.plot(compressibility, eps, label=label)
    if printout is not None:
        lam, eps = printout
        ax.plot(lam, eps, "ks", ms=4, label="Fig. 3.3.1 input ε0")
    ax.set_xlabel("compressibility number Λ")
    ax.set_ylabel("eccentricity ratio ε0 at W̄ = 0.2")
    ax.legend(fontsize="small")
    ax.set_title("Design bearing, P̄s = 5: reference theory and hypothesis 1")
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
    fig, axs = new_axes(ncols=2, nrows=2, width=4.6, height=3.3)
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
    fig.suptitle(f"Gas-film coefficients: {kind}, L/D = {p.length_to_diameter:g}, ε0 = {view.eccentricity:g}")
    return fig
