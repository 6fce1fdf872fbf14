"""Figures of chapter 3, part 1: the gas film (Figs 3.3.2, 3.4.1-3.4.5 and the film models).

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

from ...model.film_models import deprecated_alias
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

    Examples
    --------
    The load of a bearing with P̄s = 5, L/D = 1, Λs = 1 at ε₀ = 0.1, over three speeds:

    >>> import matplotlib.pyplot as plt
    >>> from gbcore.theory.film import FilmParameters, steady_state
    >>> lam = [0.5, 1.0, 2.0]
    >>> load = steady_state(FilmParameters(5.0, 1.0, 1.0), lam, 0.1).load
    >>> fig = plot_load_curves(lam, {"P̄s = 5, ε₀ = 0.1": load}, title="design bearing")
    >>> ax = fig.axes[0]
    >>> len(ax.lines), ax.get_ylabel()
    (1, 'dimensionless load W̄ = W/($p_a$ L D)')
    >>> plt.close(fig)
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
    """Fig. 3.4.1: steady ε₀ and attitude angle φ₀ (deg) against Λ at a fixed load, one line per case.

    The three dicts map the same labels to arrays (Λ, ε₀, φ₀); ``colours`` maps labels to colours.

    Examples
    --------
    A bearing with P̄s = 5, L/D = 1, Λs = 1 carrying W̄ = 0.2, at three speeds:

    >>> import matplotlib.pyplot as plt
    >>> from gbcore.theory.film import FilmParameters, eccentricity_for_load
    >>> lam = [0.5, 1.0, 2.0]
    >>> s = eccentricity_for_load(FilmParameters(5.0, 1.0, 1.0), lam, 0.2)
    >>> fig = plot_locus({"P̄s = 5": lam}, {"P̄s = 5": s.eccentricity}, {"P̄s = 5": s.attitude_deg}, load=0.2)
    >>> [ax.get_ylabel() for ax in fig.axes]
    ['eccentricity ratio ε₀ at W̄ = 0.2', 'attitude angle φ₀, deg']
    >>> plt.close(fig)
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

    Examples
    --------
    The coefficients of a bearing with P̄s = 5, L/D = 1, Λs = 1 at ε₀ = 0.1 and γ = 1, over three speeds:

    >>> import matplotlib.pyplot as plt
    >>> from gbcore.theory.film import FilmParameters, dynamic_coefficients
    >>> lam = [0.5, 1.0, 2.0]
    >>> k, c = dynamic_coefficients(FilmParameters(5.0, 1.0, 1.0), lam, 0.1, 1.0)
    >>> fig = plot_coefficients(lam, k, c, "compressibility number Λ", "P̄s = 5, ε₀ = 0.1")
    >>> ax_k, ax_c = fig.axes
    >>> [line.get_label() for line in ax_k.lines[:4]]
    ['K̄xx', 'K̄xy', 'K̄yx', 'K̄yy']
    >>> fig.get_suptitle()
    'P̄s = 5, ε₀ = 0.1'
    >>> plt.close(fig)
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
    (``where="lower"``: below them, for a figure whose title is above).

    Examples
    --------
    >>> import matplotlib.pyplot as plt
    >>> from gbcore.views.plotting import new_axes
    >>> fig, axes = new_axes(ncols=2)
    >>> entry_legend(fig, "lower")
    >>> [t.get_text() for t in fig.legends[0].get_texts()]
    ['K̄xx, C̄xx', 'K̄xy, C̄xy', 'K̄yx, C̄yx', 'K̄yy, C̄yy']
    >>> plt.close(fig)
    """
    handles = [proxy(f"K̄{lab}, C̄{lab}", color=_ENTRY_COLOURS[idx], ls=_STYLES[idx]) for idx, lab in ENTRY_LABELS.items()]
    fig.legend(handles=handles, loc=f"outside {where} center", ncol=4, frameon=False, handlelength=2.6)


def plot_frequency_dependence(gamma, cases: dict, title: str):
    """Fig. 3.4.5: K̄ and C̄ against γ for several Λ; ``cases`` maps a label to (K, C) of shape (n, 2, 2).

    One row of two panels (K̄, C̄) per case, one legend for all.

    Examples
    --------
    A bearing with P̄s = 5, L/D = 1, Λs = 1 at ε₀ = 0.1, at two speeds and three whirl ratios:

    >>> import matplotlib.pyplot as plt
    >>> from gbcore.theory.film import FilmParameters, dynamic_coefficients
    >>> p = FilmParameters(5.0, 1.0, 1.0)
    >>> gamma = [0.5, 1.0, 1.5]
    >>> cases = {f"Λ = {lam:g}": dynamic_coefficients(p, lam, 0.1, gamma) for lam in (1.0, 5.0)}
    >>> fig = plot_frequency_dependence(gamma, cases, "")
    >>> [ax.get_title() for ax in fig.axes]
    ['Λ = 1', 'Λ = 1', 'Λ = 5', 'Λ = 5']
    >>> plt.close(fig)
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
    """Hydrostatic film stiffness (Λ = 0, ε₀ → 0) against P̄s, one line per labelled film model.

    Examples
    --------
    The clean theory at two supply pressures, with the thesis' value of section 3.4.3:

    >>> import matplotlib.pyplot as plt
    >>> from gbcore.theory.film import FilmParameters, hydrostatic_stiffness
    >>> ps = [5.0, 10.0]
    >>> k = [hydrostatic_stiffness(FilmParameters(p, 1.0, 1.0)) for p in ps]
    >>> fig = plot_hydrostatic_stiffness(ps, {"clean theory": k}, thesis_point=(5.0, 1.43))
    >>> [t.get_text() for t in fig.axes[0].get_legend().get_texts()]
    ['clean theory', 'thesis, section 3.4.3 (P̄s = 5: 1.43)']
    >>> plt.close(fig)
    """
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


def plot_film_model_eccentricity(compressibility, curves: dict, printout=None):
    """ε₀ at the design load against Λ for each film model, with the printout's input ε₀ as points.

    Examples
    --------
    The clean theory and the choked flow without √k, at three speeds:

    >>> import matplotlib.pyplot as plt
    >>> from gbcore.theory.film import REFERENCE, FilmModel, FilmParameters, eccentricity_for_load
    >>> lam = [0.5, 1.0, 2.0]
    >>> models = {"clean theory": REFERENCE,
    ...           "choked flow without √k": FilmModel(choked_flow_without_sqrt_k=True)}
    >>> curves = {label: eccentricity_for_load(FilmParameters(5.0, 1.0, 1.0, film_model=m), lam, 0.2).eccentricity
    ...           for label, m in models.items()}
    >>> fig = plot_film_model_eccentricity(lam, curves)
    >>> [line.get_linestyle() for line in fig.axes[0].lines]
    ['-', '--']
    >>> plt.close(fig)

    Its old name, ``plot_variant_eccentricity``, still draws the same figure, with a warning:

    >>> import warnings
    >>> with warnings.catch_warnings(record=True) as w:
    ...     warnings.simplefilter("always")
    ...     fig = plot_variant_eccentricity(lam, curves)
    >>> len(fig.axes[0].lines), str(w[0].message)
    (2, 'plot_variant_eccentricity is deprecated: call plot_film_model_eccentricity')
    >>> plt.close(fig)
    """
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


#: deprecated: the old name of :func:`plot_film_model_eccentricity`
plot_variant_eccentricity = deprecated_alias(plot_film_model_eccentricity, "plot_variant_eccentricity")


def coefficient_rows(abscissa, stiffness, damping, name: str = "Λ", digits: int = 4) -> str:
    """A fixed-format text table of K̄ and C̄ entries (for notebook output compared by the book's checks).

    Examples
    --------
    >>> from gbcore.theory.film import FilmParameters, dynamic_coefficients
    >>> lam = [0.5, 2.0]
    >>> k, c = dynamic_coefficients(FilmParameters(5.0, 1.0, 1.0), lam, 0.1, 1.0)
    >>> print(coefficient_rows(lam, k, c, digits=2))
         Λ       Kxx       Kxy       Kyx       Kyy       Cxx       Cxy       Cyx       Cyy
      0.50      1.66      0.05     -0.05      1.63      0.11     -0.02      0.02      0.11
      2.00      1.84      0.08     -0.08      1.81      0.29     -0.13      0.13      0.29
    """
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

    Examples
    --------
    >>> import matplotlib.pyplot as plt
    >>> from gbcore.views.explore import film_view
    >>> fig = plot_film_explorer(film_view(eccentricity=0.2))
    >>> len(fig.axes), fig.get_suptitle()
    (4, 'Gas-film coefficients: P̄s = 5, Λs = 1, L/D = 1, ε₀ = 0.2')
    >>> plt.close(fig)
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
    """The eight K̄ and C̄ entries along ``abscissa`` as a :class:`~gbcore.views.plotting.tables.Table`.

    Examples
    --------
    >>> from gbcore.theory.film import FilmParameters, dynamic_coefficients
    >>> lam = [0.5, 2.0]
    >>> k, c = dynamic_coefficients(FilmParameters(5.0, 1.0, 1.0), lam, 0.1, 1.0)
    >>> table = coefficient_table(lam, k, c, digits=2, caption="P̄s = 5, ε₀ = 0.1, γ = 1")
    >>> table.columns[:3], table.rows[1][:3]
    (('Λ', 'K̄xx', 'K̄xy'), ['2.00', '1.84', '0.08'])
    """
    from .tables import Table

    cols = [name] + [f"K̄{lab}" for lab in ENTRY_LABELS.values()] + [f"C̄{lab}" for lab in ENTRY_LABELS.values()]
    rows = []
    for x, k, c in zip(np.atleast_1d(abscissa), stiffness, damping):
        vals = [float(np.round(k[i], digits)) + 0.0 for i in ENTRY_LABELS] + \
            [float(np.round(c[i], digits)) + 0.0 for i in ENTRY_LABELS]   # + 0.0: no "-0.0000"
        rows.append([f"{x:.2f}"] + [f"{v:.{digits}f}" for v in vals])
    return Table(cols, rows, caption=caption)
