"""Checks of the theory by independent means (never evidence of agreement with the thesis).

* :mod:`.derivation` — the Reynolds equation to the G-function ODEs, symbolically (sympy);
* :mod:`.linearization` — the full Reynolds solution against the linearized film;
* :mod:`.eigenvalues` — thresholds from the eigenvalues of the time-domain system;
* :mod:`.ross_bridge` — the rotor–support system rebuilt in ROSS.

Examples
--------
>>> from gbcore.verify.ross_cases import CASES
>>> [c.figure for c in CASES][:3]
['Fig. 3.4.7', 'Fig. 3.4.7', 'Fig. 3.4.8']
"""
