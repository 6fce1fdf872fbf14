"""Where each thesis figure is drawn in the book, and what the ledger says about it.

:data:`FIGURE_PAGES` maps every figure of the thesis (Appendix II's as ``"II-4"``) to the
book page that redraws it and the section there; :func:`figure_index` joins it with the
ledger's rows (each row names the figures its source cites, :attr:`gbcore.ledger.Entry.figures`).

Examples
--------
>>> from gbcore.ledger.figures import figure_label
>>> figure_label("3.4.8"), figure_label("II-4")
('Fig. 3.4.8', 'App. II Fig. 4')
"""
from __future__ import annotations

from .registry import JUDGES, Entry

#: thesis figure -> (book page, section of that page); the measured figures whose points the OCR lost say so
FIGURE_PAGES: dict[str, tuple[str, str]] = {
    "3.3.1": ("notebooks/ch3b_stability", "Fig. 3.3.1: the sample printout"),
    "3.3.2": ("notebooks/ch3a_gas_film", "Fig. 3.3.2: load against compressibility number"),
    "3.3.3": ("notebooks/ch3b_stability", "Fig. 3.3.3: the check against Lund"),
    "3.4.1": ("notebooks/ch3a_gas_film", "Fig. 3.4.1: the steady journal-centre locus"),
    "3.4.2": ("notebooks/ch3a_gas_film", "Figs 3.4.2-3.4.4: synchronous coefficients"),
    "3.4.3": ("notebooks/ch3a_gas_film", "Figs 3.4.2-3.4.4: synchronous coefficients"),
    "3.4.4": ("notebooks/ch3a_gas_film", "Figs 3.4.2-3.4.4: synchronous coefficients"),
    "3.4.5": ("notebooks/ch3a_gas_film", "Fig. 3.4.5: frequency dependence"),
    "3.4.6": ("notebooks/ch3b_stability", "Figs 3.4.6-3.4.9: stability maps"),
    "3.4.7": ("notebooks/ch3b_stability", "Figs 3.4.6-3.4.9: stability maps"),
    "3.4.8": ("notebooks/ch3b_stability", "Figs 3.4.6-3.4.9: stability maps"),
    "3.4.9": ("notebooks/ch3b_stability", "Figs 3.4.6-3.4.9: stability maps"),
    "3.4.10": ("notebooks/ch3b_stability", "Fig. 3.4.10: the effect of bearing mass"),
    "3.4.11": ("notebooks/ch3b_stability", "Figs 3.4.11-3.4.14: threshold frequency ratios"),
    "3.4.12": ("notebooks/ch3b_stability", "Figs 3.4.11-3.4.14: threshold frequency ratios"),
    "3.4.13": ("notebooks/ch3b_stability", "Figs 3.4.11-3.4.14: threshold frequency ratios"),
    "3.4.14": ("notebooks/ch3b_stability", "Figs 3.4.11-3.4.14: threshold frequency ratios"),
    "3.4.15": ("notebooks/ch3b_stability", "Figs 3.4.15-3.4.16: rigid-body synchronous whirl speeds"),
    "3.4.16": ("notebooks/ch3b_stability", "Figs 3.4.15-3.4.16: rigid-body synchronous whirl speeds"),
    "5.1.2": ("notebooks/ch5_orings", "A family of resonance curves (cf. Fig. 5.1.2)"),
    "5.1.3": ("notebooks/ch5_orings", "The frequency trend (cf. Fig. 5.1.3)"),
    "5.3.1": ("notebooks/ch6_rig", "hydrostatic film stiffness (the measured points are not in the OCR)"),
    "5.4.1": ("notebooks/ch6_rig", "synchronous whirl (the measured points are not in the OCR)"),
    "6.2.1": ("notebooks/ch6_rig", "hydrostatic film stiffness against supply pressure"),
    "6.3.1": ("notebooks/ch6_rig", "Fig. 6.3.1: threshold speed against supply pressure"),
    "II-3": ("notebooks/appendix2_ausman", "Fig. 3: the steady locus of the journal centre"),
    "II-4": ("notebooks/appendix2_ausman", "Fig. 4: typical conical stability curves, two zones"),
    "II-5": ("notebooks/appendix2_ausman", "Fig. 5: the critical roots in the Argand plane"),
    "II-6": ("notebooks/appendix2_ausman", "Fig. 6: the general conical map over stiffness and damping"),
    "II-7": ("notebooks/appendix2_ausman", "Fig. 7: the inertia ratio"),
    "II-8": ("notebooks/appendix2_ausman", "Fig. 8: gyroscopic terms, and a sign to check"),
    "II-9": ("notebooks/appendix2_ausman", "Figs 9 and 10: translatory (cylindrical) whirl"),
    "II-10": ("notebooks/appendix2_ausman", "Figs 9 and 10: translatory (cylindrical) whirl"),
    "II-11": ("notebooks/appendix2_ausman", "Fig. 11: Marsh's experiments"),
}


def figure_label(fig: str) -> str:
    """How the book names a thesis figure ("Fig. 3.3.1", "App. II Fig. 4").

    Examples
    --------
    >>> figure_label("3.3.1"), figure_label("II-4")
    ('Fig. 3.3.1', 'App. II Fig. 4')
    """
    return f"App. II Fig. {fig[3:]}" if fig.startswith("II-") else f"Fig. {fig}"


def figure_index(entries: list[Entry]) -> list[dict]:
    """One row per thesis figure: its book page and section, the ledger rows citing it and their verdicts.

    ``verdicts[model]`` counts, over the *predictions* citing the figure, the out-of-sample
    ``agrees``/``differs``/``not checkable`` and the ``evidence`` rows; ``other`` lists the
    calibrations and inputs that cite it.

    Examples
    --------
    One prediction citing Fig. 3.3.2, built by hand (:func:`gbcore.ledger.compute.ledger` gives the real rows),
    judged by the clean theory only:

    >>> from gbcore.ledger.registry import Ruling
    >>> e = Entry(id="film.below_lund", chapter="film", source="section 3.3, Fig. 3.3.2", thesis=0.1, book=0.0,
    ...           unit="", tolerance=0.03, tolerance_kind="absolute", why="", status="differs", expect="differs",
    ...           note="", figures=("3.3.2",), verdicts={"reference": Ruling("reference", 0.0, "differs", "differs", "")})
    >>> fig = next(f for f in figure_index([e]) if f["figure"] == "3.3.2")
    >>> fig["label"], fig["doc"], fig["predictions"]
    ('Fig. 3.3.2', 'notebooks/ch3a_gas_film', ['film.below_lund'])
    >>> fig["verdicts"]["reference"], fig["verdicts"]["thesis program"]["judged"]
    ({'agrees': 0, 'differs': 1, 'not checkable': 0, 'evidence': 0, 'judged': 1}, 0)
    """
    out = []
    for fig, (doc, section) in FIGURE_PAGES.items():
        rows = [e for e in entries if fig in e.figures]
        preds = [e for e in rows if e.kind == "prediction"]
        counts = {}
        for m in JUDGES:
            c = {"agrees": 0, "differs": 0, "not checkable": 0, "evidence": 0, "judged": 0}
            for e in preds:
                v = e.verdicts.get(m)
                if v is None:
                    continue
                c["judged"] += 1
                c["evidence" if v.sample == "in" else v.status] += 1
            counts[m] = c
        out.append({"figure": fig, "label": figure_label(fig), "doc": doc, "section": section,
                    "predictions": [e.id for e in preds], "other": [e.id for e in rows if e.kind != "prediction"],
                    "verdicts": counts})
    return out
