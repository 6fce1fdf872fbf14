"""Tables and comparisons for the book's pages: HTML for the reader, plain text for the book's checks.

:class:`Table` shows as a compact HTML table that fits the text column (and scrolls
sideways, every column reachable, if it cannot), and as an aligned plain-text table
in its ``text/plain`` form, which is what the book's checks compare when the notebooks are
re-executed; so a table's numbers are checked on every build even when the page
folds it away.  :func:`comparison` and :func:`verdict` turn ledger entries into the
Markdown of the book's "against the thesis" boxes and figure captions, so that no
book number in them is typed by hand.

Examples
--------
>>> from gbcore.views.plotting.tables import Table
>>> t = Table(("Λ", "ε0"), [(0.5, 0.1231), (1.0, 0.1219)],
...           caption="the design bearing at W̄ = 0.2")
>>> print(t.text())
the design bearing at W̄ = 0.2
Λ        ε0
---  ------
0.5  0.1231
1.0  0.1219
"""
from __future__ import annotations

import html
import re
from dataclasses import dataclass, field

from . import reader_label

__all__ = ["Table", "comparison", "verdict", "ledger_link", "markdown", "status_word", "count_phrase"]

_CSS = ("border-collapse:collapse;font-size:0.82em;line-height:1.35;margin:0.2em 0 0.6em 0;"
        "font-variant-numeric:tabular-nums")


#: the trade name as a material key spells it ("viton 60"), written as a reader reads it
_TRADE_NAME = re.compile(r"\bviton\b")


def _cell(v) -> str:
    return v if isinstance(v, str) else format(v)


#: a one-letter symbol with a plain-text subscript (C_D, f_n, k_ROSS, Z_full, Λ_lin), not part of a longer identifier
_SUBSCRIPT = re.compile(r"(?<![\w\\.-])([A-Za-zΑ-Ωα-ω])_([A-Za-z0-9θζ]{1,6})\b")
#: a Greek symbol with a plain-text digit subscript (ε0, φ0, ω0)
_GREEK_DIGIT = re.compile(r"(?<![\w\\.-])([α-ω])(\d)\b")


def subscripted(text: str) -> str:
    """HTML-escaped ``text`` with each plain-text subscript written as one (``C_D`` → C<sub>D</sub>).

    Examples
    --------
    >>> subscripted("C_D = 0.6, P_d/P_s < 0.528, ε0 = 0.1, Λ_lin, case ps2_kp3_cp1")
    'C<sub>D</sub> = 0.6, P<sub>d</sub>/P<sub>s</sub> &lt; 0.528, ε<sub>0</sub> = 0.1, Λ<sub>lin</sub>, case ps2_kp3_cp1'
    """
    text = _SUBSCRIPT.sub(r"\1<sub>\2</sub>", html.escape(text))
    return _GREEK_DIGIT.sub(r"\1<sub>\2</sub>", text)


def capitalised(text: str) -> str:
    """``text`` with its first letter a capital, unless that letter is a symbol (a Greek γ stays γ, not Γ).

    Examples
    --------
    >>> capitalised("threshold speed"), capitalised("γ at the threshold")
    ('Threshold speed', 'γ at the threshold')
    """
    return text[0].upper() + text[1:] if text[:1].isascii() else text


@dataclass
class Table:
    """A table of already formatted cells (strings), with optional header groups and a note.

    Parameters
    ----------
    columns : sequence of str
        Column headings.
    rows : sequence of sequences
        One sequence of cells per row (strings, or anything :func:`format` turns into one).
    caption : str, optional
        A line above the table (plain text).
    align : str, optional
        One letter per column, ``l`` or ``r`` (default: first column left, the others right).
    note : str, optional
        A line below the table (plain text), e.g. what "—" means.

    Examples
    --------
    Cells may be numbers; a material key's "viton" is shown as the trade name:

    >>> t = Table(("material", "k (lbf/in)"), [("viton 60", "—"), ("nitrile 60", 12807)],
    ...           note="—: no clear resonance peak")
    >>> print(t.text())
    material    k (lbf/in)
    ----------  ----------
    Viton 60             —
    nitrile 60       12807
    —: no clear resonance peak
    >>> "<table" in t._repr_html_()
    True
    >>> Table(("Λ", "ε0"), [(0.5,)])
    Traceback (most recent call last):
    ...
    ValueError: every row needs 2 cells, one per column; got 1: ['0.5']
    """

    columns: tuple
    rows: list
    caption: str = ""
    align: str = ""
    note: str = ""
    _strings: list = field(default_factory=list, init=False, repr=False)

    def __post_init__(self):
        self.columns = tuple(str(c) for c in self.columns)
        self._strings = [[_TRADE_NAME.sub("Viton", _cell(v)) for v in r] for r in self.rows]
        n = len(self.columns)
        for r in self._strings:
            if len(r) != n:
                raise ValueError(f"every row needs {n} cells, one per column; got {len(r)}: {r}")
        if not self.align:
            self.align = "l" + "r" * (n - 1)
        if len(self.align) != n:
            raise ValueError(f"align needs one letter per column ({n}); got {self.align!r}")

    def text(self) -> str:
        """The table as aligned plain text (its ``text/plain`` form)."""
        cols = [self.columns] + [tuple(r) for r in self._strings]
        widths = [max(len(c[i]) for c in cols) for i in range(len(self.columns))]

        def line(cells):
            return "  ".join(c.ljust(w) if a == "l" else c.rjust(w)
                             for c, w, a in zip(cells, widths, self.align)).rstrip()

        out = ([self.caption] if self.caption else []) + [line(self.columns),
                                                           "  ".join("-" * w for w in widths)]
        out += [line(r) for r in self._strings]
        if self.note:
            out.append(self.note)
        return "\n".join(out)

    def __repr__(self) -> str:
        return self.text()

    def _repr_html_(self) -> str:
        esc = subscripted
        ta = {"l": "left", "r": "right"}
        head = "".join(f"<th style='text-align:{ta[a]};padding:3px 8px;border-bottom:1.5px solid #444;"
                       f"vertical-align:bottom'>{esc(c)}</th>" for c, a in zip(self.columns, self.align))
        ws = {"l": "normal", "r": "nowrap"}      # text may wrap, numbers never
        body = "".join("<tr>" + "".join(f"<td style='text-align:{ta[a]};padding:2px 8px;white-space:{ws[a]};"
                                        f"vertical-align:top;border-bottom:1px solid #e4e4e4'>{esc(v)}</td>"
                                        for v, a in zip(r, self.align)) + "</tr>" for r in self._strings)
        cap = (f"<caption style='caption-side:top;text-align:left;font-weight:600;padding:0 0 3px 0;"
               f"color:#333'>{esc(self.caption)}</caption>" if self.caption else "")
        note = (f"<div style='font-size:0.8em;color:#555;margin-top:-0.3em'>{esc(self.note)}</div>"
                if self.note else "")
        return (f"<div class='gbcore-table' style='overflow-x:auto;max-width:100%'>"
                f"<table style='{_CSS}'>{cap}<thead><tr>{head}</tr></thead><tbody>{body}</tbody></table>"
                f"{note}</div>")


class markdown(str):
    """A Markdown string that a notebook shows rendered (``text/markdown``) and the book's checks read as text.

    Examples
    --------
    >>> m = markdown("The onset speed " + status_word("agrees") + ".")
    >>> m
    The onset speed **agrees**.
    >>> m._repr_markdown_(), isinstance(m, str)
    ('The onset speed **agrees**.', True)
    """

    def _repr_markdown_(self) -> str:
        return str(self)

    def __repr__(self) -> str:
        return str(self)


def status_word(status: str) -> str:
    """The ledger status as the book prints it: **agrees**, **differs**, **not checkable**.

    Examples
    --------
    >>> status_word("agrees"), status_word("not checkable")
    ('**agrees**', '**not checkable**')
    """
    return f"**{status}**"


def _value(v, unit: str = "", digits: int = 4) -> str:
    from ...ledger import format_value

    s = format_value(v, digits)
    return f"{s} {unit}".strip() if unit and not isinstance(v, str) else s


def ledger_link(chapter: str, text: str = "the ledger") -> str:
    """A link (raw HTML, for Markdown) to one chapter's group of rows on the ledger page.

    Examples
    --------
    >>> ledger_link("film")
    "<a href='ledger.html#ledger-film'>the ledger</a>"
    >>> ledger_link("rig", "the rig's rows")
    "<a href='ledger.html#ledger-rig'>the rig&#x27;s rows</a>"
    """
    from ... import ledger

    anchor = getattr(ledger, "chapter_anchor", lambda c: f"ledger-{c}")(chapter)
    return f"<a href='ledger.html#{html.escape(anchor)}'>{html.escape(text)}</a>"


def comparison(rows, digits: int = 4) -> markdown:
    """Markdown bullets, one per ledger entry: what the thesis says, what the book computes, the verdict and why.

    Parameters
    ----------
    rows : sequence of (label, entry)
        A short label of the claim and its ledger entry (:func:`gbcore.ledger.entry`).
        Only the entry's top-level fields are read (thesis, book, unit, status, note, id, kind); a check of the
        book's solvers (kind ``identity``) with no thesis value shows the book's value alone.
    digits : int
        Significant digits of the numbers.

    Examples
    --------
    Any object with the entry's fields will do; here a prediction and a check of the book's solvers:

    >>> from types import SimpleNamespace as E
    >>> onset = E(thesis=0.53, book=0.5319, unit="", status="agrees", note="read off Fig. 4",
    ...           id="ausman.lower_onset", kind="prediction")
    >>> check = E(thesis=None, book=3e-11, unit="", status="agrees", note="", id="verify.static", kind="identity")
    >>> print(comparison([("the lower onset H", onset), ("static limit gap", check)]))
    - <span title="ledger row ausman.lower_onset">**Lower onset H.**</span> Thesis: 0.53; this book: 0.5319 — **agrees**. Read off Fig. 4.
    - <span title="ledger row verify.static">**Static limit gap.**</span> The book's check: 3 × 10⁻¹¹ — **agrees**.
    """
    out = []
    for label, e in rows:
        unit = getattr(e, "unit", "") or ""
        thesis, book = (reader_label(x) if isinstance(v, str) else x
                        for v, x in ((e.thesis, _value(e.thesis, unit, digits)), (e.book, _value(e.book, unit, digits))))
        note = (e.note or "").strip()
        note = capitalised(note) if note else ""
        # (a check of the book's own solvers has no thesis value to print)
        values = (f"the book's check: {book}" if getattr(e, "kind", "prediction") == "identity" and e.thesis is None
                  else f"Thesis: {thesis}; this book: {book}")
        # (the ledger row's id is in the label's tooltip, not in the text)
        out.append(f"- <span title=\"ledger row {html.escape(e.id, quote=True)}\">**{capitalised(_proper(label))}.**</span> "
                   f"{capitalised(values)} — {status_word(e.status)}."
                   + (f" {reader_label(note)}{'' if note.endswith('.') else '.'}" if note else ""))
    return markdown("\n".join(out))


#: how a caption names ledger rows that are not predictions (and so not evidence): one of a kind, several
KIND_PHRASES = {"calibration": ("a calibration", "calibrations"), "input": ("an input", "inputs"),
                "identity": ("a check of the book's own solvers", "checks of the book's own solvers"),
                "arithmetic": ("a calculation on the thesis' own inputs", "calculations on the thesis' own inputs"),
                "method": ("a check of the numerical method", "checks of the numerical method"),
                "simulation": ("a simulation with noise the book chose", "simulations with noise the book chose"),
                "derived": ("a value derived from rows scored elsewhere", "values derived from rows scored elsewhere"),
                "calibrated": ("a value of the calibrated model", "values of the calibrated model")}
#: proper nouns as a label may type them in lower case
PROPER_NOUNS = {"viton": "Viton", "lund": "Lund", "lund's": "Lund's", "ross": "ROSS", "kerr": "Kerr",
                "kerr's": "Kerr's", "marsh": "Marsh", "marsh's": "Marsh's", "ausman": "Ausman", "boffey": "Boffey"}
#: a caption judges at most this many predictions one by one, with their numbers; more are summarised
SENTENCES_AT_MOST = 3


def _prediction_sentence(label: str, e) -> str:
    """One prediction as a sentence: what the thesis says and whether the book agrees.

    A qualitative prediction (its thesis value a statement) quotes the statement; a quantitative one gives the
    thesis' number and the book's after its label.
    """
    thesis = getattr(e, "thesis", None)
    agrees = e.status == "agrees"
    lost = "the data to check it did not survive"
    if isinstance(thesis, str) and thesis.strip():
        said = f"The thesis says that {reader_label(thesis.strip().rstrip('.'))}"
        if e.status == "not checkable":
            return f"{said}; this cannot be checked, as {lost}."
        return f"{said}; the book {'agrees' if agrees else 'does not agree'}."
    head = capitalised(label)
    if thesis is None or not hasattr(e, "book"):
        if e.status == "not checkable":
            return f"{head}: this cannot be checked, as {lost}."
        return f"{head}: the book {'agrees with' if agrees else 'does not agree with'} the thesis."
    unit = getattr(e, "unit", "") or ""
    values = f"the thesis gives {_value(thesis, unit)}"
    if e.status == "not checkable":
        return f"{head}: {values}, which cannot be checked, as {lost}."
    return f"{head}: {values}, the book {_value(e.book, unit)}; they {'agree' if agrees else 'do not agree'}."


def verdict(rows) -> markdown:
    """Sentences for a figure caption: what the thesis says of each prediction the figure tests and whether the
    book agrees; the other ledger rows it shows (calibrations, inputs, checks of the book's solvers) are named
    as not evidence.

    ``rows`` are (label, entry) pairs as for :func:`comparison`; a label is a noun phrase ("threshold speed at
    45 psig").  Only an entry of kind ``prediction`` is judged against the thesis.  Up to
    ``SENTENCES_AT_MOST`` predictions get a sentence each (with the numbers, for a quantitative one); more
    are summarised by their counts, the ones that do not agree named.

    Examples
    --------
    >>> from types import SimpleNamespace as E
    >>> print(verdict([("onset speed", E(status="agrees", kind="prediction", thesis=0.53, book=0.5319, unit="")),
    ...                ("viton curve", E(status="differs", kind="prediction", thesis="it flattens", book="")),
    ...                ("fitted onset", E(status="agrees", kind="calibration"))]))
    Onset speed: the thesis gives 0.53, the book 0.5319; they agree. The thesis says that it flattens; the book does not agree. The fitted onset is a calibration, shown but not counted as evidence.
    >>> print(verdict([("load W̄", E(status="agrees", kind="input")), ("mass ratio m̄", E(status="agrees", kind="input"))]))
    This figure tests no prediction of the thesis. The load W̄ and the mass ratio m̄ are inputs, shown but not counted as evidence.

    More predictions than ``SENTENCES_AT_MOST`` are counted ("none" when the book reproduces none), and so are more
    values of one kind that is not evidence:

    >>> differs = E(status="differs", kind="prediction", thesis=1.0, book=2.0, unit="")
    >>> fits = [(f"zone edge {i}", E(status="agrees", kind="calibration")) for i in range(5)]
    >>> print(verdict([(f"speed {i}", differs) for i in range(4)] + fits))
    Of the 4 predictions of the thesis this figure tests, the book reproduces none; the comparison with the thesis sets out each one. 5 other values shown are calibrations, not counted as evidence.
    """
    rows = [(_proper(lab), e) for lab, e in rows]
    predictions = [(lab, e) for lab, e in rows if getattr(e, "kind", "prediction") == "prediction"]
    others = [(lab, e) for lab, e in rows if getattr(e, "kind", "prediction") != "prediction"]
    if not predictions:
        sentences = ["This figure tests no prediction of the thesis."]
    elif len(predictions) <= SENTENCES_AT_MOST:
        sentences = [_prediction_sentence(_lower(lab), e) for lab, e in predictions]
    else:
        n = len(predictions)
        agree = sum(e.status == "agrees" for _, e in predictions)
        lost = sum(e.status == "not checkable" for _, e in predictions)
        sentences = [f"Of the {n} predictions of the thesis this figure tests, the book reproduces {agree or 'none'}"
                     + (f" and {lost} cannot be checked" if lost else "")
                     + "; the comparison with the thesis sets out each one."]
    if others:
        groups: dict[str, list[str]] = {}
        for lab, e in others:
            groups.setdefault(e.kind, []).append(lab)
        for kind, labels in groups.items():
            one, several = KIND_PHRASES.get(kind, (kind, kind + "s"))
            if len(labels) > SENTENCES_AT_MOST:
                # (a list of more labels than that is no sentence a reader follows: the box names each one)
                sentences.append(f"{len(labels)} other values shown are {several}, not counted as evidence.")
                continue
            subject = "the " + _join(labels, " the ")
            sentences.append(f"{capitalised(subject)} {'is ' + one if len(labels) == 1 else 'are ' + several}, shown but not "
                             "counted as evidence.")
    text = " ".join(sentences)
    return markdown(capitalised(text))


def _proper(label: str) -> str:
    """A label with its proper nouns capitalised and no leading article ("the viton threshold" → "Viton threshold")."""
    label = label[4:] if label[:4].lower() == "the " else label
    return reader_label(" ".join(PROPER_NOUNS.get(w, w) for w in label.split(" ")))


def _lower(label: str) -> str:
    """A label as it reads inside a sentence ("Load W̄" → "load W̄"; "ERROR column", "K̄p", "Viton" unchanged)."""
    if label.split(" ")[0] in PROPER_NOUNS.values():
        return label
    return label[0].lower() + label[1:] if label[:1].isupper() and not label[1:2].isupper() else label


def _join(items, article: str = "") -> str:
    """"a, b and c"; with ``article`` (" the ") each item after the first is preceded by it."""
    items = [_lower(i) for i in items]
    if len(items) == 1:
        return items[0]
    rest = [article.strip() + " " + i if article else i for i in items[1:]]
    return ", ".join([items[0]] + rest[:-1]) + " and " + rest[-1]


def count_phrase(entries, whom: str = "the thesis") -> markdown:
    """"5 are predictions: 3 agree with the thesis, 1 differs and 1 cannot be judged".

    Only a row of kind ``prediction`` is evidence; inputs, calibrations and identities are counted apart and never
    as agreement.

    Examples
    --------
    >>> from types import SimpleNamespace as E
    >>> rows = [E(kind="prediction", status="agrees", form="quantitative"),
    ...         E(kind="prediction", status="agrees", form="qualitative"),
    ...         E(kind="prediction", status="differs", form="quantitative"),
    ...         E(kind="input", status="agrees")]
    >>> print(count_phrase(rows))
    3 are predictions: 2 agree with the thesis (1 of them quantitative) and 1 differs; the other row is not evidence (an input)
    """
    entries = list(entries)
    pred = [e for e in entries if getattr(e, "kind", "prediction") == "prediction"]
    n = {s: sum(e.status == s for e in pred) for s in ("agrees", "differs", "not checkable")}
    q = {s: sum(e.status == s and getattr(e, "form", None) == "quantitative" for e in pred) for s in n}
    parts = [f"{n['agrees']} {'agrees' if n['agrees'] == 1 else 'agree'} with {whom}"
             + (f" ({q['agrees'] or 'none'} of them quantitative)" if n["agrees"] else ""),
             f"{n['differs']} {'differs' if n['differs'] == 1 else 'differ'}"]
    if n["not checkable"]:
        parts.append(f"{n['not checkable']} cannot be judged")
    head = f"{len(pred)} {'is a prediction' if len(pred) == 1 else 'are predictions'}"
    rest = len(entries) - len(pred)
    kinds: dict[str, int] = {}
    for e in entries:
        if getattr(e, "kind", "prediction") != "prediction":
            kinds[e.kind] = kinds.get(e.kind, 0) + 1
    named = [KIND_PHRASES.get(k, (k, k + "s"))[0] if c == 1 else f"{c} {KIND_PHRASES.get(k, (k, k + 's'))[1]}"
             for k, c in kinds.items()]
    tail = (f"; the other {'row is' if rest == 1 else f'{rest} rows are'} not evidence "
            f"({_join(named, '') if len(named) > 1 else named[0]})") if rest else ""
    return markdown(head + ": " + ", ".join(parts[:-1]) + " and " + parts[-1] + tail)
