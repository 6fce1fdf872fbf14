"""The ledger is the book's spine: its declared verdicts must hold live."""
import functools
import json
import subprocess
import sys

import pytest

from gbcore import ledger

#: the declared claims (cheap: nothing is computed at collection time)
CLAIMS = ledger.declared()
IDS = [c.id for c in CLAIMS]


@functools.lru_cache(maxsize=1)
def entries() -> dict:
    """The whole ledger, computed once per test process."""
    return {e.id: e for e in ledger.ledger()}


def test_ids_unique_and_chapters_known():
    assert len(IDS) == len(set(IDS))
    assert all(c.chapter in ledger.CHAPTERS for c in CLAIMS)
    assert len(IDS) >= 17


@pytest.mark.parametrize("cid", IDS)
def test_declared_status_holds(cid):
    e = entries()[cid]
    # A claim declares what the book says (agrees / differs); the live value must bear it out.
    assert not e.note.startswith("computation failed"), e.note
    assert e.status == e.expect, (
        f"{e.id}: book {e.book!r} against thesis {e.thesis!r} (tolerance {e.tolerance} "
        f"{e.tolerance_kind}) is '{e.status}', but the book declares '{e.expect}'")


@pytest.mark.parametrize("cid", [c.id for c in CLAIMS if c.expect == "agrees" and not isinstance(c.thesis, str)])
def test_agreeing_entries_within_tolerance(cid):
    e = entries()[cid]
    assert ledger.compare(e.thesis, e.book, e.tolerance, e.tolerance_kind)
    # and the tolerance is explained
    assert e.why


def test_every_difference_has_a_note():
    for e in entries().values():
        if e.status == "differs":
            assert e.note.strip(), e.id


def test_compare_rules():
    assert ledger.compare(1.0, 1.004, 0.005, "absolute")
    assert not ledger.compare(1.0, 1.006, 0.005, "absolute")
    assert ledger.compare(100.0, 100.4, 0.005, "relative")
    assert not ledger.compare(100.0, 100.6, 0.005, "relative")
    assert ledger.compare([0.45, 0.50], 0.47, 0.0, "absolute")
    assert not ledger.compare([0.45, 0.50], 0.52, 0.01, "absolute")
    assert ledger.compare([1.0, 2.0], [1.01, 1.99], 0.02, "absolute")
    assert not ledger.compare(1.0, float("nan"), 0.5, "absolute")
    assert ledger.compare("stable", ("stable", True), None, "relative")
    assert not ledger.compare("stable", ("unstable", False), None, "relative")


def test_claim_validation():
    with pytest.raises(ValueError, match="chapter"):
        ledger.claim("x", chapter="nope", source="s", thesis=1.0, tolerance=0.1)
    with pytest.raises(ValueError, match="tolerance"):
        ledger.claim("x", chapter="design", source="s", thesis=1.0)
    with pytest.raises(ValueError, match="expect"):
        ledger.claim("x", chapter="design", source="s", thesis=1.0, tolerance=0.1, expect="maybe")


def test_failed_computation_is_reported_not_hidden():
    c = ledger.Claim("t.fail", "design", "s", 1.0, "", 0.1, "absolute", "w", "agrees", "",
                     lambda: 1 / 0)
    e = ledger.evaluate(c)
    assert e.status == "differs" and "ZeroDivisionError" in e.note


def test_cli_json_has_required_keys(capsys):
    # in-process, so the cached computations of entries() are reused
    from gbcore.cli import main
    assert main(["ledger", "--json"]) == 0
    rows = json.loads(capsys.readouterr().out)
    assert len(rows) == len(entries())
    for r in rows:
        assert {"id", "source", "thesis", "book", "unit", "tolerance", "status", "note"} <= set(r)
        assert r["status"] in ("agrees", "differs")
    by_id = {r["id"]: r for r in rows}
    assert by_id["design.Q"]["thesis"] == 524.9


def test_cli_json_subprocess_one_chapter():
    out = subprocess.run([sys.executable, "-m", "gbcore", "ledger", "--chapter", "design", "--json"],
                         capture_output=True, text=True, check=True)
    rows = json.loads(out.stdout)
    assert {r["chapter"] for r in rows} == {"design"}


def test_cli_table():
    out = subprocess.run([sys.executable, "-m", "gbcore", "ledger", "--chapter", "design"],
                         capture_output=True, text=True, check=True)
    assert "design.Q" in out.stdout and "entries:" in out.stdout
