"""Declaring a claim: the checks of ``claim``, a failed computation reported, the first edition's ids."""

import pytest

from gbcore import ledger
from gbcore.ledger import registry

#: the declared claims (cheap: nothing is computed at collection time)
CLAIMS = ledger.declared()


def test_claim_validation():
    with pytest.raises(ValueError, match="chapter"):
        ledger.claim("x.y", chapter="nope", kind="prediction", source="s", thesis=1.0, tolerance=0.1)
    with pytest.raises(ValueError, match="tolerance"):
        ledger.claim("design.x", chapter="design", kind="prediction", source="s", thesis=1.0)
    with pytest.raises(ValueError, match="expect"):
        ledger.claim("design.x", chapter="design", kind="prediction", source="s", thesis=1.0, tolerance=0.1,
                     expect="maybe")
    with pytest.raises(ValueError, match="identity"):
        ledger.claim("verify.x", chapter="verify", kind="identity", source="s", thesis=0.0, tolerance=0.1)
    with pytest.raises(ValueError, match="models"):
        ledger.claim("design.x", chapter="design", kind="prediction", source="s", thesis=1.0, tolerance=0.1,
                     models={"oracle": ("agrees", "n")})


def test_failed_computation_is_reported_not_hidden():
    c = registry.Claim("design.fail", "design", "s", 1.0, "", 0.1, "absolute", "w", "prediction", "q",
                       {"reference": ledger.Judge("agrees", "n")}, lambda model: 1 / 0)
    e = ledger.evaluate(c)
    assert e.status == "differs" and "ZeroDivisionError" in e.note


def test_first_edition_ids_still_find_their_row():
    assert ledger.entry("rig.silicon_gamma_45psig_predicted").id == "rig.silicon_gamma_45psig"
    assert ledger.entry("stability.printout.kp10.L0.60.gamma").id == "stability.printout.gamma"
    assert [c.id for c in ledger.declared("ross")] == [c.id for c in CLAIMS if c.id.startswith("ross.")]


def test_a_thesis_statement_reads_as_a_clause():
    """A caption quotes a statement of the thesis after "The thesis says that": each statement is one clause (no
    colon or semicolon joining fragments, as "rigid support: a single onset" did) with its numbers as a reader
    writes them (no e-notation)."""
    import re

    bad = [(c.id, c.thesis) for c in CLAIMS if isinstance(c.thesis, str)
           and (re.search(r"[:;]", c.thesis) or re.search(r"\d[eE][-+]?\d", c.thesis))]
    assert not bad, bad
