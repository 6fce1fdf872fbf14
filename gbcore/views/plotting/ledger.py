"""The ledger at a glance: the status of every prediction under every model, chapter by chapter.

:func:`plot_overview` draws one block per chapter: a column per prediction (numbered as
in the ledger's table) and a row per model, each cell coloured by that model's verdict.
It takes already-computed :class:`gbcore.ledger.Entry` rows.

Examples
--------
>>> import matplotlib.pyplot as plt
>>> from gbcore.ledger.registry import entry
>>> from gbcore.views.plotting.ledger import plot_overview
>>> rows = [entry("film.below_lund")]
>>> fig = plot_overview(rows, {"film.below_lund": 1}, {"film": "The gas film"},
...                     ["reference"])
>>> type(fig).__name__
'Figure'
>>> plt.close(fig)
"""
from __future__ import annotations

import math
from ...ledger.counts import bucket

#: colour of each verdict in the overview
COLOURS = {"agrees": "#2da44e", "differs": "#e16f24", "not checkable": "#8c959f", "evidence": "#9ecbff",
           "not judged": "#ffffff"}
#: the legend's words for each colour
LABELS = {"agrees": "agrees", "differs": "differs", "not checkable": "not checkable (data lost)",
          "evidence": "the model's own evidence (not a test)", "not judged": "not judged by this model"}
#: short model names for the row labels
SHORT = {"reference": "clean theory", "thesis program": "program", "printout fit": "printout fit",
         "full film": "full film"}
#: short chapter names for the block titles
CHAPTER_SHORT = {"design": "Design", "film": "Ch. 3, film", "reynolds": "Ch. 2", "stability": "Ch. 3, stability",
                 "orings": "Ch. 5, O-rings", "rig": "Chs 4-6, the rig", "ausman": "Appendix II",
                 "verify": "Verification"}
#: width of a character of a 9-pt bold title, inches (for the blocks' widths)
_CHAR_IN = 0.085


def _layout(groups: list, per_line: int) -> list:
    """Pack the chapter blocks (title, rows, width in cells) into lines of at most ``per_line`` cells, in order."""
    lines, cur, width = [], [], 0
    for g in groups:
        n = g[3]
        if cur and width + 1 + n > per_line:
            lines.append(cur)
            cur, width = [], 0
        width += n + (1 if cur else 0)
        cur.append(g)
    if cur:
        lines.append(cur)
    return lines


def plot_overview(entries, numbers: dict, chapters: dict, models, kind: str = "prediction",
                  per_line: int = 25, cell: float = 0.2):
    """The status of every ``kind`` row under every model, one block per chapter (the ledger's overview).

    Parameters
    ----------
    entries : list of gbcore.ledger.Entry
    numbers : dict
        id -> the row's number in the ledger's table (printed in its column).
    chapters : dict
        chapter key -> title (book order).
    models : sequence of str
        The models, one row each.
    per_line : int
        Columns per line of blocks.
    cell : float
        Cell size, inches (at 9-pt numbers).

    Returns
    -------
    matplotlib.figure.Figure

    Examples
    --------
    Two rows under two models; only the prediction (numbered 7) gets a column, one cell per model:

    >>> import matplotlib.pyplot as plt
    >>> from gbcore.ledger.registry import entry
    >>> rows = [entry("design.Q"), entry("film.below_lund")]
    >>> fig = plot_overview(rows, {"film.below_lund": 7}, {"design": "Design", "film": "The gas film"},
    ...                     ["reference", "thesis program"])
    >>> ax = fig.axes[0]
    >>> len(ax.patches), [t.get_text() for t in ax.texts]
    (2, ['clean theory', 'program', 'Ch. 3, film (1)', '7'])
    >>> plt.close(fig)
    """
    import matplotlib.pyplot as plt
    from matplotlib.patches import Patch, Rectangle

    models = list(models)
    groups = []
    for chap, title in chapters.items():
        rows = [e for e in entries if e.chapter == chap and e.kind == kind]
        if rows:
            label = f"{CHAPTER_SHORT.get(chap, title)} ({len(rows)})"
            groups.append((label, rows, chap, max(len(rows), math.ceil(len(label) * _CHAR_IN / cell))))
    lines = _layout(groups, per_line)
    label_w = 1.05
    width = label_w + per_line * cell + 0.15
    line_h = (len(models) + 2.6) * cell
    height = len(lines) * line_h + 0.6
    fig = plt.figure(figsize=(width, height))
    ax = fig.add_axes([0, 0, 1, 1])
    ax.set_xlim(0, width)
    ax.set_ylim(height, 0)
    ax.axis("off")
    for li, line in enumerate(lines):
        y0 = 0.1 + li * line_h
        for m_i, m in enumerate(models):
            ax.text(label_w - 0.06, y0 + (1.5 + m_i) * cell, SHORT.get(m, m), ha="right", va="center", fontsize=9)
        x = label_w
        for label, rows, chap, ncells in line:
            ax.text(x, y0 + 0.45 * cell, label, ha="left", va="center", fontsize=9, fontweight="bold")
            for j, e in enumerate(rows):
                cx = x + j * cell
                for m_i, m in enumerate(models):
                    b = bucket(e, m)
                    ax.add_patch(Rectangle((cx, y0 + (1 + m_i) * cell), cell * 0.94, cell * 0.94,
                                           facecolor=COLOURS[b], edgecolor="#57606a", linewidth=0.4))
                n = numbers.get(e.id)
                if n is not None:
                    ax.text(cx + 0.47 * cell, y0 + (1.1 + len(models)) * cell, str(n), ha="center", va="top",
                            fontsize=9, rotation=90)
            x += (ncells + 1) * cell
    handles = [Patch(facecolor=COLOURS[k], edgecolor="#57606a", label=LABELS[k]) for k in COLOURS]
    fig.legend(handles=handles, loc="lower left", ncol=3, fontsize=9, frameon=False,
               bbox_to_anchor=(0.01, 0.0), handlelength=1.2, columnspacing=1.0)
    return fig
