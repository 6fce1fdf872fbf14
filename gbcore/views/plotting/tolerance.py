"""Figures of the design page's tolerance section: the onset speeds of a study and its Sobol indices.

Each function takes a :class:`gbcore.model.tolerance.result.StudyResult`
(:func:`~gbcore.model.tolerance.study.tolerance_study`) and draws it; speeds in rpm.

Examples
--------
>>> import matplotlib.pyplot as plt
>>> from gbcore.model.tolerance.study import tolerance_study
>>> from gbcore.views.plotting.tolerance import plot_onset_histogram
>>> study = tolerance_study("examples/rig-tolerances.toml", samples=2, seed=0,
...                         scheduler="synchronous", progress=False)
>>> fig = plot_onset_histogram(study)
>>> type(fig).__name__
'Figure'
>>> plt.close(fig)
"""
from __future__ import annotations

import numpy as np

from . import new_axes

__all__ = ["plot_onset_histogram", "plot_sobol"]


def plot_onset_histogram(study, bins: int = 40, ax=None):
    """Histogram of the first onset speed over the study's Monte Carlo draws, the operating speed marked.

    Draws without an onset in their search (censored) are counted in one bar at the top of the search,
    labelled as such; the nominal design's onset is a dotted line.

    Examples
    --------
    The example rig's tolerances on two base samples (the book's study takes 256):

    >>> import matplotlib.pyplot as plt
    >>> from gbcore.model.tolerance.study import tolerance_study
    >>> study = tolerance_study("examples/rig-tolerances.toml", samples=2, seed=0, scheduler="synchronous",
    ...                         progress=False)
    >>> fig = plot_onset_histogram(study, bins=4)
    >>> ax = fig.axes[0]
    >>> len(ax.patches), [t.get_text() for t in ax.get_legend().get_texts()]
    (4, ['first onset of whirl', 'operating speed', 'nominal design'])
    >>> plt.close(fig)
    """
    if ax is None:
        fig, ax = new_axes(height=3.8)
    fig = ax.figure
    draws = study.draws_frame()
    onset = draws["onset_rpm"].to_numpy(float) / 1e3
    ax.hist(onset[np.isfinite(onset)], bins=bins, color="tab:blue", alpha=0.8, label="first onset of whirl")
    censored = int((~np.isfinite(onset)).sum())
    if censored:
        top = float(np.min(draws["searched_to_rpm"].to_numpy(float)[~np.isfinite(onset)])) / 1e3
        ax.bar([top], [censored], width=0.02 * top, color="tab:grey", label=f"no onset up to {top:,.0f}·10³ rpm")
    ax.axvline(study.operating_rpm / 1e3, color="k", ls="--", lw=1.2, label="operating speed")
    if study.nominal.get("onset_rpm"):
        ax.axvline(study.nominal["onset_rpm"] / 1e3, color="tab:red", ls=":", lw=1.5, label="nominal design")
    ax.set_xlabel("first onset speed, 10³ rpm")
    ax.set_ylabel("designs")
    ax.legend(loc="upper right", frameon=False)
    return fig


def plot_sobol(study, ax=None):
    """First-order (S1) and total (ST) Sobol indices of the onset speed per toleranced quantity, with their
    95 % intervals, largest total index first.

    Examples
    --------
    The example rig's tolerances on two base samples (far too few for the indices to mean much; the
    book's study takes 256):

    >>> import matplotlib.pyplot as plt
    >>> from gbcore.model.tolerance.study import tolerance_study
    >>> study = tolerance_study("examples/rig-tolerances.toml", samples=2, seed=0, scheduler="synchronous",
    ...                         progress=False)
    >>> fig = plot_sobol(study)
    >>> [t.get_text() for t in fig.axes[0].get_yticklabels()]
    ['support damping', 'support stiffness', 'supply pressure', 'clearance', 'discharge coefficient']
    >>> plt.close(fig)
    """
    if ax is None:
        fig, ax = new_axes(height=3.6)
    fig = ax.figure
    items = sorted(study.sobol.items(), key=lambda kv: -kv[1]["ST"])
    names = [k.replace("_", " ") for k, _ in items]
    y = np.arange(len(items))
    for off, key, colour in ((-0.2, "S1", "tab:blue"), (0.2, "ST", "tab:orange")):
        ax.barh(y + off, [v[key] for _, v in items], height=0.38, xerr=[v[f"{key}_conf"] for _, v in items],
                color=colour, capsize=3, label=r"first order $S_1$" if key == "S1" else r"total $S_T$")
    ax.set_yticks(y, names)
    ax.invert_yaxis()
    ax.axvline(0.0, color="k", lw=0.8)
    ax.set_xlabel("share of the onset speed's variance")
    ax.legend(loc="lower right", frameon=False)
    return fig
