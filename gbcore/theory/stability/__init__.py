"""Threshold of translatory whirl of a rigid rotor in flexibly supported gas bearings (chapter 3).

The system of eqs 3.2.1-3.2.4, dimensionless throughout (the thesis' groups);
axes x along the steady line of centres, y 90° ahead in the sense of rotation.

Modules, one job each:

* :mod:`gbcore.theory.stability.system` — the rotor, sleeve and support (:class:`SupportedRotor`), the
  matrix and determinant of 3.2.4, the mode functions, mode shapes and the
  time-domain state matrix;
* :mod:`gbcore.theory.stability.loaded_film` — the film along a speed line (:class:`LoadedFilm`: ε₀ from
  the load at each Λ);
* ``thresholds`` (the module) — every threshold on a speed line (:func:`thresholds`,
  :func:`is_stable`);
* :mod:`gbcore.theory.stability.synchronous` — synchronous whirl speeds and the rigid-support critical mass;
* :mod:`gbcore.theory.stability.boundaries` — stability boundaries at fixed C̄p traced through folds;
* :mod:`gbcore.theory.stability.records` — a point of the (Λ, γ) plane, and records composing a record.

The names below are the public interface; each lives in exactly one of those modules.

Examples
--------
>>> from gbcore.theory.film import FilmParameters
>>> from gbcore.theory.stability import LoadedFilm, SupportedRotor, thresholds
>>> film = LoadedFilm(FilmParameters(5.0, 1.0, 1.0, line_feed_factor=1.5),
...                   load=0.2)
>>> rotor = SupportedRotor(rotor_mass=524.9, mass_ratio=0.1,
...                        support_stiffness=10.0, support_damping=10.0)
>>> [(t.kind, t.mode, round(float(t.compressibility), 3))
...  for t in thresholds(film, rotor, (0.4, 2.5))]
[('onset', 'rotor', 0.979)]
"""
from .boundaries import BoundaryCurve, BoundaryMap, Unresolved, trace_boundaries
from .loaded_film import LoadedFilm
from .records import PlanePoint, composes
from .synchronous import rigid_critical_mass, synchronous_whirl_speeds
from .system import (WHIRL_SENSES, ModeShape, SupportedRotor, determinant, mode_functions,
                     mode_functions_of_eigen_impedances, mode_impedances, mode_shape, null_vector, required_support,
                     rotor_inertia, state_matrix, support_impedance, system_matrix)
from .thresholds import (ImpedanceGrid, Threshold, ThresholdSearch, ThresholdSearchError, check_gamma_range,
                         grid_lines, is_stable, search_thresholds, thresholds)

__all__ = [
    "BoundaryCurve", "BoundaryMap", "Unresolved", "trace_boundaries", "LoadedFilm", "rigid_critical_mass",
    "synchronous_whirl_speeds", "WHIRL_SENSES", "ModeShape", "SupportedRotor", "determinant", "mode_functions",
    "mode_functions_of_eigen_impedances", "mode_impedances", "mode_shape", "null_vector", "required_support",
    "rotor_inertia", "state_matrix", "support_impedance", "system_matrix", "ImpedanceGrid", "Threshold",
    "ThresholdSearch", "ThresholdSearchError", "is_stable", "search_thresholds", "thresholds", "grid_lines",
    "check_gamma_range",
    "PlanePoint", "composes",
]
