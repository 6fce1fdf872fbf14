"""The ``[tolerances]`` table of a design file: which quantities scatter, and how.

Each key of the table names a quantity of the bearing and holds its
distribution, relative to the nominal value of the file (a factor f on it)::

    [tolerances]
    clearance = { distribution = "normal", relative_sd = 0.03, truncate_sd = 3.0 }
    support_damping = { distribution = "uniform", relative_half_width = 0.25 }

* ``distribution = "normal"``: f ~ N(1, relative_sd²), truncated at
  ±``truncate_sd`` standard deviations.  Every quantity here is positive, and an
  untruncated normal reaches f ≤ 0 with a finite probability, so
  ``truncate_sd`` is required (and 1 − ``truncate_sd`` × ``relative_sd`` must stay > 0).
* ``distribution = "uniform"``: f uniform on 1 ± ``relative_half_width``
  (below 1).

The quantity at both ends of its range must make a valid bearing (:math:`C_D` ≤ 1, a
clearance below the radius, ...): that is checked when the table is read, so
that no design of a study can be non-physical.  Every error names the key.

Examples
--------
>>> from gbcore.model.tolerance.spec import parse_tolerances
>>> t, = parse_tolerances({"clearance": {"distribution": "normal", "relative_sd": 0.03, "truncate_sd": 3}})
>>> t.key, t.low, t.high
('clearance', 0.91, 1.09)
"""
from __future__ import annotations

import dataclasses
import math
import tomllib
from dataclasses import dataclass
from pathlib import Path

from ..bearing import Bearing

__all__ = ["QUANTITIES", "Tolerance", "parse_tolerances", "load_study_file", "apply_factors"]


def _support(b, **kw):
    return dataclasses.replace(b.support, **kw)


#: the quantities a tolerance may name: key -> (what it is, how a factor f changes the bearing's keyword arguments)
QUANTITIES = {
    "clearance": ("radial clearance C", lambda b, f: {"clearance": b.clearance * f}),
    "diameter": ("journal diameter D", lambda b, f: {"diameter": b.diameter * f}),
    "length": ("bearing length L", lambda b, f: {"length": b.length * f}),
    "feed_hole_diameter": ("feed-hole diameter d",
                           lambda b, f: {"feed_hole_diameter": b.feed_hole_diameter * f}),
    "discharge_coefficient": ("discharge coefficient C_D",
                              lambda b, f: {"discharge_coefficient": b.discharge_coefficient * f}),
    "supply_pressure": ("supply pressure (gauge)",
                        lambda b, f: {"supply_gauge_pressure": b.supply_gauge_pressure * f}),
    "viscosity": ("gas viscosity μ", lambda b, f: {"gas": dataclasses.replace(b.gas, viscosity=b.gas.viscosity * f)}),
    "support_stiffness": ("support stiffness k_p", lambda b, f: {"support": ("stiffness", b.support.stiffness * f)}),
    "support_damping": ("support damping c_p", lambda b, f: {"support": ("damping", b.support.damping * f)}),
    "rotor_mass": ("rotor mass per bearing m_r", lambda b, f: {"rotor_mass": b.rotor_mass * f}),
    "sleeve_mass": ("sleeve mass m_b", lambda b, f: {"sleeve_mass": b.sleeve_mass * f}),
}
#: the fields of each distribution
DISTRIBUTIONS = {"normal": ("relative_sd", "truncate_sd"), "uniform": ("relative_half_width",)}
#: widest relative standard deviation and half-width accepted (a "tolerance" beyond is a different design)
MAX_RELATIVE_SD, MAX_HALF_WIDTH, MAX_TRUNCATE_SD = 0.5, 0.9, 6.0


@dataclass(frozen=True)
class Tolerance:
    """One toleranced quantity: a factor f on its nominal value.

    Attributes
    ----------
    key : str
        A key of :data:`QUANTITIES`.
    distribution : {"normal", "uniform"}
    width : float
        relative_sd (normal) or relative_half_width (uniform).
    truncate_sd : float or None
        The normal's truncation, in standard deviations.

    Examples
    --------
    A clearance within 2 % (one standard deviation), truncated at three, and a damping within ±30 %:

    >>> t = Tolerance("clearance", "normal", 0.02, 3.0)
    >>> t.low, t.high, t.salib()
    (0.94, 1.06, ('truncnorm', [0.94, 1.06, 1.0, 0.02]))
    >>> u = Tolerance("support_damping", "uniform", 0.3)
    >>> u.salib(), u.as_dict()
    (('unif', [0.7, 1.3]), {'distribution': 'uniform', 'relative_half_width': 0.3})
    """

    key: str
    distribution: str
    width: float
    truncate_sd: float | None = None

    @property
    def low(self) -> float:
        """The smallest factor the distribution reaches."""
        reach = self.width * (self.truncate_sd if self.distribution == "normal" else 1.0)
        return round(1.0 - reach, 12)

    @property
    def high(self) -> float:
        """The largest factor the distribution reaches."""
        return round(2.0 - self.low, 12)

    def salib(self) -> tuple[str, list]:
        """SALib's name and bounds of this distribution (``dists`` and ``bounds`` of a SALib problem)."""
        if self.distribution == "uniform":
            return "unif", [self.low, self.high]
        return "truncnorm", [self.low, self.high, 1.0, self.width]

    def as_dict(self) -> dict:
        if self.distribution == "uniform":
            return {"distribution": "uniform", "relative_half_width": self.width}
        return {"distribution": "normal", "relative_sd": self.width, "truncate_sd": self.truncate_sd}


def _positive(where: str, value, high: float) -> float:
    if isinstance(value, bool) or not isinstance(value, (int, float)) or not math.isfinite(value) \
            or not 0.0 < value <= high:
        raise ValueError(f"{where} must be a number in (0, {high:g}]; got {value!r}")
    return float(value)


def parse_tolerances(table: dict, nominal: Bearing | None = None) -> tuple[Tolerance, ...]:
    """The tolerances of a ``[tolerances]`` table, validated key by key (in the table's order).

    With ``nominal``, the bearing at both ends of every range is built, so that a range that reaches a
    non-physical value is refused here, naming the key.

    Examples
    --------
    >>> tol = parse_tolerances({
    ...     "clearance": {"distribution": "normal", "relative_sd": 0.02, "truncate_sd": 3.0},
    ...     "support_damping": {"distribution": "uniform", "relative_half_width": 0.3}})
    >>> [(t.key, t.low, t.high) for t in tol]
    [('clearance', 0.94, 1.06), ('support_damping', 0.7, 1.3)]

    On the rig, whose :math:`C_D` is 0.6, a :math:`C_D` within ±80 % would reach 1.08:

    >>> from gbcore import Bearing
    >>> rig = Bearing.from_toml("examples/rig.toml")
    >>> parse_tolerances({"discharge_coefficient": {"distribution": "uniform", "relative_half_width": 0.8}}, rig)
    Traceback (most recent call last):
    ...
    ValueError: tolerances.discharge_coefficient: at 1.8 × the nominal value the bearing is non-physical: discharge_coefficient C_D must be a number in (0, 1]; got 1.08
    """
    if not isinstance(table, dict) or not table:
        raise ValueError("tolerances: the table must name at least one quantity "
                         f"(known: {', '.join(QUANTITIES)})")
    out = []
    for key, value in table.items():
        where = f"tolerances.{key}"
        if key not in QUANTITIES:
            raise ValueError(f"unknown key {where} (known quantities: {', '.join(QUANTITIES)})")
        if not isinstance(value, dict):
            raise ValueError(f"{where} must be a table such as {{ distribution = \"normal\", relative_sd = 0.05, "
                             f"truncate_sd = 3 }}; got {value!r}")
        dist = value.get("distribution")
        if dist not in DISTRIBUTIONS:
            raise ValueError(f"{where}.distribution must be one of {list(DISTRIBUTIONS)}; got {dist!r}")
        unknown = sorted(set(value) - {"distribution", *DISTRIBUTIONS[dist]})
        if unknown:
            raise ValueError(f"unknown key {where}.{unknown[0]} (a {dist} distribution has "
                             f"{list(DISTRIBUTIONS[dist])})")
        if dist == "uniform":
            if "relative_half_width" not in value:
                raise ValueError(f"{where}.relative_half_width is missing (a number in (0, {MAX_HALF_WIDTH:g}])")
            t = Tolerance(key, dist, _positive(f"{where}.relative_half_width", value["relative_half_width"],
                                               MAX_HALF_WIDTH))
        else:
            if "relative_sd" not in value:
                raise ValueError(f"{where}.relative_sd is missing (a number in (0, {MAX_RELATIVE_SD:g}])")
            sd = _positive(f"{where}.relative_sd", value["relative_sd"], MAX_RELATIVE_SD)
            if "truncate_sd" not in value:
                raise ValueError(f"{where}: an untruncated normal distribution reaches {QUANTITIES[key][0]} ≤ 0 "
                                 f"(non-physical); give truncate_sd (standard deviations, in (0, "
                                 f"{MAX_TRUNCATE_SD:g}]) with 1 − truncate_sd × relative_sd > 0")
            t = Tolerance(key, dist, sd, _positive(f"{where}.truncate_sd", value["truncate_sd"], MAX_TRUNCATE_SD))
        if t.low <= 0.0:
            raise ValueError(f"{where}: the distribution reaches {QUANTITIES[key][0]} ≤ 0 (factor {t.low:g} of "
                             "the nominal value): non-physical; narrow or truncate it")
        if nominal is not None:
            for f in (t.low, t.high):
                try:
                    apply_factors(nominal, (t,), (f,))
                except ValueError as exc:
                    raise ValueError(f"{where}: at {f:g} × the nominal value the bearing is non-physical: "
                                     f"{exc}") from None
        out.append(t)
    return tuple(out)


def apply_factors(nominal: Bearing, tolerances, factors) -> Bearing:
    """The design with each toleranced quantity of ``nominal`` multiplied by its factor (validated again).

    Examples
    --------
    The rig with a clearance 5 % wide of nominal and its O-rings' damping 20 % low:

    >>> from gbcore import Bearing
    >>> rig = Bearing.from_toml("examples/rig.toml")
    >>> tol = (Tolerance("clearance", "normal", 0.02, 3.0), Tolerance("support_damping", "uniform", 0.3))
    >>> d = apply_factors(rig, tol, (1.05, 0.8))
    >>> round(d.clearance / rig.clearance, 6), round(float(d.support.damping / rig.support.damping), 6)
    (1.05, 0.8)
    >>> bool(d.support.stiffness == rig.support.stiffness)        # not toleranced: unchanged
    True
    """
    kw, support = {}, {}
    for t, f in zip(tolerances, factors):
        if t.key == "feed_hole_diameter" and nominal.feed_hole_diameter is None:
            raise ValueError("the bearing has no feed_hole_diameter to tolerance")
        change = QUANTITIES[t.key][1](nominal, float(f))
        if "support" in change:
            field, value = change.pop("support")
            support[field] = value
        kw.update(change)
    if support:
        kw["support"] = _support(nominal, **support)
    return nominal.with_(**kw)


def load_study_file(path) -> tuple[Bearing, tuple[Tolerance, ...]]:
    """The nominal bearing and its tolerances from a design file with a ``[tolerances]`` table.

    The bearing is read as :meth:`~gbcore.model.bearing.Bearing.from_toml` reads it (the ``[tolerances]`` table
    aside); it needs an operating speed (``[operation] speed``), at which the study gives its verdict.

    Examples
    --------
    >>> nominal, tolerances = load_study_file("examples/rig-tolerances.toml")
    >>> nominal.speed_rpm, [(t.key, t.distribution) for t in tolerances[:3]]
    (30000.0, [('clearance', 'normal'), ('supply_pressure', 'normal'), ('discharge_coefficient', 'uniform')])

    A design file without a ``[tolerances]`` table is not a study:

    >>> load_study_file("examples/rig.toml")
    Traceback (most recent call last):
    ...
    ValueError: examples/rig.toml: tolerances: the file has no [tolerances] table
    """
    p = Path(path)
    try:
        doc = tomllib.loads(p.read_bytes().decode("utf-8"))
    except OSError as exc:
        raise ValueError(f"cannot read design file {str(p)!r}: {exc.strerror or exc}") from None
    except (UnicodeDecodeError, tomllib.TOMLDecodeError) as exc:
        raise ValueError(f"{p}: invalid TOML: {exc}") from None
    table = doc.pop("tolerances", None)
    try:
        bearing = Bearing.from_dict(doc, source=p.stem)
        if table is None:
            raise ValueError("tolerances: the file has no [tolerances] table")
        if bearing.speed_rpm is None:
            raise ValueError("operation.speed is missing: the study's verdict is at the operating speed")
        return bearing, parse_tolerances(table, bearing)
    except ValueError as exc:
        raise ValueError(f"{p}: {exc}") from None
