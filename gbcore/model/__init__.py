"""Physical units: the one layer where a bearing has dimensions.

* :mod:`.units` — conversions between inch-lbf-s / SI data and the thesis' groups;
* :mod:`.bearing` — a bearing in physical units and its dimensionless groups;
* :mod:`.supports` — O-ring materials and frequency-dependent support models;
* :mod:`.design` — a bearing described in a TOML file and its analysis in rpm and Hz.
"""
