"""Judging a claim now (gbcore.ledger.judging): every judge's value and status, a failure reported in the row."""
import dataclasses

from gbcore.ledger import judging, registry


def _claim(**changes):
    """A declared claim of the design chapter (the rotor mass group Q), with some of its fields changed."""
    return dataclasses.replace(registry.declared("design")[1], **changes)


def test_a_claim_is_judged_by_each_of_its_judges_against_the_thesis():
    c = _claim()
    e = judging.evaluate(c)
    assert e.id == "design.Q" and set(e.verdicts) == {m for m in registry.JUDGES if m in c.judges}
    assert e.status == "agrees" and abs(e.book - 525.375) < 0.01
    # the same book value judged against a thesis value 5 % off is a difference
    assert judging.evaluate(_claim(thesis=1.05 * 525.375)).status == "differs"


def test_a_failed_computation_is_reported_in_the_row_never_hidden():
    def fails(model):
        raise RuntimeError("the film did\n not converge")

    e = judging.evaluate(_claim(compute=fails))
    assert e.status == "differs" and e.book is None
    assert e.note == "computation failed: RuntimeError: the film did not converge", e.note


def test_a_simulation_is_never_scored_as_reproduced():
    assert judging.evaluate(_claim(kind="simulation")).status == "not checkable"
