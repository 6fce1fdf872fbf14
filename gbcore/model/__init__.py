"""Physical units: the one layer where a bearing has dimensions.

* :mod:`.units` — conversions between inch-lbf-s / SI data and the thesis' groups;
* :mod:`.bearing` — a bearing in physical units and its dimensionless groups;
* :mod:`.supports` — O-ring materials and frequency-dependent support models;
* :mod:`.bearing_file` — a bearing described in a TOML file (the design file);
* :mod:`.analysis` — the one stability pipeline: thresholds in rpm and Hz, synchronous speeds, a verdict.
"""
