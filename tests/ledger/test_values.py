"""The comparison rules of a ledger row (number, range, column, identity, sentence) and the figures a source names."""

from gbcore import ledger


def test_compare_rules():
    assert ledger.compare(1.0, 1.004, 0.005, "absolute")
    assert not ledger.compare(1.0, 1.006, 0.005, "absolute")
    assert ledger.compare(100.0, 100.4, 0.005, "relative")
    assert not ledger.compare(100.0, 100.6, 0.005, "relative")
    assert ledger.compare([0.45, 0.50], 0.47, 0.0, "absolute")
    assert not ledger.compare([0.45, 0.50], 0.52, 0.01, "absolute")
    assert ledger.compare([1.0, 2.0], [1.01, 1.99], 0.02, "absolute")
    assert not ledger.compare([0.45, 0.50], [0.5, 0.5], 0.005, "absolute")              # ends matched
    assert ledger.compare([0.45, 0.50], [0.5, 0.5], 0.005, "absolute", within=True)     # values inside
    assert not ledger.compare([0.45, 0.50], [0.3, 0.5], 0.005, "absolute", within=True)
    assert ledger.compare([1.0, 2.0, 3.0], [1.0, 2.001, 3.0], 0.002, "absolute")        # a column
    assert not ledger.compare([1.0, 2.0, 3.0], [1.0, 2.01, 3.0], 0.002, "absolute")
    assert ledger.compare(None, 7e-13, 1e-4, "absolute")                                 # an identity's gap
    assert not ledger.compare(None, 2e-4, 1e-4, "absolute")
    assert not ledger.compare(1.0, float("nan"), 0.5, "absolute")
    assert ledger.compare("stable", ("stable", True), None, "relative")
    assert not ledger.compare("stable", ("unstable", False), None, "relative")
    assert ledger.compare("stable", ("lost", None), None, "relative") is None


def test_figures_are_read_from_sources():
    assert ledger.figures_in("Figs 3.4.7-3.4.9") == ("3.4.7", "3.4.8", "3.4.9")
    assert ledger.figures_in("Appendix II (1969 paper), Figs 9-10") == ("II-9", "II-10")
    assert ledger.figures_in("section 3.3, Fig. 3.3.2") == ("3.3.2",)
