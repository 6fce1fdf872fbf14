"""The thesis' own cases and studies, built on :mod:`gbcore.theory` and :mod:`gbcore.model`.

* :mod:`.cases` — the design bearing of section 3.4 and the rig of chapters 4-6, defined once;
* :mod:`.printout` — the sample printout of Fig. 3.3.1 and the thesis' own search procedure;
* :mod:`.maps` — the stability maps of section 3.4 (Figs 3.4.6-3.4.16) and the Lund check (Fig. 3.3.3);
* :mod:`.oring_tests` — the O-ring dynamic tests of chapter 5;
* :mod:`.rig` — the test rig of chapter 4 and the comparison with experiment of chapter 6;
* :mod:`.appendix2` — the 1969 paper's base case and the calibrations of what the OCR lost.

Examples
--------
>>> from gbcore.thesis.cases import design_groups
>>> from gbcore.model.analysis import analyse
>>> a = analyse(design_groups(support_stiffness=10.0, support_damping=10.0),
...             lambda_range=(0.4, 2.5))
>>> # the design bearing of section 3.4 (K̄p = C̄p = 10)
>>> round(float(a.first_onset.compressibility), 3)
0.979
"""
