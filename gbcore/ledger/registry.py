"""The reproducibility ledger: one row per claim the thesis makes, judged live by each model that can judge it.

Each row pairs a statement of the thesis (a number, a range or a sentence, with
its own words in ``quote``) with the values the book computes **now**, live,
from :mod:`gbcore`.  A row is declared with :func:`claim` in one of the modules
of :mod:`gbcore.ledger.claims`; its book value is the return value of the
decorated function, called once per model (``fn(model)``).  Nothing here is
typed in.

What a row is (``kind``)
------------------------
* ``"prediction"`` — a statement the book can test: only these count in a headline;
* ``"calibration"`` — a number the book *fitted* a parameter to (it shows the fit, never agreement);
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

Comparison rules
----------------
* number against number: ``|book - thesis| <= tol`` (absolute) or ``<= tol * |thesis|`` (relative);
* ``[low, high]`` thesis range against a number: ``low - t <= book <= high + t``
  (relative tolerances scale with the range's ends); range against range: each end as a number,
  or, for a statement that values lie in a range (``within=True``), both ends inside it;
* a column (a list of more than two values) against a column of the same length: every
  element as a number;
* an identity (thesis ``None``): the gap ``0 <= book <= tol``;
* a qualitative claim (a string): the function returns ``(text, holds)``; ``holds`` True
  agrees, False differs, None means the data to check it did not survive ("not checkable").

Book values are computed once per version of gbcore's source through the disk cache
of :mod:`gbcore.theory.cache`; a failed computation is reported, never cached.
"""
from __future__ import annotations

import math
import os
import re
from dataclasses import dataclass, field
from typing import Any, Callable

from ..theory.cache import cache_dir, disk_cached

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

#: what a row is
KINDS = ("prediction", "calibration", "input", "identity")
#: a verdict's status
STATUSES = ("agrees", "differs", "not checkable")
#: the models that judge rows, in the order the book shows them
MODELS: dict[str, str] = {
    "reference": "the clean theory (Lund's linearized ph film as the book rebuilds it)",
    "thesis program": "the thesis' program reconstructed: choked flow without √k and film coefficients taken "
                      "at ε₀ → 0 (Appendix II: the gyroscopic sign the paper's results need); no fitted "
                      "continuous parameter",
    "printout fit": "the reconstruction with the squeeze factor κ fitted to the ERROR column of Fig. 3.3.1 "
                    "(a calibration: it judges only rows it was not fitted to)",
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
    """

    expect: str
    note: str
    sample: str = "out"
    same_as: str | None = None


#: the note of a verdict that shares the reference's value
SAME_NOTE = "the same number as the clean theory: the reconstructed program's hypotheses do not enter it"


def same(note: str = SAME_NOTE) -> str:
    """Marker for ``models={...}``: this model shares the reference's value and verdict."""
    return "same:" + note


@dataclass(frozen=True)
class Claim:
    """A declared ledger row, before its book values are computed."""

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

    @property
    def expect(self) -> str:
        """The reference model's declared status."""
        return self.judges["reference"].expect

    @property
    def note(self) -> str:
        """The reference model's note."""
        return self.judges["reference"].note


@dataclass(frozen=True)
class Verdict:
    """One model's live verdict on a claim."""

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
    """A ledger row with its live verdicts; the top-level book, status and note are the reference's."""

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

    def verdict(self, model: str) -> Verdict | None:
        """This row's verdict by ``model`` (None if the model does not judge it)."""
        return self.verdicts.get(model)

    def as_dict(self, models=None) -> dict:
        """JSON-ready form with the keys of ``python -m gbcore ledger --json``.

        ``models`` restricts ``verdicts`` to those models (the top level stays the reference's).
        """
        v = {m: self.verdicts[m].as_dict(self.tolerance) for m in MODELS
             if m in self.verdicts and (models is None or m in models)}
        return {
            "id": self.id, "chapter": self.chapter, "kind": self.kind, "source": self.source,
            "quote": self.quote, "thesis": _jsonable(self.thesis), "unit": self.unit, "ocr": self.ocr,
            "ocr_note": self.ocr_note, "book": _jsonable(self.book), "tolerance": self.tolerance,
            "tolerance_kind": self.tolerance_kind, "tolerance_why": self.why, "status": self.status,
            "expected_status": self.expect, "note": self.note, "datum": self.datum,
            "figures": list(self.figures), "verdicts": v,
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


_FIG = re.compile(r"(?:(II),? )?Figs?\.? ?((?:\d+\.)*\d+)(?:\s*(?:-|–|to|and)\s*((?:\d+\.)*\d+))?")


def figures_in(source: str) -> tuple:
    """The thesis figures a source string names ("Fig. 3.3.1", "Figs 3.4.7-3.4.9"; Appendix II's as "II-4")."""
    appendix = "Appendix II" in source
    out = []
    for m in _FIG.finditer(source):
        a, b = m.group(2), m.group(3)
        pre = "II-" if (appendix or m.group(1)) and "." not in a else ""
        if b is None:
            out.append(pre + a)
            continue
        ha, hb = a.rsplit(".", 1) if "." in a else ("", a), b.rsplit(".", 1) if "." in b else ("", b)
        stem = ha[0] + "." if ha[0] else ""
        for n in range(int(ha[1]), int(hb[1]) + 1):
            out.append(pre + stem + str(n))
    seen = []
    for f in out:
        if f not in seen:
            seen.append(f)
    return tuple(seen)


def claim(id: str, *, chapter: str, kind: str, source: str, thesis: Any, quote: str = "", unit: str = "",
          tolerance: float | None = None, tolerance_kind: str = "relative",
          why: str = "", expect: str = "agrees", note: str = "", models: dict | None = None,
          ocr: str = "as printed", ocr_note: str = "", datum: str = "", figures=None,
          replaces: tuple = (), within: bool = False, sample: str | None = None,
          fitted: Callable[[str], dict] | None = None) -> Callable:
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
    kind : {"prediction", "calibration", "input", "identity"}
        Required: what the row is (only predictions count in a headline).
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
    ref = Judge(expect, note, sample or ("in" if kind == "calibration" else "out"))
    if models is None:
        models = {} if kind == "identity" else {"thesis program": same()}
    judges = {"reference": ref}
    for m, spec in models.items():
        if m not in MODELS or m == "reference":
            raise ValueError(f"claim {id!r}: models must be among {list(MODELS)[1:]}; got {m!r}")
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
                              quote, judges, fn, ocr, ocr_note, datum or id, figs, within, fitted)
        for old in replaces:
            ALIASES[old] = id
        return fn

    return register


def _load_claims() -> None:
    """Import :mod:`gbcore.ledger.claims`, which lists every claim module, so that their claims register."""
    from .claims import MODULES  # noqa: F401  (importing the package registers every claim)


def _within(book: float, thesis: float, tol: float, kind: str) -> bool:
    allowed = tol * abs(thesis) if kind == "relative" else tol
    return abs(float(book) - float(thesis)) <= allowed * (1.0 + 1e-12)


def compare(thesis: Any, book: Any, tolerance: float | None, kind: str, within: bool = False):
    """Whether ``book`` agrees with ``thesis`` under the rules of this module (None: not checkable)."""
    if isinstance(thesis, str):
        if not (isinstance(book, tuple) and len(book) == 2):
            raise TypeError("a qualitative claim's function must return (text, holds)")
        return None if book[1] is None else bool(book[1])
    if isinstance(book, (list, tuple)) and not isinstance(thesis, (list, tuple)):
        raise TypeError("a numeric claim's function must return a number")
    values = book if isinstance(book, (list, tuple)) else [book]
    if any(v is None or not math.isfinite(float(v)) for v in values):
        return False
    if thesis is None:                                     # an identity: the gap itself
        return 0.0 <= float(book) <= tolerance * (1.0 + 1e-12)
    if isinstance(thesis, (list, tuple)):
        if len(thesis) != 2:
            if not isinstance(book, (list, tuple)) or len(book) != len(thesis):
                raise TypeError("a column claim's function must return a column of the same length")
            return all(_within(b, t, tolerance, kind) for b, t in zip(book, thesis))
        lo, hi = thesis
        t_lo = tolerance * abs(lo) if kind == "relative" else tolerance
        t_hi = tolerance * abs(hi) if kind == "relative" else tolerance
        if isinstance(book, (list, tuple)):
            if within:
                return all(lo - t_lo * (1 + 1e-12) <= float(b) <= hi + t_hi * (1 + 1e-12) for b in book)
            return _within(book[0], lo, tolerance, kind) and _within(book[1], hi, tolerance, kind)
        return lo - t_lo <= float(book) <= hi + t_hi
    return _within(book, thesis, tolerance, kind)


def _status(holds) -> str:
    return "not checkable" if holds is None else ("agrees" if holds else "differs")


@disk_cached("ledger-claim")
def _book_value(claim_id: str, model: str):
    """The book value of a declared claim for one model, computed once per code version (:mod:`gbcore.theory.cache`)."""
    return _REGISTRY[claim_id].compute(model)


@disk_cached("ledger-fitted")
def _fitted_value(claim_id: str, model: str):
    """The fitted parameters of a calibration row for one model, computed once per code version."""
    return _REGISTRY[claim_id].fitted(model)


def _value(c: Claim, model: str):
    return _book_value(c.id, model) if _REGISTRY.get(c.id) is c else c.compute(model)


def _fitted(c: Claim, model: str):
    if c.fitted is None:
        return None
    return _fitted_value(c.id, model) if _REGISTRY.get(c.id) is c else c.fitted(model)


def _verdict(c: Claim, model: str, values: dict) -> Verdict:
    j = c.judges[model]
    try:
        src = j.same_as or model
        if src not in values:
            values[src] = _value(c, src)
        book = values[src]
        status = _status(compare(c.thesis, book, c.tolerance, c.tolerance_kind, c.within))
        note = j.note
        fitted = _fitted(c, src)
    except Exception as exc:  # a failed computation is reported, never hidden
        book, status, fitted = None, "differs", None
        note = f"computation failed: {type(exc).__name__}: {' '.join(str(exc).split())}"
    if isinstance(book, tuple) and isinstance(c.thesis, str):
        book = book[0]
    return Verdict(model, book, status, j.expect, note, j.sample, fitted)


def evaluate(c: Claim) -> Entry:
    """Compute one declared claim now: every model's live book value and status (a failure is reported)."""
    values: dict = {}
    verdicts = {m: _verdict(c, m, values) for m in MODELS if m in c.judges}
    r = verdicts["reference"]
    return Entry(c.id, c.chapter, c.source, c.thesis, r.book, c.unit, c.tolerance, c.tolerance_kind, c.why,
                 r.status, r.expect, r.note, c.kind, c.quote, c.ocr, c.ocr_note, c.datum, c.figures, verdicts)


def declared(chapter: str | None = None) -> list[Claim]:
    """All declared claims (optionally of one chapter), in book order: by chapter, then as declared."""
    _load_claims()
    order = {k: i for i, k in enumerate(CHAPTERS)}
    claims = sorted(_REGISTRY.values(), key=lambda c: order[c.chapter])
    if chapter in _CHAPTER_ALIASES:
        chap, prefix = _CHAPTER_ALIASES[chapter]
        return [c for c in claims if c.chapter == chap and c.id.startswith(prefix)]
    return [c for c in claims if chapter is None or c.chapter == chapter]


#: claims computed by a second process when the ledger is computed cold: the ROSS cross-checks (ROSS's import
#: and the five thresholds, ~13 s) and the full film's checks (its transient orbits, ~4 s), so that the two
#: processes take about as long (~17 s each, against ~21 s for all the other claims in one process)
PARALLEL_PREFIXES = ("ross.", "verify.full_film.")
#: set to "0" to compute every claim in this process
WORKERS_ENV = "GBCORE_LEDGER_WORKERS"


def _worker_main(argv=None) -> int:
    """Entry point of the worker process: compute the named claims' values into the shared disk cache."""
    import sys

    ids = list(sys.argv[1:] if argv is None else argv)
    _load_claims()
    for i in ids:
        c = _REGISTRY.get(i)
        if c is None:
            continue
        for m, j in c.judges.items():
            if j.same_as is None:
                try:
                    _book_value(i, m)
                except Exception:  # the main process computes it again and reports the failure
                    pass
    return 0


def _cached(c: Claim) -> bool:
    """Whether every model value of a claim is already in the disk cache (as entries that pass its checks)."""
    from ..theory.cache import is_cached

    return all(is_cached("ledger-claim", (c.id, m), {}) for m in c.judges if c.judges[m].same_as is None)


def _start_worker(ids: list):
    """A fresh interpreter computing ``ids`` into the disk cache (None if it cannot be started)."""
    import subprocess
    import sys

    try:
        return subprocess.Popen([sys.executable, "-c", "import sys; from gbcore.ledger.registry import "
                                 "_worker_main; sys.exit(_worker_main())", *ids],
                                stdin=subprocess.DEVNULL, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    except OSError:
        return None


def worker_claims(claims: list[Claim]) -> list[str]:
    """The ids of ``claims`` that :func:`ledger` hands to a second process: those of :data:`PARALLEL_PREFIXES`
    not yet in the disk cache, when this process has other claims to compute meanwhile (else none: a worker
    would only make this process wait, and import ROSS a second time where this one goes on to use it)."""
    if cache_dir() is None or (os.cpu_count() or 1) < 2 or os.environ.get(WORKERS_ENV) == "0":
        return []
    todo = [c for c in claims if not _cached(c)]
    heavy = [c.id for c in todo if c.id.startswith(PARALLEL_PREFIXES)]
    return heavy if len(heavy) < len(todo) else []


def ledger(chapter: str | None = None) -> list[Entry]:
    """Compute the ledger now: every claim's live book values and statuses.

    With the disk cache on and more than one CPU, the claims of :data:`PARALLEL_PREFIXES`
    (ROSS, with its import, and the full film's transient orbits) are computed by a second Python process while
    this one computes the rest (``worker_claims``); their values reach this process through the cache (a
    claim the worker could not compute is computed, and its failure reported, here).
    """
    claims = declared(chapter)
    heavy = worker_claims(claims)
    worker = _start_worker(heavy) if heavy else None
    try:
        done = {c.id: evaluate(c) for c in claims if worker is None or c.id not in heavy}
        if worker is not None:
            worker.wait()
        return [done[c.id] if c.id in done else evaluate(c) for c in claims]
    finally:
        if worker is not None and worker.poll() is None:
            worker.kill()
            worker.wait()


def known_ids() -> list[str]:
    """Every declared id, sorted."""
    _load_claims()
    return sorted(_REGISTRY)


def id_pattern() -> str:
    """How ledger ids look, for error messages."""
    return ("ids are '<chapter>.<name>' with chapter one of " + ", ".join(CHAPTERS)
            + " (e.g. design.Q; `python -m gbcore ledger --json` lists them)")


def entry(id: str) -> Entry:
    """Compute one ledger entry by id (an id of the first edition finds the row that now carries it)."""
    _load_claims()
    if not isinstance(id, str) or not id.strip():
        raise ValueError(f"a ledger id must be given; got {id!r}: {id_pattern()}")
    key = ALIASES.get(id, id)
    if key not in _REGISTRY:
        raise ValueError(f"no ledger entry {id!r}: {id_pattern()}")
    return evaluate(_REGISTRY[key])


# --------------------------------------------------------------------------- each datum once


def _fingerprint(book: Any):
    if book is None:
        return None
    if isinstance(book, str):
        return ("text", book)
    if isinstance(book, (list, tuple)):
        parts = [_fingerprint(b) for b in book]
        return None if any(p is None for p in parts) else ("list", tuple(parts))
    try:
        v = float(book)
    except (TypeError, ValueError):
        return None
    return ("number", float(f"{v:.12g}")) if math.isfinite(v) else None


def duplicated_data(entries: list[Entry]) -> list[tuple[str, str, str]]:
    """Pairs of predictions that score one datum twice: ``(id, id, why)``.

    Two predictions score the same datum when they declare the same ``datum``, or when
    their clean-theory book values coincide (to 12 significant figures, or the same
    text): one number of the book judged against two statements of the thesis.
    """
    preds = [e for e in entries if e.kind == "prediction"]
    out, by_datum, by_value = [], {}, {}
    for e in preds:
        if e.datum in by_datum:
            out.append((by_datum[e.datum], e.id, f"the same datum {e.datum!r}"))
        by_datum.setdefault(e.datum, e.id)
        fp = _fingerprint(e.book)
        if fp is not None and e.status != "not checkable":
            if fp in by_value:
                out.append((by_value[fp], e.id, f"the same book value {format_value(e.book)}"))
            by_value.setdefault(fp, e.id)
    return out


# --------------------------------------------------------------------------- counts


def _bucket(e: Entry, model: str) -> str:
    v = e.verdicts.get(model)
    if v is None:
        return "not judged"
    if v.sample == "in":
        return "evidence"
    return v.status


def summary(entries: list[Entry]) -> dict:
    """Counts of the predictions per model × chapter × status, and of the other kinds apart.

    ``by_model[model][chapter]`` counts ``agrees``, ``differs`` and ``not checkable``
    (out-of-sample verdicts), ``evidence`` (the model was built on the claim) and
    ``not judged``; ``by_model[model]["total"]`` sums the chapters.  ``headline``
    partitions the predictions once: reproduced by the clean theory; reproduced only
    by the reconstructed program, out of sample; accounted for only by the hypothesis
    the claim itself motivated; not reproduced; not checkable.
    """
    preds = [e for e in entries if e.kind == "prediction"]
    buckets = ("agrees", "differs", "not checkable", "evidence", "not judged")
    by_model = {}
    for m in MODELS:
        per = {}
        for chap in CHAPTERS:
            rows = [e for e in preds if e.chapter == chap]
            if rows:
                per[chap] = {b: sum(_bucket(e, m) == b for e in rows) for b in buckets}
        per["total"] = {b: sum(d[b] for d in per.values()) for b in buckets}
        by_model[m] = per
    head = {"predictions": len(preds), "clean theory": 0, "reconstructed program": 0,
            "only by the hypothesis built on it": 0, "not reproduced": 0, "not checkable": 0}
    lists = {k: [] for k in head if k != "predictions"}
    for e in preds:
        ref = e.verdicts["reference"]
        prog = e.verdicts.get("thesis program")
        if ref.status == "not checkable":
            k = "not checkable"
        elif ref.status == "agrees":
            k = "clean theory"
        elif prog is not None and prog.status == "agrees" and prog.sample == "out":
            k = "reconstructed program"
        elif prog is not None and prog.status == "agrees":
            k = "only by the hypothesis built on it"
        else:
            k = "not reproduced"
        head[k] += 1
        lists[k].append(e.id)
    others = {}
    for kind in ("calibration", "input", "identity"):
        rows = [e for e in entries if e.kind == kind]
        others[kind] = {"n": len(rows), "agrees": sum(e.status == "agrees" for e in rows),
                        "differs": sum(e.status == "differs" for e in rows), "ids": [e.id for e in rows]}
    return {"headline": head, "headline_ids": lists, "by_model": by_model, "calibrations": others["calibration"],
            "inputs": others["input"], "identities": others["identity"],
            "models": dict(MODELS), "chapters": dict(CHAPTERS)}


def format_summary(s: dict) -> str:
    """Plain-text form of :func:`summary`."""
    h = s["headline"]
    lines = [f"{h['predictions']} predictions: {h['clean theory']} reproduced by the clean theory, "
             f"{h['reconstructed program']} more by the reconstructed program (out of sample), "
             f"{h['only by the hypothesis built on it']} only by the hypothesis built on them, "
             f"{h['not reproduced']} not reproduced, {h['not checkable']} not checkable (data lost)"]
    cols = ("agrees", "differs", "not checkable", "evidence", "not judged")
    for m, per in s["by_model"].items():
        lines.append(f"\n{m}:")
        lines.append(f"  {'chapter':<10} " + " ".join(f"{c:>13}" for c in cols))
        for chap, d in per.items():
            lines.append(f"  {chap:<10} " + " ".join(f"{d[c]:>13}" for c in cols))
    for k in ("calibrations", "inputs", "identities"):
        d = s[k]
        lines.append(f"\n{k}: {d['n']} ({d['agrees']} agree, {d['differs']} differ), listed apart")
    return "\n".join(lines)


# --------------------------------------------------------------------------- text and HTML


def _jsonable(v: Any) -> Any:
    if isinstance(v, tuple):
        return [_jsonable(x) for x in v]
    if isinstance(v, list):
        return [_jsonable(x) for x in v]
    if isinstance(v, dict):
        return {str(k): _jsonable(x) for k, x in v.items()}
    if isinstance(v, bool) or v is None or isinstance(v, (int, str)):
        return v
    if isinstance(v, float):
        return v if math.isfinite(v) else None
    if hasattr(v, "item"):  # numpy scalar
        return _jsonable(v.item())
    return v


def format_value(v: Any, digits: int = 4) -> str:
    """Short text form of a thesis or book value for tables."""
    if v is None:
        return "—"
    if isinstance(v, str):
        return v
    if isinstance(v, (list, tuple)):
        if len(v) > 6:
            return "[" + ", ".join(format_value(x, 3) for x in v[:3]) + f", … ({len(v)} values)]"
        return "[" + ", ".join(format_value(x, digits) for x in v) + "]"
    try:
        return f"{float(v):.{digits}g}"
    except (TypeError, ValueError):
        return str(v)


def _tol_text(e: Entry) -> str:
    if e.tolerance is None:
        return ""
    return f"±{e.tolerance:g}" + ("" if e.tolerance_kind == "absolute" else " rel")


def format_table(entries: list[Entry], models=None) -> str:
    """Plain-text table of ledger entries, grouped by chapter, one status column per model."""
    ms = [m for m in MODELS if models is None or m in models]
    short = {"reference": "ref", "thesis program": "prog", "printout fit": "fit"}
    lines = []
    for chap, title in CHAPTERS.items():
        rows = [e for e in entries if e.chapter == chap]
        if not rows:
            continue
        lines.append(f"== {title}")
        w = max(len(e.id) for e in rows)
        for e in rows:
            st = "  ".join(f"{short[m]}:{_short_status(e, m):<8}" for m in ms)
            lines.append(f"  {e.id:<{w}}  {e.kind[:5]:<5}  {st}  thesis {format_value(e.thesis):<12} "
                         f"book {format_value(e.book):<12} {e.unit:<6} {_tol_text(e):<10} {e.source}")
            if e.note:
                lines.append(f"  {'':<{w}}  {e.note}")
    return "\n".join(lines)


def _short_status(e: Entry, m: str) -> str:
    v = e.verdicts.get(m)
    if v is None:
        return "—"
    s = {"agrees": "agrees", "differs": "differs", "not checkable": "no data"}[v.status]
    return s + ("*" if v.sample == "in" else "")


_COLOURS = {"agrees": "#1a7f37", "differs": "#b35900", "not checkable": "#6e7781"}
_HEADERS = {"reference": "clean theory", "thesis program": "program", "printout fit": "printout fit"}


def chapter_anchor(chapter: str) -> str:
    """The HTML id of a chapter's group on the ledger page."""
    return f"ledger-{chapter}"


def html_contents(entries: list[Entry]) -> str:
    """An HTML list of links to each chapter's group of :func:`html_table`, with its counts."""
    import html

    items = []
    for chap, title in CHAPTERS.items():
        rows = [e for e in entries if e.chapter == chap]
        if rows:
            p = [e for e in rows if e.kind == "prediction"]
            n = sum(e.status == "agrees" for e in p)
            items.append(f"<li><a href='#{chapter_anchor(chap)}'>{html.escape(title)}</a> — {len(rows)} rows, "
                         f"{len(p)} predictions ({n} reproduced by the clean theory)</li>")
    return "<ul class='ledger-contents'>" + "".join(items) + "</ul>"


def html_table(entries: list[Entry], numbers: dict | None = None) -> str:
    """HTML tables of ledger entries, one per chapter, for the book's ledger page.

    Each entry is one row (number, id, one status cell per model, kind, thesis, book, tolerance)
    and a second, full-width row with the source, the thesis' words and the notes.  The status cells
    come right after the id, so they stay in view on a narrow page.  ``numbers`` maps ids to the
    numbers of the overview figure.
    """
    import html

    def esc(v: Any) -> str:
        return html.escape(format_value(v))

    style = ("<style>table.ledger{font-size:0.78em;border-collapse:collapse;width:100% !important;"
             "table-layout:fixed !important}"
             "table.ledger td,table.ledger th{padding:2px 4px;vertical-align:top;overflow-wrap:anywhere}"
             "table.ledger col.n{width:4%}table.ledger col.id{width:21%}table.ledger col.st{width:9%}"
             "table.ledger col.kind{width:8%}table.ledger col.tol{width:8%}table.ledger col.val{width:16%}"
             "table.ledger tr.note td{color:#444;border-bottom:1px solid #ddd;padding-bottom:6px}"
             "table.ledger code{font-size:0.95em}table.ledger .in{font-style:italic}</style>")
    parts = [style]
    for chap, title in CHAPTERS.items():
        rows = [e for e in entries if e.chapter == chap]
        if not rows:
            continue
        preds = [e for e in rows if e.kind == "prediction"]
        kinds = {k: sum(e.kind == k for e in rows) for k in KINDS}
        parts.append(f"<h3 id='{chapter_anchor(chap)}'>{html.escape(title)}</h3><p>{len(rows)} rows: "
                     + ", ".join(f"{n} {k}{'s' if n != 1 else ''}" for k, n in kinds.items() if n)
                     + f". Of the {len(preds)} predictions the clean theory reproduces "
                     f"{sum(e.status == 'agrees' for e in preds)}.</p>")
        parts.append("<table class='ledger'><colgroup><col class='n'><col class='id'>"
                     + "<col class='st'>" * len(MODELS)
                     + "<col class='kind'><col class='val'><col class='val'><col class='tol'></colgroup><thead><tr><th>#</th><th>id</th>"
                     + "".join(f"<th>{_HEADERS.get(m, m)}</th>" for m in MODELS)
                     + "<th>kind</th><th>thesis</th><th>book (clean theory)</th><th>tolerance</th>"
                       "</tr></thead><tbody>")
        for e in rows:
            unit = f" {html.escape(e.unit)}" if e.unit else ""
            cells = []
            for m in MODELS:
                v = e.verdicts.get(m)
                if v is None:
                    cells.append("<td>—</td>")
                    continue
                label = {"agrees": "agrees", "differs": "differs", "not checkable": "no data"}[v.status]
                cls = " class='in'" if v.sample == "in" else ""
                tip = html.escape(f"{m}: {format_value(v.book)} — {v.note}", quote=True)
                cells.append(f"<td{cls} title=\"{tip}\" style='color:{_COLOURS[v.status]};font-weight:bold'>"
                             f"{label}{' (evidence)' if v.sample == 'in' else ''}</td>")
            ocr = " <em>(OCR reconstructed)</em>" if e.ocr == "reconstructed" else (
                " <em>(lost in the OCR)</em>" if e.ocr == "lost" else "")
            num = "" if numbers is None or e.id not in numbers else str(numbers[e.id])
            parts.append(
                f"<tr><td>{num}</td><td><code>{html.escape(e.id)}</code></td>{''.join(cells)}"
                f"<td>{e.kind}</td><td>{esc(e.thesis)}{unit if e.thesis is not None else ''}{ocr}</td>"
                f"<td>{esc(e.book)}{unit}</td><td title=\"{html.escape(e.why, quote=True)}\">{_tol_text(e)}</td>"
                "</tr>")
            notes = [f"<b>{html.escape(e.source)}</b>"]
            if e.quote:
                notes.append(f"<em>“{html.escape(e.quote)}”</em>")
            for m in MODELS:
                v = e.verdicts.get(m)
                if v is not None and (m == "reference" or v.note != SAME_NOTE):
                    fit = "" if not v.fitted else " [fitted: " + ", ".join(
                        f"{html.escape(k)} = {format_value(x)}" for k, x in v.fitted.items()) + "]"
                    notes.append(f"<b>{html.escape(m)}</b>: {html.escape(v.note)}{fit}"
                                 + ("" if m == "reference" else f" ({esc(v.book)}{unit})"))
            if e.ocr_note:
                notes.append(f"<b>OCR</b>: {html.escape(e.ocr_note)}")
            if e.why:
                notes.append(f"<b>tolerance</b>: {html.escape(e.why)}")
            parts.append(f"<tr class='note'><td></td><td colspan='{len(MODELS) + 5}'>{' — '.join(notes)}</td></tr>")
        parts.append("</tbody></table>")
    return "\n".join(parts)
