"""Physical units: the one layer where a bearing has dimensions.

* :mod:`.groups_si` — the thesis' dimensionless groups from SI quantities (their one home);
* :mod:`.units` — the thesis' inch-lbf-s units: conversions, and the groups from inch data through SI;
* :mod:`.bearing` — a bearing in physical units (SI, or pint Quantities at the door) and its groups;
* :mod:`.film_models` — the film models an analysis can use, by name;
* :mod:`.supports` — O-ring materials and frequency-dependent support models;
* :mod:`.bearing_file` — a bearing described in a TOML file (the design file);
* :mod:`.analysis` — the one stability pipeline: thresholds in rpm and Hz, synchronous speeds, a verdict;
* :mod:`.sweep` — the analysis repeated over the values of one quantity.

Examples
--------
>>> from gbcore.model.bearing import Bearing
>>> b = Bearing.from_toml("examples/rig.toml")
>>> g = b.groups()
>>> round(g.supply_pressure, 3), round(g.support_stiffness, 3)
(4.061, 2.795)
"""
