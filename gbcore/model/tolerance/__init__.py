"""Design under manufacturing tolerance: Monte Carlo and Sobol sensitivity of the whirl onset, on Dask.

* :mod:`.spec` — the ``[tolerances]`` table of a design file;
* :mod:`.sampling` — the designs (SALib's Saltelli scheme);
* :mod:`.design` — one design's first onset and verdict, continued from the nominal design;
* :mod:`.store` — the chunk files of a study (Parquet, resumable);
* :mod:`.result` — the statistics;
* ``worker`` — what a Dask worker loads once;
* :mod:`.study` — :func:`tolerance_study`, the designs as Dask tasks.

Examples
--------
>>> from gbcore.model.tolerance.spec import load_study_file
>>> nominal, tolerances = load_study_file("examples/rig-tolerances.toml")
>>> [t.key for t in tolerances]
['clearance', 'supply_pressure', 'discharge_coefficient', 'support_stiffness', 'support_damping']
"""
from .study import tolerance_study

__all__ = ["tolerance_study"]
