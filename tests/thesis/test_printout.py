"""The printout of Fig. 3.3.1: the clean theory's thresholds against its brackets, and the thesis' procedure."""

from gbcore.theory import stability as st
from gbcore.thesis import printout
from tests.theory.stability.test_thresholds import DESIGN, Q, design_film


def test_printout_brackets_reference_theory(design_film):
    # Fig. 3.3.1: thresholds between Λ = 0.95 and 1.00 (K̄p = 10) and 1.10 and 1.20 (K̄p = 4), C̄p = 10.
    t10 = [t for t in st.thresholds(design_film, st.SupportedRotor(Q, 0.1, 10.0, 10.0), (0.5, 2.0))
           if t.kind == "onset"][0]
    assert 0.95 < t10.compressibility < 1.00 and t10.mode == "rotor"
    t4 = [t for t in st.thresholds(design_film, st.SupportedRotor(Q, 0.1, 4.0, 10.0), (0.5, 2.0))
          if t.kind == "onset"][0]
    # the honest gap: the clean theory puts it beyond the printout's bracket (notes §9), by about 0.1-0.2 in Λ
    assert 1.2 < t4.compressibility < 1.45


def test_thesis_procedure_reports_printout_columns():
    rows = printout.thesis_procedure(DESIGN, st.SupportedRotor(Q, 0.1, 10.0, 10.0), [0.6, 1.0], [0.136, 0.135])
    assert rows[0].error < 0 < rows[1].error          # stable at 0.60, unstable at 1.00, as printed
    assert rows[0].gamma > rows[1].gamma               # γΛ roughly constant along the root
