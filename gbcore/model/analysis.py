"""The one stability pipeline: a bearing's (or its groups') thresholds, synchronous speeds and verdict.

:func:`analyse` takes a :class:`gbcore.model.bearing.Bearing` (physical units)
or its :class:`gbcore.model.bearing.Groups`, forms the film along the speed
line (ε_0 from the static load at each Λ), finds **every** threshold of
translatory whirl in the search window (:func:`gbcore.theory.stability.thresholds`),
the rigid-body synchronous whirl speeds, and, for an operating speed, whether
the bearing is stable there and by what margin.  The design calculator, the
rig of chapter 6, the section 3.4 maps' speed lines and the explorers all go
through it.

The theory is the thesis' (Lund's linearized ph film, the translatory whirl
of a rigid rotor in flexibly supported sleeves, chapter 3) and carries its
limits: a rigid rotor, translatory (cylindrical) whirl only, an isoelastic
support with viscous damping.

.. rubric:: Examples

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
"""
from __future__ import annotations

from dataclasses import dataclass, field
from functools import lru_cache


from ..theory import film as _film
from ..theory import stability as _st
from ..theory.checks import check_choice, check_positive
from .bearing import Bearing, Groups, model_variant
from . import units

__all__ = ["analyse", "Analysis", "ThresholdSpeed", "Verdict", "DEFAULT_GAMMA_RANGE", "search_window"]

#: γ window of the threshold search (whirl ratios 1/γ from 0.67 to 50)
DEFAULT_GAMMA_RANGE = (0.02, 1.5)


@dataclass(frozen=True)
class ThresholdSpeed:
    """One threshold of translatory whirl, in Λ and, where the speed scale is known, in rpm and Hz.

    Attributes
    ----------
    compressibility : float
        Λ at the threshold.
    gamma : float
        Frequency ratio γ = ν/ω (whirl ratio 1/γ).
    kind : str
        "onset" (unstable just above) or "cessation" (stable just above).
    whirl : str
        "forward" or "backward".
    mode : str
        "rotor" or "bearing" (which mass carries most kinetic energy).
    branch : str
        "lower" (journal and sleeve in phase) or "upper" (anti-phase).
    eccentricity : float
        ε_0 at the threshold.
    sleeve_energy_share : float
        The sleeve's share of the mode's kinetic energy.
    residual : float
        :math:`|h|` at the polished root relative to the scale of its terms.
    speed_rpm, whirl_frequency_hz : float or None
        Journal speed (rpm) and whirl frequency γN/60 (Hz); None without a speed scale.
    """

    compressibility: float
    gamma: float
    kind: str
    whirl: str
    mode: str
    branch: str
    eccentricity: float
    sleeve_energy_share: float
    residual: float
    speed_rpm: float | None = None
    whirl_frequency_hz: float | None = None

    def as_dict(self) -> dict:
        return {"speed_rpm": self.speed_rpm, "whirl_frequency_hz": self.whirl_frequency_hz, "gamma": self.gamma,
                "lambda": self.compressibility, "kind": self.kind, "whirl": self.whirl, "mode": self.mode,
                "branch": self.branch, "eps0": self.eccentricity, "sleeve_energy_share": self.sleeve_energy_share,
                "residual": self.residual}


@dataclass(frozen=True)
class Verdict:
    """Stability at an operating speed, and the margin to the threshold that would change it.

    Attributes
    ----------
    speed_rpm, compressibility, eccentricity : float
        The operating point (rpm, Λ, ε_0).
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
    model : str
        Name of the film model (``"reference"``: the clean theory).
    lambda_range : tuple
        (lowest, highest) Λ searched.
    gamma_range : tuple
        (lowest, highest) γ searched.
    thresholds : tuple of ThresholdSpeed
        Every threshold in the window, by Λ.
    synchronous_compressibility : dict
        {"lower": Λ, "upper": Λ}: the rigid-body synchronous whirl speeds (None where absent).
    verdict : Verdict or None
        At the operating speed, when one was given.
    warnings : tuple of str
        What the numbers rest on and where they may be off (a part of the window not searched, a state
        beyond the eccentricity where the linearized film is trusted, O-ring data used out of their range).
    valid : bool
        False when the whole window could not be searched, or a threshold or the operating point lies
        beyond :data:`gbcore.theory.film.VALID_ECCENTRICITY`; the warnings say why.
    """

    groups: Groups
    bearing: Bearing | None
    model: str
    lambda_range: tuple
    gamma_range: tuple
    thresholds: tuple
    synchronous_compressibility: dict
    verdict: Verdict | None = None
    warnings: tuple = field(default_factory=tuple)
    valid: bool = True

    @property
    def first_onset(self) -> ThresholdSpeed | None:
        """The lowest onset of instability in the window (None: stable throughout)."""
        return next((t for t in self.thresholds if t.kind == "onset"), None)

    @property
    def first_onset_rpm(self) -> float | None:
        """Speed of :attr:`first_onset`, rpm (None when stable throughout or without a speed scale)."""
        t = self.first_onset
        return None if t is None else t.speed_rpm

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
            "variant": self.model, "support": b.support.label if b else None,
            "supply_gauge_psi": b.supply_gauge_pressure / units.PASCAL_PER_PSI if b else None,
            "groups": self.groups.as_dict(),
            "search_rpm": None if self.search_rpm is None else list(self.search_rpm),
            "search_lambda": list(self.lambda_range),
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


def search_window(groups: Groups, speed_rpm: float | None, max_speed_rpm: float | None) -> tuple[float, float]:
    """The Λ window of the threshold search: up to max_speed, else 2 × the operating speed, else Λ = 3."""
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


def analyse(subject, speed_rpm: float | None = None, model=None, *, compressibility: float | None = None,
            max_speed_rpm: float | None = None,
            lambda_range=None, gamma_range=DEFAULT_GAMMA_RANGE, increments: int | None = None,
            synchronous: bool = True, grid: _st.ImpedanceGrid | None = None, film: str = "linearized") -> Analysis:
    """Every threshold of a bearing, its synchronous whirl speeds and the stability of an operating speed.

    Parameters
    ----------
    subject : Bearing or Groups
        The bearing (its :meth:`~gbcore.model.bearing.Bearing.groups` are formed once) or its groups.
    speed_rpm : float, optional
        Operating speed, rpm; default the bearing's ``speed_rpm``.
    compressibility : float, optional
        The operating point as Λ instead (for groups without a speed scale); not with ``speed_rpm``.
    model : str or ModelVariant, optional
        The film model (a key of :data:`gbcore.model.bearing.MODELS`); default the bearing's ``model``, or
        "reference" (the clean theory).
    max_speed_rpm : float, optional
        Top of the search, rpm; default the bearing's ``max_speed_rpm``, else 2 × the operating speed, else Λ = 3.
    lambda_range : (float, float), optional
        The Λ window instead (``max_speed_rpm`` is then ignored).
    gamma_range : (float, float)
        The γ window.
    increments : int, optional
        Axial increments of the G-function march; default the bearing's (10).
    synchronous : bool
        Whether to find the synchronous whirl speeds.
    grid : ImpedanceGrid, optional
        A film impedance grid to reuse (built for the same film; the stability maps share one per
        pressure); by default one is built (and cached) for the window.
    film : {"linearized", "full"}
        "linearized" (default): Lund's linearized ph film of the thesis.  "full": each threshold is
        polished on the full Reynolds equation from the linearized one
        (:func:`gbcore.theory.reynolds_dynamic.full_film_thresholds`, the reference model only; about
        a second per threshold); a threshold the linearized film does not have is not found.  The
        synchronous speeds and the operating ε₀ stay those of the linearized film.

    Returns
    -------
    Analysis
    """
    if isinstance(subject, Bearing):
        bearing, groups = subject, subject.groups()
        speed_rpm = subject.speed_rpm if speed_rpm is None else speed_rpm
        max_speed_rpm = subject.max_speed_rpm if max_speed_rpm is None else max_speed_rpm
        model = subject.model if model is None else model
        increments = subject.increments if increments is None else increments
    elif isinstance(subject, Groups):
        bearing, groups = None, subject
    else:
        raise ValueError(f"subject must be a Bearing or Groups; got {type(subject).__name__}")
    variant = model_variant("reference" if model is None else model)
    increments = 10 if increments is None else increments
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
        lo, hi = search_window(groups, speed_rpm, max_speed_rpm) if groups.rpm_per_compressibility else (0.05, 3.0)
    else:
        lo, hi = _film.check_lambda_range(lambda_range)
    glo, ghi = _st.check_gamma_range(gamma_range)

    params = groups.film_parameters(variant, increments)
    rotor = groups.rotor()
    if grid is not None and grid.film.params == params and grid.film.load == (groups.load or None):
        lf = grid.film
    else:
        lf, grid = _film_and_grid(params, groups.load, (lo, hi), (glo, ghi))
    _check_load(lf, groups, bearing, (lo, hi), speed_rpm, compressibility)
    search = _st.search_thresholds(lf, rotor, (lo, hi), (glo, ghi), grid=grid)
    if search.unresolved:
        raise _st.ThresholdSearchError("threshold search: " + "; ".join(search.problems()),
                                       0.5 * sum(search.unresolved[0][0]), 0.5 * sum(search.unresolved[0][1]),
                                       search.thresholds)
    found = list(search.thresholds)
    check_choice("film", film, ("linearized", "full"))
    if film == "full":
        from ..theory.reynolds_dynamic import full_film_thresholds

        found = full_film_thresholds(params, rotor, (lo, hi), (glo, ghi), load=groups.load if groups.load > 0
                                     else None, eps0=None if groups.load > 0 else 0.0)
    scale = groups.rpm_per_compressibility
    out = []
    for t in found:
        rpm = None if scale is None else groups.speed_rpm_at(t.compressibility)
        out.append(ThresholdSpeed(t.compressibility, t.gamma, t.kind, t.whirl, t.mode, t.branch, t.eccentricity,
                                  t.sleeve_energy_share, t.residual, rpm,
                                  None if rpm is None else t.gamma * units.frequency_hz_from_rpm(rpm)))
    sync = (_st.synchronous_whirl_speeds(lf, rotor, (lo, max(hi, 3.0)), n=80) if synchronous
            else {"lower": None, "upper": None})

    warnings = list(search.problems())
    if film == "full":
        warnings.append("full Reynolds film: every threshold of the linearized film polished on the full equation; "
                        "the synchronous speeds and the operating eccentricity are the linearized film's")
    if bearing is not None and "O-ring" in bearing.support.label:
        warnings.append("O-ring properties are the thesis' measurements on its own BS 225 rings near 130-250 Hz; "
                        "another ring size or frequency needs its own k and c")
    if groups.supply_pressure > 1.0 and groups.feeding_parameter > 0 and not params.feed_solution().choked:
        warnings.append("the restrictors are not choked: the line-feed factor λ affects the result")

    verdict = None
    if speed_rpm is not None or compressibility is not None:
        lam = groups.compressibility(speed_rpm) if speed_rpm is not None else compressibility
        below = [(a, b) for a, b in search.undefined if a <= lam]
        if below:
            raise ValueError(f"the film cannot represent the state for Λ in [{below[0][0]:.4g}, {below[0][1]:.4g}] "
                             f"(it cannot carry the load there), so the stability at Λ = {lam:.4g} cannot be "
                             "decided by counting the thresholds below it")
        stable = _st.is_stable(lf, rotor, lam, found=found)
        onsets = [t.compressibility for t in out if t.kind == "onset"]
        if stable:
            above = [x for x in onsets if x > lam]
            nearest = min(above) if above else None
        else:
            nearest = max(x for x in onsets if x < lam)
        to_rpm = (lambda x: None if x is None else groups.speed_rpm_at(x)) if scale is not None else (lambda x: None)
        if speed_rpm is not None:
            near_rpm = to_rpm(nearest)
            margin = None if near_rpm is None else near_rpm - speed_rpm
            pct = None if margin is None else 100.0 * margin / speed_rpm
        else:
            near_rpm, margin, pct = to_rpm(nearest), None, None
        verdict = Verdict(None if speed_rpm is None else float(speed_rpm), float(lam), float(lf.eccentricity(lam)),
                          bool(stable), near_rpm, margin, pct,
                          to_rpm(hi) if (stable and nearest is None) else None, nearest)
    eps_seen = [] if film == "full" else (
        [t.eccentricity for t in out] + ([verdict.eccentricity] if verdict is not None else []))
    film_valid, film_warnings = _film.validity(eps_seen) if eps_seen else (True, [])
    if film != "full":                  # judged over every Λ searched too, not only where something was found
        film_valid = film_valid and search.validity.valid
        film_warnings = list(search.validity.warnings) + film_warnings
    valid = film_valid and search.complete
    return Analysis(groups, bearing, variant.name + ("" if film == "linearized" else ", full film"), (lo, hi),
                    (glo, ghi), tuple(out), sync, verdict,
                    tuple(warnings + film_warnings), valid)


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
    """A short text report of an :class:`Analysis` (given as its ``as_dict()``)."""
    g = out["groups"]
    kp = "rigid" if g["support_stiffness"] is None else f"{g['support_stiffness']:.3f}"
    lines = [out["title"],
             f"  support: {out['support']}",
             f"  supply {out['supply_gauge_psi']:.2f} psig; theory variant: {out['variant']} "
             f"(file in {out['units']} units)",
             f"  groups: Ps = {g['supply_pressure']:.4f}, Λs = {g['feeding_parameter']:.4f}, "
             f"λ = {g['line_feed_factor']:.3f}, CD = {g['discharge_coefficient']:.2f}, "
             f"L/D = {g['length_to_diameter']:.3f}",
             f"          W = {g['load']:.4f}, Q = {g['rotor_mass']:.2f}, m = {g['mass_ratio']:.4f}, "
             f"Kp = {kp}, Cp = {g['support_damping']:.3f}",
             f"  thresholds searched {out['search_rpm'][0]:,.0f}-{out['search_rpm'][1]:,.0f} rpm:"]
    if not out["thresholds"]:
        lines.append("    none: stable over the whole window")
    for t in out["thresholds"]:
        lines.append(f"    {t['speed_rpm']:>10,.0f} rpm  {t['kind']:<9}  whirl {t['whirl_frequency_hz']:8.1f} Hz "
                     f"(γ = {t['gamma']:.3f}, {t['whirl']} {t['mode']} mode)")
    for k in ("lower", "upper"):
        s = out["synchronous"].get(k)
        if s is not None:
            lines.append(f"  synchronous whirl ({k}): {s['speed_rpm']:,.0f} rpm = {s['whirl_frequency_hz']:.1f} Hz")
    op = out["operating"]
    if op is not None:
        state = "STABLE" if op["stable"] else "UNSTABLE"
        if op["margin_rpm"] is None:
            margin = f"no threshold up to {op['stable_to_rpm']:,.0f} rpm"
        elif op["stable"]:
            margin = (f"next threshold {op['nearest_threshold_rpm']:,.0f} rpm, margin {op['margin_rpm']:+,.0f} rpm "
                      f"({op['margin_percent']:+.1f} %)")
        else:
            margin = (f"threshold {op['nearest_threshold_rpm']:,.0f} rpm lies below, margin "
                      f"{op['margin_rpm']:+,.0f} rpm ({op['margin_percent']:+.1f} %)")
        lines.append(f"  at {op['speed_rpm']:,.0f} rpm (Λ = {op['lambda']:.4f}, ε0 = {op['eps0']:.3f}): "
                     f"{state}; {margin}")
    if not out.get("valid", True):
        lines.append("  CAUTION: part of this result lies where the theory is not trusted (see the notes below)")
    for w in out["warnings"]:
        lines.append(f"  note: {w}")
    return "\n".join(lines)
