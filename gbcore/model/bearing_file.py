"""The design file: a bearing described in TOML, in inch-lbf or SI units.

A file (:func:`load_bearing`, or :meth:`gbcore.model.bearing.Bearing.from_toml`)
or a dict (:func:`parse_bearing`) describes one bearing of a symmetric
two-bearing rotor, in inch-lbf or SI units as the file says; the values are
validated field by field (an error names the field, e.g. ``bearing.clearance``)
and converted once, through :mod:`gbcore.model.units`, to the SI values of a
frozen :class:`gbcore.model.bearing.Bearing`.  :func:`gbcore.model.analysis.analyse`
analyses it; ``python -m gbcore design FILE.toml`` is the command line.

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
    film_model = "reference"      # a key of gbcore.model.film_models.FILM_MODELS; the clean theory by default
    increments = 10               # axial increments of the G-function march (1 to 20000)

Examples
--------
>>> from gbcore.model.bearing_file import load_bearing
>>> b = load_bearing("examples/rig.toml")
>>> # m × 1e6, the support's label
>>> round(b.clearance * 1e6, 2), b.support.label
(33.02, '2 × viton 60 O-ring (thesis section 6.3, at 250 Hz)')
"""
from __future__ import annotations

import tomllib
import warnings
from pathlib import Path

from ..theory.checks import check_number
from ..theory.film import MAX_INCREMENTS, MAX_LINE_FEED_FACTOR
from . import units
from .bearing import Bearing, Gas, Support
from .film_models import FILM_MODELS, unknown_film_model
from .supports import ORINGS_PER_BEARING, oring

__all__ = ["UNIT_SYSTEMS", "SUPPLY_UNITS", "load_bearing", "parse_bearing"]

#: unit systems a file may declare, with the units of each kind of field
UNIT_SYSTEMS = {
    "inch": {"length": "in", "mass": "lb", "force": "lbf", "viscosity": "reyn", "pressure": "psi",
             "stiffness": "lbf/in", "damping": "lbf s/in"},
    "SI": {"length": "m", "mass": "kg", "force": "N", "viscosity": "Pa s", "pressure": "Pa",
           "stiffness": "N/m", "damping": "N s/m"},
}
#: gauge supply-pressure units
SUPPLY_UNITS = ("psig", "bar")

#: the physical values a bearing may take, in SI, by kind of field: far beyond any gas bearing, but within
#: what the dimensionless groups can be computed from (1e-300 m or 1e300 lb overflow them, or divide by zero)
PHYSICAL_RANGES_SI = {"length": (1e-7, 100.0), "mass": (0.0, 1e6), "force": (0.0, 1e9), "viscosity": (1e-9, 1.0),
                      "pressure": (1.0, 1e9), "gauge": (0.0, 1e9), "stiffness": (0.0, 1e12),
                      "damping": (0.0, 1e9), "temperature": (-units.ZERO_CELSIUS_K, 5000.0), "rpm": (0.0, 1e8)}
#: what one unit of each kind of field is in SI, in the inch-lbf system (°C and rpm are the same in both)
_INCH_IN_SI = {"length": units.METRE_PER_INCH, "mass": units.KG_PER_LB, "force": units.NEWTON_PER_LBF,
               "viscosity": units.PASCAL_SECOND_PER_REYN, "pressure": units.PASCAL_PER_PSI,
               "gauge": units.PASCAL_PER_PSI, "stiffness": units.NEWTON_PER_LBF / units.METRE_PER_INCH,
               "damping": units.NEWTON_PER_LBF / units.METRE_PER_INCH, "temperature": 1.0, "rpm": 1.0}
#: the most feed holes and O-rings a bearing may have
MAX_FEED_HOLES, MAX_ORINGS = 1000, 100


def physical_range(kind: str, system: str = "SI") -> tuple[float, float]:
    """The (low, high) a field of ``kind`` may take, in the units of ``system`` ("SI" or "inch").

    Examples
    --------
    >>> [float(f"{x:.4g}") for x in physical_range("length", "inch")]
    [3.937e-06, 3937.0]
    """
    lo, hi = PHYSICAL_RANGES_SI[kind]
    f = 1.0 if system == "SI" else _INCH_IN_SI[kind]
    return lo / f, hi / f


_TABLES = {
    "bearing": ("diameter", "length", "clearance", "feed", "feed_holes", "feed_hole_diameter",
                "discharge_coefficient", "line_feed_factor"),
    "gas": ("viscosity", "temperature", "ambient_pressure"),
    "supply": ("pressure", "unit"),
    "rotor": ("mass_per_bearing", "bearing_mass", "load"),
    "support": ("material", "o_rings", "stiffness", "damping", "rigid"),
    "operation": ("speed", "max_speed"),
    "model": ("film_model", "variant", "increments"),
}
_TOP_KEYS = ("title", "units", "note")
_REQUIRED_TABLES = ("bearing", "gas", "supply", "rotor", "support")


def _where(table: str | None, key: str) -> str:
    return key if table is None else f"{table}.{key}"


def _number(d: dict, table: str, key: str, unit: str, *, required: bool = True, positive: bool = True,
            default=None, within: tuple[float, float] | None = None):
    """A number from ``d[key]``: missing, not a number, negative (or zero when ``positive``) is an error, and so is
    one outside ``within`` (low, high: a physical range, :func:`physical_range`)."""
    name = _where(table, key)
    if key not in d:
        if required:
            raise ValueError(f"{name} is missing{(' (' + unit + ')') if unit else ''}")
        return default
    low, high = (0.0, None) if within is None else (max(0.0, within[0]) if positive else within[0], within[1])
    return check_number(name, d[key], low=low, low_open=positive and low == 0.0, high=high, unit=unit)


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


def _integer(d: dict, table: str, key: str, *, required: bool = True, default=None, high: int | None = None) -> int:
    name = _where(table, key)
    valid = "a whole number >= 1" if high is None else f"a whole number in [1, {high}]"
    if key not in d:
        if required:
            raise ValueError(f"{name} is missing ({valid})")
        return default
    v = d[key]
    if isinstance(v, bool) or not isinstance(v, int) or v < 1 or (high is not None and v > high):
        raise ValueError(f"{name} must be {valid}; got {v!r}")
    return int(v)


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


def parse_bearing(doc: dict, source: str = "") -> Bearing:
    """Validate a design given as a dict (the parsed TOML) and convert it to a :class:`~gbcore.model.bearing.Bearing` (SI).

    Every field is checked: a missing required value, a value that is not a
    number, a negative (or, where it must be positive, zero) value, an
    unknown unit system, supply unit, feed type, O-ring material, model
    or key is a :class:`ValueError` whose message names the field
    (``bearing.clearance``, ``support.material``, ...).

    Parameters
    ----------
    doc : dict
        The document (see the module's introduction for the fields).
    source : str
        Name of the file, for the title when the document has none.

    Examples
    --------
    >>> b = parse_bearing({"units": "SI",
    ...     "bearing": {"diameter": 0.025, "length": 0.025, "clearance": 25e-6, "feed": "orifice",
    ...                 "feed_holes": 8, "feed_hole_diameter": 0.15e-3, "discharge_coefficient": 0.8},
    ...     "gas": {"viscosity": 2.09e-5, "temperature": 80.0},
    ...     "supply": {"pressure": 3.0, "unit": "bar"},
    ...     "rotor": {"mass_per_bearing": 0.5, "bearing_mass": 0.1},
    ...     "support": {"stiffness": 1.0e7, "damping": 3000.0}})
    >>> round(b.groups().supply_pressure, 4)     # 3 bar gauge over the default 14.7 psi ambient
    3.96
    >>> parse_bearing({"units": "furlongs"})
    Traceback (most recent call last):
    ...
    ValueError: units must be one of ['inch', 'SI']; got 'furlongs'
    """
    if not isinstance(doc, dict):
        raise ValueError(f"a design must be a table of fields; got {type(doc).__name__}")
    unknown = sorted(set(doc) - set(_TOP_KEYS) - set(_TABLES))
    if unknown:
        raise ValueError(f"unknown key {unknown[0]} (known: {list(_TOP_KEYS) + list(_TABLES)})")
    system = _string(doc, None, "units", tuple(UNIT_SYSTEMS))
    u = UNIT_SYSTEMS[system]
    si = system == "SI"
    length = (lambda x: x) if si else units.si_from_inch
    mass = (lambda x: x) if si else (lambda x: x * units.KG_PER_LB)
    tables = {name: _table(doc, name, name in _REQUIRED_TABLES) for name in _TABLES}

    b = tables["bearing"]
    within = {kind: physical_range(kind, system) for kind in PHYSICAL_RANGES_SI}
    diameter = _number(b, "bearing", "diameter", u["length"], within=within["length"])
    bl = _number(b, "bearing", "length", u["length"], within=within["length"])
    clearance = _number(b, "bearing", "clearance", u["length"], within=within["length"])
    if clearance < 0.5e-6 * diameter:
        raise ValueError(f"bearing.clearance ({b['clearance']!r} {u['length']}) must be at least 1e-6 of the journal "
                         f"radius (valid range: [{0.5e-6 * diameter:g}, {diameter / 2.0:g}) {u['length']})")
    if clearance >= diameter / 2.0:
        raise ValueError(f"bearing.clearance ({b['clearance']!r} {u['length']}) must be much smaller than the "
                         f"journal radius (valid range: < {diameter / 2.0:g} {u['length']})")
    feed = _string(b, "bearing", "feed", ("inherent", "orifice"))
    holes = _integer(b, "bearing", "feed_holes", high=MAX_FEED_HOLES)
    hole_d = _number(b, "bearing", "feed_hole_diameter", u["length"], within=within["length"])
    cd = _number(b, "bearing", "discharge_coefficient", "")
    if cd > 1.0:
        raise ValueError(f"bearing.discharge_coefficient must be a number in (0, 1]; got {b['discharge_coefficient']!r}")
    lam = _number(b, "bearing", "line_feed_factor", "", required=False, within=(0.0, MAX_LINE_FEED_FACTOR))

    g = tables["gas"]
    mu = _number(g, "gas", "viscosity", u["viscosity"], within=within["viscosity"])
    mu = mu if si else mu * units.PASCAL_SECOND_PER_REYN
    if "temperature" not in g:
        raise ValueError("gas.temperature is missing (°C)")
    temp = check_number("gas.temperature", g["temperature"], low=-units.ZERO_CELSIUS_K, low_open=True, unit="°C")
    check_number("gas.temperature", temp, low=-units.ZERO_CELSIUS_K, high=within["temperature"][1], unit="°C")
    pa_default = units.AMBIENT_PSI * (units.PASCAL_PER_PSI if si else 1.0)
    pa = _number(g, "gas", "ambient_pressure", u["pressure"] + " absolute", required=False, default=pa_default,
                 within=within["pressure"])
    pa = pa if si else pa * units.PASCAL_PER_PSI

    s = tables["supply"]
    supply_unit = _string(s, "supply", "unit", SUPPLY_UNITS, required=False, default="bar" if si else "psig")
    gauge_range = physical_range("gauge", "SI")
    per_unit = units.PASCAL_PER_BAR if supply_unit == "bar" else units.PASCAL_PER_PSI
    p = _number(s, "supply", "pressure", supply_unit, within=(0.0, gauge_range[1] / per_unit))
    gauge = p * (units.PASCAL_PER_BAR if supply_unit == "bar" else units.PASCAL_PER_PSI)

    r = tables["rotor"]
    rotor_mass = mass(_number(r, "rotor", "mass_per_bearing", u["mass"], within=within["mass"]))
    sleeve_mass = mass(_number(r, "rotor", "bearing_mass", u["mass"], within=within["mass"]))
    load = _number(r, "rotor", "load", u["force"], required=False, positive=False, within=within["force"])
    load_n = None if load is None else (load if si else load * units.NEWTON_PER_LBF)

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
            oring(name)
        except ValueError as exc:
            raise ValueError(f"support.material: {exc}") from None
        support = Support.from_orings(name, _integer(sp, "support", "o_rings", required=False,
                                                     default=ORINGS_PER_BEARING, high=MAX_ORINGS))
    elif chosen == ["stiffness"]:
        if "o_rings" in sp:
            raise ValueError("support.o_rings applies only with support.material")
        k = _number(sp, "support", "stiffness", u["stiffness"], within=within["stiffness"])
        c = _number(sp, "support", "damping", u["damping"], positive=False, within=within["damping"])
        label = f"stiffness {k:g} {u['stiffness']}, damping {c:g} {u['damping']}"
        support = Support(k, c, label) if si else Support(units.si_from_lbf_per_in(k),
                                                         units.si_from_lbf_s_per_in(c), label)
    else:
        if sp["rigid"] is not True:
            raise ValueError(f"support.rigid must be true when given; got {sp['rigid']!r}")
        for k in ("o_rings", "damping"):
            if k in sp:
                raise ValueError(f"support.{k} cannot be combined with support.rigid")
        support = Support.rigid_support()

    op = tables["operation"]
    speed = _number(op, "operation", "speed", "rpm", required=False, within=within["rpm"])
    max_speed = _number(op, "operation", "max_speed", "rpm", required=False, within=within["rpm"])
    if speed is not None and max_speed is not None and max_speed <= speed:
        raise ValueError(f"operation.max_speed ({max_speed:g} rpm) must exceed operation.speed ({speed:g} rpm)")

    m = tables["model"]
    key = "variant" if "variant" in m else "film_model"    # "variant": the key's old name, still read
    if key == "variant":
        warnings.warn("model.variant is deprecated: name the film model model.film_model", DeprecationWarning,
                      stacklevel=3)
    model = _string(m, "model", key, required=False, default="reference")
    if model not in FILM_MODELS:
        raise ValueError(unknown_film_model(model, f"model.{key}"))
    increments = _integer(m, "model", "increments", required=False, default=10, high=MAX_INCREMENTS)

    title = doc.get("title", source or "bearing")
    note = doc.get("note", "")
    for key, v in (("title", title), ("note", note)):
        if not isinstance(v, str):
            raise ValueError(f"{key} must be a string; got {v!r}")

    gas = Gas(mu, temp + units.ZERO_CELSIUS_K, pa, units.AIR_GAS_CONSTANT_SI, f"gas at {temp:g} °C")
    return Bearing(diameter=length(diameter), length=length(bl), clearance=length(clearance),
                   rotor_mass=rotor_mass, sleeve_mass=sleeve_mass, supply_gauge_pressure=gauge, feed=feed,
                   feed_holes=holes, feed_hole_diameter=length(hole_d), discharge_coefficient=cd,
                   line_feed_factor=lam, support=support, gas=gas, load=load_n, speed_rpm=speed,
                   max_speed_rpm=max_speed, film_model=model, increments=increments, title=title, note=note,
                   source=source, unit_system=system)


#: the file keys each dimensionless group (as its checks name it) is formed from: a group out of its range is
#: reported as those keys' fault (sections 2.3, 3.2 and 3.4 define the groups)
GROUP_KEYS = {
    "rotor_mass Q": ("rotor.mass_per_bearing", "gas.ambient_pressure", "gas.viscosity", "bearing.clearance",
                     "bearing.diameter", "bearing.length"),
    "feeding_parameter Λ": ("bearing.feed_holes", "bearing.feed_hole_diameter", "bearing.clearance",
                            "gas.viscosity", "gas.temperature", "gas.ambient_pressure", "bearing.diameter",
                            "bearing.length"),
    "supply_pressure P̄_s": ("supply.pressure", "gas.ambient_pressure"),
    "length_to_diameter L/D": ("bearing.length", "bearing.diameter"),
    "mass_ratio m̄": ("rotor.bearing_mass", "rotor.mass_per_bearing"),
    "support_stiffness K̄p": ("support.stiffness", "support.o_rings", "bearing.clearance", "gas.ambient_pressure",
                             "bearing.diameter", "bearing.length"),
    "support_damping C̄p": ("support.damping", "support.o_rings", "bearing.clearance", "gas.ambient_pressure",
                           "gas.viscosity", "bearing.diameter", "bearing.length"),
    "line_feed_factor λ": ("bearing.line_feed_factor", "bearing.feed_holes", "bearing.feed_hole_diameter"),
    "load W̄": ("rotor.load", "rotor.mass_per_bearing", "gas.ambient_pressure", "bearing.diameter",
               "bearing.length"),
}


def check_groups(bearing: Bearing) -> Bearing:
    """``bearing``, once its dimensionless groups have been formed; a group out of its range (or one that cannot
    be computed) is a ValueError naming the file keys it is formed from (:data:`GROUP_KEYS`), not the group alone.

    Examples
    --------
    >>> b = load_bearing("examples/rig.toml")
    >>> check_groups(b) is b
    True

    A million kilograms on the one-inch rig bearing: each field is within its own range, but the mass group
    Q they form is not:

    >>> check_groups(b.with_(rotor_mass=1e6))
    Traceback (most recent call last):
    ...
    ValueError: rotor.mass_per_bearing, gas.ambient_pressure, ...: together these values give rotor_mass Q must be a number in (0, 1e+09]; got ...
    """
    try:
        groups = bearing.groups()
        groups.film_parameters()
        groups.rotor()
    except (ValueError, ArithmeticError) as exc:
        message = " ".join(str(exc).split())
        keys = next((k for g, k in GROUP_KEYS.items() if message.startswith(g)), None)
        if keys is None:
            keys = sorted({k for ks in GROUP_KEYS.values() for k in ks})
            message = f"the dimensionless groups cannot be computed ({type(exc).__name__}: {message})"
        raise ValueError(f"{', '.join(keys)}: together these values give {message}; each key's own range "
                         "holds, but not the group they form (see gbcore.model.bearing_file)") from None
    return bearing


def load_bearing(path) -> Bearing:
    """Read and validate a design TOML file (:func:`parse_bearing`); errors name the file and the field.

    Examples
    --------
    >>> b = load_bearing("examples/rig.toml")
    >>> b.unit_system, b.speed_rpm, b.support.label
    ('inch', 30000.0, '2 × viton 60 O-ring (thesis section 6.3, at 250 Hz)')
    >>> round(b.diameter * 1000, 2)              # 1 in, held in SI (mm here)
    25.4

    A field out of range is reported with the file and the key:

    >>> import pathlib, tempfile
    >>> text = pathlib.Path("examples/rig.toml").read_text().replace("clearance = 0.0013", "clearance = -1")
    >>> with tempfile.TemporaryDirectory() as d:
    ...     bad = pathlib.Path(d) / "bad.toml"
    ...     _ = bad.write_text(text)
    ...     load_bearing(bad)
    Traceback (most recent call last):
    ...
    ValueError: .../bad.toml: bearing.clearance must be a number in [3.93701e-06, 3937.01] (in); got -1
    """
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
        return check_groups(parse_bearing(doc, source=p.stem))
    except ValueError as exc:
        raise ValueError(f"{p}: {exc}") from None
