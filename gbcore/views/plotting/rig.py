"""Figures of chapters 4 and 6 (the test rig, theory against experiment) and of the design page.

Each function takes results already computed by :mod:`gbcore.thesis.rig` or
:func:`gbcore.model.analysis.analyse` and draws them; speeds in rpm, pressures in psig,
stiffness in lbf/in, power in W.

Examples
--------
>>> import matplotlib.pyplot as plt
>>> from gbcore.thesis.rig import film_stiffness_lbf_in
>>> from gbcore.views.plotting.rig import plot_film_stiffness
>>> psig = [30.0, 45.0, 60.0]
>>> # Fig. 6.2.1
>>> fig = plot_film_stiffness(psig, {0.6: film_stiffness_lbf_in(psig)})
>>> type(fig).__name__
'Figure'
>>> plt.close(fig)
"""
from __future__ import annotations

import math

import numpy as np

from . import new_axes, plain_log_axis, reader_label

_STYLE = {"silicon 75": ("tab:green", "D"), "nitrile 60": ("tab:blue", "o"), "nitrile 75": ("tab:orange", "s"),
          "nitrile 90": ("tab:purple", "^"), "viton 60": ("tab:red", "v"), "rigid (Araldite)": ("k", "x")}


def show(fig) -> None:
    """Display ``fig`` once and close it, whatever the matplotlib backend (stable stored outputs).

    Examples
    --------
    Outside a notebook the figure is displayed as its text form; either way it is closed:

    >>> import matplotlib.pyplot as plt
    >>> fig = plot_film_stiffness([30.0, 60.0], {0.6: [9000.0, 16000.0]})
    >>> show(fig)  # doctest: +ELLIPSIS
    Figure(...)
    >>> plt.fignum_exists(fig.number)
    False
    """
    import matplotlib.pyplot as plt
    from IPython.display import display

    display(fig)
    plt.close(fig)


def plot_film_stiffness(pressures_psig, curves: dict, ax=None):
    """Hydrostatic film stiffness against supply pressure (cf. Fig. 6.2.1).

    ``curves`` maps a discharge coefficient :math:`C_D` to the stiffness (lbf/in) at ``pressures_psig``.

    Examples
    --------
    The rig's film at three pressures for two discharge coefficients:

    >>> import matplotlib.pyplot as plt
    >>> from gbcore.thesis.rig import film_stiffness_lbf_in
    >>> psig = [30.0, 45.0, 60.0]
    >>> fig = plot_film_stiffness(psig, {cd: film_stiffness_lbf_in(psig, cd) for cd in (1.0, 0.6)})
    >>> [t.get_text() for t in fig.axes[0].get_legend().get_texts()]
    ['$C_D$ = 1.0', '$C_D$ = 0.6 (adopted by the thesis)']
    >>> plt.close(fig)
    """
    if ax is None:
        fig, ax = new_axes(height=4.0)
    fig = ax.figure
    for (cd, k), ls in zip(curves.items(), ("-", "--", "-.", ":")):
        ax.plot(pressures_psig, np.asarray(k) / 1e3, ls, marker="o", ms=3, lw=2.2 if cd == 0.6 else 1.4,
                label=f"$C_D$ = {cd:.1f}" + (" (adopted by the thesis)" if cd == 0.6 else ""))
    ax.set_xlabel("bearing supply pressure, psig")
    ax.set_ylabel("hydrostatic film stiffness, 10³ lbf/in")
    ax.legend()
    return fig


def plot_threshold_speeds(curves: dict, thesis_points=(), bounds=(), dashed: dict | None = None, ax=None,
                          synchronous: bool = True):
    """Threshold speed against supply pressure, one curve per support (cf. Fig. 6.3.1).

    The synchronous whirl speeds, which lie within a few thousand rpm of one another, are drawn in a
    panel of their own below the thresholds, on a scale that keeps the six apart (on the thresholds'
    scale they would be one band).

    Parameters
    ----------
    curves : dict
        Support name -> list of :class:`gbcore.thesis.rig.RigThreshold` (one per pressure).
    thesis_points : iterable of (psig, rpm, label)
        The thesis' computed values, drawn as large open markers.
    bounds : iterable of (psig, rpm, label)
        Experimental lower bounds (stable at that speed), drawn as upward arrows.
    dashed : dict, optional
        Further curves (e.g. another film model) drawn dashed, name -> list of RigThreshold.
    synchronous : bool
        Also draw the lower translational synchronous whirl speed of each support (dotted, open markers),
        in a second panel below ``ax`` (made only when ``ax`` is None).

    Examples
    --------
    60° Viton at two pressures, with a bound measured on the rig:

    >>> import matplotlib.pyplot as plt
    >>> from gbcore.thesis.rig import threshold_curve
    >>> curves = {"viton 60": threshold_curve("viton 60", [45.0, 55.0])}
    >>> fig = plot_threshold_speeds(curves, bounds=[(45.0, 42500.0, "measured: stable")])
    >>> upper, lower = fig.axes
    >>> upper.get_ylabel(), lower.get_ylabel().split(",")[0]
    ('threshold speed, 10³ rpm', 'synchronous whirl')
    >>> plt.close(fig)
    """
    sync_ax = None
    if ax is None:
        if synchronous:
            fig, axes = new_axes(nrows=2, height=6.4, sharex=True, gridspec_kw={"height_ratios": [3.0, 1.3]})
            ax, sync_ax = axes[0, 0], axes[1, 0]
        else:
            fig, ax = new_axes(height=5.2)
    fig = ax.figure
    sync_ax = sync_ax or ax
    for name, pts in curves.items():
        colour, marker = _STYLE.get(name, (None, "o"))
        p = [t.gauge_psi for t in pts]
        n = [np.nan if t.speed_rpm is None else t.speed_rpm / 1e3 for t in pts]
        line, = ax.plot(p, n, marker=marker, ms=4, color=colour, label=reader_label(name))
        if synchronous:
            sync_ax.plot(p, [t.synchronous_rpm["lower"] / 1e3 for t in pts], ls=":", lw=1.5, color=line.get_color(),
                         marker=marker, ms=4, mfc="white")
    for name, pts in (dashed or {}).items():
        p = [t.gauge_psi for t in pts]
        n = [np.nan if t.speed_rpm is None else t.speed_rpm / 1e3 for t in pts]
        ax.plot(p, n, ls="--", color="0.4", label=reader_label(name))
    for psig, rpm, label in thesis_points:
        ax.plot([psig], [rpm / 1e3], marker="*", ms=13, mfc="none", mec="tab:red", ls="none", label=label)
    for psig, rpm, label in bounds:
        ax.annotate("", xy=(psig, rpm / 1e3 + 6), xytext=(psig, rpm / 1e3),
                    arrowprops=dict(arrowstyle="->", color="tab:red"))
        ax.plot([psig], [rpm / 1e3], marker="_", ms=14, mew=2, color="tab:red", ls="none", label=label)
    ax.set_ylabel("threshold speed, 10³ rpm")
    ax.set_ylim(bottom=0)
    if sync_ax is not ax:
        sync_ax.set_ylabel("synchronous whirl,\n10³ rpm")
    else:
        ax.set_xlabel("bearing supply pressure, psig")
    sync_ax.set_xlabel("bearing supply pressure, psig")
    handles, labels = ax.get_legend_handles_labels()
    if synchronous:
        from . import proxy
        where = ", lower panel" if sync_ax is not ax else ""
        handles.append(proxy(f"lower synchronous whirl speed (dotted, open markers{where})", color="0.3", ls=":",
                             lw=1.5, marker="o", ms=4, mfc="white"))
    fig.legend(handles=handles, loc="outside lower center", ncol=2, frameon=False)
    return fig


def plot_turbine_balance(speeds_rpm, turbine_powers: dict, friction_w, marks=(), ax=None):
    """Turbine power and bearing friction against speed (section 4.2.2), in W.

    ``turbine_powers`` maps a label (e.g. an efficiency) to the turbine power (W) at ``speeds_rpm``;
    ``friction_w`` is the Petroff loss of the bearings; ``marks`` are (rpm, label) vertical lines.

    Examples
    --------
    The drive turbine as designed against the friction of the rig's two bearings:

    >>> import numpy as np
    >>> import matplotlib.pyplot as plt
    >>> from gbcore.model.units import WATT_PER_IN_LBF_PER_S
    >>> from gbcore.thesis.turbine import DRIVE_TURBINE, bearing_friction_power
    >>> rpm = np.linspace(1000.0, 180000.0, 5)
    >>> fig = plot_turbine_balance(rpm, {"η = 1": DRIVE_TURBINE.power(rpm) * WATT_PER_IN_LBF_PER_S},
    ...                            bearing_friction_power(rpm) * WATT_PER_IN_LBF_PER_S,
    ...                            marks=[(42500.0, "42,500 rpm")])
    >>> ax = fig.axes[0]
    >>> ax.get_yscale(), [t.get_text() for t in ax.texts]
    ('log', ['42,500 rpm'])
    >>> plt.close(fig)
    """
    if ax is None:
        fig, ax = new_axes(height=4.2)
    fig = ax.figure
    n = np.asarray(speeds_rpm) / 1e3
    for label, p in turbine_powers.items():
        ax.plot(n, p, label=f"turbine, {label}")
    ax.plot(n, friction_w, "k-", lw=2, label="Petroff friction, two bearings")
    ax.set_yscale("log")
    top = max(float(np.nanmax(p)) for p in turbine_powers.values())
    ax.set_ylim(1.0, 3.0 * top)
    for rpm, label in marks:
        ax.axvline(rpm / 1e3, color="0.5", ls=":", lw=1)
        # (above the frame: written along the line inside it, a label crossed the curves)
        ax.text(rpm / 1e3, 1.01, label, transform=ax.get_xaxis_transform(), ha="center", va="bottom")
    plain_log_axis(ax, "y")
    ax.set_xlabel("rotor speed, 10³ rpm")
    ax.set_ylabel("power, W")
    # (below the axes: inside, the turbine curves fell through it on their way down to runaway)
    fig.legend(loc="outside lower center", ncol=2, frameon=False)
    return fig


def plot_design_sweep(x, results, xlabel: str, operating_rpm: float | None = None, ax=None, title: str = "",
                      logx: bool = False, label: str = ""):
    """Every threshold speed of a family of designs against one varied quantity (the design page).

    ``results`` is a list of :class:`gbcore.model.analysis.Analysis`, one per ``x``.
    Onsets are filled markers, cessations open; the lower synchronous whirl
    speed is dotted; the operating speed a horizontal line.  Where a design
    has no threshold in its window the window's top is marked with an upward
    arrow (stable at least up to there).  ``logx`` puts x on a log scale (x must
    then be > 0); ``label`` prefixes the legend entries (to draw two families on one axes).

    Examples
    --------
    The example rig bearing on two support dampings:

    >>> import matplotlib.pyplot as plt
    >>> import gbcore
    >>> dampings = [2000.0, 8000.0]                    # N s/m
    >>> s = gbcore.sweep(gbcore.Bearing.from_toml("examples/rig.toml"), speed_rpm=30000, support_damping=dampings)
    >>> fig = plot_design_sweep(dampings, s.analyses, "support damping, N s/m", operating_rpm=30000.0)
    >>> ax = fig.axes[0]
    >>> [round(float(y), 2) for y in ax.lines[0].get_ydata()]        # first onsets, 10³ rpm
    [29.55, 35.65]
    >>> [t.get_text() for t in ax.get_legend().get_texts()][:2]
    ['first onset of whirl', 'onset']
    >>> plt.close(fig)
    """
    if ax is None:
        fig, ax = new_axes(height=4.4)
    fig = ax.figure
    xs_on, ys_on, xs_off, ys_off, xs_up, ys_up = [], [], [], [], [], []
    for xv, r in zip(x, results):
        if not r.thresholds:
            xs_up.append(xv)
            ys_up.append(r.search_rpm[1] / 1e3)
        for t in r.thresholds:
            (xs_on if t.kind == "onset" else xs_off).append(xv)
            (ys_on if t.kind == "onset" else ys_off).append(t.speed_rpm / 1e3)
    first = [np.nan if r.first_onset_rpm is None else r.first_onset_rpm / 1e3 for r in results]
    pre = f"{label}: " if label else ""
    line, = ax.plot(x, first, "-", lw=1.5, color=None if label else "tab:red", label=f"{pre}first onset of whirl")
    c = line.get_color()
    # (smaller dots on a fine grid, where they follow the curve point by point)
    ax.plot(xs_on, ys_on, "o", color=c, ms=5 if len(x) <= 12 else 3, ls="none", label=f"{pre}onset")
    if xs_off:
        ax.plot(xs_off, ys_off, "o", mfc="none", color=c, ms=7, ls="none", label=f"{pre}cessation")
    if xs_up:
        ax.plot(xs_up, ys_up, "^", color=c, ms=7, ls="none", label=f"{pre}stable up to the search limit")
    sync = [np.nan if r.synchronous_rpm.get("lower") is None else r.synchronous_rpm["lower"] / 1e3 for r in results]
    ax.plot(x, sync, ":", color=c, label=f"{pre}synchronous whirl (lower)")
    if logx:
        ax.set_xscale("log")
        plain_log_axis(ax, "x")
    if operating_rpm is not None:
        ax.axhline(operating_rpm / 1e3, color="k", lw=1, ls="--", label="operating speed")
    ax.set_xlabel(xlabel)
    ax.set_ylabel("speed, 10³ rpm")
    ax.set_ylim(bottom=0)
    if title:
        ax.set_title(title)
    ax.legend(loc="upper left", bbox_to_anchor=(1.02, 1.0), borderaxespad=0.0, frameon=False)
    return fig


def finite_or_nan(v):
    """``v`` as a float, or NaN for None/inf (for tables and plots).

    Examples
    --------
    >>> finite_or_nan(36658), finite_or_nan(None), finite_or_nan(float("inf"))
    (36658.0, nan, nan)
    """
    return math.nan if v is None or (isinstance(v, float) and math.isinf(v)) else float(v)


def plot_rig_explorer(view, ax=None):
    """The rig explorer's figure: threshold speed against supply pressure for one support, the rigid bearing
    for comparison, and the operating pressure marked (rpm, psig; ``view`` a :class:`gbcore.views.explore.RigView`).

    Examples
    --------
    >>> import matplotlib.pyplot as plt
    >>> from gbcore.views.explore import rig_view
    >>> fig = plot_rig_explorer(rig_view("viton 60", gauge_psi=45.0))
    >>> ax = fig.axes[0]
    >>> ax.get_title()
    'Rig threshold of whirl on Viton 60 (clean theory, $C_D$ = 0.6)'
    >>> [t.get_text() for t in fig.legends[0].get_texts()][-1]
    '45 psig: 36,658 rpm'
    >>> plt.close(fig)
    """
    if ax is None:
        fig, ax = new_axes(height=4.8)
    fig = ax.figure
    colour, marker = _STYLE.get(view.support.name, ("tab:blue", "o"))
    for pts, name, c, m, ls in ((view.curve, view.support.name, colour, marker, "-"),
                                (view.rigid_curve, "rigid (Araldite)", "k", "x", "--")):
        p = [t.gauge_psi for t in pts]
        n = [np.nan if t.speed_rpm is None else t.speed_rpm / 1e3 for t in pts]
        ax.plot(p, n, ls=ls, marker=m, ms=4, color=c, label=f"{reader_label(name)}: threshold")
        ax.plot(p, [finite_or_nan(t.synchronous_rpm.get("lower")) / 1e3 for t in pts], ls=":", lw=0.9, color=c,
                label=f"{reader_label(name)}: synchronous (lower)")
        top = [t.max_speed_rpm / 1e3 for t, v in zip(pts, n) if np.isnan(v)]
        if top:
            ax.plot([t.gauge_psi for t, v in zip(pts, n) if np.isnan(v)], top, "^", color=c, ls="none",
                    label=f"{reader_label(name)}: stable up to the search limit")
    t = view.point
    ax.axvline(view.gauge_psi, color="0.6", lw=0.8, ls="-.")
    if t.speed_rpm is not None:
        ax.plot([view.gauge_psi], [t.speed_rpm / 1e3], "o", ms=10, mfc="none", mec="tab:red", mew=2,
                label=f"{view.gauge_psi:.0f} psig: {t.speed_rpm:,.0f} rpm")
    ax.set_xlabel("bearing supply pressure, psig")
    ax.set_ylabel("speed, 10³ rpm")
    ax.set_ylim(bottom=0)
    ax.set_title(f"Rig threshold of whirl on {reader_label(view.support.name)} (clean theory, $C_D$ = 0.6)")
    # (below the axes: inside, it covered the rigid bearing's curves)
    fig.legend(loc="outside lower center", ncol=2, frameon=False)
    return fig
