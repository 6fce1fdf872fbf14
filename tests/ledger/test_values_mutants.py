"""Ledger rows are judged by behaviour: a book value moved just outside a row's tolerance changes its status,
just inside it does not, and a tolerance is what the row's own reason says it is.

(The values are not computed here: each row is judged with a book value put in its place, through the same
verdict machinery the ledger uses, so these tests take a second.)
"""
from __future__ import annotations

import dataclasses
import math
import re

import pytest

from gbcore import ledger
from gbcore.ledger import compute, judging

CLAIMS = ledger.declared()
#: the numeric rows with one thesis number and a tolerance (the rows a moved value can be judged on)
NUMERIC = [c for c in CLAIMS if isinstance(c.thesis, (int, float)) and not isinstance(c.thesis, bool)
           and c.tolerance is not None]


def _allowed(c) -> float:
    return c.tolerance * abs(c.thesis) if c.tolerance_kind == "relative" else c.tolerance


def _status_with(c, book: float, model: str) -> str:
    """The status the ledger gives row ``c`` for ``model`` when its book value is ``book``."""
    moved = dataclasses.replace(c, compute=lambda _m: book, fitted=None)
    return judging._ruling(moved, model, {}).status


def test_there_are_numeric_rows_to_judge():
    assert len(NUMERIC) >= 30


@pytest.mark.parametrize("c", NUMERIC, ids=[c.id for c in NUMERIC])
def test_a_value_moved_just_outside_the_tolerance_changes_the_status(c):
    allowed = _allowed(c)
    assert allowed > 0
    for model in c.judges:
        for sign in (1.0, -1.0):
            inside = c.thesis + sign * 0.99 * allowed
            outside = c.thesis + sign * 1.01 * allowed
            assert _status_with(c, inside, model) == "agrees", (c.id, model, inside)
            assert _status_with(c, outside, model) == "differs", (c.id, model, outside)
    assert _status_with(c, math.inf, next(iter(c.judges))) == "differs"


def _printed_step(c) -> float | None:
    """Half a unit of the last digit the thesis printed, when the row's reason is only how the number was
    printed ("printed to 2 decimals", "printed to 3 significant figures", "the printout gives 2 decimals")."""
    why = c.why.lower()
    m = re.search(r"(?:print(?:ed|s)(?: \S+)? to|printout gives|prints \S+ \()\s*(\d) decimals?", why)
    if m and ";" not in why:
        return 0.5 * 10.0 ** -int(m.group(1))
    m = re.search(r"printed to (\d) significant figures", why)
    if m and ";" not in why and c.thesis != 0:
        digits = int(m.group(1))
        return 0.5 * 10.0 ** (math.floor(math.log10(abs(c.thesis))) - digits + 1)
    return None


PRINTED = [c for c in NUMERIC if _printed_step(c) is not None]


def test_rows_whose_reason_is_the_printed_precision_are_found():
    assert len(PRINTED) >= 6, [c.id for c in PRINTED]      # the regex above finds them (7 rows in 2026-12)


@pytest.mark.parametrize("c", PRINTED, ids=[c.id for c in PRINTED])
def test_a_tolerance_is_what_the_rows_reason_says(c):
    """A row that says the thesis printed its number to so many digits allows half a unit of the last of them:
    a value that would have been printed otherwise differs, one that would have been printed the same agrees."""
    step = _printed_step(c)
    assert _allowed(c) == pytest.approx(step, rel=1e-9), (c.id, c.why, c.tolerance, c.tolerance_kind)
    for model in c.judges:
        assert _status_with(c, c.thesis + 1.02 * step, model) == "differs"
        assert _status_with(c, c.thesis - 0.98 * step, model) == "agrees"


def test_a_planted_cache_entry_cannot_turn_a_row(tmp_path, monkeypatch):
    """A valid pickle of inf at a row's cache path turned it from agrees to differs with no warning: now the
    entry is ignored, the value recomputed (and the entry replaced), with one warning."""
    import pickle

    from gbcore.theory import cache

    monkeypatch.setenv(cache.CACHE_ENV, str(tmp_path / "cache"))
    monkeypatch.setenv("XDG_CONFIG_HOME", str(tmp_path / "config"))
    c = next(c for c in CLAIMS if c.id == "design.load")
    assert judging.evaluate(c).verdicts["reference"].status == "agrees"
    assert compute._cached(c)
    (entry,) = (tmp_path / "cache" / "ledger-claim").glob(f"*{cache.ENTRY_SUFFIX}")
    entry.write_bytes(pickle.dumps(math.inf))
    assert not compute._cached(c)
    with pytest.warns(cache.CacheWarning):
        assert judging.evaluate(c).verdicts["reference"].status == "agrees"
    assert compute._cached(c)
