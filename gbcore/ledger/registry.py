"""The reproducibility ledger: one row per claim the thesis makes, judged live by each model that can judge it.

Each row pairs a statement of the thesis (a number, a range or a sentence, with
its own words in ``quote``) with the values the book computes **now**, live,
from :mod:`gbcore`.  A row is declared with :func:`claim` in one of the modules
of :mod:`gbcore.ledger.claims`, which hold their rows as tables (``row``,
``declare``); its book value is the return value of the row's function,
called once per model (``fn(model)``).  Nothing here is typed in.

What a row is (``kind``, ``KIND_TEXT``)
---------------------------------------
* ``"prediction"`` — a statement whose truth depends on the thesis' theory or its measurements:
  only these count in the headline, each with its ``form`` (``"quantitative"``: a number with a
  tolerance; ``"qualitative"``: a trend, a sign, an ordering) and, with ``measured=True``, judged
  against a measurement rather than against a number the thesis computed;
* ``"arithmetic"`` — the thesis' own numbers recomputed from its own inputs (a normalisation, a
  worked example, a unit conversion): the same under every model, so it tests the book's reading
  of the thesis, not the theory;
* ``"method"`` — the numerical method checking itself, or checked by the book's own second solver;
* ``"simulation"`` — a conclusion drawn from synthetic data whose noise the book chose: never
  scored as reproduced (``not checkable`` when the thesis' own evidence is lost);
* ``"derived"`` — a number the thesis derives from rows scored elsewhere (a ratio of two of them):
  shown, not scored again;
* ``"calibration"`` — a number the book *fitted* a parameter to (it shows the fit, never agreement);
* ``"calibrated"`` — what a model gives after such a fit (``calibrated_by`` names the fit): shown
  beside the prediction made at the thesis' own inputs, never counted;
* ``"input"`` — a number the thesis chose or read, which the book only uses or restates;
* ``"identity"`` — a check of the book's own code against an independent computation
  (ROSS, eigenvalues, exact identities): no thesis value, the gap is shown.

Who judges it (``verdicts``)
----------------------------
Every row is judged by the clean theory (``"reference"``) and, except an identity, by
the reconstruction of what the thesis' own program computed (``"thesis program"``,
:mod:`gbcore.thesis.program`).  The printout fit (``"printout fit"``, the
reconstruction with its squeeze factor κ fitted to the ERROR column of Fig. 3.3.1)
is a calibration: it judges only rows it was not fitted to.  A verdict of a model
on a row that is part of the evidence the model was built on carries
``sample="in"``: it is shown, but it is not a test.

Each verdict is *declared* (``expect``) with a note, and computed live from the
tolerance; the test suite checks that the two coincide, so a change in gbcore
that moves a number across its tolerance fails the tests in both directions.
The reference verdict is also the row's top-level ``book``, ``status`` and ``note``
(the keys of the first edition, which scripts read).

How a book value is compared with the thesis is the rule set of :mod:`gbcore.ledger.values`, and how a row is
judged now, every judge's value and status, is :func:`gbcore.ledger.judging.evaluate`.

Examples
--------
>>> from gbcore.ledger.registry import declared, entry
>>> [c.id for c in declared("design")][:3]
['design.load', 'design.Q', 'design.mass_ratio']
>>> # Λs of the rig: the thesis' 0.82 against 0.78
>>> entry("rig.feeding_parameter").status
'differs'
"""
from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any, Callable

from ..model.film_models import LEDGER_JUDGES
from .values import _jsonable, figures_in

#: chapters in book order, with the modules that declare their claims
CHAPTERS: dict[str, str] = {
    "design": "Design bearing and support groups (sections 3.4, 4.1)",
    "film": "Chapter 3, part 1: the gas film of a hybrid bearing (sections 3.3-3.4)",
    "reynolds": "Chapter 2: the linearized ph solution against the full Reynolds equation",
    "stability": "Chapter 3, part 2: stability of translatory whirl (section 3.4, chapters 6.1 and 7)",
    "orings": "Chapter 5 and section 4.1: the O-rings",
    "rig": "Chapters 4-6: the test rig, theory against experiment",
    "ausman": "Appendix II: the 1969 paper (self-acting bearing)",
    "verify": "Verification apart from the thesis: ROSS, eigenvalues and identities",
}
#: the first edition's chapter names that still select rows (``ledger("ross")``)
_CHAPTER_ALIASES = {"ross": ("verify", "ross.")}

#: what a row is, and what it tests, in one sentence each (the ledger page shows these)
KIND_TEXT: dict[str, str] = {
    "prediction": "a statement whose truth depends on the thesis' theory or its measurements; only these are "
                  "evidence, and only these enter the headline",
    "arithmetic": "the thesis' own numbers recomputed from its own inputs; the same under every model, it checks "
                  "the book's reading of the thesis, not the theory",
    "method": "the numerical method checking itself, or checked by the book's own second solver",
    "simulation": "a conclusion drawn from synthetic data whose noise the book chose; never scored as reproduced",
    "derived": "a number the thesis derives from rows scored elsewhere; shown, not scored again",
    "calibration": "a number the book fitted a parameter to; it shows the fit, never agreement",
    "calibrated": "what a model gives after a parameter was fitted to other data; shown beside the prediction "
                  "made at the thesis' own inputs, never counted",
    "input": "a number the thesis chose or read, which the book only uses or restates",
    "identity": "a check of the book's own code against an independent computation; no thesis value",
}
KINDS = tuple(KIND_TEXT)
#: a prediction's form
FORMS = ("quantitative", "qualitative")
#: a verdict's status
STATUSES = ("agrees", "differs", "not checkable")
#: the models that judge rows (the ledger's judges), in the order the book shows them; their names have one home,
#: :data:`gbcore.model.film_models.LEDGER_JUDGES`, so that a film model's error can name them too
JUDGES: dict[str, str] = {
    "reference": "the clean theory (Lund's linearized ph film as the book rebuilds it)",
    "thesis program": "the thesis' program reconstructed: choked flow without √k and film coefficients taken "
                      "at ε₀ → 0 (Appendix II: the gyroscopic sign the paper's results need); no fitted "
                      "continuous parameter",
    "printout fit": "the reconstruction with the squeeze factor κ fitted to the ERROR column of Fig. 3.3.1 "
                    "(a calibration: it judges only rows it was not fitted to)",
    "full film": "the full Reynolds equation's film, with no linearization in ε₀ (the book's own solver, "
                 "48 × 12 grid, Richardson-extrapolated), searched by its own characteristic function at the "
                 "thesis' own inputs; it judges the thresholds it can compute",
}
assert tuple(JUDGES) == LEDGER_JUDGES, "the ledger's judges and their names in gbcore.model.film_models differ"
#: the parameters each judge fitted to the thesis' data (an empty list: none; the model is judged at the
#: thesis' own inputs)
JUDGE_FITTED: dict[str, tuple] = {
    "reference": (),
    "thesis program": (),
    "printout fit": ("κ, the squeeze factor, fitted to the ERROR column of Fig. 3.3.1",),
    "full film": (),
}
#: how a thesis value came through the OCR
OCR_STATES = ("as printed", "reconstructed", "lost")

_TOL_KINDS = ("relative", "absolute")


@dataclass(frozen=True)
class Judge:
    """A model's declared verdict on a claim.

    Attributes
    ----------
    expect : {"agrees", "differs", "not checkable"}
        What the book states this model gives.
    note : str
        One line: what the verdict shows, and for a gap its explanation.
    sample : {"out", "in"}
        "in" when the claim is part of the evidence the model was built on (not a test).
    same_as : str or None
        The model whose value this one shares (the model's hypotheses do not enter the number).

    Examples
    --------
    A verdict declared by hand, and the one a claim module declares for the reconstructed program on the
    hydrostatic stiffness it was built on:

    >>> j = Judge("differs", "the clean film is stiffer")
    >>> j.expect, j.sample, j.same_as
    ('differs', 'out', None)
    >>> c = next(c for c in declared("film") if c.id == "film.hydrostatic_stiffness_ps5")
    >>> c.judges["thesis program"].expect, c.judges["thesis program"].sample
    ('agrees', 'in')
    """

    expect: str
    note: str
    sample: str = "out"
    same_as: str | None = None


#: the note of a verdict that shares the reference's value
SAME_NOTE = "the same number as the clean theory: the reconstructed program's hypotheses do not enter it"


def same(note: str = SAME_NOTE) -> str:
    """Marker for ``models={...}``: this model shares the reference's value and verdict.

    Examples
    --------
    >>> same("the film does not enter this number")
    'same:the film does not enter this number'
    >>> # the program's verdict on Q, declared with same(): it takes the reference's value
    >>> declared("design")[1].judges["thesis program"].same_as
    'reference'
    """
    return "same:" + note


@dataclass(frozen=True)
class Claim:
    """A declared ledger row, before its book values are computed.

    Examples
    --------
    The design bearing's rotor mass group Q, as declared, and its book value computed for one model:

    >>> c = declared("design")[1]
    >>> c.id, c.thesis, c.kind, c.expect, c.figures
    ('design.Q', 524.9, 'arithmetic', 'agrees', ('3.3.1',))
    >>> round(c.compute("reference"), 1)
    525.4
    """

    id: str
    chapter: str
    source: str
    thesis: Any
    unit: str
    tolerance: float | None
    tolerance_kind: str
    why: str
    kind: str
    quote: str
    judges: dict = field(compare=False)
    compute: Callable[[str], Any] = field(compare=False, repr=False)
    ocr: str = "as printed"
    ocr_note: str = ""
    datum: str = ""
    figures: tuple = ()
    within: bool = False
    fitted: Callable[[str], dict] | None = field(default=None, compare=False, repr=False)
    form: str | None = None
    measured: bool = False
    calibrated_by: str = ""

    @property
    def expect(self) -> str:
        """The reference model's declared status."""
        return self.judges["reference"].expect

    @property
    def note(self) -> str:
        """The reference model's note."""
        return self.judges["reference"].note


@dataclass(frozen=True)
class Ruling:
    """One model's live verdict on a claim.

    Examples
    --------
    >>> r = Ruling("reference", 525.375, "agrees", "agrees", "Q recomputed from the groups")
    >>> d = r.as_dict(0.005)
    >>> d["book"], d["status"], d["tolerance"], d["sample"]
    (525.375, 'agrees', 0.005, 'out')
    >>> entry("design.Q").verdicts["thesis program"].status
    'agrees'
    """

    model: str
    book: Any
    status: str
    expect: str
    note: str
    sample: str = "out"
    fitted: dict | None = None

    def as_dict(self, tolerance) -> dict:
        out = {"book": _jsonable(self.book), "status": self.status, "tolerance": tolerance,
               "note": self.note, "sample": self.sample, "expected_status": self.expect}
        if self.fitted is not None:
            out["fitted"] = _jsonable(self.fitted)
        return out


@dataclass(frozen=True)
class Entry:
    """A ledger row with its live verdicts; the top-level book, status and note are the reference's.

    Examples
    --------
    >>> e = entry("design.Q")
    >>> e.thesis, round(e.book, 1), e.status, e.verdict("thesis program").status, e.verdict("full film")
    (524.9, 525.4, 'agrees', 'agrees', None)
    >>> d = e.as_dict(models=["reference"])
    >>> d["id"], list(d["verdicts"])
    ('design.Q', ['reference'])
    """

    id: str
    chapter: str
    source: str
    thesis: Any
    book: Any
    unit: str
    tolerance: float | None
    tolerance_kind: str
    why: str
    status: str
    expect: str
    note: str
    kind: str = "prediction"
    quote: str = ""
    ocr: str = "as printed"
    ocr_note: str = ""
    datum: str = ""
    figures: tuple = ()
    verdicts: dict = field(default_factory=dict)
    form: str | None = None
    measured: bool = False
    calibrated_by: str = ""

    def verdict(self, model: str) -> Ruling | None:
        """This row's verdict by ``model`` (None if the model does not judge it)."""
        return self.verdicts.get(model)

    def as_dict(self, models=None) -> dict:
        """JSON-ready form with the keys of ``python -m gbcore ledger --json``.

        ``models`` restricts ``verdicts`` to those models (the top level stays the reference's).
        """
        v = {m: self.verdicts[m].as_dict(self.tolerance) for m in JUDGES
             if m in self.verdicts and (models is None or m in models)}
        return {
            "id": self.id, "chapter": self.chapter, "kind": self.kind, "source": self.source,
            "quote": self.quote, "thesis": _jsonable(self.thesis), "unit": self.unit, "ocr": self.ocr,
            "ocr_note": self.ocr_note, "book": _jsonable(self.book), "tolerance": self.tolerance,
            "tolerance_kind": self.tolerance_kind, "tolerance_why": self.why, "status": self.status,
            "expected_status": self.expect, "note": self.note, "datum": self.datum,
            "figures": list(self.figures), "form": self.form, "measured": self.measured,
            "calibrated_by": self.calibrated_by or None, "verdicts": v,
        }


_REGISTRY: dict[str, Claim] = {}
#: ids of the first edition that now live in another row (``entry(old)`` still finds it)
ALIASES: dict[str, str] = {}


def _judge(model: str, spec, ref: Judge) -> Judge:
    if isinstance(spec, Judge):
        return spec
    if isinstance(spec, str) and spec.startswith("same:"):
        return Judge(ref.expect, spec[5:], ref.sample, "reference")
    if isinstance(spec, tuple) and 2 <= len(spec) <= 3:
        return Judge(*spec)
    raise ValueError(f"the verdict of model {model!r} must be a Judge, (expect, note[, sample]) or same(); "
                     f"got {spec!r}")


def claim(id: str, *, chapter: str, kind: str, source: str, thesis: Any, quote: str = "", unit: str = "",
          tolerance: float | None = None, tolerance_kind: str = "relative",
          why: str = "", expect: str = "agrees", note: str = "", models: dict | None = None,
          ocr: str = "as printed", ocr_note: str = "", datum: str = "", figures=None,
          replaces: tuple = (), within: bool = False, sample: str | None = None,
          fitted: Callable[[str], dict] | None = None, form: str | None = None, measured: bool = False,
          calibrated_by: str = "") -> Callable:
    """Declare a ledger row; the decorated function ``fn(model)`` computes the book value for a model.

    Parameters
    ----------
    id : str
        Unique, stable identifier ``<chapter>.<name>`` (e.g. ``"design.Q"``).
    chapter : str
        A key of :data:`CHAPTERS`.
    source : str
        Where the thesis states it, e.g. ``"section 3.4"`` or ``"Fig. 3.3.1"``.
    thesis : float, [low, high], list, str or None
        The thesis' value as printed (a range where it gives one, a column, a short sentence for a
        qualitative claim; None for an identity).
    quote : str
        The thesis' own words (a short quote).
    unit : str
        Unit of the value ("" for dimensionless).
    kind : str
        Required: what the row is, one of ``KINDS`` (only predictions count in the headline).
    tolerance : float or None
        Allowed gap (None for qualitative claims).
    tolerance_kind : {"relative", "absolute"}
    why : str
        Why this tolerance, and the reading of the thesis' words.
    expect, note : str
        The reference model's declared status and note.
    models : dict, optional
        The other models' verdicts: model -> :class:`Judge`, ``(expect, note[, sample])`` or
        :func:`same`.  By default the reconstructed program shares the reference's value
        (``same()``), except for an identity, which only the reference judges.
    ocr : {"as printed", "reconstructed", "lost"}
        How the thesis value came through the OCR; ``ocr_note`` says how it was read.
    datum : str
        The thesis datum the row scores (default: its id); a datum is scored once.
    figures : tuple, optional
        The thesis figures the row concerns (default: those its source names).
    replaces : tuple of str
        Ids of the first edition that this row now carries.
    within : bool
        For a ``[low, high]`` thesis range and a ``[min, max]`` book value: the statement is
        that the values lie in the range, so both ends must lie inside it (not match its ends).
    sample : {"out", "in"}, optional
        The reference verdict's sample; by default "in" for a calibration (the parameter was
        fitted on this row), else "out".
    fitted : callable, optional
        For a calibration: ``fitted(model)`` returns the fitted parameters by name (shown with
        each verdict as ``fitted``).
    form : {"quantitative", "qualitative"}, optional
        A prediction's form; by default qualitative for a sentence (``thesis`` a str), else
        quantitative.  Only predictions have one.
    measured : bool
        A prediction judged against the thesis' measurement (not against a number it computed):
        the same book value may then also be scored against the thesis' computed value.
    calibrated_by : str
        For a ``"calibrated"`` row: the id of the calibration row whose fitted parameter it uses.

    Examples
    --------
    Declare a row (here an input of the design chapter), read it back, and remove it again:

    >>> @claim("design.example_half", chapter="design", kind="input", source="section 3.4", thesis=0.5,
    ...        tolerance=0.01, tolerance_kind="absolute", note="one half")
    ... def _half(model):
    ...     return 1.0 / 2.0
    >>> c = _REGISTRY["design.example_half"]
    >>> c.thesis, c.compute("reference"), list(c.judges)
    (0.5, 0.5, ['reference', 'thesis program'])
    >>> del _REGISTRY["design.example_half"]

    A declaration that breaks a rule is refused:

    >>> claim("design.example_bad", chapter="design", kind="input", source="section 3.4", thesis=0.5)
    Traceback (most recent call last):
        ...
    ValueError: claim 'design.example_bad': a numeric thesis value (or an identity's gap) needs a tolerance
    """
    if chapter not in CHAPTERS:
        raise ValueError(f"chapter must be one of {list(CHAPTERS)}; got {chapter!r}")
    if kind not in KINDS:
        raise ValueError(f"kind must be one of {KINDS}; got {kind!r}")
    if expect not in STATUSES:
        raise ValueError(f"expect must be one of {STATUSES}; got {expect!r}")
    if tolerance_kind not in _TOL_KINDS:
        raise ValueError(f"tolerance_kind must be 'relative' or 'absolute'; got {tolerance_kind!r}")
    if ocr not in OCR_STATES:
        raise ValueError(f"ocr must be one of {OCR_STATES}; got {ocr!r}")
    if not isinstance(thesis, str) and tolerance is None:
        raise ValueError(f"claim {id!r}: a numeric thesis value (or an identity's gap) needs a tolerance")
    if kind == "identity" and thesis is not None:
        raise ValueError(f"claim {id!r}: an identity has no thesis value (thesis=None); it shows the gap")
    if kind != "identity" and thesis is None:
        raise ValueError(f"claim {id!r}: only an identity has no thesis value")
    if not id.startswith(chapter + ".") and not (chapter == "verify" and "." in id):
        raise ValueError(f"claim {id!r}: ids are '<chapter>.<name>' (chapter {chapter!r})")
    if kind == "prediction":
        form = form or ("qualitative" if isinstance(thesis, str) else "quantitative")
        if form not in FORMS:
            raise ValueError(f"claim {id!r}: form must be one of {FORMS}; got {form!r}")
        if form == "quantitative" and isinstance(thesis, str):
            raise ValueError(f"claim {id!r}: a quantitative prediction needs a number with a tolerance, not a sentence")
    elif form is not None or measured:
        raise ValueError(f"claim {id!r}: only a prediction has a form and may be measured (kind {kind!r})")
    if (kind == "calibrated") != bool(calibrated_by):
        raise ValueError(f"claim {id!r}: a 'calibrated' row, and only one, names its calibration (calibrated_by)")
    if kind == "simulation":
        specs = [expect] + [j.expect if isinstance(j, Judge) else (j[0] if isinstance(j, tuple) else expect)
                            for j in (models or {}).values()]
        if any(e == "agrees" for e in specs):
            raise ValueError(f"claim {id!r}: a simulation is never scored as reproduced (expect 'not checkable')")
    ref = Judge(expect, note, sample or ("in" if kind == "calibration" else "out"))
    if models is None:
        models = {} if kind == "identity" else {"thesis program": same()}
    judges = {"reference": ref}
    for m, spec in models.items():
        if m not in JUDGES or m == "reference":
            raise ValueError(f"claim {id!r}: models must be among {list(JUDGES)[1:]}; got {m!r}")
        j = _judge(m, spec, ref)
        if j.expect not in STATUSES or j.sample not in ("in", "out"):
            raise ValueError(f"claim {id!r}, model {m!r}: expect in {STATUSES}, sample 'in' or 'out'")
        judges[m] = j
    if kind != "identity" and "thesis program" not in judges:
        raise ValueError(f"claim {id!r}: every thesis claim carries a verdict of the reconstructed program")
    figs = figures_in(source) if figures is None else tuple(figures)

    def register(fn: Callable[[str], Any]) -> Callable[[str], Any]:
        if id in _REGISTRY:
            raise ValueError(f"duplicate ledger id {id!r}")
        _REGISTRY[id] = Claim(id, chapter, source, thesis, unit, tolerance, tolerance_kind, why, kind,
                              quote, judges, fn, ocr, ocr_note, datum or id, figs, within, fitted, form,
                              measured, calibrated_by)
        for old in replaces:
            ALIASES[old] = id
        return fn

    return register


@dataclass(frozen=True)
class Row:
    """One claim of a table of claims: its id, the function of its book value, and its own keywords of :func:`claim`.

    A claim module declares the claims that share a shape as a tuple of rows and registers them with
    :func:`declare`, which gives each row the keywords the table shares; a row's own keywords win.

    Examples
    --------
    >>> def half(model):
    ...     return 0.5
    >>> r = Row("design.example_half", half, {"thesis": 0.5, "note": "one half"})
    >>> r.id, r.compute("reference"), r.keywords["thesis"]
    ('design.example_half', 0.5, 0.5)
    """

    id: str
    compute: Callable[[str], Any] = field(repr=False)
    keywords: dict = field(default_factory=dict)


def row(id: str, compute: Callable[[str], Any], **keywords) -> Row:
    """A :class:`Row`: ``row(id, fn, thesis=..., note=...)`` reads as the :func:`claim` it declares.

    Examples
    --------
    >>> def half(model):
    ...     return 0.5
    >>> r = row("design.example_half", half, thesis=0.5, note="one half")
    >>> r.keywords, r == Row("design.example_half", half, {"thesis": 0.5, "note": "one half"})
    ({'thesis': 0.5, 'note': 'one half'}, True)
    """
    return Row(id, compute, keywords)


def declare(rows, **shared) -> None:
    """Register a table of claims, in its order: :func:`claim` ``(row.id, **shared, **row.keywords)(row.compute)``.

    Examples
    --------
    >>> declare((row("design.example_a", lambda model: 1.0, thesis=1.0), row("design.example_b", lambda model: 2.0,
    ...          thesis=2.0, note="its own note")), chapter="design", kind="input", source="section 3.4",
    ...         tolerance=0.0, tolerance_kind="absolute", note="the shared note")
    >>> [(_REGISTRY[i].thesis, _REGISTRY[i].note) for i in ("design.example_a", "design.example_b")]
    [(1.0, 'the shared note'), (2.0, 'its own note')]
    >>> for i in ("design.example_a", "design.example_b"):
    ...     del _REGISTRY[i]
    """
    for r in rows:
        claim(r.id, **{**shared, **r.keywords})(r.compute)


def _load_claims() -> None:
    """Import :mod:`gbcore.ledger.claims`, which lists every claim module, so that their claims register."""
    from .claims import MODULES  # noqa: F401  (importing the package registers every claim)


def declared(chapter: str | None = None) -> list[Claim]:
    """All declared claims (optionally of one chapter), in book order: by chapter, then as declared.

    Examples
    --------
    >>> [c.id for c in declared("design")][:2], declared()[0].chapter
    (['design.load', 'design.Q'], 'design')
    >>> # a chapter name of the first edition still selects its rows
    >>> declared("ross")[0].id
    'ross.ps2_kp3_cp1_rotor_onset'
    """
    _load_claims()
    order = {k: i for i, k in enumerate(CHAPTERS)}
    claims = sorted(_REGISTRY.values(), key=lambda c: order[c.chapter])
    if chapter in _CHAPTER_ALIASES:
        chap, prefix = _CHAPTER_ALIASES[chapter]
        return [c for c in claims if c.chapter == chap and c.id.startswith(prefix)]
    return [c for c in claims if chapter is None or c.chapter == chapter]


def known_ids() -> list[str]:
    """Every declared id, sorted.

    Examples
    --------
    >>> ids = known_ids()
    >>> ids == sorted(ids), "design.Q" in ids, len(ids) == len(declared())
    (True, True, True)
    """
    _load_claims()
    return sorted(_REGISTRY)


def id_pattern() -> str:
    """How ledger ids look, for error messages.

    Examples
    --------
    >>> import textwrap
    >>> print(textwrap.fill(id_pattern(), 80))
    ids are '<chapter>.<name>' with chapter one of design, film, reynolds,
    stability, orings, rig, ausman, verify (e.g. design.Q; `python -m gbcore ledger
    --json` lists them)
    """
    return ("ids are '<chapter>.<name>' with chapter one of " + ", ".join(CHAPTERS)
            + " (e.g. design.Q; `python -m gbcore ledger --json` lists them)")


def entry(id: str) -> Entry:
    """Compute one ledger entry by id (an id of the first edition finds the row that now carries it).

    Examples
    --------
    >>> entry("design.Q").status
    'agrees'
    >>> # an id of the first edition: the row that now carries it
    >>> entry("design.c_over_k_ps5").id
    'design.c_over_k'
    >>> entry("Q")                                              # doctest: +ELLIPSIS
    Traceback (most recent call last):
        ...
    ValueError: no ledger entry 'Q': ids are '<chapter>.<name>' with chapter one of design, film, ...
    """
    _load_claims()
    if not isinstance(id, str) or not id.strip():
        raise ValueError(f"a ledger id must be given; got {id!r}: {id_pattern()}")
    key = ALIASES.get(id, id)
    if key not in _REGISTRY:
        raise ValueError(f"no ledger entry {id!r}: {id_pattern()}")
    from .judging import evaluate

    return evaluate(_REGISTRY[key])
