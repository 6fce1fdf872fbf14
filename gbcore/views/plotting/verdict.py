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
>>> "nothing of the thesis' theory to test" in md.data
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
    """Markdown whose plain-text form is its text (so the book's checks compare the verdict itself)."""

    def __repr__(self) -> str:
        return self.data


def _of_form(rep: dict, every: dict, form: str) -> str:
    """"2 of the 3 quantitative" (the reproduced ones of one form, out of that form's predictions); "" if none."""
    n = every[form]
    if not n:
        return ""
    return f"{rep[form]} of the {n} {form}" if n > 1 else f"{'the' if rep[form] else 'not the'} {form} one"


def _reproduced(head: dict) -> str:
    """The predictions' outcomes as a sentence: "8 of its 12 predictions reproduce (2 of the 3 quantitative, 6 of
    the 9 qualitative), 2 differ and 2 cannot be checked, as the thesis' data are lost"."""
    every, rep, lost = head["predictions"], head["clean theory"], head["not checkable"]["total"]
    m, n = every["total"], rep["total"]
    differ = m - n - lost
    forms = ", ".join(x for x in (_of_form(rep, every, "quantitative"), _of_form(rep, every, "qualitative")) if x)
    rest = ([f"{differ} {'differs' if differ == 1 else 'differ'}"] if differ else []) + \
           ([f"{lost} cannot be checked, as the thesis' data are lost"] if lost else [])
    if not n:
        return f"none of its {m} predictions reproduces" + (": " + " and ".join(rest) if rest else "")
    if n == m:
        return "its one prediction reproduces" if m == 1 else f"all {m} of its predictions reproduce"
    text = f"{n} of its {m} predictions {'reproduces' if n == 1 else 'reproduce'}" + (f" ({forms})" if forms else "")
    if len(rest) == 2:
        return f"{text}, {rest[0]} and {rest[1]}"
    return f"{text} and {rest[0]}" if rest else text


def _others(entries) -> str:
    """What a chapter's rows that are not predictions are, counted by kind ("three calculations on the thesis'
    own inputs and two inputs")."""
    from .tables import KIND_PHRASES

    parts = []
    for kind in ("arithmetic", "method", "simulation", "derived", "calibration", "calibrated", "input", "identity"):
        rows = [e for e in entries if e.kind == kind]
        if rows:
            one, several = KIND_PHRASES[kind]
            parts.append(one if len(rows) == 1 else f"{len(rows)} {several}")
    return parts[0] if len(parts) == 1 else ", ".join(parts[:-1]) + " and " + parts[-1]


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
        "**Verdict:** <word> — N of its M predictions reproduce (q of the Q quantitative, …), d differ and …" (the word of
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
        text = f"**Verdict:** {word} — {_reproduced(head)}"
    else:
        text = (f"**Verdict:** nothing of the thesis' theory to test here — "
                + (f"the chapter's one ledger row is {_others(entries)}, which is not evidence" if len(entries) == 1
                   else f"the chapter's ledger rows are {_others(entries)}, none of them evidence"))
    href, label = KEY_FIGURES.get(chapter, ("", ""))
    link = f" — key figure: <a href=\"{html.escape(href)}\">{html.escape(label)}</a>" if href else ""
    return _Verdict(f'<div class="chapter-verdict">\n\n{text}{link}.\n\n</div>')
