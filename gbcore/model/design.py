"""A design calculator in physical units: a bearing described in a TOML file, its whirl thresholds in rpm.

The front door of :mod:`gbcore` for an engineer with a new bearing.  A file
(:func:`load_design`) or a dict (:func:`parse_design`) describes one bearing of
a symmetric two-bearing rotor, in inch-lbf or SI units as the file says; the
values are validated field by field and converted once, through
:mod:`gbcore.model.units`, to the inch-lbf-s units of a frozen :class:`BearingDesign`.
:func:`analyse` forms the thesis' dimensionless groups, runs the chapter-3
stability analysis (:mod:`gbcore.theory.film`, :mod:`gbcore.theory.stability`) and returns a
:class:`DesignResult`: every threshold speed in rpm with its whirl frequency in
Hz, the synchronous whirl speeds, and, for an operating speed, whether the
bearing is stable there and by what margin.  ``python -m gbcore design FILE.toml``
is the command line.

File format
-----------
::

    title = "..."                 # optional
    units = "inch"                # "inch" (in, lb, lbf, reyn, psi) or "SI" (m, kg, N, Pa s, Pa)
    note = "..."                  # optional free text

    [bearing]
    diameter = 1.0                # journal diameter D, in | m
    length = 1.0                  # bearing length L, in | m
    clearance = 0.0013            # radial clearance C, in | m
    feed = "inherent"             # "inherent" (curtain area π d h) or "orifice" (area π a²)
    feed_holes = 8                # N holes in the central plane
    feed_hole_diameter = 0.0135   # d, in | m
    discharge_coefficient = 0.6   # C_D, in (0, 1]
    line_feed_factor = 1.46       # optional λ; default the source/sink value 2.3.25a

    [gas]
    viscosity = 2.62e-9           # μ, reyn | Pa s
    temperature = 20.0            # °C (either system)
    ambient_pressure = 14.7       # optional, absolute, psi | Pa (default 14.7 psi)

    [supply]
    pressure = 45.0               # supply pressure, gauge
    unit = "psig"                 # "psig" or "bar" (gauge); default psig (inch) or bar (SI)

    [rotor]
    mass_per_bearing = 2.85       # rotor mass carried by one bearing, lb | kg
    bearing_mass = 1.1            # mass of the bearing sleeve (bush), lb | kg
    load = 2.85                   # optional static load per bearing, lbf | N (default: the rotor's weight)

    [support]                     # exactly one of: material | stiffness + damping | rigid = true
    material = "viton 60"         # an O-ring of the thesis' table (section 6.1, 6.3)
    o_rings = 2                   # O-rings per bearing (with material; default 2)
    # stiffness = 31600.0         # total radial stiffness per bearing, lbf/in | N/m
    # damping = 23.2              # total viscous damping per bearing, lbf s/in | N s/m
    # rigid = true                # the sleeve fixed to the housing

    [operation]                   # optional
    speed = 30000.0               # operating speed, rpm
    max_speed = 100000.0          # top of the threshold search, rpm (default 2 × speed, or Λ = 3)

    [model]                       # optional
    variant = "reference"         # a key of gbcore.theory.film.VARIANTS; the clean theory by default
    increments = 10               # axial increments of the G-function march

The theory is the thesis' (Lund's linearized ph film, the translatory whirl
of a rigid rotor in flexibly supported sleeves, chapter 3) and carries its
limits: a rigid rotor, translatory (cylindrical) whirl only, an isoelastic
support with viscous damping, and O-ring properties as the thesis measured
them on its own BS 225 rings near 130-250 Hz.
"""
from __future__ import annotations

import math
import tomllib
from dataclasses import dataclass, field, replace
from functools import lru_cache
from numbers import Real
from pathlib import Path

import numpy as np

from ..theory import film as _film
from ..theory import stability as _st
from . import units
from ..thesis.cases import BearingData
from ..theory.feeding import line_feed_factor
from .supports import ORINGS_PER_BEARING, oring

#: unit systems a file may declare, with the units of each kind of field
UNIT_SYSTEMS = {
    "inch": {"length": "in", "mass": "lb", "force": "lbf", "viscosity": "reyn", "pressure": "psi",
             "stiffness": "lbf/in", "damping": "lbf s/in"},
    "SI": {"length": "m", "mass": "kg", "force": "N", "viscosity": "Pa s", "pressure": "Pa",
           "stiffness": "N/m", "damping": "N s/m"},
}
#: gauge supply-pressure units
SUPPLY_UNITS = ("psig", "bar")

_TABLES = {
    "bearing": ("diameter", "length", "clearance", "feed", "feed_holes", "feed_hole_diameter",
                "discharge_coefficient", "line_feed_factor"),
    "gas": ("viscosity", "temperature", "ambient_pressure"),
    "supply": ("pressure", "unit"),
    "rotor": ("mass_per_bearing", "bearing_mass", "load"),
    "support": ("material", "o_rings", "stiffness", "damping", "rigid"),
    "operation": ("speed", "max_speed"),
    "model": ("variant", "increments"),
}
_TOP_KEYS = ("title", "units", "note")
_REQUIRED_TABLES = ("bearing", "gas", "supply", "rotor", "support")


# =========================================================================== the design


@dataclass(frozen=True)
class BearingDesign:
    """One bearing of a symmetric two-bearing rotor, validated, in inch-lbf-s units.

    Attributes
    ----------
    title : str
    unit_system : str
        The system the file was written in ("inch" or "SI"); values here are inch-lbf-s.
    diameter_in, length_in, clearance_in : float
        D, L and the radial clearance C, in.
    feed : str
        "inherent" or "orifice".
    feed_holes : int
        N.
    feed_hole_diameter_in : float
        d, in.
    discharge_coefficient : float
        C_D in (0, 1].
    line_feed_factor : float or None
        λ, or None for the source/sink value of 2.3.25a.
    viscosity_reyn : float
        μ, reyn.
    temperature_c : float
        Gas temperature, °C.
    ambient_psi : float
        p_a, psi absolute.
    supply_gauge_psi : float
        Supply pressure, psig (> 0).
    rotor_weight_lbf : float
        Weight of the rotor mass carried by one bearing, lbf.
    bearing_weight_lbf : float
        Weight of the bearing sleeve, lbf.
    load_lbf : float
        Static load per bearing, lbf (>= 0; 0 for a vertical rotor, ε_0 = 0).
    support_stiffness_lbf_in : float
        Total radial support stiffness per bearing, lbf/in (``math.inf`` = rigid).
    support_damping_lbf_s_in : float
        Total viscous support damping per bearing, lbf s/in.
    support_label : str
        Where the support values came from.
    speed_rpm : float or None
        Operating speed, rpm.
    max_speed_rpm : float or None
        Top of the threshold search, rpm.
    variant : str
        Key of :data:`gbcore.theory.film.VARIANTS`.
    increments : int
        Axial increments m of the G-function march.
    note : str
    """

    title: str
    unit_system: str
    diameter_in: float
    length_in: float
    clearance_in: float
    feed: str
    feed_holes: int
    feed_hole_diameter_in: float
    discharge_coefficient: float
    line_feed_factor: float | None
    viscosity_reyn: float
    temperature_c: float
    ambient_psi: float
    supply_gauge_psi: float
    rotor_weight_lbf: float
    bearing_weight_lbf: float
    load_lbf: float
    support_stiffness_lbf_in: float
    support_damping_lbf_s_in: float
    support_label: str = ""
    speed_rpm: float | None = None
    max_speed_rpm: float | None = None
    variant: str = "reference"
    increments: int = 10
    note: str = ""

    def __post_init__(self):
        for name in ("diameter_in", "length_in", "clearance_in", "feed_hole_diameter_in", "viscosity_reyn",
                     "ambient_psi", "supply_gauge_psi", "rotor_weight_lbf", "bearing_weight_lbf"):
            units._positive(name, getattr(self, name))
        units._non_negative("load_lbf", self.load_lbf, "lbf")
        if not (self.support_stiffness_lbf_in == math.inf):
            units._non_negative("support_stiffness_lbf_in", self.support_stiffness_lbf_in, "lbf/in")
        units._non_negative("support_damping_lbf_s_in", self.support_damping_lbf_s_in, "lbf s/in")
        if self.feed not in ("inherent", "orifice"):
            raise ValueError(f"feed must be 'inherent' or 'orifice'; got {self.feed!r}")
        if not (0.0 < self.discharge_coefficient <= 1.0):
            raise ValueError(f"discharge_coefficient must lie in (0, 1]; got {self.discharge_coefficient!r}")
        if self.variant not in _film.VARIANTS:
            raise ValueError(f"variant must be one of {sorted(_film.VARIANTS)}; got {self.variant!r}")
        if self.speed_rpm is not None:
            units._positive("speed_rpm", self.speed_rpm, "rpm")
        if self.max_speed_rpm is not None:
            units._positive("max_speed_rpm", self.max_speed_rpm, "rpm")
            if self.speed_rpm is not None and self.max_speed_rpm <= self.speed_rpm:
                raise ValueError(f"max_speed_rpm ({self.max_speed_rpm:g}) must exceed the operating speed "
                                 f"({self.speed_rpm:g} rpm)")

    @property
    def rigid(self) -> bool:
        """True when the sleeve is fixed (infinite support stiffness)."""
        return math.isinf(self.support_stiffness_lbf_in)

    def bearing_data(self) -> BearingData:
        """The dimensional data as :class:`gbcore.thesis.cases.BearingData` (inch-lbf)."""
        return BearingData(self.length_in, self.diameter_in, self.clearance_in, self.rotor_weight_lbf,
                           self.bearing_weight_lbf, self.viscosity_reyn, self.ambient_psi,
                           source=self.title)

    def groups(self) -> dict:
        """The thesis' dimensionless groups of this bearing (all through :mod:`gbcore.model.units`).

        Keys: ``supply_pressure`` P̄_s, ``feeding_parameter`` Λ_s,
        ``line_feed_factor`` λ, ``length_to_diameter`` δ, ``load`` W̄,
        ``rotor_mass`` Q, ``mass_ratio`` m̄, ``support_stiffness`` K̄_p (inf =
        rigid), ``support_damping`` C̄_p, ``discharge_coefficient`` C_D.
        """
        b = self.bearing_data()
        lam_s = units.feeding_parameter(self.feed, self.feed_holes, self.feed_hole_diameter_in, self.clearance_in,
                                        self.temperature_c, self.viscosity_reyn, self.ambient_psi)
        lf = self.line_feed_factor
        if lf is None:
            lf = line_feed_factor(self.feed_holes, self.feed_hole_diameter_in / 2.0 / b.radius_in,
                                  b.length_to_diameter)
        kp = math.inf if self.rigid else b.support_stiffness_parameter(self.support_stiffness_lbf_in)
        return {"supply_pressure": units.supply_pressure_ratio(self.supply_gauge_psi, self.ambient_psi),
                "feeding_parameter": lam_s, "line_feed_factor": lf,
                "length_to_diameter": b.length_to_diameter,
                "load": units.load_parameter(self.load_lbf, self.length_in, self.diameter_in, self.ambient_psi),
                "rotor_mass": b.rotor_mass_parameter(), "mass_ratio": b.mass_ratio(),
                "support_stiffness": kp,
                "support_damping": b.support_damping_parameter(self.support_damping_lbf_s_in),
                "discharge_coefficient": self.discharge_coefficient}

    def film_parameters(self) -> _film.FilmParameters:
        """The :class:`gbcore.theory.film.FilmParameters` of this bearing."""
        g = self.groups()
        return _film.FilmParameters(g["supply_pressure"], g["length_to_diameter"], g["feeding_parameter"],
                                    self.feed, g["line_feed_factor"], self.discharge_coefficient,
                                    increments=self.increments, variant=_film.VARIANTS[self.variant])

    def rotor(self) -> _st.SupportedRotor:
        """The :class:`gbcore.theory.stability.SupportedRotor` (Q, m̄, K̄_p, C̄_p) of this bearing."""
        g = self.groups()
        return _st.SupportedRotor(g["rotor_mass"], g["mass_ratio"], g["support_stiffness"], g["support_damping"])


# =========================================================================== parsing and validation


def _where(table: str | None, key: str) -> str:
    return key if table is None else f"{table}.{key}"


def _number(d: dict, table: str, key: str, unit: str, *, required: bool = True, positive: bool = True,
            default=None):
    """A number from ``d[key]``: missing, not a number, negative (or zero when ``positive``) is an error."""
    name = _where(table, key)
    if key not in d:
        if required:
            raise ValueError(f"{name} is missing{(' (' + unit + ')') if unit else ''}")
        return default
    v = d[key]
    if isinstance(v, bool) or not isinstance(v, Real):
        raise ValueError(f"{name} must be a number{(' in ' + unit) if unit else ''}; got {v!r}")
    v = float(v)
    if not math.isfinite(v):
        raise ValueError(f"{name} must be finite; got {d[key]!r}")
    if positive and v <= 0.0:
        raise ValueError(f"{name} must be positive{(' (' + unit + ')') if unit else ''}; got {d[key]!r} "
                         f"(valid range: > 0)")
    if not positive and v < 0.0:
        raise ValueError(f"{name} must be non-negative{(' (' + unit + ')') if unit else ''}; got {d[key]!r} "
                         f"(valid range: >= 0)")
    return v


def _string(d: dict, table: str | None, key: str, choices=None, *, required: bool = True, default=None) -> str:
    name = _where(table, key)
    if key not in d:
        if required:
            raise ValueError(f"{name} is missing" + (f" (one of {list(choices)})" if choices else ""))
        return default
    v = d[key]
    if not isinstance(v, str):
        raise ValueError(f"{name} must be a string; got {v!r}")
    if choices is not None and v not in choices:
        raise ValueError(f"{name} must be one of {list(choices)}; got {v!r}")
    return v


def _integer(d: dict, table: str, key: str, *, required: bool = True, default=None) -> int:
    name = _where(table, key)
    if key not in d:
        if required:
            raise ValueError(f"{name} is missing (a whole number >= 1)")
        return default
    v = d[key]
    if isinstance(v, bool) or not isinstance(v, int) or v < 1:
        raise ValueError(f"{name} must be a whole number >= 1; got {v!r}")
    return int(v)


def _celsius(g: dict) -> float:
    """gas.temperature in °C: any finite number above absolute zero (negative values are allowed)."""
    if "temperature" not in g:
        raise ValueError("gas.temperature is missing (°C)")
    t = g["temperature"]
    if isinstance(t, bool) or not isinstance(t, Real) or not math.isfinite(float(t)):
        raise ValueError(f"gas.temperature must be a number in °C; got {t!r}")
    if float(t) <= -273.15:
        raise ValueError(f"gas.temperature must be above -273.15 °C; got {t!r}")
    return float(t)


def _table(doc: dict, name: str, required: bool) -> dict:
    if name not in doc:
        if required:
            raise ValueError(f"[{name}] table is missing")
        return {}
    t = doc[name]
    if not isinstance(t, dict):
        raise ValueError(f"{name} must be a table ([{name}]); got {t!r}")
    unknown = sorted(set(t) - set(_TABLES[name]))
    if unknown:
        raise ValueError(f"unknown key {name}.{unknown[0]} (known keys of [{name}]: {list(_TABLES[name])})")
    return t


def parse_design(doc: dict, source: str = "") -> BearingDesign:
    """Validate a design given as a dict (the parsed TOML) and convert it to inch-lbf-s.

    Every field is checked: a missing required value, a value that is not a
    number, a negative (or, where it must be positive, zero) value, an
    unknown unit system, supply unit, feed type, O-ring material, model
    variant or key is a :class:`ValueError` whose message names the field
    (``bearing.clearance``, ``support.material``, ...).  SI values are
    converted with :mod:`gbcore.model.units`.

    Parameters
    ----------
    doc : dict
        The document (see the module docstring for the fields).
    source : str
        Name of the file, for the title when the document has none.
    """
    if not isinstance(doc, dict):
        raise ValueError(f"a design must be a table of fields; got {type(doc).__name__}")
    unknown = sorted(set(doc) - set(_TOP_KEYS) - set(_TABLES))
    if unknown:
        raise ValueError(f"unknown key {unknown[0]} (known: {list(_TOP_KEYS) + list(_TABLES)})")
    system = _string(doc, None, "units", tuple(UNIT_SYSTEMS))
    u = UNIT_SYSTEMS[system]
    si = system == "SI"
    length = units.inch_from_si if si else float
    tables = {name: _table(doc, name, name in _REQUIRED_TABLES) for name in _TABLES}

    b = tables["bearing"]
    diameter = length(_number(b, "bearing", "diameter", u["length"]))
    bl = length(_number(b, "bearing", "length", u["length"]))
    clearance = length(_number(b, "bearing", "clearance", u["length"]))
    if clearance >= diameter / 2.0:
        raise ValueError(f"bearing.clearance ({b['clearance']!r} {u['length']}) must be much smaller than the "
                         f"journal radius")
    feed = _string(b, "bearing", "feed", ("inherent", "orifice"))
    holes = _integer(b, "bearing", "feed_holes")
    hole_d = length(_number(b, "bearing", "feed_hole_diameter", u["length"]))
    cd = _number(b, "bearing", "discharge_coefficient", "")
    if cd > 1.0:
        raise ValueError(f"bearing.discharge_coefficient must lie in (0, 1]; got {b['discharge_coefficient']!r}")
    lam = _number(b, "bearing", "line_feed_factor", "", required=False)

    g = tables["gas"]
    mu = _number(g, "gas", "viscosity", u["viscosity"])
    mu = units.reyn_from_pascal_second(mu) if si else mu
    temp = _celsius(g)
    pa_default = units.AMBIENT_PSI * (units.PASCAL_PER_PSI if si else 1.0)
    pa = _number(g, "gas", "ambient_pressure", u["pressure"] + " absolute", required=False, default=pa_default)
    pa = units.psi_from_pascal(pa) if si else pa

    s = tables["supply"]
    supply_unit = _string(s, "supply", "unit", SUPPLY_UNITS, required=False, default="bar" if si else "psig")
    p = _number(s, "supply", "pressure", supply_unit)
    psig = units.gauge_psi_from_bar(p) if supply_unit == "bar" else p

    r = tables["rotor"]
    mass = _number(r, "rotor", "mass_per_bearing", u["mass"])
    sleeve = _number(r, "rotor", "bearing_mass", u["mass"])
    weight = units.weight_lbf_from_kg(mass) if si else mass
    sleeve_w = units.weight_lbf_from_kg(sleeve) if si else sleeve
    load = _number(r, "rotor", "load", u["force"], required=False, positive=False)
    load_lbf = weight if load is None else (units.lbf_from_newton(load) if si else load)

    sp = tables["support"]
    chosen = [k for k in ("material", "stiffness", "rigid") if k in sp]
    if len(chosen) != 1:
        raise ValueError("support needs exactly one of support.material, support.stiffness (with "
                         f"support.damping) or support.rigid = true; got {chosen or 'none'}")
    if chosen == ["material"]:
        for k in ("stiffness", "damping", "rigid"):
            if k in sp:
                raise ValueError(f"support.{k} cannot be combined with support.material")
        name = _string(sp, "support", "material")
        try:
            ring = oring(name)
        except ValueError as exc:
            raise ValueError(f"support.material: {exc}") from None
        n = _integer(sp, "support", "o_rings", required=False, default=ORINGS_PER_BEARING)
        k_lbf = n * ring.stiffness_lbf_in
        c_lbf = n * ring.damping_lbf_s_in
        label = f"{n} × {ring.material} O-ring ({ring.source}, at {ring.frequency_hz:g} Hz)"
    elif chosen == ["stiffness"]:
        if "o_rings" in sp:
            raise ValueError("support.o_rings applies only with support.material")
        k = _number(sp, "support", "stiffness", u["stiffness"])
        c = _number(sp, "support", "damping", u["damping"], positive=False)
        k_lbf = units.lbf_per_in_from_si(k) if si else k
        c_lbf = units.lbf_s_per_in_from_si(c) if si else c
        label = f"stiffness {k:g} {u['stiffness']}, damping {c:g} {u['damping']}"
    else:
        if sp["rigid"] is not True:
            raise ValueError(f"support.rigid must be true when given; got {sp['rigid']!r}")
        for k in ("o_rings", "damping"):
            if k in sp:
                raise ValueError(f"support.{k} cannot be combined with support.rigid")
        k_lbf, c_lbf, label = math.inf, 0.0, "rigid (sleeve fixed)"

    op = tables["operation"]
    speed = _number(op, "operation", "speed", "rpm", required=False)
    max_speed = _number(op, "operation", "max_speed", "rpm", required=False)
    if speed is not None and max_speed is not None and max_speed <= speed:
        raise ValueError(f"operation.max_speed ({max_speed:g} rpm) must exceed operation.speed ({speed:g} rpm)")

    m = tables["model"]
    variant = _string(m, "model", "variant", tuple(_film.VARIANTS), required=False, default="reference")
    increments = _integer(m, "model", "increments", required=False, default=10)

    title = doc.get("title", source or "bearing")
    note = doc.get("note", "")
    for key, v in (("title", title), ("note", note)):
        if not isinstance(v, str):
            raise ValueError(f"{key} must be a string; got {v!r}")

    return BearingDesign(title=title, unit_system=system, diameter_in=diameter, length_in=bl,
                         clearance_in=clearance, feed=feed, feed_holes=holes, feed_hole_diameter_in=hole_d,
                         discharge_coefficient=cd, line_feed_factor=lam, viscosity_reyn=mu, temperature_c=temp,
                         ambient_psi=pa, supply_gauge_psi=psig, rotor_weight_lbf=weight,
                         bearing_weight_lbf=sleeve_w, load_lbf=load_lbf, support_stiffness_lbf_in=k_lbf,
                         support_damping_lbf_s_in=c_lbf, support_label=label, speed_rpm=speed,
                         max_speed_rpm=max_speed, variant=variant, increments=increments, note=note)


def load_design(path) -> BearingDesign:
    """Read and validate a design TOML file (:func:`parse_design`); errors name the file and the field."""
    p = Path(path)
    try:
        text = p.read_bytes()
    except OSError as exc:
        raise ValueError(f"cannot read design file {str(p)!r}: {exc.strerror or exc}") from None
    try:
        doc = tomllib.loads(text.decode("utf-8"))
    except UnicodeDecodeError:
        raise ValueError(f"{p}: not a UTF-8 text file") from None
    except tomllib.TOMLDecodeError as exc:
        raise ValueError(f"{p}: invalid TOML: {exc}") from None
    try:
        return parse_design(doc, source=p.stem)
    except ValueError as exc:
        raise ValueError(f"{p}: {exc}") from None


# =========================================================================== analysis


@dataclass(frozen=True)
class ThresholdSpeed:
    """One threshold of translatory whirl in physical units."""

    speed_rpm: float            #: journal speed at the threshold, rpm
    whirl_frequency_hz: float   #: whirl frequency γN/60, Hz
    gamma: float                #: frequency ratio γ = ν/ω
    compressibility: float      #: Λ
    kind: str                   #: "onset" (unstable above) or "cessation" (stable above)
    whirl: str                  #: "forward" or "backward"
    mode: str                   #: "rotor" or "bearing" (which mass carries most kinetic energy)
    eccentricity: float         #: ε_0 at the threshold

    def as_dict(self) -> dict:
        return {"speed_rpm": self.speed_rpm, "whirl_frequency_hz": self.whirl_frequency_hz, "gamma": self.gamma,
                "lambda": self.compressibility, "kind": self.kind, "whirl": self.whirl, "mode": self.mode,
                "eps0": self.eccentricity}


@dataclass(frozen=True)
class DesignResult:
    """What :func:`analyse` finds for a :class:`BearingDesign` (speeds in rpm, frequencies in Hz).

    Attributes
    ----------
    design : BearingDesign
    groups : dict
        The dimensionless groups (:meth:`BearingDesign.groups`).
    search_rpm : tuple
        (lowest, highest) speed searched for thresholds, rpm.
    thresholds : tuple of ThresholdSpeed
        Every threshold in the window, by speed.
    first_onset_rpm : float or None
        The lowest speed at which the bearing becomes unstable (None: stable throughout the window).
    synchronous : dict
        {"lower": rpm, "upper": rpm} rigid-body synchronous whirl speeds (None where absent);
        their whirl frequency in Hz is rpm/60.
    operating : dict or None
        For an operating speed: speed_rpm, compressibility, eccentricity, stable, margin_rpm,
        margin_percent and nearest_threshold_rpm (see :func:`analyse`).
    warnings : tuple of str
    """

    design: BearingDesign
    groups: dict
    search_rpm: tuple
    thresholds: tuple
    first_onset_rpm: float | None
    synchronous: dict
    operating: dict | None
    warnings: tuple = field(default_factory=tuple)

    def as_dict(self) -> dict:
        d = self.design
        g = {k: (None if isinstance(v, float) and math.isinf(v) else v) for k, v in self.groups.items()}
        return {
            "title": d.title, "units": d.unit_system, "variant": d.variant,
            "support": d.support_label, "supply_gauge_psi": d.supply_gauge_psi,
            "groups": g, "search_rpm": list(self.search_rpm),
            "thresholds": [t.as_dict() for t in self.thresholds],
            "first_onset_rpm": self.first_onset_rpm,
            "synchronous": {k: (None if v is None else {"speed_rpm": v, "whirl_frequency_hz": v / 60.0})
                            for k, v in self.synchronous.items()},
            "operating": self.operating, "warnings": list(self.warnings),
        }


@lru_cache(maxsize=64)
def _film_grid(params: _film.FilmParameters, load: float, lambda_range: tuple, n_lambda: int):
    lf = _st.LoadedFilm(params, load=load) if load > 0 else _st.LoadedFilm(params, eps0=0.0)
    return lf, _st.ImpedanceGrid.build(lf, lambda_range, (0.02, 1.5), n_lambda=n_lambda)


def search_window(design: BearingDesign) -> tuple[float, float]:
    """The Λ window of the threshold search: up to max_speed, else 2 × the operating speed, else Λ = 3."""
    b = design.bearing_data()
    if design.max_speed_rpm is not None:
        hi = b.compressibility(design.max_speed_rpm)
    elif design.speed_rpm is not None:
        hi = b.compressibility(2.0 * design.speed_rpm)
    else:
        hi = 3.0
    return (min(0.05, hi / 50.0), hi)


def analyse(design: BearingDesign, speed_rpm: float | None = None) -> DesignResult:
    """Threshold speeds, synchronous whirl speeds and the stability of an operating speed (rpm, Hz).

    The groups of :meth:`BearingDesign.groups` feed a
    :class:`gbcore.theory.stability.LoadedFilm` (ε_0 from the static load at each Λ),
    :func:`gbcore.theory.stability.thresholds` finds every threshold in the
    :func:`search_window`, and speeds are converted with
    :meth:`gbcore.thesis.cases.BearingData.speed_rpm`.  At an operating speed the
    bearing is stable when the onsets below it are cancelled by as many
    cessations (:func:`gbcore.theory.stability.is_stable`); the margin is the signed
    distance to the nearest threshold that would change that: the next onset
    above (positive) for a stable speed, the last onset below (negative) for
    an unstable one; ``margin_rpm`` is None when a stable speed has no onset
    up to the top of the window.

    Parameters
    ----------
    design : BearingDesign
    speed_rpm : float, optional
        Operating speed, rpm; overrides ``design.speed_rpm``.
    """
    if not isinstance(design, BearingDesign):
        raise ValueError(f"design must be a BearingDesign; got {type(design).__name__}")
    if speed_rpm is not None:
        units._positive("speed_rpm", speed_rpm, "rpm")
        if design.max_speed_rpm is not None and design.max_speed_rpm <= speed_rpm:
            raise ValueError(f"speed_rpm ({speed_rpm:g}) must be below operation.max_speed "
                             f"({design.max_speed_rpm:g} rpm)")
        design = replace(design, speed_rpm=float(speed_rpm))
    b = design.bearing_data()
    groups = design.groups()
    params = design.film_parameters()
    rotor = design.rotor()
    lo, hi = search_window(design)
    n_lambda = int(np.clip(round(25 * hi) + 1, 61, 241))
    lf, grid = _film_grid(params, groups["load"], (lo, hi), n_lambda)
    found = _st.thresholds(lf, rotor, (lo, hi), grid=grid)
    out = []
    for t in found:
        rpm = b.speed_rpm(t.compressibility)
        out.append(ThresholdSpeed(rpm, t.gamma * units.frequency_hz_from_rpm(rpm), t.gamma, t.compressibility,
                                  t.kind, t.whirl, t.mode, t.eccentricity))
    first = next((t.speed_rpm for t in out if t.kind == "onset"), None)
    sync = _st.synchronous_whirl_speeds(lf, rotor, (lo, max(hi, 3.0)), n=80)
    sync_rpm = {k: (None if v is None else b.speed_rpm(v)) for k, v in sync.items()}

    warnings = []
    if design.support_label and "O-ring" in design.support_label:
        warnings.append("O-ring properties are the thesis' measurements on its own BS 225 rings near 130-250 Hz; "
                        "another ring size or frequency needs its own k and c")
    if groups["supply_pressure"] > 1.0 and not params.feed_solution().choked:
        warnings.append("the restrictors are not choked: the line-feed factor λ affects the result")

    operating = None
    if design.speed_rpm is not None:
        lam = b.compressibility(design.speed_rpm)
        stable = _st.is_stable(lf, rotor, lam, found=found)
        if stable:
            above = [t.speed_rpm for t in out if t.kind == "onset" and t.speed_rpm > design.speed_rpm]
            nearest = min(above) if above else None
        else:
            below = [t.speed_rpm for t in out if t.kind == "onset" and t.speed_rpm < design.speed_rpm]
            nearest = max(below)
        margin = None if nearest is None else nearest - design.speed_rpm
        operating = {"speed_rpm": design.speed_rpm, "lambda": lam,
                     "eps0": float(lf.eccentricity(lam)), "stable": bool(stable),
                     "nearest_threshold_rpm": nearest, "margin_rpm": margin,
                     "margin_percent": None if margin is None else 100.0 * margin / design.speed_rpm,
                     "stable_to_rpm": b.speed_rpm(hi) if (stable and nearest is None) else None}
    return DesignResult(design, groups, (b.speed_rpm(lo), b.speed_rpm(hi)), tuple(out), first, sync_rpm,
                        operating, tuple(warnings))


def format_result(result) -> str:
    """A short text report of :func:`analyse`'s result (a :class:`DesignResult` or its ``as_dict()``).

    Speeds in rpm, frequencies in Hz; the dimensionless groups for reference.
    """
    out = result.as_dict() if isinstance(result, DesignResult) else result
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
    for w in out["warnings"]:
        lines.append(f"  note: {w}")
    return "\n".join(lines)
