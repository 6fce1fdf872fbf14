"""A chapter's one-line verdict, shown at the end of its Overview: does the book reproduce the thesis here?

The line is computed from the chapter's ledger rows (:func:`gbcore.ledger.compute.ledger`), never typed
in, with the ledger's own counts (:func:`gbcore.ledger.counts.headline`): only rows of kind ``prediction``
are evidence, each quantitative or qualitative, and a prediction *reproduces* when the clean theory agrees
with the thesis (the reference verdict).

Examples
--------
>>> from gbcore.views.plotting.verdict import chapter_verdict_markdown
>>> # Markdown, shown at the end of the chapter's Overview
>>> md = chapter_verdict_markdown("design")
>>> md.data.startswith('<div class="chapter-verdict">')
True
>>> "makes no prediction" in md.data
True
"""
from __future__ import annotations

import html

from IPython.display import Markdown

__all__ = ["chapter_verdict_markdown", "KEY_FIGURES"]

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
    "full film": ("ch7b_full_film.html#fig-ch7b-validity", "the validity map of the linearized theory"),
}


class _Verdict(Markdown):
    """Markdown whose plain-text form is its text (so nbval compares the verdict itself)."""

    def __repr__(self) -> str:
        return self.data


def _count(d: dict) -> str:
    return f"{d['quantitative']} quantitative, {d['qualitative']} qualitative"


def _others(entries) -> str:
    """What a chapter's rows that are not predictions are, counted by kind ("12 arithmetic on the thesis'
    own inputs (10 agree), 2 checks of the method")."""
    from .tables import KIND_PHRASES

    parts = []
    for kind in ("arithmetic", "method", "simulation", "derived", "calibration", "calibrated", "input", "identity"):
        rows = [e for e in entries if e.kind == kind]
        if rows:
            one, several = KIND_PHRASES[kind]
            agree = sum(e.status == "agrees" for e in rows)
            parts.append(f"{len(rows)} {several if len(rows) > 1 else one.removeprefix('a ').removeprefix('an ')}"
                         f" ({agree} agree)")
    return ", ".join(parts)


def chapter_verdict_markdown(chapter: str) -> Markdown:
    """The verdict line of one chapter, as Markdown in a ``div`` of class ``chapter-verdict``.

    Parameters
    ----------
    chapter : str
        A chapter of the ledger (:data:`gbcore.ledger.registry.CHAPTERS`, or ``"ross"``), or ``"full film"``
        (the thesis' predictions judged again on the full film: how many keep their verdict).

    Returns
    -------
    IPython.display.Markdown
        "**Verdict:** <word> — N of M predictions reproduce (q quantitative, k qualitative) …" (the word of
        :func:`gbcore.ledger.counts.chapter_verdict`) and a link to the chapter's key figure; a chapter with no
        prediction of the thesis says so and what its rows are instead.

    Examples
    --------
    >>> md = chapter_verdict_markdown("orings")
    >>> md.data.split("**Verdict:** ")[1].split(" — ")[0]
    'does not reproduce'
    >>> "ch5_orings.html#fig-5-1-2" in md.data
    True
    """
    from ...ledger import counts
    from ...ledger.compute import ledger

    if chapter == "full film":
        ff = counts.full_film_verdicts(ledger())
        text = (f"**Verdict:** on the full film, {ff['same']} of the {ff['judged']} predictions of the thesis it "
                f"can judge keep the clean theory's verdict")
        href, label = KEY_FIGURES["full film"]
        return _Verdict(f'<div class="chapter-verdict">\n\n{text} — key figure: <a href="{html.escape(href)}">'
                        f'{html.escape(label)}</a>.\n\n</div>')
    entries = ledger(chapter)
    head = counts.headline(entries)
    word = counts.chapter_verdict(entries)
    m = head["predictions"]["total"]
    if m:
        rep, lost = head["clean theory"], head["not checkable"]
        text = (f"**Verdict:** {word} — {rep['total']} of {m} predictions reproduce ({_count(rep)}; of all "
                f"{m}: {_count(head['predictions'])})")
        if lost["total"]:
            text += f"; {lost['total']} cannot be checked (the thesis' data are lost)"
    else:
        text = (f"**Verdict:** the chapter {word} of the thesis' theory to test — its rows are {_others(entries)}, "
                "none of them evidence")
    href, label = KEY_FIGURES.get(chapter, ("", ""))
    link = f" — key figure: <a href=\"{html.escape(href)}\">{html.escape(label)}</a>" if href else ""
    return _Verdict(f'<div class="chapter-verdict">\n\n{text}{link}.\n\n</div>')
