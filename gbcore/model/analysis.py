"""The one stability pipeline: a bearing's (or its groups') thresholds, synchronous speeds and verdict.

:func:`analyse` takes a :class:`gbcore.model.bearing.Bearing` (physical units)
or its :class:`gbcore.model.bearing.Groups`, forms the film along the speed
line (ε₀ from the static load at each Λ), finds **every** threshold of
translatory whirl in the search window (:func:`gbcore.theory.stability.thresholds`),
the rigid-body synchronous whirl speeds, and, for an operating speed, whether
the bearing is stable there and by what margin.  The design calculator, the
rig of chapter 6, the section 3.4 maps' speed lines and the explorers all go
through it.

The theory is the thesis' (Lund's linearized ph film, the translatory whirl
of a rigid rotor in flexibly supported sleeves, chapter 3) and carries its
limits: a rigid rotor, translatory (cylindrical) whirl only, an isoelastic
support with viscous damping.

Examples
--------
>>> from gbcore import Bearing, analyse
>>> a = analyse(Bearing.from_toml("examples/rig.toml"), speed_rpm=30000)
>>> round(a.verdict.margin_rpm), round(a.verdict.margin_percent, 1)
(5399, 18.0)

In groups alone (no physical speed scale), with a Λ window:

>>> from gbcore.thesis.cases import design_groups
>>> a = analyse(design_groups(support_stiffness=10.0, support_damping=10.0), lambda_range=(0.4, 2.5))
>>> t = a.first_onset
>>> float(round(t.compressibility, 3)), t.kind, t.mode
(0.979, 'onset', 'rotor')

The pieces one by one, on the rig (what :func:`analyse` does in order):

>>> b = Bearing.from_toml("examples/rig.toml")
>>> g = b.groups()
>>> window = search_window(g, 30000.0, None)
>>> film, search, found = find_thresholds(g, g.film_parameters(), window, DEFAULT_GAMMA_RANGE)
>>> {k: round(v, 4) for k, v in synchronous_speeds(film, g.rotor(), window).items()}
{'lower': 0.1402, 'upper': 0.5952}
>>> v = operating_verdict(g, film, search, found, g.compressibility(30000.0), 30000.0)
>>> v.stable, round(v.nearest_threshold_rpm), round(v.margin_percent, 1)
(True, 35399, 18.0)
>>> notes, valid = analysis_warnings(g, b, g.film_parameters(), search, found, v, "linearized")
>>> valid, [" ".join(n.split()[:4]) for n in notes]      # ε₀ lies above where the linearized film is trusted
(False, ['O-ring properties are the', 'for Λ in [0.01988,', 'ε0 = 0.321 exceeds'])
"""
from __future__ import annotations

import warnings
from contextlib import contextmanager
from dataclasses import dataclass, field, fields
from functools import lru_cache

from ..theory import film as _film
from ..theory import stability as _st
from ..theory.checks import check_choice, check_positive
from .bearing import Bearing, Groups
from .film_models import renamed_keyword, resolve_film_model
from . import units

__all__ = ["analyse", "Analysis", "ThresholdSpeed", "OperatingVerdict", "DEFAULT_GAMMA_RANGE", "search_window",
           "find_thresholds", "synchronous_speeds", "operating_verdict", "analysis_warnings", "CompilationNotice"]

#: γ window of the threshold search (whirl ratios 1/γ from 0.67 to 50)
DEFAULT_GAMMA_RANGE = (0.02, 1.5)


@_st.composes("threshold", _st.Threshold)
@dataclass(frozen=True)
class ThresholdSpeed:
    """One threshold of translatory whirl, in Λ and, where the speed scale is known, in rpm and Hz.

    Attributes
    ----------
    threshold : gbcore.theory.stability.Threshold
        The threshold itself (dimensionless): its fields read as attributes of this record
        (``compressibility`` Λ, ``gamma`` γ = ν/ω, ``kind`` "onset" or "cessation", ``whirl``, ``mode``,
        ``branch``, ``eccentricity`` ε₀, ``sleeve_energy_share``, ``residual``).
    speed_rpm, whirl_frequency_hz : float or None
        Journal speed (rpm) and whirl frequency γN/60 (Hz); None without a speed scale.

    Examples
    --------
    >>> t = _st.Threshold(1.0, 0.5, "onset", "forward", "rotor", "lower", 0.1, 0.2, 0.0)
    >>> ts = ThresholdSpeed(t, 60000.0, 500.0)
    >>> ts.compressibility, ts.kind, ts.whirl_frequency_hz
    (1.0, 'onset', 500.0)
    """

    threshold: _st.Threshold
    speed_rpm: float | None = None
    whirl_frequency_hz: float | None = None

    def as_dict(self) -> dict:
        return {"speed_rpm": self.speed_rpm, "whirl_frequency_hz": self.whirl_frequency_hz, "gamma": self.gamma,
                "lambda": self.compressibility, "kind": self.kind, "whirl": self.whirl, "mode": self.mode,
                "branch": self.branch, "eps0": self.eccentricity, "sleeve_energy_share": self.sleeve_energy_share,
                "residual": self.residual}


@dataclass(frozen=True)
class OperatingVerdict:
    """Stability at an operating speed, and the margin to the threshold that would change it.

    (The ledger's verdict on a claim is another thing: :mod:`gbcore.ledger`.)

    Attributes
    ----------
    speed_rpm, compressibility, eccentricity : float
        The operating point (rpm, Λ, ε₀).
    stable : bool
        Whether the bearing is stable there (the onsets below it cancelled by as many cessations).
    nearest_threshold_rpm : float or None
        The next onset above (stable) or the last onset below (unstable); None: no onset up to the top of the
        window.
    margin_rpm, margin_percent : float or None
        nearest − speed (positive when stable), in rpm and in per cent of the speed.
    stable_to_rpm : float or None
        For a stable speed with no onset above it in the window: the top of the window, rpm.
    nearest_threshold_compressibility : float or None
        The nearest threshold as Λ (always known, with or without a speed scale).

    Examples
    --------
    >>> v = OperatingVerdict(30000.0, 0.497, 0.321, True, 35399.0, 5399.0, 18.0, None, 0.586)
    >>> v.as_dict()["margin_rpm"], v.as_dict()["nearest_threshold_lambda"]
    (5399.0, 0.586)
    """

    speed_rpm: float | None
    compressibility: float
    eccentricity: float
    stable: bool
    nearest_threshold_rpm: float | None
    margin_rpm: float | None
    margin_percent: float | None
    stable_to_rpm: float | None
    nearest_threshold_compressibility: float | None = None

    def as_dict(self) -> dict:
        return {"speed_rpm": self.speed_rpm, "lambda": self.compressibility, "eps0": self.eccentricity,
                "stable": self.stable, "nearest_threshold_rpm": self.nearest_threshold_rpm,
                "margin_rpm": self.margin_rpm, "margin_percent": self.margin_percent,
                "stable_to_rpm": self.stable_to_rpm,
                "nearest_threshold_lambda": self.nearest_threshold_compressibility}


@dataclass(frozen=True)
class Analysis:
    """What :func:`analyse` finds (speeds in rpm, frequencies in Hz where the speed scale is known).

    Attributes
    ----------
    groups : Groups
        The dimensionless groups analysed.
    bearing : Bearing or None
        The physical bearing, when one was given.
    film_model : str
        Name of the film model (``"reference"``: the clean theory).
    lambda_range : tuple
        (lowest, highest) Λ searched.
    gamma_range : tuple
        (lowest, highest) γ searched.
    thresholds : tuple of ThresholdSpeed
        Every threshold in the window, by Λ.
    synchronous_compressibility : dict
        {"lower": Λ, "upper": Λ}: the rigid-body synchronous whirl speeds (None where absent).
    verdict : OperatingVerdict or None
        At the operating speed, when one was given.
    warnings : tuple of str
        What the numbers rest on and where they may be off (a part of the window not searched, a state
        beyond the eccentricity where the linearized film is trusted, O-ring data used out of their range).
    valid : bool
        False when the whole window could not be searched, or a threshold or the operating point lies
        beyond :data:`gbcore.theory.film.VALID_ECCENTRICITY`; the warnings say why.

    Examples
    --------
    >>> import gbcore
    >>> a = gbcore.analyse(gbcore.Bearing.from_toml("examples/rig.toml"), speed_rpm=10000, max_speed_rpm=20000)
    >>> a.first_onset_rpm is None, a.searched_to_rpm          # no onset up to 20,000 rpm
    (True, 20000.0)
    """

    groups: Groups
    bearing: Bearing | None
    film_model: str
    lambda_range: tuple
    gamma_range: tuple
    thresholds: tuple
    synchronous_compressibility: dict
    verdict: OperatingVerdict | None = None
    warnings: tuple = field(default_factory=tuple)
    valid: bool = True

    @property
    def first_onset(self) -> ThresholdSpeed | None:
        """The lowest onset of instability in the window (None: no onset up to :attr:`searched_to_rpm`)."""
        return next((t for t in self.thresholds if t.kind == "onset"), None)

    @property
    def first_onset_rpm(self) -> float | None:
        """Speed of :attr:`first_onset`, rpm.

        None means "no onset up to :attr:`searched_to_rpm`" (the search went no higher), or no speed scale.
        """
        t = self.first_onset
        return None if t is None else t.speed_rpm

    @property
    def searched_to_rpm(self) -> float | None:
        """How far the threshold search went: the speed at the top of the window, rpm (None without a
        speed scale; the window's top as Λ is ``lambda_range[1]``)."""
        rpm = self.search_rpm
        return None if rpm is None else rpm[1]

    @property
    def search_rpm(self) -> tuple | None:
        """The window in rpm (None without a speed scale)."""
        if self.groups.rpm_per_compressibility is None:
            return None
        return tuple(self.groups.speed_rpm_at(x) for x in self.lambda_range)

    @property
    def synchronous_rpm(self) -> dict:
        """{"lower": rpm, "upper": rpm}: the synchronous whirl speeds (their whirl frequency in Hz is rpm/60)."""
        if self.groups.rpm_per_compressibility is None:
            return {k: None for k in self.synchronous_compressibility}
        return {k: (None if v is None else self.groups.speed_rpm_at(v))
                for k, v in self.synchronous_compressibility.items()}

    def as_dict(self) -> dict:
        """JSON-ready form (the keys of ``python -m gbcore design --json``)."""
        b = self.bearing
        return {
            "title": b.title if b else self.groups.source, "units": b.unit_system if b else None,
            "file": (b.source or None) if b else None,
            "film_model": self.film_model, "support": b.support.label if b else None,
            "supply_gauge_psi": b.supply_gauge_pressure / units.PASCAL_PER_PSI if b else None,
            "groups": self.groups.as_dict(),
            "search_rpm": None if self.search_rpm is None else list(self.search_rpm),
            "search_lambda": list(self.lambda_range),
            "searched_to_rpm": self.searched_to_rpm,
            "thresholds": [t.as_dict() for t in self.thresholds],
            "first_onset_rpm": self.first_onset_rpm,
            "synchronous": {k: (None if v is None else {"speed_rpm": v, "whirl_frequency_hz": v / 60.0})
                            for k, v in self.synchronous_rpm.items()},
            "operating": None if self.verdict is None else self.verdict.as_dict(),
            "valid": self.valid, "warnings": list(self.warnings),
        }

    def report(self) -> str:
        """A short text report (speeds in rpm, frequencies in Hz, the groups for reference)."""
        return format_report(self.as_dict())


class CompilationNotice(UserWarning):
    """Said once per process when an analysis must first compile the film kernels (numba, cached on disk).

    Examples
    --------
    Silenced like any warning:

    >>> import warnings
    >>> with warnings.catch_warnings():
    ...     warnings.simplefilter("ignore", CompilationNotice)
    ...     warnings.warn("compiling", CompilationNotice)      # (nothing is shown)
    """


_compilation_announced = False


@contextmanager
def _compilation_notice():
    """Warn once (:class:`CompilationNotice`) if numba really compiles a kernel (not a load from its cache)."""
    if _compilation_announced:
        yield
        return
    from numba.core import event

    class _Once(event.Listener):
        def on_start(self, ev):
            global _compilation_announced
            if not _compilation_announced:
                _compilation_announced = True
                # one line, from "gbcore" (not from the numba frame that triggers it)
                warnings.warn_explicit("compiling the film and mode kernels (numba) for this machine, once; this "
                                       "takes a few seconds and is cached on disk", CompilationNotice, "gbcore", 0,
                                       module="gbcore")

        def on_end(self, ev):
            pass

    with event.install_listener("numba:compile", _Once()):
        yield


def search_window(groups: Groups, speed_rpm: float | None, max_speed_rpm: float | None) -> tuple[float, float]:
    """The Λ window of the threshold search: up to max_speed, else 2 × the operating speed, else Λ = 3.

    Examples
    --------
    >>> from gbcore.thesis.cases import design_groups
    >>> search_window(design_groups().with_(rpm_per_compressibility=60000.0), 30000.0, None)
    (0.02, 1.0)
    """
    if max_speed_rpm is not None:
        hi = groups.compressibility(max_speed_rpm)
    elif speed_rpm is not None:
        hi = groups.compressibility(2.0 * speed_rpm)
    else:
        hi = 3.0
    return (min(0.05, hi / 50.0), hi)


@lru_cache(maxsize=128)
def _film_and_grid(params: _film.FilmParameters, load: float, lambda_range: tuple, gamma_range: tuple):
    lf = _st.LoadedFilm(params, load=load) if load > 0 else _st.LoadedFilm(params, eps0=0.0)
    return lf, _st.ImpedanceGrid.build(lf, lambda_range, gamma_range)


def _threshold_of(t) -> _st.Threshold:
    """``t`` as the one threshold record (a full-film threshold carries the same fields and more)."""
    if isinstance(t, _st.Threshold):
        return t
    return _st.Threshold(*(getattr(t, f.name) for f in fields(_st.Threshold)))


def find_thresholds(groups: Groups, params: _film.FilmParameters, window: tuple, gamma_window: tuple,
                    grid: _st.ImpedanceGrid | None = None, film: str = "linearized", *, bearing: Bearing | None = None,
                    speed_rpm: float | None = None, compressibility: float | None = None):
    """Every threshold in the window (search, section 3.3), in Λ and, with a speed scale, rpm and Hz.

    Returns ``(loaded film, search, thresholds)``: the :class:`~gbcore.theory.stability.LoadedFilm`,
    the :class:`~gbcore.theory.stability.ThresholdSearch` (what was searched) and a tuple of
    :class:`ThresholdSpeed`; ``film="full"`` polishes each on the full Reynolds equation.
    Raises :class:`~gbcore.theory.stability.ThresholdSearchError` when a root could not be resolved, and
    ValueError, naming the load and the bearing's capacity, when the film cannot carry the load in the
    window or at the operating point (``speed_rpm`` or ``compressibility``; ``bearing`` names the load as
    its file gives it).

    Examples
    --------
    >>> from gbcore.thesis.cases import design_groups
    >>> g = design_groups(support_stiffness=10.0, support_damping=10.0)
    >>> _, search, found = find_thresholds(g, g.film_parameters(), (0.4, 2.5), DEFAULT_GAMMA_RANGE)
    >>> search.complete, [(float(round(t.compressibility, 3)), t.kind) for t in found][:1]
    (True, [(0.979, 'onset')])
    """
    rotor = groups.rotor()
    if grid is not None and grid.film.params == params and grid.film.load == (groups.load or None):
        lf = grid.film
    else:
        lf, grid = _film_and_grid(params, groups.load, window, gamma_window)
    _check_load(lf, groups, bearing, window, speed_rpm, compressibility)
    search = _st.search_thresholds(lf, rotor, window, gamma_window, grid=grid)
    if search.unresolved:
        raise _st.ThresholdSearchError("threshold search: " + "; ".join(search.problems()),
                                       0.5 * sum(search.unresolved[0][0]), 0.5 * sum(search.unresolved[0][1]),
                                       search.thresholds)
    found = list(search.thresholds)
    if film == "full":
        from ..theory.reynolds_dynamic import full_film_thresholds

        found = full_film_thresholds(params, rotor, window, gamma_window, load=groups.load if groups.load > 0
                                     else None, eps0=None if groups.load > 0 else 0.0)
    out = []
    for t in found:
        rpm = None if groups.rpm_per_compressibility is None else groups.speed_rpm_at(t.compressibility)
        out.append(ThresholdSpeed(_threshold_of(t), rpm,
                                  None if rpm is None else float(t.gamma * units.frequency_hz_from_rpm(rpm))))
    return lf, search, tuple(out)


def synchronous_speeds(film: _st.LoadedFilm, rotor: _st.SupportedRotor, window: tuple) -> dict:
    """The rigid-body synchronous whirl speeds as Λ, {"lower", "upper"} (Fig. 3.4.15), looked for up to
    the top of the window or Λ = 3, whichever is higher.

    Examples
    --------
    The design case of section 3.4, its film carrying the static load; only the lower synchronous speed
    lies below Λ = 3:

    >>> from gbcore.thesis.cases import design_groups
    >>> from gbcore.theory.stability import LoadedFilm
    >>> g = design_groups(support_stiffness=10.0, support_damping=10.0)
    >>> film = LoadedFilm(g.film_parameters(), load=g.load)
    >>> sync = synchronous_speeds(film, g.rotor(), (0.4, 2.5))
    >>> {k: (None if v is None else round(float(v), 3)) for k, v in sync.items()}
    {'lower': 0.441, 'upper': None}
    """
    return _st.synchronous_whirl_speeds(film, rotor, (window[0], max(window[1], 3.0)), n=80)


def operating_verdict(groups: Groups, film: _st.LoadedFilm, search, thresholds: tuple, compressibility: float,
                      speed_rpm: float | None = None) -> OperatingVerdict:
    """Stability at Λ = ``compressibility`` (the speed ``speed_rpm``, if given), by counting the onsets and
    cessations below it, and the margin to the nearest onset.

    ``search`` is the :class:`~gbcore.theory.stability.ThresholdSearch` that found ``thresholds``; a part of
    the window below the operating point that could not be searched makes the verdict undecidable
    (ValueError).

    Examples
    --------
    The design case of section 3.4 has one onset, near Λ = 0.98 (about 35,000 rpm); 21,000 rpm lies
    below it:

    >>> from gbcore.thesis.cases import design_groups
    >>> g = design_groups(support_stiffness=10.0, support_damping=10.0)
    >>> film, search, found = find_thresholds(g, g.film_parameters(), (0.4, 2.5), DEFAULT_GAMMA_RANGE)
    >>> v = operating_verdict(g, film, search, found, g.compressibility(21000.0), 21000.0)
    >>> v.stable, round(v.nearest_threshold_rpm), round(v.margin_rpm), round(v.margin_percent, 1)
    (True, 34985, 13985, 66.6)

    Above the onset the verdict turns, and the margin is negative:

    >>> v = operating_verdict(g, film, search, found, g.compressibility(42000.0), 42000.0)
    >>> v.stable, round(v.margin_rpm)
    (False, -7015)
    """
    lam = compressibility
    below = [(a, b) for a, b in search.undefined if a <= lam]
    if below:
        raise ValueError(f"the film cannot represent the state for Λ in [{below[0][0]:.4g}, {below[0][1]:.4g}] "
                         f"(it cannot carry the load there), so the stability at Λ = {lam:.4g} cannot be "
                         "decided by counting the thresholds below it")
    stable = _st.is_stable(film, groups.rotor(), lam, found=[t.threshold for t in thresholds])
    onsets = [t.compressibility for t in thresholds if t.kind == "onset"]
    if stable:
        nearest = min((x for x in onsets if x > lam), default=None)
    else:
        nearest = max(x for x in onsets if x < lam)
    scaled = groups.rpm_per_compressibility is not None

    def to_rpm(x):
        return None if x is None or not scaled else groups.speed_rpm_at(x)

    near_rpm = to_rpm(nearest)
    margin = None if near_rpm is None or speed_rpm is None else near_rpm - speed_rpm
    pct = None if margin is None else 100.0 * margin / speed_rpm
    return OperatingVerdict(None if speed_rpm is None else float(speed_rpm), float(lam),
                            float(film.eccentricity(lam)), bool(stable), near_rpm, margin, pct,
                            to_rpm(search.lambda_range[1]) if (stable and nearest is None) else None, nearest)


def analysis_warnings(groups: Groups, bearing: Bearing | None, params: _film.FilmParameters, search,
                      thresholds: tuple, verdict: OperatingVerdict | None, film: str) -> tuple[tuple, bool]:
    """What the numbers rest on and where they may be off, and whether the result is valid: ``(warnings, valid)``.

    A part of the window not searched, the full film's limits, O-ring data used away from where they were
    measured, unchoked restrictors, and a state beyond :data:`gbcore.theory.film.VALID_ECCENTRICITY`.

    Examples
    --------
    The design case of section 3.4, as groups: the whole window was searched and the film stays where
    it is trusted, so there is nothing to say:

    >>> from gbcore.thesis.cases import design_groups
    >>> g = design_groups(support_stiffness=10.0, support_damping=10.0)
    >>> params = g.film_parameters()
    >>> film, search, found = find_thresholds(g, params, (0.4, 2.5), DEFAULT_GAMMA_RANGE)
    >>> v = operating_verdict(g, film, search, found, 0.6)
    >>> analysis_warnings(g, None, params, search, found, v, "linearized")
    ((), True)

    With the full Reynolds film the result says what was and was not polished:

    >>> notes, valid = analysis_warnings(g, None, params, search, found, v, "full")
    >>> valid, notes[0][:40]
    (True, 'full Reynolds film: every threshold of t')
    """
    out = list(search.problems())
    if film == "full":
        out.append("full Reynolds film: every threshold of the linearized film polished on the full equation; "
                   "the synchronous speeds and the operating eccentricity are the linearized film's")
    if bearing is not None and "O-ring" in bearing.support.label:
        out.append("O-ring properties are the thesis' measurements on its own BS 225 rings near 130-250 Hz; "
                   "another ring size or frequency needs its own k and c")
    if groups.supply_pressure > 1.0 and groups.feeding_parameter > 0 and not params.feed_solution().choked:
        out.append("the restrictors are not choked: the line-feed factor λ affects the result")
    eps_seen = [] if film == "full" else (
        [t.eccentricity for t in thresholds] + ([verdict.eccentricity] if verdict is not None else []))
    film_valid, film_warnings = _film.validity(eps_seen) if eps_seen else (True, [])
    if film != "full":                  # judged over every Λ searched too, not only where something was found
        film_valid = film_valid and search.validity.valid
        film_warnings = list(search.validity.warnings) + list(film_warnings)
    return tuple(out + list(film_warnings)), film_valid and search.complete


def _operating_point(groups: Groups, speed_rpm, compressibility, max_speed_rpm, lambda_range, gamma_range):
    """Check the operating point and the window; returns (Λ window, γ window, operating Λ or None)."""
    if speed_rpm is not None and compressibility is not None:
        raise ValueError("give the operating point as speed_rpm or as compressibility, not both")
    if compressibility is not None:
        check_positive("compressibility Λ", compressibility)
    if speed_rpm is not None:
        check_positive("speed_rpm", speed_rpm, "rpm")
        if max_speed_rpm is not None and lambda_range is None and max_speed_rpm <= speed_rpm:
            raise ValueError(f"speed_rpm ({speed_rpm:g}) must be below the top of the search, max_speed_rpm "
                             f"({max_speed_rpm:g} rpm)")
    if max_speed_rpm is not None:
        check_positive("max_speed_rpm", max_speed_rpm, "rpm")
    if lambda_range is None:
        if groups.rpm_per_compressibility is None and (speed_rpm is not None or max_speed_rpm is not None):
            raise ValueError("speeds in rpm need a physical bearing (these groups carry no speed scale); "
                             "give lambda_range instead")
        window = search_window(groups, speed_rpm, max_speed_rpm) if groups.rpm_per_compressibility else (0.05, 3.0)
    else:
        window = _film.check_lambda_range(lambda_range)
    lam = groups.compressibility(speed_rpm) if speed_rpm is not None else compressibility
    return tuple(window), _st.check_gamma_range(gamma_range), lam


@renamed_keyword("model")
def analyse(subject, speed_rpm: float | None = None, film_model=None, *, compressibility: float | None = None,
            max_speed_rpm: float | None = None, lambda_range=None, gamma_range=DEFAULT_GAMMA_RANGE,
            increments: int | None = None, synchronous: bool = True, grid: _st.ImpedanceGrid | None = None,
            film: str = "linearized") -> Analysis:
    """Every threshold of a bearing, its synchronous whirl speeds and the stability of an operating speed.

    In pieces: the window (:func:`search_window`), the search (:func:`find_thresholds`, section 3.3), the
    synchronous speeds (:func:`synchronous_speeds`), the verdict (:func:`operating_verdict`), the warnings
    (:func:`analysis_warnings`).  Returns an :class:`Analysis`; its ``first_onset_rpm`` None means no onset
    up to ``searched_to_rpm``.

    Parameters
    ----------
    subject : Bearing or Groups
        The bearing (its :meth:`~gbcore.model.bearing.Bearing.groups` are formed once) or its groups.
    speed_rpm, compressibility : float, optional
        The operating point in rpm (default the bearing's ``speed_rpm``) or, for groups without a speed
        scale, as Λ; not both.
    film_model : str or FilmModel, optional
        A key of :data:`gbcore.model.film_models.FILM_MODELS`; default the bearing's, or "reference" (the
        clean theory).  ``model=`` is its old name, still accepted with a DeprecationWarning.
    max_speed_rpm : float, optional
        Top of the search, rpm; default the bearing's ``max_speed_rpm``, else 2 × the operating speed, else Λ = 3.
    lambda_range, gamma_range : (float, float)
        The Λ window instead of ``max_speed_rpm``; the γ window.
    increments : int, optional
        Axial increments of the G-function march; default the bearing's (10).
    synchronous : bool
        Whether to find the synchronous whirl speeds.
    grid : ImpedanceGrid, optional
        A film impedance grid of the same film to reuse; by default one is built (and cached) for the window.
    film : {"linearized", "full"}
        Lund's linearized film (default), or each threshold polished on the full Reynolds equation
        (:func:`gbcore.theory.reynolds_dynamic.full_film_thresholds`; the synchronous speeds and ε₀ stay linearized).

    Examples
    --------
    >>> import gbcore
    >>> a = gbcore.analyse(gbcore.Bearing.from_toml("examples/rig.toml"), speed_rpm=30000)
    >>> round(a.first_onset_rpm), a.first_onset.kind, a.verdict.stable, round(a.verdict.margin_rpm)
    (35399, 'onset', True, 5399)
    """
    if isinstance(subject, Bearing):
        bearing, groups = subject, subject.groups()
        speed_rpm = subject.speed_rpm if speed_rpm is None else speed_rpm
        max_speed_rpm = subject.max_speed_rpm if max_speed_rpm is None else max_speed_rpm
        film_model = subject.film_model if film_model is None else film_model
        increments = subject.increments if increments is None else increments
    elif isinstance(subject, Groups):
        bearing, groups = None, subject
    else:
        raise ValueError(f"subject must be a Bearing or Groups; got {type(subject).__name__}")
    model = resolve_film_model("reference" if film_model is None else film_model)
    window, gamma_window, lam = _operating_point(groups, speed_rpm, compressibility, max_speed_rpm, lambda_range,
                                                 gamma_range)
    check_choice("film", film, ("linearized", "full"))
    params = groups.film_parameters(model, 10 if increments is None else increments)
    with _compilation_notice():
        lf, search, found = find_thresholds(groups, params, window, gamma_window, grid, film, bearing=bearing,
                                            speed_rpm=speed_rpm, compressibility=compressibility)
        sync = (synchronous_speeds(lf, groups.rotor(), window) if synchronous else {"lower": None, "upper": None})
        verdict = None if lam is None else operating_verdict(groups, lf, search, found, lam, speed_rpm)
    notes, valid = analysis_warnings(groups, bearing, params, search, found, verdict, film)
    return Analysis(groups, bearing, model.name + ("" if film == "linearized" else ", full film"), window,
                    gamma_window, found, sync, verdict, notes, valid)


def _check_load(lf, groups: Groups, bearing, window: tuple, speed_rpm, compressibility) -> None:
    """Refuse a load the film cannot carry in the window, or at the operating point: never "stable" there.

    (:func:`gbcore.theory.stability.validity.check_load_carried`; for a bearing the message names the load
    as a design file gives it, rotor.load, or the rotor's weight when the file gives none, in its units.)
    """
    import numpy as np

    from ..theory.stability.validity import check_load_carried

    name, unit = "load W̄", None
    if bearing is not None:
        name = "load W̄ (rotor.load; by default the rotor's weight)"
        per = bearing.gas.ambient_pressure * bearing.length * bearing.diameter     # N per W̄ = W/(p_a L D)
        unit = (per / units.NEWTON_PER_LBF, "lbf") if bearing.unit_system == "inch" else (per, "N")
    check_load_carried(lf, np.geomspace(*window, 9), name=name, unit=unit)
    if speed_rpm is not None or compressibility is not None:
        lam = groups.compressibility(speed_rpm) if speed_rpm is not None else compressibility
        where = f"the operating speed, {speed_rpm:,.0f} rpm (Λ = {lam:.4g})" if speed_rpm is not None else ""
        check_load_carried(lf, [lam], name=name, where=where, unit=unit)


def format_report(out: dict) -> str:
    """A short text report of an :class:`Analysis` (given as its ``as_dict()``): speeds in rpm, or as Λ for
    groups without a speed scale.

    Examples
    --------
    >>> from gbcore.thesis.cases import design_groups
    >>> g = design_groups(support_stiffness=10.0, support_damping=10.0).with_(rpm_per_compressibility=None)
    >>> a = analyse(g, lambda_range=(0.4, 2.5), compressibility=1.0)
    >>> print("\\n".join(format_report(a.as_dict()).splitlines()[4:7]))
      thresholds searched Λ = 0.4-2.5:
            Λ = 0.9795  onset     (γ = 0.448, forward rotor mode)
      at (Λ = 1.0000, ε0 = 0.122): UNSTABLE; last onset at Λ = 0.9795
    """
    g = out["groups"]
    top_lam = out["search_lambda"][1]

    def at(rpm, lam) -> str:
        return f"Λ = {lam:.4g}" if rpm is None else f"{rpm:,.0f} rpm"

    kp = "rigid" if g["support_stiffness"] is None else f"{g['support_stiffness']:.3f}"
    lines = [out["title"]]
    if out["supply_gauge_psi"] is not None:
        lines += [f"  support: {out['support']}",
                  f"  supply {out['supply_gauge_psi']:.2f} psig; film model: {out['film_model']} "
                  + (f"(file in {out['units']} units)" if out.get("file") else f"(given in {out['units']} units)")]
    else:
        lines.append(f"  film model: {out['film_model']} (given as dimensionless groups)")
    lines += [f"  groups: Ps = {g['supply_pressure']:.4f}, Λs = {g['feeding_parameter']:.4f}, "
              f"λ = {g['line_feed_factor']:.3f}, CD = {g['discharge_coefficient']:.2f}, "
              f"L/D = {g['length_to_diameter']:.3f}",
              f"          W = {g['load']:.4f}, Q = {g['rotor_mass']:.2f}, m = {g['mass_ratio']:.4f}, "
              f"Kp = {kp}, Cp = {g['support_damping']:.3f}"]
    rpm = out["search_rpm"]
    hi = at(None if rpm is None else rpm[1], top_lam)
    lines.append(f"  thresholds searched Λ = {out['search_lambda'][0]:.4g}-{top_lam:.4g}:" if rpm is None
                 else f"  thresholds searched {rpm[0]:,.0f}-{rpm[1]:,.0f} rpm:")
    if not out["thresholds"]:
        lines.append(f"    none: no threshold up to {hi} (the top of the search)")
    for t in out["thresholds"]:
        whirl = "" if t["whirl_frequency_hz"] is None else f"  whirl {t['whirl_frequency_hz']:8.1f} Hz"
        lines.append(f"    {at(t['speed_rpm'], t['lambda']):>14}  {t['kind']:<9}{whirl} "
                     f"(γ = {t['gamma']:.3f}, {t['whirl']} {t['mode']} mode)")
    if out["thresholds"] and not any(t["kind"] == "onset" for t in out["thresholds"]):
        lines.append(f"    no onset up to {hi} (the top of the search)")
    for k in ("lower", "upper"):
        s = out["synchronous"].get(k)
        if s is not None:
            lines.append(f"  synchronous whirl ({k}): {s['speed_rpm']:,.0f} rpm = {s['whirl_frequency_hz']:.1f} Hz")
    op = out["operating"]
    if op is not None:
        state = "STABLE" if op["stable"] else "UNSTABLE"
        near = op["nearest_threshold_lambda"]
        if near is None:
            margin = f"no threshold up to {hi}"
        elif op["margin_rpm"] is None:
            margin = f"{'next' if op['stable'] else 'last'} onset at {at(op['nearest_threshold_rpm'], near)}"
        elif op["stable"]:
            margin = (f"next threshold {op['nearest_threshold_rpm']:,.0f} rpm, margin {op['margin_rpm']:+,.0f} rpm "
                      f"({op['margin_percent']:+.1f} %)")
        else:
            margin = (f"threshold {op['nearest_threshold_rpm']:,.0f} rpm lies below, margin "
                      f"{op['margin_rpm']:+,.0f} rpm ({op['margin_percent']:+.1f} %)")
        where = "" if op["speed_rpm"] is None else f"{op['speed_rpm']:,.0f} rpm "
        lines.append(f"  at {where}(Λ = {op['lambda']:.4f}, ε0 = {op['eps0']:.3f}): {state}; {margin}")
    if not out.get("valid", True):
        lines.append("  CAUTION: part of this result lies where the theory is not trusted (see the notes below)")
    for w in out["warnings"]:
        lines.append(f"  note: {w}")
    return "\n".join(lines)
