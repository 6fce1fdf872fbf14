"""gbcore: the physics of D. A. Boffey's thesis on flexibly supported gas journal bearings.

The package is dimensionless throughout, in the thesis' groups; physical units
enter only through :mod:`gbcore.model.units`.  Modules, one job each:

* :mod:`gbcore.model.units` — conversions between inch-lbf/SI data and the groups;
* :mod:`gbcore.thesis.cases` — the thesis' named parameter sets (design bearing, rig);
* :mod:`gbcore.thesis.oring_tests` — O-ring support properties;
* :mod:`gbcore.ledger` — the reproducibility ledger (claims in :mod:`gbcore.ledger.claims`);
* :mod:`gbcore.cli` — ``python -m gbcore``.

Plotting and widget modules are the only ones that import matplotlib or ipywidgets.
"""
__version__ = "0.1.0"
