"""gbcore: the physics of D. A. Boffey's thesis on flexibly supported gas journal bearings.

The front door is four names:

* :class:`Bearing` — one gas journal bearing with its rotor share and its
  support, in physical units (SI inside; :meth:`Bearing.from_inch` and
  :meth:`Bearing.from_toml` for the thesis' units and the design-file format);
  :meth:`Bearing.groups` gives its dimensionless :class:`Groups`;
* :func:`analyse` — every threshold of translatory whirl, the synchronous whirl
  speeds and the stability of an operating speed, as an :class:`Analysis`
  (its verdict an :class:`OperatingVerdict`; the film model by name, a key of
  :data:`FILM_MODELS`);
* :func:`sweep` — the analysis of a bearing at each value of one quantity, as a
  :class:`Sweep` (``to_frame()``, ``plot()``).
* :func:`tolerance_study` — the same under manufacturing tolerance: the unstable
  fraction at the operating speed, the onset quantiles and the Sobol indices.

The package is built in layers, each importing only those below it:
:mod:`gbcore.theory` (the dimensionless physics), :mod:`gbcore.model`
(physical units: the bearing, its supports, the analysis), :mod:`gbcore.thesis`
(the thesis' cases and studies), :mod:`gbcore.verify` (independent checks),
:mod:`gbcore.ledger` (the reproducibility ledger), :mod:`gbcore.views`
(figures and explorers; the only layer that imports matplotlib or ipywidgets)
and :mod:`gbcore.cli` (``python -m gbcore``).

Examples
--------
>>> import gbcore
>>> b = gbcore.Bearing.from_toml("examples/rig.toml")     # one bearing of the thesis' rig, on Viton O-rings
>>> a = gbcore.analyse(b, speed_rpm=30000)
>>> round(a.first_onset_rpm), a.first_onset.mode, a.verdict.stable
(35399, 'rotor', True)
>>> # N s/m
>>> s = gbcore.sweep(b, speed_rpm=30000, support_damping=[2000.0, 4000.0])
>>> [round(x.first_onset_rpm) for x in s.analyses]
[29550, 35301]
"""
__version__ = "0.2.0"

__all__ = ["Bearing", "Groups", "Gas", "Support", "analyse", "Analysis", "ThresholdSpeed", "OperatingVerdict",
           "FILM_MODELS", "sweep", "Sweep", "tolerance_study"]

_FRONT_DOOR = {"Bearing": "bearing", "Groups": "bearing", "Gas": "bearing", "Support": "bearing",
               "FILM_MODELS": "film_models", "analyse": "analysis", "Analysis": "analysis",
               "ThresholdSpeed": "analysis", "OperatingVerdict": "analysis", "sweep": "sweep", "Sweep": "sweep",
               "tolerance_study": "tolerance"}


def __getattr__(name):
    """The front-door names, imported on first use (so that ``python -m gbcore`` starts at once)."""
    if name in _FRONT_DOOR:
        import importlib

        module = importlib.import_module(f".model.{_FRONT_DOOR[name]}", __name__)
        value = getattr(module, name)
        globals()[name] = value
        return value
    raise AttributeError(f"module 'gbcore' has no attribute {name!r}")


def __dir__():
    return sorted(list(globals()) + list(_FRONT_DOOR))
