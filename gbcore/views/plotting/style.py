"""The book's figure style and the helpers every figure module shares (re-exported by :mod:`gbcore.views.plotting`).

Examples
--------
>>> from gbcore.views.plotting.style import new_axes, tick_label
>>> fig, axes = new_axes(ncols=2)
>>> axes.shape, tick_label(0.5), tick_label(20000.0)
((1, 2), '0.5', '20000')
>>> import matplotlib.pyplot as plt; plt.close(fig)
"""
from __future__ import annotations

from ...model.film_models import deprecated_alias

#: width of the book's text column at a 1280 px window, inches (672 CSS px at 96 px/in)
COLUMN_WIDTH_IN = 7.0
#: resolution of the book's PNG figures, dots per inch
DPI = 180
#: the smallest text size on a figure, points
MIN_FONT_PT = 9.5

#: matplotlib settings of every book figure (see the module docstring)
BOOK_STYLE = {
    "font.family": "DejaVu Sans",
    "font.size": 10.0,
    "axes.titlesize": 10.0,
    "axes.labelsize": 10.0,
    "xtick.labelsize": MIN_FONT_PT,
    "ytick.labelsize": MIN_FONT_PT,
    "legend.fontsize": MIN_FONT_PT,
    "legend.title_fontsize": MIN_FONT_PT,
    "figure.titlesize": 10.5,
    "figure.dpi": DPI,
    "savefig.dpi": DPI,
    "figure.facecolor": "white",
    "savefig.facecolor": "white",
    "axes.formatter.use_mathtext": True,
    "mathtext.fontset": "dejavusans",
    "legend.framealpha": 0.9,
    "lines.linewidth": 1.6,
}


def apply_style() -> None:
    """Set :data:`BOOK_STYLE` in matplotlib's rcParams (idempotent; every :func:`new_axes` calls it).

    Examples
    --------
    >>> import matplotlib
    >>> apply_style()
    >>> matplotlib.rcParams["figure.dpi"], matplotlib.rcParams["xtick.labelsize"]
    (180.0, 9.5)
    """
    import matplotlib

    matplotlib.rcParams.update(BOOK_STYLE)


def new_axes(ncols: int = 1, nrows: int = 1, width: float | None = None, height: float | None = None, **kw):
    """A figure with ``nrows × ncols`` axes in the book's style; returns ``(fig, axes)``.

    ``width`` and ``height`` are the whole figure's, in inches; by default the
    column width and a height that gives each panel about a 3:2 shape.  One
    panel is returned as an Axes, several as a 2-D array of them.

    Examples
    --------
    >>> import matplotlib.pyplot as plt
    >>> fig, ax = new_axes()
    >>> fig.get_size_inches().tolist(), type(ax).__name__
    ([7.0, 4.6], 'Axes')
    >>> plt.close(fig)
    >>> fig, axes = new_axes(ncols=3, nrows=2)
    >>> axes.shape, fig.get_size_inches().tolist()
    ((2, 3), [7.0, 5.2])
    >>> plt.close(fig)
    """
    import matplotlib.pyplot as plt

    apply_style()
    width = COLUMN_WIDTH_IN if width is None else width
    if height is None:
        height = max(2.6, min(4.6, 0.66 * width / ncols)) * nrows
    fig, axes = plt.subplots(nrows, ncols, figsize=(width, height), dpi=DPI,
                             constrained_layout=True, squeeze=False, **kw)
    for ax in axes.flat:
        ax.grid(True, which="major", alpha=0.3)
    if nrows * ncols == 1:
        return fig, axes[0, 0]
    return fig, axes


def tick_label(v: float, _pos=None) -> str:
    """A tick label as a plain number (0.1, 2, 50, 1000) or, far from 1, a power of ten.

    Examples
    --------
    >>> [tick_label(v) for v in (0.1, 2.0, 1000.0, 1e6, 2.5e-5)]
    ['0.1', '2', '1000', '$10^{6}$', '2.5e-05']
    """
    if v == 0 or 1e-3 <= abs(v) < 1e5:
        return f"{v:g}"
    exp = int(round(__import__("math").log10(abs(v))))
    if abs(abs(v) / 10.0**exp - 1.0) < 1e-9:
        return f"$10^{{{exp}}}$" if v > 0 else f"$-10^{{{exp}}}$"
    return f"{v:.3g}"


def plain_log_axis(ax, axis: str = "y") -> None:
    """Label a log axis with plain numbers; over less than 1.5 decades label 1-2-5 steps, under one decade 1-2-3-5,
    and denser steps (up to every integer step) wherever fewer than three labels would fall on the axis.

    Call it after the data and the limits are set.  (matplotlib's default labels a
    short log axis with minor ticks such as "4×10⁰".)

    Examples
    --------
    A log axis over less than one decade is labelled at 1, 2, 3 (and 5):

    >>> import matplotlib.pyplot as plt
    >>> fig, ax = new_axes()
    >>> _ = ax.semilogx([1.0, 4.0], [0.0, 1.0])
    >>> ax.set_xlim(1.0, 4.0)
    (1.0, 4.0)
    >>> plain_log_axis(ax, "x")
    >>> [tick_label(v) for v in ax.get_xticks() if 1.0 <= v <= 4.0]
    ['1', '2', '3']
    >>> plt.close(fig)
    """
    import math

    from matplotlib.ticker import FuncFormatter, LogLocator, NullFormatter

    a = ax.yaxis if axis == "y" else ax.xaxis
    lo, hi = (ax.get_ylim() if axis == "y" else ax.get_xlim())
    lo, hi = min(lo, hi), max(lo, hi)
    if lo <= 0:
        return
    decades = math.log10(hi / lo)
    # the sparsest steps that suit the range, made denser until at least three ticks fall inside it
    steps = [(1.0,), (1.0, 2.0, 5.0), (1.0, 2.0, 3.0, 5.0), tuple(float(k) for k in range(1, 10))]
    first = 0 if decades >= 1.5 else 1 if decades >= 1.0 else 2

    def inside(subs) -> int:
        e0, e1 = math.floor(math.log10(lo)), math.ceil(math.log10(hi))
        return sum(lo * (1 - 1e-9) <= m * 10.0**e <= hi * (1 + 1e-9) for e in range(e0, e1 + 1) for m in subs)

    subs = next((st for st in steps[first:] if inside(st) >= 3), steps[-1])
    a.set_major_locator(LogLocator(base=10.0, subs=subs))
    a.set_major_formatter(FuncFormatter(tick_label))
    a.set_minor_formatter(NullFormatter())


#: plain-text spellings a figure or a caption shows as a reader reads them: symbols in maths (mathtext, or MyST in a
#: caption), a trade name capitalised
_SPELLINGS = {"C_D": "$C_D$", "c_D": "$C_D$", "f_n": "$f_n$", "P0": "$P_0$", "viton": "Viton",
              "ε0": r"$\varepsilon_0$", "φ0": r"$\varphi_0$", "I_P": "$I_P$", "I_R": "$I_R$", "m_R": "$m_R$",
              "f_t": "$f_t$", "f_r": "$f_r$", "l_m": "$l_m$", "g_orbit": r"$g_\mathrm{orbit}$",
              "g_linear": r"$g_\mathrm{linear}$", "Λ_lin": r"$\Lambda_\mathrm{lin}$",
              "Λ_full": r"$\Lambda_\mathrm{full}$"}


def reader_label(text: str) -> str:
    """A label as a figure or a caption shows it: plain-text symbols (``C_D``, ``f_n``, ``P0``) in maths, the
    trade name Viton capitalised.

    A spelling already in maths, or inside a longer word, is left as it is.

    Examples
    --------
    >>> reader_label("viton 60, the thesis' printed groups and C_D = 0.6 ($C_D$ again)")
    "Viton 60, the thesis' printed groups and $C_D$ = 0.6 ($C_D$ again)"
    >>> print(reader_label("I_P/I_R = 0.2 at ε0 = 0.3"))
    $I_P$/$I_R$ = 0.2 at $\\varepsilon_0$ = 0.3

    """
    import re

    words = "|".join(map(re.escape, _SPELLINGS))
    return re.sub(rf"(?<![$\w])({words})(?![\w$])", lambda m: _SPELLINGS[m.group(1)], text)


def proxy(label: str, color="k", ls="-", marker=None, **kw):
    """A legend entry that draws nothing on the axes (for 'solid: rotor mode' and the like).

    Examples
    --------
    >>> import matplotlib.pyplot as plt
    >>> fig, ax = new_axes()
    >>> legend = ax.legend(handles=[proxy("solid: rotor mode"), proxy("dashed: bearing mode", ls="--")])
    >>> [t.get_text() for t in legend.get_texts()], len(ax.lines)
    (['solid: rotor mode', 'dashed: bearing mode'], 0)
    >>> plt.close(fig)
    """
    from matplotlib.lines import Line2D

    return Line2D([], [], color=color, ls=ls, marker=marker, label=label, **kw)


#: one colour per support damping C̄p, on every page (stability maps, frequency-ratio maps, explorers)
DAMPING_COLOURS = {0.0: "#1f77b4", 0.1: "#ff7f0e", 1.0: "#2ca02c", 10.0: "#d62728", 100.0: "#9467bd"}
#: one colour per supply pressure ratio P̄s (1 = hydrodynamic), on every page of chapter 3
PRESSURE_COLOURS = {1.0: "#7f4f24", 2.0: "#355f8d", 5.0: "#20a386", 10.0: "#b8860b"}
#: one colour per mass ratio m̄ (Figs 3.4.10 and 3.4.16)
MASS_COLOURS = {0.05: "#e377c2", 0.1: "#17becf", 0.2: "#8c564b"}
#: one line style per whirl mode: the lower boundary is a rotor mode, the upper one a bearing (sleeve) mode
MODE_STYLES = {"rotor": "-", "bearing": "--"}
MODE_LABELS = {"rotor": "solid: lower boundary, rotor mode", "bearing": "dashed: upper boundary, bearing mode"}


def colour(palette: dict, value, default=None):
    """The colour of ``value`` in one of the palettes above (None: matplotlib's next colour).

    Examples
    --------
    >>> colour(DAMPING_COLOURS, 10), colour(DAMPING_COLOURS, 3.0), colour(PRESSURE_COLOURS, "high", "k")
    ('#d62728', None, 'k')
    """
    try:
        return palette.get(float(value), default)
    except (TypeError, ValueError):
        return default


def film_model_label(film_model) -> str:
    """A reader's name for a film model (:class:`gbcore.theory.film.FilmModel`), as the book's pages use it.

    Examples
    --------
    >>> from gbcore.theory.film import FILM_MODELS
    >>> film_model_label(FILM_MODELS["reference"]), film_model_label(FILM_MODELS["choked-without-sqrt-k"])
    ('clean theory', 'choked flow without √k')

    The old name ``variant_label`` still answers, with a DeprecationWarning:

    >>> import warnings
    >>> with warnings.catch_warnings(record=True) as caught:
    ...     warnings.simplefilter("always")
    ...     variant_label(FILM_MODELS["reference"]), str(caught[0].message)
    ('clean theory', 'variant_label is deprecated: call film_model_label')
    """
    choked = getattr(film_model, "choked_flow_without_sqrt_k", False)
    concentric = getattr(film_model, "concentric_coefficients", False)
    kappa = getattr(film_model, "squeeze_factor", 2.0)
    if getattr(film_model, "frozen_film", False):
        return "frozen film"
    if choked and concentric:
        return "thesis program" if kappa == 2.0 else f"printout fit (κ = {kappa:.3f})"
    if choked:
        return "choked flow without √k"
    if concentric:
        return "coefficients at ε₀ → 0"
    return "clean theory" if kappa == 2.0 else f"clean theory, κ = {kappa:.3f}"


#: deprecated: the old name of :func:`film_model_label`
variant_label = deprecated_alias(film_model_label, "variant_label")
