"""Figures of chapter 5.1: resonance curves (Fig. 5.1.2), the frequency trend (Fig. 5.1.3)
and the energy-versus-bandwidth study.  Inch-lbf-s units, as :mod:`gbcore.thesis.oring_tests`.

Examples
--------
>>> import matplotlib.pyplot as plt
>>> from gbcore.thesis.oring_tests import fig513_points
>>> from gbcore.views.plotting.orings import plot_frequency_trend
>>> # Fig. 5.1.3: stiffness and damping against frequency
>>> fig = plot_frequency_trend(fig513_points())
>>> type(fig).__name__
'Figure'
>>> plt.close(fig)
"""
from __future__ import annotations

import numpy as np

from . import new_axes, plain_log_axis, reader_label


def plot_resonance_curves(curves, ax=None, phase_ax=None):
    """Amplitude (and optionally phase) against frequency.

    ``curves`` is a list of ``(label, ForcedResponse)``; amplitudes are drawn in
    units of 10⁻⁴ in, phase lags in degrees on ``phase_ax`` if given.

    Examples
    --------
    Two tabulated O-rings on the thesis' apparatus, five frequencies each:

    >>> import numpy as np
    >>> import matplotlib.pyplot as plt
    >>> from gbcore.thesis.oring_tests import apparatus_response, support_at
    >>> f = np.linspace(50.0, 250.0, 5)
    >>> curves = [(m, apparatus_response(f, support_at(m))) for m in ("nitrile 60", "silicon 75")]
    >>> fig = plot_resonance_curves(curves)
    >>> amplitude, phase = fig.axes
    >>> [line.get_label() for line in amplitude.lines], phase.get_title()
    (['nitrile 60', 'silicon 75'], 'phase')
    >>> plt.close(fig)
    """
    if ax is None:
        fig, axs = new_axes(ncols=2, height=3.6)
        ax, phase_ax = axs.flat
    fig = ax.figure
    for label, r in curves:
        m = material_of(label)
        line, = ax.plot(r.frequency_hz, r.amplitude_in * 1e4, label=reader_label(label), color=MATERIAL_COLOURS.get(m))
        if phase_ax is not None:
            phase_ax.plot(r.frequency_hz, np.degrees(r.phase_rad), color=line.get_color(), label=reader_label(label))
    ax.set_xlabel("frequency, c/s")
    ax.set_ylabel("amplitude at the pickup, 10⁻⁴ in")
    ax.set_title("amplitude")
    if phase_ax is not None:
        phase_ax.set_xlabel("frequency, c/s")
        phase_ax.set_ylabel("phase lag of displacement, deg")
        phase_ax.axhline(90.0, color="0.5", lw=0.8, ls=":")
        phase_ax.set_title("phase")
    fig.legend(*ax.get_legend_handles_labels(), loc="outside lower center", ncol=2, frameon=False)
    return fig


#: one colour per O-ring material, on every page (chapters 5 and 6 and the design page)
MATERIAL_COLOURS = {"silicon 75": "tab:green", "nitrile 60": "tab:blue", "nitrile 75": "tab:orange",
                    "nitrile 90": "tab:purple", "viton 60": "tab:red", "rigid (Araldite)": "k"}


def material_of(label: str) -> str:
    """The O-ring material a label starts with ("nitrile 60, 10 lbf" → "nitrile 60"), or the label.

    Examples
    --------
    >>> material_of("nitrile 60, 10 lbf"), material_of("steel spring")
    ('nitrile 60', 'steel spring')
    >>> MATERIAL_COLOURS[material_of("viton 60, 4 lbf")]
    'tab:red'
    """
    for m in MATERIAL_COLOURS:
        if label.startswith(m):
            return m
    return label


def plot_frequency_trend(points, laws=None, ax=None):
    """Stiffness and damping against frequency (cf. Fig. 5.1.3).

    ``points``: :class:`gbcore.thesis.oring_tests.TrendPoint` list; ``laws``: optional
    ``(k_law, c_law)`` :class:`gbcore.model.supports.PowerLaw` pair drawn over 50-300 c/s.
    Returns the figure (two panels: k and c, log-log).

    Examples
    --------
    The points of Fig. 5.1.3 with 60° nitrile's fitted laws:

    >>> import matplotlib.pyplot as plt
    >>> from gbcore.thesis.oring_tests import fig513_points, frequency_laws
    >>> k_law, c_law, _ = frequency_laws("nitrile 60")
    >>> fig = plot_frequency_trend(fig513_points(), laws=(k_law, c_law))
    >>> [ax.get_title() for ax in fig.axes], fig.axes[0].get_xscale()
    (['stiffness', 'damping'], 'log')
    >>> plt.close(fig)
    """
    if ax is None:
        fig, axs = new_axes(ncols=2, height=3.6)
        axk, axc = axs.flat
    else:
        axk, axc = ax
        fig = axk.figure
    markers = {"nitrile 60": "o", "nitrile 75": "s", "nitrile 90": "^", "silicon 75": "D", "viton 60": "v"}
    for p in points:
        m = markers.get(p.material, "x")
        col = MATERIAL_COLOURS.get(p.material)
        # (a worked example open, so that it is told from the same material's table point)
        style = dict(color=col, ms=6, mfc="white" if "worked example" in p.source else col, mew=1.5,
                     label=reader_label(f"{p.material}: {p.source}"))
        if p.stiffness_lbf_in is not None:
            axk.loglog(p.frequency_hz, p.stiffness_lbf_in, m, **style)
        if p.damping_lbf_s_in is not None:
            axc.loglog(p.frequency_hz, p.damping_lbf_s_in, m, **style)
    if laws is not None:
        f = np.geomspace(50.0, 300.0, 100)
        klaw, claw = laws
        axk.loglog(f, klaw(f), "k--", lw=1, label=f"60° nitrile: $k \\propto f^{{{klaw.exponent:.2f}}}$")
        axc.loglog(f, claw(f), "k--", lw=1, label=f"60° nitrile: $c \\propto f^{{{claw.exponent:.2f}}}$")
    axk.set_xlabel("frequency, c/s")
    axk.set_ylabel("stiffness of one O-ring, lbf/in")
    axc.set_xlabel("frequency, c/s")
    axc.set_ylabel("equivalent viscous damping, lbf s/in")
    axk.set_title("stiffness")
    axc.set_title("damping")
    for a in (axk, axc):
        plain_log_axis(a, "x")
        plain_log_axis(a, "y")
    seen, handles = set(), []
    for a in (axk, axc):
        for h, lab in zip(*a.get_legend_handles_labels()):
            if lab not in seen:
                seen.add(lab)
                handles.append(h)
    fig.legend(handles=handles, loc="outside lower center", ncol=2, frameon=False)
    return fig


def plot_reduction_study(studies, ax=None):
    """Energy-method against bandwidth-method damping for each study, relative to the true c.

    ``studies`` is a list of ``(label, ReductionStudy)``; the diagonal is where the two
    methods agree.

    Examples
    --------
    Twenty synthetic curves of a viscous ring with the worked example's k and c:

    >>> import matplotlib.pyplot as plt
    >>> from gbcore.model.supports import ViscousSupport
    >>> from gbcore.thesis.oring_tests import reduction_error_study
    >>> study = reduction_error_study(ViscousSupport(12800.0, 6.8), n_curves=20, n_points=11, seed=0)
    >>> fig = plot_reduction_study([("viscous ring", study)])
    >>> ax = fig.axes[0]
    >>> len(ax.lines[0].get_xdata()), [t.get_text() for t in ax.get_legend().get_texts()]
    (20, ['viscous ring', 'energy = bandwidth'])
    >>> plt.close(fig)
    """
    fig, ax = new_axes(height=4.6) if ax is None else (ax.figure, ax)
    lo, hi = np.inf, -np.inf
    for label, s in studies:
        x = s.damping_bandwidth / s.true_damping_lbf_s_in
        y = s.damping_energy / s.true_damping_lbf_s_in
        ax.plot(x, y, ".", ms=4, alpha=0.6, label=label)
        lo, hi = min(lo, x.min(), y.min()), max(hi, x.max(), y.max())
    ax.plot([lo, hi], [lo, hi], "k-", lw=0.8, label="energy = bandwidth")
    ax.set_xlabel("c by bandwidth (5.1.1) / true c")
    ax.set_ylabel("c by energy (5.1.2) / true c")
    ax.set_aspect("equal", adjustable="datalim")
    ax.legend(loc="upper left", bbox_to_anchor=(1.02, 1.0), borderaxespad=0.0, frameon=False, markerscale=2.5)
    return fig


def show(fig) -> None:
    """Display ``fig`` once in a notebook and close it, whatever the matplotlib backend
    (so stored outputs are the same under ``inline`` and ``Agg``).

    Examples
    --------
    Outside a notebook the figure is displayed as its text form; either way it is closed:

    >>> import matplotlib.pyplot as plt
    >>> from gbcore.views.explore import oring_test_view
    >>> fig = plot_oring_test(oring_test_view())
    >>> show(fig)  # doctest: +ELLIPSIS
    Figure(...)
    >>> plt.fignum_exists(fig.number)
    False
    """
    import matplotlib.pyplot as plt
    from IPython.display import display

    display(fig)
    plt.close(fig)


def plot_oring_test(view, ax=None):
    """The O-ring explorer's figure: readings, the model's curve, and both reductions marked.

    ``view`` is a :class:`gbcore.views.explore.ORingTestView` (inch-lbf-s; amplitudes drawn
    in 10⁻⁴ in).  The half-power level and band of the bandwidth method (5.1.1) are
    drawn when the readings could be reduced.

    Examples
    --------
    A simulated test of 60° nitrile under a 10 lbf loading weight, the readings 3 % noisy:

    >>> import matplotlib.pyplot as plt
    >>> from gbcore.views.explore import oring_test_view
    >>> view = oring_test_view("nitrile 60", loading_weight_lbf=10.0, noise=0.03, seed=0)
    >>> fig = plot_oring_test(view)
    >>> fig.axes[0].get_title().splitlines()[0]
    'Resonance test: nitrile 60, 10 lbf loading weight'
    >>> plt.close(fig)
    """
    fig, ax = new_axes(height=4.6) if ax is None else (ax.figure, ax)
    ax.plot(view.curve_frequency_hz, view.curve_in * 1e4, "-", color="0.45", lw=1.2, label="model response")
    ax.plot(view.frequency_hz, view.readings_in * 1e4, "o", color="tab:blue", ms=5,
            label=f"readings (noise {100 * view.noise:.0f} %)")
    ax.axvline(view.natural_frequency_hz, color="0.6", ls=":", lw=1, label="natural frequency $f_n$")
    r = view.reduction
    if r is not None:
        level = r.peak_amplitude_in / np.sqrt(2.0) * 1e4
        ax.plot([r.resonance_hz], [r.peak_amplitude_in * 1e4], "*", color="tab:red", ms=12, label="peak $f_0$")
        ax.hlines(level, r.lower_hz, r.upper_hz, color="tab:red", lw=2,
                  label=f"half-power band Δf = {r.bandwidth_hz:.2f} c/s")
        # (in the title, not over the curve: a text block inside the axes covered the peak or the line of f_n)
        reduced = (f"k (5.1.3) = {r.stiffness_lbf_in:,.0f} lbf/in; c = {r.damping_bandwidth_lbf_s_in:.2f} (5.1.1, "
                   f"bandwidth), {r.damping_energy_lbf_s_in:.2f} lbf s/in (5.1.2, energy)")
    else:
        reduced = "no clear peak: not reduced"
    ax.set_xlabel("frequency, c/s")
    ax.set_ylabel("amplitude at the pickup, 10⁻⁴ in")
    ax.set_ylim(bottom=0.0)
    ax.set_title(f"Resonance test: {reader_label(view.material)}, {view.loading_weight_lbf:g} lbf loading weight\n"
                 + reduced)
    # (below the axes: inside, it covered the curve of a soft ring, Viton's, whose peak lies to the right)
    fig.legend(loc="outside lower center", ncol=3, frameon=False)
    return fig
