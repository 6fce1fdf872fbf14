"""A chapter's one-line verdict, shown at the end of its Overview: does the book reproduce the thesis here?

The line is computed from the chapter's ledger rows (``gbcore.ledger.registry.ledger``), never typed in:
only rows of kind ``prediction`` are evidence, and a prediction *reproduces* when the clean theory agrees
with the thesis (the reference verdict).  A prediction whose thesis value is a sentence (a string) is
qualitative; one whose thesis value is a number, a range or a column is quantitative.
"""
from __future__ import annotations

import html

from IPython.display import Markdown

__all__ = ["chapter_verdict_markdown", "verdict_word", "KEY_FIGURES"]

#: each chapter's key figure: the HTML id of its figure (``:name:`` of the ``glue:figure``) and the page it is on
KEY_FIGURES = {
    "reynolds": ("ch2_reynolds.html#fig-reynolds-comparison", "the linearized film against the full solution"),
    "film": ("ch3a_gas_film.html#fig-film-hydrostatic", "the hydrostatic film stiffness"),
    "stability": ("ch3b_stability.html#fig-3-4-8", "Fig. 3.4.8, the thesis' worked example"),
    "ross": ("ch3c_ross.html#fig-ross-keyed", "the thresholds against ROSS"),
    "orings": ("ch5_orings.html#fig-5-1-2", "Fig. 5.1.2, the resonance curves"),
    "rig": ("ch6_rig.html#fig-6-3-1", "Fig. 6.3.1, threshold speed against supply pressure"),
    "design": ("design.html#fig-design-turbo-damping", "the threshold against support damping"),
    "ausman": ("appendix2_ausman.html#fig-a2-4", "Fig. 4, the two stability zones"),
    "verify": ("ch7_beyond.html#fig-beyond-error-map", "the full film against the linearized threshold"),
}


class _Verdict(Markdown):
    """Markdown whose plain-text form is its text (so nbval compares the verdict itself)."""

    def __repr__(self) -> str:
        return self.data


def verdict_word(reproduced: int, judged: int, predictions: int) -> str:
    """reproduces / partly reproduces / does not reproduce / cannot be checked.

    >>> verdict_word(3, 3, 3), verdict_word(1, 4, 5), verdict_word(0, 2, 2), verdict_word(0, 0, 2)
    ('reproduces', 'partly reproduces', 'does not reproduce', 'cannot be checked')
    """
    if judged == 0:
        return "cannot be checked"
    if reproduced == predictions:
        return "reproduces"
    return "partly reproduces" if reproduced else "does not reproduce"


def chapter_verdict_markdown(chapter: str) -> Markdown:
    """The verdict line of one chapter, as Markdown in a ``div`` of class ``chapter-verdict``.

    Parameters
    ----------
    chapter : str
        A chapter of the ledger (:data:`gbcore.ledger.registry.CHAPTERS`, or ``"ross"``).

    Returns
    -------
    IPython.display.Markdown
        "**Verdict:** <word> — N of M predictions reproduce (q quantitative, k qualitative) …" and a link to
        the chapter's key figure; a chapter with no prediction of the thesis (the book's own checks) says so
        and how many of its checks agree.
    """
    from ...ledger.registry import ledger, summary

    entries = ledger(chapter)
    head = summary(entries)["headline"]
    preds = [e for e in entries if e.kind == "prediction"]
    reproduced = [e for e in preds if e.status == "agrees"]
    qualitative = sum(isinstance(e.thesis, str) for e in reproduced)
    m, n = head["predictions"], len(reproduced)
    if m:
        word = verdict_word(n, m - head["not checkable"], m)
        text = (f"**Verdict:** {word} — {n} of {m} predictions reproduce ({n - qualitative} quantitative, "
                f"{qualitative} qualitative)")
        if head["not checkable"]:
            text += f"; {head['not checkable']} cannot be checked (the thesis' data are lost)"
    else:
        checks = [e for e in entries if e.kind == "identity"]
        text = (f"**Verdict:** no prediction of the thesis is judged here — "
                f"{sum(e.status == 'agrees' for e in checks)} of {len(checks)} checks of the book's own solvers agree")
    href, label = KEY_FIGURES.get(chapter, ("", ""))
    link = f" — key figure: <a href=\"{html.escape(href)}\">{html.escape(label)}</a>" if href else ""
    return _Verdict(f'<div class="chapter-verdict">\n\n{text}{link}.\n\n</div>')
