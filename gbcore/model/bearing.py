"""The front door: one gas journal bearing in physical units (``Bearing``) and its groups (``Groups``).

A :class:`Bearing` is one bearing of a symmetric two-bearing rotor: the
journal and its clearance, the feed (orifice or inherent restrictors, or none
for a self-acting bearing), the gas, the share of the rotor it carries, its
sleeve and the sleeve's support.  Values are SI inside (m, kg, N, Pa, Pa s,
K); :meth:`Bearing.from_inch` takes the thesis' inch-lbf units and
:meth:`Bearing.from_toml` reads the design-file format of
:mod:`gbcore.model.bearing_file` in either system.

:meth:`Bearing.groups` forms the thesis' dimensionless groups once, as a
frozen :class:`Groups`, which builds the theory's objects
(:class:`gbcore.theory.film.FilmParameters`,
:class:`gbcore.theory.stability.SupportedRotor`,
:class:`gbcore.theory.stability.LoadedFilm`) and converts Λ to rpm and back.
:func:`gbcore.model.analysis.analyse` runs the stability analysis on either.

=================================  ================================================  ==========
group (thesis symbol)              definition (SI)                                    source
=================================  ================================================  ==========
compressibility number Λ           6 μ ω / :math:`p_a` (R/C)²                        nomenclature
supply pressure ratio P̄s           :math:`p_s` / :math:`p_a` (absolute)              section 6
feeding parameter :math:`Λ_s`      orifice 6 μ N a² √(ℜT)/(:math:`p_a` C³);          section 6.1
                                   inherent 6 μ N d √(ℜT)/(:math:`p_a` C²)
load W̄                             W / (:math:`p_a` L D)                             section 3.4
rotor mass Q                       2 :math:`m_r` :math:`p_a` C⁵ / (μ² R⁴ L D)        section 3.4
mass ratio m̄                       :math:`m_b` / :math:`m_r`                         section 3.4
support stiffness K̄p               :math:`k_p` C / (:math:`p_a` L D)                 section 4.1
support damping C̄p                 2 :math:`c_p` C³ / (μ R² L D)                     section 4.1
=================================  ================================================  ==========

Examples
--------
The thesis' rig bearing on two 60° Viton O-rings at 45 psig:

>>> from gbcore.model.bearing import Bearing, Gas, Support
>>> b = Bearing.from_inch(diameter=1.0, length=1.0, clearance=0.0013, rotor_mass=2.85, sleeve_mass=1.1,
...                       supply_gauge_psi=45.0, feed="inherent", feed_holes=8, feed_hole_diameter=0.0135,
...                       discharge_coefficient=0.6, line_feed_factor=1.46,
...                       support=Support.from_orings("viton 60"))
>>> g = b.groups()
>>> round(g.supply_pressure, 4), round(g.support_stiffness, 3), round(g.support_damping, 1)
(4.0612, 2.795, 155.6)
>>> round(g.speed_rpm_at(1.0))          # rpm at compressibility number Λ = 1
60365

>>> from gbcore.model.bearing import Bearing
>>> # the thesis' rig, in inch-lbf
>>> b = Bearing.from_toml("examples/rig.toml")
>>> round(b.diameter, 4), round(b.groups().rotor_mass, 1)
(0.0254, 1878.2)
"""
from __future__ import annotations

import math
import warnings
from dataclasses import dataclass, field, replace

from ..theory import film as _film
from ..theory import stability as _st
from ..theory.checks import check_choice, check_integer, check_number, check_positive
from ..theory.feeding import FEED_TYPES, line_feed_factor as _source_sink_line_feed_factor
from . import groups_si as _si
from . import units
from .film_models import FILM_MODELS, resolve_film_model, unknown_film_model

__all__ = ["Gas", "Support", "Bearing", "Groups", "AIR"]

#: the highest speed a bearing is asked about, rpm (far above any gas bearing's)
MAX_SPEED_RPM = 1.0e8


# =========================================================================== pint at the door

#: the SI unit of each field a Bearing, a Support or a Gas takes as a pint Quantity
SI_UNITS = {"diameter": "m", "length": "m", "clearance": "m", "rotor_mass": "kg", "sleeve_mass": "kg",
            "supply_gauge_pressure": "Pa", "feed_hole_diameter": "m", "load": "N", "speed_rpm": "rpm",
            "max_speed_rpm": "rpm", "stiffness": "N/m", "damping": "N*s/m", "viscosity": "Pa*s",
            "temperature": "K", "ambient_pressure": "Pa", "gas_constant": "J/(kg*K)"}
#: below this gauge supply (Pa) a fed bearing was probably given in bar or psi
LOW_SUPPLY_PA = 1000.0


def _to_si(record) -> None:
    """Replace every pint Quantity among ``record``'s fields by its magnitude in SI (``SI_UNITS``);
    ValueError naming the field, its value and the unit expected for a wrong dimension."""
    for name, unit in SI_UNITS.items():
        value = getattr(record, name, None)
        if not (hasattr(value, "magnitude") and hasattr(value, "dimensionality") and hasattr(value, "to")):
            continue
        try:
            si = value.to(unit).magnitude
        except Exception as exc:      # pint's DimensionalityError (pint itself is imported only by the caller)
            if type(exc).__name__ != "DimensionalityError":
                raise
            raise ValueError(f"{name} must be a quantity in {unit} (or one convertible to it); got {value}") from None
        object.__setattr__(record, name, float(si))


# =========================================================================== gas


@dataclass(frozen=True)
class Gas:
    """The gas in the film (SI).

    Each value may be a pint Quantity (converted to SI; a temperature in °C as ``Q_(20, "degC")``).

    Attributes
    ----------
    viscosity : float
        Dynamic viscosity μ, Pa s (> 0).
    temperature : float
        Supply temperature T, K (> 0); it enters the feeding parameter through √(ℜT).
    ambient_pressure : float
        :math:`p_a`, Pa absolute (> 0).
    gas_constant : float
        Specific gas constant ℜ, J/(kg K) (287.05 for air).
    name : str
        A label for reports (empty by default).

    Examples
    --------
    >>> Gas.air(20.0).temperature
    293.15
    """

    viscosity: float
    temperature: float
    ambient_pressure: float = units.AMBIENT_PSI * units.PASCAL_PER_PSI
    gas_constant: float = units.AIR_GAS_CONSTANT_SI
    name: str = ""

    def __post_init__(self):
        _to_si(self)
        check_positive("gas viscosity μ", self.viscosity, "Pa s")
        check_positive("gas temperature T", self.temperature, "K")
        check_positive("ambient pressure p_a", self.ambient_pressure, "Pa")
        check_positive("gas constant ℜ", self.gas_constant, "J/(kg K)")

    @classmethod
    def air(cls, temperature_c: float = 20.0, viscosity: float | None = None,
            ambient_pressure: float = units.AMBIENT_PSI * units.PASCAL_PER_PSI) -> "Gas":
        """Air at ``temperature_c`` °C; μ by Sutherland's law unless ``viscosity`` (Pa s) is given."""
        t = check_number("gas temperature", temperature_c, low=-units.ZERO_CELSIUS_K, low_open=True, unit="°C")
        mu = (units.air_viscosity_reyn(t) * units.PASCAL_SECOND_PER_REYN if viscosity is None
              else check_positive("gas viscosity μ", viscosity, "Pa s"))
        name = f"air at {t:g} °C" + (" (Sutherland)" if viscosity is None else f", μ = {mu:.4g} Pa s")
        return cls(mu, t + units.ZERO_CELSIUS_K, ambient_pressure, units.AIR_GAS_CONSTANT_SI, name)

    @property
    def temperature_c(self) -> float:
        """T in °C."""
        return self.temperature - units.ZERO_CELSIUS_K


#: the thesis' air: μ = 2.62 × 10⁻⁹ reyn (what its printout, O-ring table and section 4.1 imply), 20 °C, 14.7 psi
AIR = Gas(units.AIR_VISCOSITY_REYN * units.PASCAL_SECOND_PER_REYN, 20.0 + units.ZERO_CELSIUS_K,
          units.AMBIENT_PSI * units.PASCAL_PER_PSI, units.AIR_GAS_CONSTANT_SI,
          "air at 20 °C, μ = 2.62e-9 reyn (the thesis' own viscosity)")


# =========================================================================== support


@dataclass(frozen=True)
class Support:
    """The support of one bearing sleeve: isoelastic stiffness and viscous damping (SI, totals per bearing).

    Attributes
    ----------
    stiffness : float
        :math:`k_p`, N/m (≥ 0; ``math.inf`` for a rigid support: the sleeve fixed to the housing).
    damping : float
        :math:`c_p`, N s/m (≥ 0).
    label : str
        Where the values came from (default: the values themselves).

    Notes
    -----
    ``stiffness`` and ``damping`` may be pint Quantities (converted to N/m and N s/m).

    Examples
    --------
    >>> Support.rigid_support().rigid
    True
    >>> Support(2.0e6, 500.0).label
    'stiffness 2e+06 N/m, damping 500 N s/m'
    >>> round(Support.from_orings("viton 60").stiffness)      # N/m: 2 × 15,800 lbf/in
    5534008
    """

    stiffness: float
    damping: float = 0.0
    label: str = ""

    def __post_init__(self):
        _to_si(self)
        k = check_number("support stiffness k_p", self.stiffness, allow_inf=True, unit="N/m")
        c = check_number("support damping c_p", self.damping, unit="N s/m")
        if not self.label:
            object.__setattr__(self, "label", "rigid (sleeve fixed)" if math.isinf(k) and c == 0.0
                               else f"stiffness {k:g} N/m, damping {c:g} N s/m")

    @property
    def rigid(self) -> bool:
        """True when the sleeve is fixed (infinite stiffness)."""
        return math.isinf(self.stiffness)

    @classmethod
    def rigid_support(cls) -> "Support":
        """The sleeve fixed to the housing."""
        return cls(math.inf, 0.0, "rigid (sleeve fixed)")

    @classmethod
    def from_inch(cls, stiffness_lbf_in: float, damping_lbf_s_in: float, label: str = "") -> "Support":
        """A support given in lbf/in and lbf s/in."""
        k = check_number("support stiffness", stiffness_lbf_in, allow_inf=True, unit="lbf/in")
        c = check_number("support damping", damping_lbf_s_in, unit="lbf s/in")
        return cls(math.inf if math.isinf(k) else units.si_from_lbf_per_in(k), units.si_from_lbf_s_per_in(c),
                   label or f"stiffness {k:g} lbf/in, damping {c:g} lbf s/in")

    @classmethod
    def from_orings(cls, material: str, n_rings: int = 2) -> "Support":
        """``n_rings`` O-rings of a material the thesis measured (:func:`gbcore.model.supports.oring`), in parallel."""
        from .supports import oring

        n = check_integer("o_rings", n_rings)
        ring = oring(material)
        return cls(units.si_from_lbf_per_in(n * ring.stiffness_lbf_in),
                   units.si_from_lbf_s_per_in(n * ring.damping_lbf_s_in),
                   f"{n} × {ring.material} O-ring ({ring.source}, at {ring.frequency_hz:g} Hz)")


# =========================================================================== the bearing


@dataclass(frozen=True)
class Bearing:
    """One gas journal bearing of a symmetric two-bearing rotor, with its rotor share and support (SI).

    Attributes
    ----------
    diameter, length, clearance : float
        Journal diameter D, bearing length L and radial clearance C, m (C < D/2).
    rotor_mass : float
        Rotor mass carried by this bearing :math:`m_r`, kg (> 0).
    sleeve_mass : float
        Mass of the bearing sleeve (bush) :math:`m_b`, kg (> 0).
    supply_gauge_pressure : float
        Supply pressure above ambient, Pa (≥ 0; 0 is the self-acting bearing).
    feed : {"orifice", "inherent"}
        Restrictor type: orifice (area π a²) or inherent (curtain area π d h).
    feed_holes : int or None
        N, holes in the central plane.
    feed_hole_diameter : float or None
        d, m.
    feeding_parameter : float or None
        :math:`Λ_s` given directly (as section 3.4 gives it) instead of from the holes.
    discharge_coefficient : float
        :math:`C_D` in (0, 1]; default 1.0 (the ideal restrictor of the design study of section 3.4).  The thesis'
        rig (chapter 6) uses 0.6: give it explicitly for a real restrictor.
    line_feed_factor : float or None
        λ of eq. 2.3.25a; None: the source/sink value from the holes.
    support : Support
        The sleeve's support (default rigid).
    gas : Gas
        The gas (default :data:`AIR`, the thesis' air).
    load : float or None
        Static load per bearing, N (≥ 0; None: the rotor's weight :math:`m_r` g).
    speed_rpm, max_speed_rpm : float or None
        Operating speed and top of the threshold search, rpm (the defaults of an analysis).
    film_model : str
        Film model of an analysis by default (a key of :data:`gbcore.model.film_models.FILM_MODELS`;
        "reference" is the clean theory).
    increments : int
        Axial increments m of the G-function march (the thesis: 10).
    title, note, source : str
    unit_system : {"SI", "inch"}
        The units the bearing was given in (for reports; the values here are SI).

    Notes
    -----
    Every dimensional field may be a pint Quantity (``3 * ureg.bar``, ``25 * ureg.mm``): it is converted to
    SI (``SI_UNITS``), and one of the wrong dimension is refused naming the field.  A fed bearing whose
    supply is below 1 kPa gauge warns that it was probably given in bar or psi.

    Examples
    --------
    >>> import pint
    >>> ureg = pint.UnitRegistry()
    >>> b = Bearing(diameter=25 * ureg.mm, length=25 * ureg.mm, clearance=33 * ureg.um, rotor_mass=1.3,
    ...             sleeve_mass=0.5, supply_gauge_pressure=3 * ureg.bar, feed="inherent", feed_holes=8,
    ...             feed_hole_diameter=0.34 * ureg.mm, discharge_coefficient=0.6)
    >>> b.diameter, b.supply_gauge_pressure
    (0.025, 300000.0)
    >>> Bearing(diameter=25 * ureg.mm, length=25 * ureg.mm, clearance=33 * ureg.kg, rotor_mass=1.3,
    ...         sleeve_mass=0.5)
    Traceback (most recent call last):
    ...
    ValueError: clearance must be a quantity in m (or one convertible to it); got 33 kilogram
    """

    diameter: float
    length: float
    clearance: float
    rotor_mass: float
    sleeve_mass: float
    supply_gauge_pressure: float = 0.0
    feed: str = "orifice"
    feed_holes: int | None = None
    feed_hole_diameter: float | None = None
    feeding_parameter: float | None = None
    discharge_coefficient: float = 1.0
    line_feed_factor: float | None = None
    support: Support = field(default_factory=Support.rigid_support)
    gas: Gas = AIR
    load: float | None = None
    speed_rpm: float | None = None
    max_speed_rpm: float | None = None
    film_model: str = "reference"
    increments: int = 10
    title: str = ""
    note: str = ""
    source: str = ""
    unit_system: str = "SI"

    def __post_init__(self):
        _to_si(self)
        d = check_positive("diameter D", self.diameter, "m")
        check_positive("length L", self.length, "m")
        check_number("clearance C (between 1e-6 of the journal radius and the radius)", self.clearance,
                     low=1e-6 * d / 2.0, high=d / 2.0, high_open=True, unit="m")
        check_positive("rotor_mass m_r", self.rotor_mass, "kg")
        check_positive("sleeve_mass m_b", self.sleeve_mass, "kg")
        check_number("supply_gauge_pressure", self.supply_gauge_pressure, unit="Pa")
        check_choice("feed", self.feed, FEED_TYPES)
        if self.feed_holes is not None:
            check_integer("feed_holes N", self.feed_holes)
        if self.feed_hole_diameter is not None:
            check_positive("feed_hole_diameter d", self.feed_hole_diameter, "m")
        if self.feeding_parameter is not None:
            check_number("feeding_parameter Λ_s", self.feeding_parameter)
            if self.feed_holes is not None or self.feed_hole_diameter is not None:
                raise ValueError("give either feeding_parameter Λ_s or feed_holes with feed_hole_diameter, not both")
        elif self.supply_gauge_pressure > 0 and (self.feed_holes is None or self.feed_hole_diameter is None):
            raise ValueError("an externally pressurised bearing needs feed_holes and feed_hole_diameter "
                             "(or its feeding_parameter Λ_s)")
        check_number("discharge_coefficient C_D", self.discharge_coefficient, low=0.0, low_open=True, high=1.0)
        if 0.0 < self.supply_gauge_pressure < LOW_SUPPLY_PA:
            warnings.warn(f"supply_gauge_pressure = {self.supply_gauge_pressure:g} Pa is below 1 kPa gauge: was it "
                          "given in bar or psi? (it is in Pa; a pint Quantity such as 3 * ureg.bar is converted)",
                          UserWarning, stacklevel=3)
        if self.line_feed_factor is not None:
            check_positive("line_feed_factor λ", self.line_feed_factor)
        if not isinstance(self.support, Support):
            raise ValueError(f"support must be a Support; got {self.support!r}")
        if not isinstance(self.gas, Gas):
            raise ValueError(f"gas must be a Gas; got {self.gas!r}")
        if self.load is not None:
            check_number("load W", self.load, unit="N")
        if self.speed_rpm is not None:
            check_positive("speed_rpm", self.speed_rpm, "rpm")
        if self.max_speed_rpm is not None:
            check_positive("max_speed_rpm", self.max_speed_rpm, "rpm")
            if self.speed_rpm is not None and self.max_speed_rpm <= self.speed_rpm:
                raise ValueError(f"max_speed_rpm ({self.max_speed_rpm:g}) must exceed the operating speed "
                                 f"({self.speed_rpm:g} rpm)")
        if not isinstance(self.film_model, str) or self.film_model not in FILM_MODELS:
            raise ValueError(unknown_film_model(self.film_model))
        check_integer("increments m", self.increments)
        check_choice("unit_system", self.unit_system, ("SI", "inch"))

    # ------------------------------------------------------------------ constructors

    @classmethod
    def from_inch(cls, *, diameter: float, length: float, clearance: float, rotor_mass: float, sleeve_mass: float,
                  supply_gauge_psi: float = 0.0, feed_hole_diameter: float | None = None,
                  load: float | None = None, viscosity: float | None = None, temperature_c: float = 20.0,
                  ambient_psi: float = units.AMBIENT_PSI, support: Support | None = None, **kw) -> "Bearing":
        """A bearing in the thesis' units: lengths in in, masses in lb, load in lbf, pressures in psi (gauge for
        the supply, absolute for ambient), viscosity in reyn (default 2.62 × 10⁻⁹), temperature in °C.

        Other keyword arguments (``feed``, ``feed_holes``, ``feeding_parameter``, ``discharge_coefficient``,
        ``line_feed_factor``, ``speed_rpm``, ``film_model``, ``title``, ...) are those of :class:`Bearing`.
        """
        # at most 1 reyn (about 7000 Pa s, far above any lubricant); far beyond it μ² overflows in Q
        mu = units.AIR_VISCOSITY_REYN if viscosity is None else check_number("viscosity", viscosity, low=0.0,
                                                                             low_open=True, high=1.0, unit="reyn")
        pa = check_positive("ambient pressure", ambient_psi, "psi")
        gas = Gas(mu * units.PASCAL_SECOND_PER_REYN,
                  check_number("temperature", temperature_c, low=-units.ZERO_CELSIUS_K, low_open=True, unit="°C")
                  + units.ZERO_CELSIUS_K, pa * units.PASCAL_PER_PSI, units.AIR_GAS_CONSTANT_SI,
                  "air" if viscosity is None and temperature_c == 20.0 else f"gas, μ = {mu:g} reyn, {temperature_c:g} °C")
        if viscosity is None and temperature_c == 20.0 and pa == units.AMBIENT_PSI:
            gas = AIR
        d_in = check_positive("diameter", diameter, "in")
        return cls(diameter=units.si_from_inch(d_in),
                   length=units.si_from_inch(check_positive("length", length, "in")),
                   clearance=units.si_from_inch(check_number(
                       "clearance (between 1e-6 of the journal radius and the radius)", clearance,
                       low=0.5e-6 * d_in, high=0.5 * d_in, high_open=True, unit="in")),
                   rotor_mass=check_positive("rotor_mass", rotor_mass, "lb") * units.KG_PER_LB,
                   sleeve_mass=check_positive("sleeve_mass", sleeve_mass, "lb") * units.KG_PER_LB,
                   supply_gauge_pressure=check_number("supply_gauge_psi", supply_gauge_psi, unit="psig")
                   * units.PASCAL_PER_PSI,
                   feed_hole_diameter=None if feed_hole_diameter is None
                   else units.si_from_inch(check_positive("feed_hole_diameter", feed_hole_diameter, "in")),
                   load=None if load is None else check_number("load", load, unit="lbf") * units.NEWTON_PER_LBF,
                   gas=gas, support=Support.rigid_support() if support is None else support,
                   unit_system="inch", **kw)

    @classmethod
    def from_toml(cls, path) -> "Bearing":
        """Read and validate a design file (format: :mod:`gbcore.model.bearing_file`); errors name the field."""
        from .bearing_file import load_bearing

        return load_bearing(path)

    @classmethod
    def from_dict(cls, document: dict, source: str = "") -> "Bearing":
        """A bearing from a parsed design document (the TOML file as a dict), validated field by field."""
        from .bearing_file import parse_bearing

        return parse_bearing(document, source)

    def with_(self, **changes) -> "Bearing":
        """A copy with some fields changed (validated again; pint Quantities converted to SI).

        Examples
        --------
        >>> b = Bearing(diameter=0.0254, length=0.0254, clearance=33e-6, rotor_mass=1.3, sleeve_mass=0.5)
        >>> b.with_(clearance=30e-6).clearance, b.with_(film_model="printout").film_model
        (3e-05, 'printout')
        """
        return replace(self, **changes)

    # ------------------------------------------------------------------ dimensions

    @property
    def radius(self) -> float:
        """Journal radius R = D/2, m."""
        return self.diameter / 2.0

    @property
    def length_to_diameter(self) -> float:
        """δ = L/D (the thesis' δ, also the dimensionless half-length)."""
        return self.length / self.diameter

    @property
    def static_load(self) -> float:
        """The static load per bearing W, N: ``load``, or the rotor's weight :math:`m_r` g."""
        return self.rotor_mass * units.GRAVITY_SI if self.load is None else self.load

    def angular_speed(self, compressibility: float) -> float:
        """ω in rad/s at compressibility number Λ: ω = Λ :math:`p_a` C²/(6 μ R²)."""
        lam = check_number("compressibility Λ", compressibility)
        g = self.gas
        return _si.angular_speed(lam, self.radius, self.clearance, g.viscosity, g.ambient_pressure)

    def speed_rpm_at(self, compressibility: float) -> float:
        """Journal speed in rpm at compressibility number Λ."""
        return self.angular_speed(compressibility) * 60.0 / (2.0 * math.pi)

    def compressibility(self, speed_rpm: float) -> float:
        """Compressibility number Λ = 6 μ ω/:math:`p_a` (R/C)² at a speed in rpm (≥ 0)."""
        omega = check_number("speed_rpm", speed_rpm, high=MAX_SPEED_RPM, unit="rpm") * 2.0 * math.pi / 60.0
        g = self.gas
        return _si.compressibility(omega, self.radius, self.clearance, g.viscosity, g.ambient_pressure)

    # ------------------------------------------------------------------ groups

    def support_stiffness_parameter(self, stiffness: float) -> float:
        """K̄p = :math:`k_p` C/(:math:`p_a` L D) for a stiffness in N/m (inf stays inf)."""
        k = check_number("support stiffness k_p", stiffness, allow_inf=True, unit="N/m")
        return _si.support_stiffness(k, self.length, self.diameter, self.clearance, self.gas.ambient_pressure)

    def support_damping_parameter(self, damping: float) -> float:
        """C̄p = 2 :math:`c_p` C³/(μ R² L D) for a damping in N s/m."""
        c = check_number("support damping c_p", damping, unit="N s/m")
        return _si.support_damping(c, self.length, self.diameter, self.clearance, self.gas.viscosity)

    def support_stiffness_from_parameter(self, kp: float) -> float:
        """:math:`k_p` in N/m from K̄p (the inverse of :meth:`support_stiffness_parameter`)."""
        return _si.support_stiffness_from_group(check_number("K̄p", kp, allow_inf=True), self.length, self.diameter,
                                                self.clearance, self.gas.ambient_pressure)

    def support_damping_from_parameter(self, cp: float) -> float:
        """:math:`c_p` in N s/m from C̄p (the inverse of :meth:`support_damping_parameter`)."""
        return _si.support_damping_from_group(check_number("C̄p", cp), self.length, self.diameter, self.clearance,
                                              self.gas.viscosity)

    def damping_to_stiffness_time(self, cp_over_kp: float) -> float:
        """The dimensional ratio :math:`c_p/k_p` in seconds from C̄p/K̄p (section 4.1):
        (C̄p/K̄p) μ R²/(2 C² :math:`p_a`).
        """
        r = check_number("cp_over_kp C̄p/K̄p", cp_over_kp)
        return _si.damping_to_stiffness_time(r, self.radius, self.clearance, self.gas.viscosity,
                                             self.gas.ambient_pressure)

    def rotor_mass_from_parameter(self, q: float) -> float:
        """:math:`m_r` in kg from Q (the inverse of the rotor-mass group)."""
        g = self.gas
        return _si.rotor_mass_from_group(check_positive("Q", q), self.length, self.diameter, self.clearance,
                                         g.viscosity, g.ambient_pressure)

    def feeding_parameter_value(self) -> float:
        """:math:`Λ_s`: as given, or from the holes (orifice 6μNa²√(ℜT)/(:math:`p_a` C³),
        inherent 6μNd√(ℜT)/(:math:`p_a` C²))."""
        if self.feeding_parameter is not None:
            return float(self.feeding_parameter)
        if self.feed_holes is None or self.feed_hole_diameter is None:
            return 0.0
        g = self.gas
        return _si.feeding_parameter(self.feed, self.feed_holes, self.feed_hole_diameter, self.clearance,
                                     g.viscosity, g.ambient_pressure, math.sqrt(g.gas_constant * g.temperature))

    def line_feed_factor_value(self) -> float:
        """λ: as given, else the source/sink value of 2.3.25a from the holes, else 1 (no correction)."""
        if self.line_feed_factor is not None:
            return float(self.line_feed_factor)
        if self.feed_holes is None or self.feed_hole_diameter is None:
            return 1.0
        return _source_sink_line_feed_factor(self.feed_holes, self.feed_hole_diameter / 2.0 / self.radius,
                                             self.length_to_diameter)

    def groups(self) -> "Groups":
        """The thesis' dimensionless groups of this bearing, computed once (see the module table)."""
        g = self.gas
        pa, mu = g.ambient_pressure, g.viscosity
        L, D, C = self.length, self.diameter, self.clearance
        return Groups(
            supply_pressure=(self.supply_gauge_pressure + pa) / pa,
            length_to_diameter=L / D,
            feeding_parameter=self.feeding_parameter_value(),
            feed=self.feed,
            line_feed_factor=self.line_feed_factor_value(),
            discharge_coefficient=self.discharge_coefficient,
            load=_si.load(self.static_load, L, D, pa),
            rotor_mass=_si.rotor_mass(self.rotor_mass, L, D, C, mu, pa),
            mass_ratio=self.sleeve_mass / self.rotor_mass,
            support_stiffness=self.support_stiffness_parameter(self.support.stiffness),
            support_damping=self.support_damping_parameter(self.support.damping),
            rpm_per_compressibility=self.speed_rpm_at(1.0),
            source=self.title or self.source)


# =========================================================================== the groups


@dataclass(frozen=True)
class Groups:
    """The thesis' dimensionless groups of one bearing: all the theory needs (chapter 3, section 3.4).

    Attributes
    ----------
    supply_pressure : float
        P̄s = :math:`p_s`/:math:`p_a`, absolute (≥ 1; 1 is the self-acting bearing).
    length_to_diameter : float
        δ = L/D.
    feeding_parameter : float
        :math:`Λ_s` (≥ 0).
    feed : {"orifice", "inherent"}
    line_feed_factor : float
        λ (eq. 2.3.25a).
    discharge_coefficient : float
        :math:`C_D`.
    load : float
        W̄ = W/(:math:`p_a` L D) (≥ 0; 0 gives ε₀ = 0 at every speed).
    rotor_mass : float
        Q = 2 :math:`m_r` :math:`p_a` C⁵/(μ² R⁴ L D) (> 0).
    mass_ratio : float
        m̄ = :math:`m_b`/:math:`m_r` (≥ 0).
    support_stiffness : float
        K̄p (≥ 0, inf for a rigid support).
    support_damping : float
        C̄p (≥ 0).
    rpm_per_compressibility : float or None
        The speed in rpm at Λ = 1 (N = Λ × this): the one physical number that turns Λ into rpm; None
        for a case given in groups only.
    adiabatic_exponent : float
        k (1.4 for air).
    source : str

    Examples
    --------
    The design bearing of section 3.4 on the printout's support:

    >>> g = Groups(supply_pressure=5.0, length_to_diameter=1.0, feeding_parameter=1.0, feed="orifice",
    ...            line_feed_factor=1.5, discharge_coefficient=1.0, load=0.2, rotor_mass=524.9, mass_ratio=0.1,
    ...            support_stiffness=10.0, support_damping=10.0)
    >>> g.rotor()
    SupportedRotor(rotor_mass=524.9, mass_ratio=0.1, support_stiffness=10.0, support_damping=10.0)
    >>> round(float(g.loaded_film().eccentricity(1.0)), 4)
    0.1219
    """

    supply_pressure: float
    length_to_diameter: float
    feeding_parameter: float
    feed: str
    line_feed_factor: float
    discharge_coefficient: float
    load: float
    rotor_mass: float
    mass_ratio: float
    support_stiffness: float
    support_damping: float
    rpm_per_compressibility: float | None = None
    adiabatic_exponent: float = 1.4
    source: str = ""

    def __post_init__(self):
        check_number("supply_pressure P̄s", self.supply_pressure, low=1.0)
        check_positive("length_to_diameter L/D", self.length_to_diameter)
        check_number("feeding_parameter Λs", self.feeding_parameter)
        check_choice("feed", self.feed, FEED_TYPES)
        check_positive("line_feed_factor λ", self.line_feed_factor)
        check_positive("discharge_coefficient C_D", self.discharge_coefficient)
        check_number("load W̄", self.load)
        check_positive("rotor_mass Q", self.rotor_mass)
        check_number("mass_ratio m̄", self.mass_ratio)
        check_number("support_stiffness K̄p", self.support_stiffness, allow_inf=True)
        check_number("support_damping C̄p", self.support_damping)
        if self.rpm_per_compressibility is not None:
            check_positive("rpm_per_compressibility", self.rpm_per_compressibility, "rpm")

    def with_(self, **changes) -> "Groups":
        """A copy with some groups changed (validated again), e.g. ``g.with_(support_stiffness=5.0)``."""
        return replace(self, **changes)

    @property
    def rigid(self) -> bool:
        """True for a rigid support (K̄p = ∞)."""
        return math.isinf(self.support_stiffness)

    def film_parameters(self, film_model="reference", increments: int = 10) -> _film.FilmParameters:
        """The film of these groups (:class:`gbcore.theory.film.FilmParameters`) under a film model (a key of
        :data:`gbcore.model.film_models.FILM_MODELS` or a :class:`~gbcore.theory.film.FilmModel`)."""
        return _film.FilmParameters(self.supply_pressure, self.length_to_diameter, self.feeding_parameter,
                                    self.feed, self.line_feed_factor, self.discharge_coefficient,
                                    self.adiabatic_exponent, increments, resolve_film_model(film_model))

    def rotor(self) -> _st.SupportedRotor:
        """The rotor, sleeve and support (:class:`gbcore.theory.stability.SupportedRotor`)."""
        return _st.SupportedRotor(self.rotor_mass, self.mass_ratio, self.support_stiffness, self.support_damping)

    def loaded_film(self, film_model="reference", increments: int = 10) -> _st.LoadedFilm:
        """The film along a speed line, ε₀ from the load W̄ at each Λ (ε₀ = 0 for W̄ = 0)."""
        params = self.film_parameters(film_model, increments)
        return _st.LoadedFilm(params, load=self.load) if self.load > 0 else _st.LoadedFilm(params, eps0=0.0)

    def speed_rpm_at(self, compressibility: float) -> float:
        """Speed in rpm at Λ (needs ``rpm_per_compressibility``)."""
        return check_number("compressibility Λ", compressibility) * self._rpm_scale()

    def compressibility(self, speed_rpm: float) -> float:
        """Λ at a speed in rpm (needs ``rpm_per_compressibility``)."""
        return check_number("speed_rpm", speed_rpm, unit="rpm") / self._rpm_scale()

    def _rpm_scale(self) -> float:
        if self.rpm_per_compressibility is None:
            raise ValueError("these groups carry no speed scale (rpm_per_compressibility is None): speeds in rpm "
                             "need a physical bearing")
        return self.rpm_per_compressibility

    def as_dict(self) -> dict:
        """The groups by name (K̄p = ∞ as None), for JSON."""
        out = {k: getattr(self, k) for k in ("supply_pressure", "feeding_parameter", "line_feed_factor",
                                               "length_to_diameter", "load", "rotor_mass", "mass_ratio",
                                               "support_stiffness", "support_damping", "discharge_coefficient")}
        if math.isinf(out["support_stiffness"]):
            out["support_stiffness"] = None
        return out
