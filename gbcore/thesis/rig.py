"""The test rig of chapter 4 and the comparison of theory with experiment of chapter 6.

Unit system: the data of the rig are in the thesis' inch-lbf-s units (lengths
in in, weights in lbf, rotor inertia in lb in², viscosity in reyn, pressures in
psi, speeds in rpm, frequencies in Hz); every conversion to the dimensionless
groups of chapter 3 goes through :mod:`gbcore.model.units`.  The stability
calculations themselves are those of :mod:`gbcore.theory.film` and
:mod:`gbcore.theory.stability`, unchanged.

Contents
--------
* :data:`TABLE_I` — Table I of the thesis ("Details of test rotor and
  bearings") as a frozen :class:`RigTable`, with the unit of every field
  (:meth:`RigTable.rows`).
* :class:`GasProperties` (:data:`AIR_20C`, the thesis' own air) and the rig's
  dimensionless groups: :data:`THESIS_GROUPS` as section 6.1 prints them
  (Λ_s = 0.82, W̄ = 0.195, λ = 1.46, Q = 1920, m̄ = 0.385) and
  :func:`table_groups`, the same groups computed from Table I, with the
  assumptions that would close each gap (:func:`gap_closers`).
* the supports of Fig. 6.3.1 (:func:`support`, :data:`RIGID`): the O-ring
  table of section 6.1, 60° Viton of section 6.3, and the bearing fixed with
  Araldite;
* the hydrostatic film stiffness against supply pressure (Fig. 6.2.1,
  :func:`film_stiffness_lbf_in`), threshold speeds in rpm against supply
  pressure (Fig. 6.3.1, :func:`threshold_at`, :func:`threshold_curve`), the
  translational and conical synchronous whirl speeds (section 5.4,
  :func:`synchronous_speeds`, :func:`conical_rotor`);
* the drive-turbine estimate of section 4.2.2: Petroff's bearing friction
  (:func:`petroff_power_loss`) against the power of the impulse turbine
  (:class:`DriveTurbine`), the speed at which they balance
  (:func:`turbine_balance_speed`) and the turbine efficiency the rig's
  42,500 rpm implies (:func:`efficiency_for_speed`).

Theory variant
--------------
Every function takes ``variant`` (a :class:`gbcore.theory.film.ModelVariant`) and
defaults to :data:`gbcore.theory.film.REFERENCE`, the clean theory: isentropic
choked flow with √k, the ε_0-dependent coefficients 2.3.33-2.3.36 and the
Reynolds squeeze term 2γΛ, with **inherent** compensation (curtain area
π d h ∝ H, so the source term S cancels from the first-order feed
condition) and C_D = 0.6 (section 6.2).  With the thesis' λ = 1.46 the
restrictors are choked over the whole range 30-80 psig, so λ has no effect on
the chapter-6 results (the source/sink λ = 1.556 just unchokes them at 30 psig).
"""
from __future__ import annotations

import math
from dataclasses import dataclass, field, replace
from functools import lru_cache

import numpy as np

from ..theory import film as _film
from ..theory import stability as _st
from ..model import units
from .cases import BearingData
from ..theory.feeding import line_feed_factor
from ..model.supports import ORINGS_PER_BEARING, oring
from ..theory.checks import check_range

# =========================================================================== Table I


@dataclass(frozen=True)
class RigTable:
    """Table I of the thesis, "Details of Test Rotor and Bearings" (inch-lbf units).

    Attributes
    ----------
    bearing_diameter_in, bearing_length_in : float
        D and L of each bearing, in (1.0 and 1.0).
    clearance_thrust_end_in, clearance_free_end_in : float
        Radial clearances of the two bearings after the re-grinding of
        section 5.2, in (0.00128 and 0.00132).
    feed : str
        "inherent" (8 equi-spaced holes in the central plane).
    feed_holes : int
        N = 8.
    feed_hole_diameter_in : float
        d = 0.0135 in.
    bearing_spacing_in : float
        Distance between the bearing centres, in (8.0).
    bearing_weight_lbf : float
        Weight of one bearing bush (sleeve), lbf (1.1).
    rotor_length_in, rotor_max_diameter_in : float
        Overall length 10.0 in and maximum diameter 2.0 in.
    rotor_weight_lbf : float
        Rotor weight, lbf (5.7), shared by the two bearings.
    rotor_transverse_inertia_lb_in2 : float
        Transverse moment of inertia of the rotor about its centre, lb in² (27.8).
    turbine_rows, turbine_buckets_per_row : int
        The drive turbine: 2 rows of 12 buckets.
    bucket_depth_in : float
        Depth of the buckets, in (0.01).
    material : str
        Rotor and bearing material.
    orings_per_bearing : int
        O-rings per bearing (2: the air enters the annular chamber between
        them, section 4.2.1; not in Table I itself).
    source : str
        Where the data are stated.
    """

    bearing_diameter_in: float
    bearing_length_in: float
    clearance_thrust_end_in: float
    clearance_free_end_in: float
    feed: str
    feed_holes: int
    feed_hole_diameter_in: float
    bearing_spacing_in: float
    bearing_weight_lbf: float
    rotor_length_in: float
    rotor_max_diameter_in: float
    rotor_weight_lbf: float
    rotor_transverse_inertia_lb_in2: float
    turbine_rows: int
    turbine_buckets_per_row: int
    bucket_depth_in: float
    material: str
    orings_per_bearing: int
    source: str

    #: (field, unit, description) of every number of the table, in the thesis' order
    _UNITS = (
        ("bearing_diameter_in", "in", "bearing diameter D"),
        ("bearing_length_in", "in", "bearing length L"),
        ("clearance_thrust_end_in", "in", "radial clearance, thrust end (1)"),
        ("clearance_free_end_in", "in", "radial clearance, free end (0)"),
        ("feed_holes", "", "feed holes in the central plane (inherent compensation)"),
        ("feed_hole_diameter_in", "in", "feed hole diameter d"),
        ("bearing_spacing_in", "in", "distance between bearing centres"),
        ("bearing_weight_lbf", "lb", "bearing (bush) mass"),
        ("rotor_length_in", "in", "rotor overall length"),
        ("rotor_max_diameter_in", "in", "rotor maximum diameter"),
        ("rotor_weight_lbf", "lb", "rotor mass"),
        ("rotor_transverse_inertia_lb_in2", "lb in²", "rotor transverse moment of inertia"),
        ("turbine_rows", "", "drive turbine: rows of buckets"),
        ("turbine_buckets_per_row", "", "drive turbine: buckets per row"),
        ("bucket_depth_in", "in", "bucket depth"),
        ("orings_per_bearing", "", "O-rings per bearing (section 4.2.1)"),
    )

    def __post_init__(self):
        for name, unit, _ in self._UNITS:
            v = getattr(self, name)
            if name in ("feed_holes", "turbine_rows", "turbine_buckets_per_row", "orings_per_bearing"):
                if isinstance(v, bool) or not isinstance(v, int) or v < 1:
                    raise ValueError(f"RigTable.{name} must be a whole number >= 1; got {v!r}")
            else:
                units._positive(f"RigTable.{name}", v, unit)
        if self.feed not in ("orifice", "inherent"):
            raise ValueError(f"RigTable.feed must be 'orifice' or 'inherent'; got {self.feed!r}")

    def rows(self) -> list[dict]:
        """Every number of the table with its unit and description (for the book's table)."""
        return [{"field": n, "value": getattr(self, n), "unit": u, "description": d}
                for n, u, d in self._UNITS]

    @property
    def mean_clearance_in(self) -> float:
        """Mean radial clearance of the two bearings, in (0.0013; section 6.1's "average")."""
        return 0.5 * (self.clearance_thrust_end_in + self.clearance_free_end_in)

    @property
    def rotor_weight_per_bearing_lbf(self) -> float:
        """Rotor weight carried by one bearing, lbf (half the rotor: it is symmetric)."""
        return self.rotor_weight_lbf / 2.0

    def conical_weight_per_bearing_lbf(self, polar_inertia_lb_in2: float = 0.0) -> float:
        """Equivalent weight per bearing of the conical (rocking) mode, lbf.

        A rigid rotor rocking by θ about its centre moves each journal by
        (l/2)θ, l the bearing spacing; with the film force k(l/2)θ at each
        bearing, (I_t − I_p) θ̈ = −2k(l/2)²θ for synchronous forward whirl, so
        each bearing sees the mass (I_t − I_p)/(2(l/2)²).  Table I gives no
        polar moment I_p; ``polar_inertia_lb_in2`` = 0 (the default) neglects the
        gyroscopic stiffening.
        """
        ip = units._non_negative("polar_inertia_lb_in2", polar_inertia_lb_in2, "lb in²")
        it = self.rotor_transverse_inertia_lb_in2
        if ip >= it:
            raise ValueError(f"polar_inertia_lb_in2 must be below the transverse inertia {it:g} lb in² "
                             f"(synchronous conical whirl would not exist); got {polar_inertia_lb_in2!r}")
        half = self.bearing_spacing_in / 2.0
        return (it - ip) / (2.0 * half**2)

    def bearing(self, gas: "GasProperties | None" = None) -> BearingData:
        """One rig bearing as :class:`gbcore.thesis.cases.BearingData`, with the mean clearance."""
        gas = AIR_20C if gas is None else gas
        return BearingData(self.bearing_length_in, self.bearing_diameter_in, self.mean_clearance_in,
                           self.rotor_weight_per_bearing_lbf, self.bearing_weight_lbf, gas.viscosity_reyn,
                           gas.ambient_psi, source=self.source)


#: Table I of the thesis (clearances after the re-grinding of section 5.2).
TABLE_I = RigTable(
    bearing_diameter_in=1.0, bearing_length_in=1.0,
    clearance_thrust_end_in=0.00128, clearance_free_end_in=0.00132,
    feed="inherent", feed_holes=8, feed_hole_diameter_in=0.0135,
    bearing_spacing_in=8.0, bearing_weight_lbf=1.1,
    rotor_length_in=10.0, rotor_max_diameter_in=2.0, rotor_weight_lbf=5.7,
    rotor_transverse_inertia_lb_in2=27.8,
    turbine_rows=2, turbine_buckets_per_row=12, bucket_depth_in=0.01,
    material="free cutting stainless steel", orings_per_bearing=ORINGS_PER_BEARING,
    source="thesis Table I; clearances also section 5.2; two O-rings per bearing section 4.2.1",
)


# =========================================================================== gas and groups


@dataclass(frozen=True)
class GasProperties:
    """The gas in the bearing (inch-lbf units).

    Attributes
    ----------
    viscosity_reyn : float
        μ, reyn (lbf s/in²).
    temperature_c : float
        Supply temperature, °C (enters the feeding parameter through √(ℜT)).
    ambient_psi : float
        p_a, psi absolute.
    name : str
        Label for tables.
    """

    viscosity_reyn: float
    temperature_c: float
    ambient_psi: float = units.AMBIENT_PSI
    name: str = ""

    def __post_init__(self):
        units._positive("GasProperties.viscosity_reyn", self.viscosity_reyn, "reyn")
        units._positive("GasProperties.temperature_c + 273.15", self.temperature_c + 273.15, "K")
        units._positive("GasProperties.ambient_psi", self.ambient_psi, "psi")

    @classmethod
    def air(cls, temperature_c: float, ambient_psi: float = units.AMBIENT_PSI) -> "GasProperties":
        """Air at ``temperature_c`` °C with μ from Sutherland's law (:func:`gbcore.model.units.air_viscosity_reyn`)."""
        return cls(units.air_viscosity_reyn(temperature_c), float(temperature_c), ambient_psi,
                   f"air at {temperature_c:g} °C (Sutherland)")


#: The thesis' air: μ = 2.62e-9 reyn (what its printout, O-ring table and section 4.1 imply) at 20 °C.
AIR_20C = GasProperties(units.AIR_VISCOSITY_REYN, 20.0, units.AMBIENT_PSI,
                        "air at 20 °C, μ = 2.62e-9 reyn (the thesis' own viscosity)")


@dataclass(frozen=True)
class RigGroups:
    """The dimensionless groups of one rig bearing (section 6.1).

    Attributes
    ----------
    feeding_parameter : float
        Λ_s (inherent: 6μNd√(ℜT)/(p_aC²)).
    load : float
        W̄ = W/(p_aLD), W the rotor weight per bearing.
    line_feed_factor : float
        λ (2.3.25a).
    rotor_mass : float
        Q = 2m_r p_a C⁵/(μ²R⁴LD), rotor mass per bearing.
    mass_ratio : float
        m̄ = m_b/m_r.
    length_to_diameter : float
        δ = L/D.
    feed : str
        "inherent".
    discharge_coefficient : float
        C_D (0.6 adopted in section 6.2).
    source : str
    """

    feeding_parameter: float
    load: float
    line_feed_factor: float
    rotor_mass: float
    mass_ratio: float
    length_to_diameter: float = 1.0
    feed: str = "inherent"
    discharge_coefficient: float = 0.6
    source: str = ""

    def film_parameters(self, gauge_psi: float, variant: _film.ModelVariant = _film.REFERENCE,
                        ambient_psi: float = units.AMBIENT_PSI, increments: int = 10) -> _film.FilmParameters:
        """:class:`gbcore.theory.film.FilmParameters` at a supply pressure in psig (P̄_s = (p + p_a)/p_a)."""
        return _film.FilmParameters(units.supply_pressure_ratio(gauge_psi, ambient_psi), self.length_to_diameter,
                                    self.feeding_parameter, self.feed, self.line_feed_factor,
                                    self.discharge_coefficient, increments=increments, variant=variant)

    def rotor(self, rig_support: "RigSupport") -> _st.SupportedRotor:
        """The :class:`gbcore.theory.stability.SupportedRotor` of this bearing on ``rig_support``."""
        return _st.SupportedRotor(self.rotor_mass, self.mass_ratio, rig_support.support_stiffness,
                                  rig_support.support_damping)


#: The groups as section 6.1 prints them, with C_D = 0.6 of section 6.2: the inputs of the thesis' own
#: chapter-6 computations, and the default for the theory-against-experiment curves.
THESIS_GROUPS = RigGroups(feeding_parameter=0.82, load=0.195, line_feed_factor=1.46, rotor_mass=1920.0,
                          mass_ratio=0.385, length_to_diameter=1.0, feed="inherent", discharge_coefficient=0.6,
                          source="thesis section 6.1 (C_D = 0.6 from section 6.2)")


def table_groups(table: RigTable = TABLE_I, gas: GasProperties = AIR_20C,
                 discharge_coefficient: float = 0.6) -> RigGroups:
    """The groups of section 6.1 computed from Table I and ``gas`` (inch-lbf units in, numbers out).

    Λ_s by :func:`gbcore.model.units.feeding_parameter` (inherent, N holes of
    diameter d, mean clearance); W̄, Q and m̄ by :class:`gbcore.thesis.cases.BearingData`
    with the rotor weight per bearing (half of 5.7 lb); λ by the source/sink
    formula :func:`gbcore.theory.feeding.line_feed_factor` with a = d/2.
    """
    b = table.bearing(gas)
    lam_s = units.feeding_parameter(table.feed, table.feed_holes, table.feed_hole_diameter_in,
                                    table.mean_clearance_in, gas.temperature_c, gas.viscosity_reyn,
                                    gas.ambient_psi)
    lf = line_feed_factor(table.feed_holes, table.feed_hole_diameter_in / 2.0 / b.radius_in, b.length_to_diameter)
    return RigGroups(lam_s, b.load_parameter(), lf, b.rotor_mass_parameter(), b.mass_ratio(),
                     b.length_to_diameter, table.feed, discharge_coefficient,
                     source=f"computed from Table I with {gas.name}")


@dataclass(frozen=True)
class GapClosers:
    """What would make Table I give the groups section 6.1 prints (each one assumption alone)."""

    #: supply temperature (°C) giving Λ_s = 0.82 with μ held at 2.62e-9 reyn
    temperature_fixed_viscosity_c: float
    #: supply temperature (°C) giving Λ_s = 0.82 with μ(T) by Sutherland's law
    temperature_sutherland_c: float
    #: viscosity (reyn) giving Λ_s = 0.82 at 20 °C
    viscosity_for_feeding_reyn: float
    #: mean clearance (in) giving Λ_s = 0.82
    clearance_for_feeding_in: float
    #: viscosity (reyn) giving Q = 1920 (Q ∝ 1/μ²)
    viscosity_for_q_reyn: float
    #: rotor weight (lbf, whole rotor) giving Q = 1920
    rotor_weight_for_q_lbf: float
    #: rotor weight (lbf, whole rotor) giving W̄ = 0.195
    rotor_weight_for_load_lbf: float
    #: rotor weight (lbf, whole rotor) giving m̄ = 0.385
    rotor_weight_for_mass_ratio_lbf: float
    #: feed-hole diameter (in) for which the source/sink λ is 1.46
    hole_diameter_for_line_feed_in: float


def gap_closers(table: RigTable = TABLE_I, thesis: RigGroups = THESIS_GROUPS) -> GapClosers:
    """For each group that Table I does not reproduce, the single assumption that closes the gap.

    Λ_s ∝ μ√T/C², Q ∝ m_r C⁵/μ², W̄ ∝ m_r and m̄ ∝ 1/m_r are scaled in closed
    form; the Sutherland temperature and the hole diameter for λ are roots
    found by :func:`scipy.optimize.brentq`.
    """
    from scipy.optimize import brentq

    g = table_groups(table, AIR_20C)
    ratio = thesis.feeding_parameter / g.feeding_parameter
    t0 = AIR_20C.temperature_c + 273.15
    t_fixed = t0 * ratio**2 - 273.15

    def feed_at(tc):
        gas = GasProperties.air(tc)
        return units.feeding_parameter(table.feed, table.feed_holes, table.feed_hole_diameter_in,
                                       table.mean_clearance_in, tc, gas.viscosity_reyn, gas.ambient_psi) \
            - thesis.feeding_parameter

    t_suth = brentq(feed_at, -50.0, 300.0, xtol=1e-10)
    R = table.bearing_diameter_in / 2.0
    delta = table.bearing_length_in / table.bearing_diameter_in

    def lam_at(d):
        return line_feed_factor(table.feed_holes, d / 2.0 / R, delta) - thesis.line_feed_factor

    d_lam = brentq(lam_at, 1e-4, 0.2, xtol=1e-12)
    return GapClosers(
        temperature_fixed_viscosity_c=t_fixed,
        temperature_sutherland_c=t_suth,
        viscosity_for_feeding_reyn=AIR_20C.viscosity_reyn * ratio,
        clearance_for_feeding_in=table.mean_clearance_in / math.sqrt(ratio),
        viscosity_for_q_reyn=AIR_20C.viscosity_reyn * math.sqrt(g.rotor_mass / thesis.rotor_mass),
        rotor_weight_for_q_lbf=table.rotor_weight_lbf * thesis.rotor_mass / g.rotor_mass,
        rotor_weight_for_load_lbf=table.rotor_weight_lbf * thesis.load / g.load,
        rotor_weight_for_mass_ratio_lbf=table.rotor_weight_lbf * g.mass_ratio / thesis.mass_ratio,
        hole_diameter_for_line_feed_in=d_lam,
    )


# =========================================================================== supports


@dataclass(frozen=True)
class RigSupport:
    """The support of one rig bearing, dimensionless (K̄_p = k_pC/(p_aLD), C̄_p = 2c_pC³/(μR²LD)).

    ``support_stiffness`` is ``math.inf`` for the bearing fixed with Araldite.
    """

    name: str
    support_stiffness: float
    support_damping: float
    source: str = ""


#: the bushes "fixed" to the pedestals with Araldite (section 5.4): a rigid support
RIGID = RigSupport("rigid (Araldite)", math.inf, 0.0, "section 5.4: bushes fixed with Araldite")

#: the supports of Fig. 6.3.1, in the order of the section 6.1 table, then Viton (6.3) and the rigid bearing
FIG_631_SUPPORTS = ("silicon 75", "nitrile 60", "nitrile 75", "nitrile 90", "viton 60", "rigid")


def support(material: str, values: str = "thesis", table: RigTable = TABLE_I,
            gas: GasProperties = AIR_20C) -> RigSupport:
    """The support of a rig bearing on the O-rings of ``material`` (or ``"rigid"``).

    Parameters
    ----------
    material : str
        A material of the section 6.1 table, ``"viton 60"`` (section 6.3) or ``"rigid"``.
    values : {"thesis", "computed"}
        ``"thesis"``: the K̄_p, C̄_p the thesis prints (the inputs of its own
        Fig. 6.3.1); ``"computed"``: from the tabulated k and c of one O-ring,
        times the O-rings per bearing, through :mod:`gbcore.model.units` with the
        rig's mean clearance and ``gas`` (they agree within 1 %, see the
        ``orings`` ledger).
    """
    if values not in ("thesis", "computed"):
        raise ValueError(f"values must be 'thesis' or 'computed'; got {values!r}")
    if " ".join(str(material).lower().split()) == "rigid":
        return RIGID
    try:
        p = oring(material)
    except ValueError as exc:
        raise ValueError(f"{exc} (or 'rigid')") from None
    if values == "thesis":
        return RigSupport(p.material, p.thesis_kp, p.thesis_cp, p.source)
    b = table.bearing(gas)
    n = table.orings_per_bearing
    return RigSupport(p.material, p.support_stiffness(b, n), p.support_damping(b, n),
                      f"{p.source}, recomputed for {n} O-rings")


# =========================================================================== film stiffness (Fig. 6.2.1)


def film_stiffness_lbf_in(gauge_psi, discharge_coefficient: float = 0.6, groups: RigGroups = THESIS_GROUPS,
                          variant: _film.ModelVariant = _film.REFERENCE, table: RigTable = TABLE_I,
                          gas: GasProperties = AIR_20C):
    """Hydrostatic film stiffness of one rig bearing in lbf/in against supply pressure (Fig. 6.2.1).

    K̄ = kC/(p_aLD) at Λ = 0, ε_0 → 0 (:func:`gbcore.theory.film.hydrostatic_stiffness`),
    converted with the rig's mean clearance (the same normalisation as the
    support stiffness, :func:`gbcore.model.units.support_stiffness_from_parameter`).

    Parameters
    ----------
    gauge_psi : float or array
        Supply pressure, psig.
    discharge_coefficient : float
        C_D of the inherent restrictor (the thesis tries 1.0, 0.8 and 0.6).

    Returns
    -------
    float or ndarray, lbf/in.
    """
    cd = units._positive("discharge_coefficient", discharge_coefficient)
    g = replace(groups, discharge_coefficient=cd)
    b = table.bearing(gas)
    ps = np.atleast_1d(np.asarray(gauge_psi, dtype=float))
    out = np.array([units.support_stiffness_from_parameter(
        _film.hydrostatic_stiffness(g.film_parameters(float(p), variant, gas.ambient_psi)),
        b.length_in, b.diameter_in, b.clearance_in, b.ambient_psi) for p in ps])
    return out if np.ndim(gauge_psi) else float(out[0])


# =========================================================================== thresholds (Fig. 6.3.1)

#: Λ window of the threshold search: 0.05-2.5 is about 3,000-151,000 rpm for the rig
DEFAULT_LAMBDA_RANGE = (0.05, 2.5)
#: γ window of the threshold search
DEFAULT_GAMMA_RANGE = (0.02, 1.5)


@lru_cache(maxsize=128)
def _film_and_grid(groups: RigGroups, gauge_psi: float, variant: _film.ModelVariant, ambient_psi: float,
                   lambda_range: tuple, gamma_range: tuple):
    params = groups.film_parameters(gauge_psi, variant, ambient_psi)
    lf = _st.LoadedFilm(params, load=groups.load)
    return lf, _st.ImpedanceGrid.build(lf, lambda_range, gamma_range)


@dataclass(frozen=True)
class RigThreshold:
    """The threshold of whirl of one rig bearing at one supply pressure (one point of Fig. 6.3.1).

    Attributes
    ----------
    gauge_psi : float
        Supply pressure, psig.
    support : str
        Support name.
    variant : str
        Name of the film model variant.
    compressibility, gamma : float or None
        Λ and γ = ν/ω at the first onset of instability (None: stable over the window).
    speed_rpm : float or None
        The threshold speed, rpm.
    whirl_frequency_hz : float or None
        γ × speed/60, Hz.
    whirl, mode : str or None
        Sense and mode of the unstable whirl (see :class:`gbcore.theory.stability.Threshold`).
    lambda_range : tuple
        The Λ window searched.
    max_speed_rpm : float
        The speed at the top of the window.
    thresholds : tuple of gbcore.theory.stability.Threshold
        Every threshold in the window (onsets and cessations).
    synchronous_rpm : dict
        Translational synchronous whirl speeds {"lower", "upper"}, rpm (None if none).
    """

    gauge_psi: float
    support: str
    variant: str
    compressibility: float | None
    gamma: float | None
    speed_rpm: float | None
    whirl_frequency_hz: float | None
    whirl: str | None
    mode: str | None
    lambda_range: tuple
    max_speed_rpm: float
    thresholds: tuple = field(repr=False)
    synchronous_rpm: dict = field(default_factory=dict)

    @property
    def whirl_ratio(self) -> float | None:
        """Threshold speed / lower synchronous whirl speed (Fig. 5.4.1's "whirl ratio")."""
        s = self.synchronous_rpm.get("lower")
        return None if self.speed_rpm is None or not s else self.speed_rpm / s

    def as_dict(self) -> dict:
        return {"gauge_psi": self.gauge_psi, "support": self.support, "variant": self.variant,
                "lambda": self.compressibility, "gamma": self.gamma, "speed_rpm": self.speed_rpm,
                "whirl_frequency_hz": self.whirl_frequency_hz, "whirl": self.whirl, "mode": self.mode,
                "max_speed_rpm": self.max_speed_rpm, "synchronous_rpm": dict(self.synchronous_rpm),
                "whirl_ratio": self.whirl_ratio,
                "thresholds": [t.as_dict() for t in self.thresholds]}


def _check_support(rig_support) -> RigSupport:
    if isinstance(rig_support, str):
        return support(rig_support)
    if not isinstance(rig_support, RigSupport):
        raise ValueError(f"support must be a RigSupport or a material name; got {rig_support!r}")
    return rig_support


@lru_cache(maxsize=512)
def _threshold_cached(rig_support: RigSupport, gauge_psi: float, groups: RigGroups, variant: _film.ModelVariant,
                      table: RigTable, gas: GasProperties, lambda_range: tuple, gamma_range: tuple) -> RigThreshold:
    lf, grid = _film_and_grid(groups, gauge_psi, variant, gas.ambient_psi, lambda_range, gamma_range)
    rotor = groups.rotor(rig_support)
    found = tuple(_st.thresholds(lf, rotor, lambda_range, gamma_range, grid=grid))
    b = table.bearing(gas)
    onset = next((t for t in found if t.kind == "onset"), None)
    sync = _st.synchronous_whirl_speeds(lf, rotor, (0.01, max(3.0, lambda_range[1])), n=80)
    sync_rpm = {k: (None if v is None else b.speed_rpm(v)) for k, v in sync.items()}
    if onset is None:
        lam = gam = rpm = hz = whirl = mode = None
    else:
        lam, gam = onset.compressibility, onset.gamma
        rpm = b.speed_rpm(lam)
        hz = gam * units.frequency_hz_from_rpm(rpm)
        whirl, mode = onset.whirl, onset.mode
    return RigThreshold(float(gauge_psi), rig_support.name, variant.name, lam, gam, rpm, hz, whirl, mode,
                        lambda_range, b.speed_rpm(lambda_range[1]), found, sync_rpm)


def threshold_at(rig_support, gauge_psi: float, groups: RigGroups = THESIS_GROUPS,
                 variant: _film.ModelVariant = _film.REFERENCE, table: RigTable = TABLE_I,
                 gas: GasProperties = AIR_20C, lambda_range=DEFAULT_LAMBDA_RANGE,
                 gamma_range=DEFAULT_GAMMA_RANGE) -> RigThreshold:
    """Threshold speed (rpm) of a rig bearing at one supply pressure (psig): one point of Fig. 6.3.1.

    The film of :meth:`RigGroups.film_parameters` is loaded by W̄ (ε_0 from
    the load at each Λ, :class:`gbcore.theory.stability.LoadedFilm`); its impedance
    on the (Λ, γ) grid is built once per pressure and reused for every
    support; :func:`gbcore.theory.stability.thresholds` finds every threshold in the
    window, and the first onset is converted to rpm with the rig's mean
    clearance and ``gas`` (N = Λp_aC²/(6μR²) · 60/2π).  Cached.

    Parameters
    ----------
    rig_support : RigSupport or str
        The support (a material name is passed to :func:`support`).
    gauge_psi : float
        Supply pressure, psig (>= 0).
    groups : RigGroups
        :data:`THESIS_GROUPS` (default) or :func:`table_groups`.
    variant : gbcore.theory.film.ModelVariant
        :data:`gbcore.theory.film.REFERENCE` (default) or a named hypothesis.
    """
    s = _check_support(rig_support)
    p = units._non_negative("gauge_psi", gauge_psi, "psig")
    lr = check_range("lambda_range", lambda_range)
    gr = check_range("gamma_range", gamma_range)
    return _threshold_cached(s, p, groups, variant, table, gas, lr, gr)


def threshold_curve(rig_support, pressures_psig, **kw) -> list[RigThreshold]:
    """:func:`threshold_at` for each supply pressure (psig): one curve of Fig. 6.3.1."""
    return [threshold_at(rig_support, float(p), **kw) for p in np.atleast_1d(pressures_psig)]


def discharge_coefficient_for_speed(rig_support, gauge_psi: float, target_rpm: float,
                                    bracket=(0.4, 1.0), groups: RigGroups = THESIS_GROUPS, **kw) -> float:
    """The C_D at which the threshold speed equals ``target_rpm`` (to show what would close a gap).

    :func:`scipy.optimize.brentq` on C_D within ``bracket``; raises ValueError
    if the target is not bracketed there or the root finder does not converge.
    """
    from scipy.optimize import brentq

    units._positive("target_rpm", target_rpm, "rpm")

    def f(cd):
        t = threshold_at(rig_support, gauge_psi, replace(groups, discharge_coefficient=float(cd)), **kw)
        top = t.max_speed_rpm if t.speed_rpm is None else t.speed_rpm
        return top - target_rpm

    lo, hi = bracket
    flo, fhi = f(lo), f(hi)
    if flo * fhi > 0:
        raise ValueError(f"discharge_coefficient_for_speed: {target_rpm:g} rpm is not reached for C_D in "
                         f"[{lo:g}, {hi:g}] at {gauge_psi:g} psig (threshold {flo + target_rpm:.0f} to "
                         f"{fhi + target_rpm:.0f} rpm)")
    root, info = brentq(f, lo, hi, xtol=1e-3, full_output=True)
    if not info.converged:
        raise ValueError(f"discharge_coefficient_for_speed: brentq did not converge ({info.flag})")
    return float(root)


# =========================================================================== synchronous whirl (section 5.4)


def conical_rotor(groups: RigGroups, rig_support, table: RigTable = TABLE_I,
                  polar_inertia_lb_in2: float = 0.0) -> _st.SupportedRotor:
    """The per-bearing system of the conical (rocking) mode: Q and m̄ scaled by the rotor's inertia.

    Q_c = Q · m_c/m_r and m̄_c = m_b/m_c, m_c from
    :meth:`RigTable.conical_weight_per_bearing_lbf` (translatory film and
    support per bearing are the same as in the cylindrical mode).
    """
    s = _check_support(rig_support)
    mc = table.conical_weight_per_bearing_lbf(polar_inertia_lb_in2)
    scale = mc / table.rotor_weight_per_bearing_lbf
    return _st.SupportedRotor(groups.rotor_mass * scale, groups.mass_ratio / scale, s.support_stiffness,
                              s.support_damping)


@lru_cache(maxsize=256)
def _sync_cached(s: RigSupport, gauge_psi: float, groups: RigGroups, variant: _film.ModelVariant,
                 table: RigTable, gas: GasProperties, polar: float) -> dict:
    lf, _ = _film_and_grid(groups, gauge_psi, variant, gas.ambient_psi, DEFAULT_LAMBDA_RANGE, DEFAULT_GAMMA_RANGE)
    b = table.bearing(gas)
    rng = (0.01, 3.0)
    tr = _st.synchronous_whirl_speeds(lf, groups.rotor(s), rng, n=80)
    co = _st.synchronous_whirl_speeds(lf, conical_rotor(groups, s, table, polar), rng, n=80)
    rpm = {f"translational_{k}": (None if v is None else b.speed_rpm(v)) for k, v in tr.items()}
    rpm.update({f"conical_{k}": (None if v is None else b.speed_rpm(v)) for k, v in co.items()})
    return rpm


def synchronous_speeds(rig_support, gauge_psi: float, groups: RigGroups = THESIS_GROUPS,
                       variant: _film.ModelVariant = _film.REFERENCE, table: RigTable = TABLE_I,
                       gas: GasProperties = AIR_20C, polar_inertia_lb_in2: float = 0.0) -> dict:
    """Rigid-body synchronous whirl speeds of the rig in rpm, translational and conical (section 5.4).

    :func:`gbcore.theory.stability.synchronous_whirl_speeds` (γ = 1, no damping,
    isotropic film stiffness at γ = 1) for the per-bearing translational
    system and for the conical one (:func:`conical_rotor`).  Keys
    ``translational_lower``, ``translational_upper``, ``conical_lower``,
    ``conical_upper`` (rpm; None where a mode has no synchronous speed below
    Λ = 3).  The O-ring properties are held at their tabulated values (the
    thesis' "fixed mean values"), although rubber stiffens with frequency.
    """
    s = _check_support(rig_support)
    p = units._non_negative("gauge_psi", gauge_psi, "psig")
    ip = units._non_negative("polar_inertia_lb_in2", polar_inertia_lb_in2, "lb in²")
    return dict(_sync_cached(s, p, groups, variant, table, gas, ip))


# =========================================================================== drive turbine (section 4.2.2)


def petroff_power_loss(speed_rpm, diameter_in: float, length_in: float, clearance_in: float,
                       viscosity_reyn: float = units.AIR_VISCOSITY_REYN):
    """Friction power of one concentric (lightly loaded) bearing by Petroff's law, in lbf/s (section 4.2.2).

    E = μπ³D³LN²/C with N in rev/s: the shear stress μωR/C on the area πDL
    at the surface speed ωR.  Inch-lbf-s units in (rpm, in, reyn); in lbf/s
    out (1 in lbf/s = 0.113 W, :func:`gbcore.model.units.watt_from_in_lbf_per_s`).
    """
    n = np.asarray(speed_rpm, dtype=float) / 60.0
    if np.any(~np.isfinite(n)) or np.any(n < 0):
        raise ValueError(f"speed_rpm must be >= 0; got {speed_rpm!r}")
    D = units._positive("diameter_in", diameter_in, "in")
    L = units._positive("length_in", length_in, "in")
    C = units._positive("clearance_in", clearance_in, "in")
    mu = units._positive("viscosity_reyn", viscosity_reyn, "reyn")
    out = mu * math.pi**3 * D**3 * L * n**2 / C
    return out if out.ndim else float(out)


@dataclass(frozen=True)
class DriveTurbine:
    """The impulse air turbine of section 4.2.2 (inch-lbf-s units).

    Three convergent-divergent nozzles direct air tangentially into 180°
    buckets milled in the rotor's surface.  The ideal power of an impulse
    turbine with 180° buckets is P = 2ηṁu(V_j − u): the relative velocity
    V_j − u is turned back, so the force is 2ṁ(V_j − u) at the bucket speed u;
    P vanishes at rest and at the "runaway" speed u = V_j.

    Attributes
    ----------
    nozzles : int
        3 (section 4.2.2).
    free_air_cfm : float
        Total flow the nozzles were designed for, ft³ of free air per minute (6.8).
    nozzle_pressure_ratio : float
        Supply-to-exhaust pressure ratio of the nozzles (6.1).
    bucket_diameter_in : float
        Diameter at the buckets.  **Assumption**: the rotor's maximum diameter
        (2.0 in, Table I); the thesis does not state it.
    supply_temperature_c : float
        Stagnation temperature of the turbine air, °C.  **Assumption**: 20 °C.
    efficiency : float
        η.  **Assumption**: 1 (the thesis does not print the efficiency it
        assumed; section 5.4 says it was much higher than the rig achieved).
    source : str
    """

    nozzles: int = 3
    free_air_cfm: float = 6.8
    nozzle_pressure_ratio: float = 6.1
    bucket_diameter_in: float = 2.0
    supply_temperature_c: float = 20.0
    efficiency: float = 1.0
    ambient_psi: float = units.AMBIENT_PSI
    source: str = ("section 4.2.2 (3 nozzles, 6.8 cu ft of free air per minute, pressure ratio 6.1); "
                   "bucket diameter, air temperature and efficiency are the book's assumptions")

    def __post_init__(self):
        if isinstance(self.nozzles, bool) or not isinstance(self.nozzles, int) or self.nozzles < 1:
            raise ValueError(f"DriveTurbine.nozzles must be a whole number >= 1; got {self.nozzles!r}")
        units._positive("DriveTurbine.free_air_cfm", self.free_air_cfm, "ft³/min")
        if not (isinstance(self.nozzle_pressure_ratio, (int, float)) and self.nozzle_pressure_ratio > 1.0):
            raise ValueError(f"DriveTurbine.nozzle_pressure_ratio must be > 1; got {self.nozzle_pressure_ratio!r}")
        units._positive("DriveTurbine.bucket_diameter_in", self.bucket_diameter_in, "in")
        units._positive("DriveTurbine.efficiency", self.efficiency)
        if self.efficiency > 1.0:
            raise ValueError(f"DriveTurbine.efficiency must be in (0, 1]; got {self.efficiency!r}")

    def jet_velocity_in_s(self, adiabatic_exponent: float = units.AIR_ADIABATIC_EXPONENT) -> float:
        """Fully expanded isentropic jet velocity V_j = √(2k/(k−1) ℜT_0 (1 − r^{−(k−1)/k})), in/s."""
        k = adiabatic_exponent
        rt = units.sqrt_gas_constant_temperature(self.supply_temperature_c) ** 2
        return math.sqrt(2.0 * k / (k - 1.0) * rt * (1.0 - self.nozzle_pressure_ratio ** (-(k - 1.0) / k)))

    def mass_flow(self) -> float:
        """Total mass flow ṁ = ρ_a Q_free, lbf s/in (the inch-lbf-s mass flow unit)."""
        rho = units.gas_density(self.ambient_psi, 20.0)
        return rho * units.cubic_in_per_s_from_cfm(self.free_air_cfm)

    def bucket_speed_in_s(self, speed_rpm):
        """Peripheral speed of the buckets u = πD_b N, in/s."""
        return math.pi * self.bucket_diameter_in * np.asarray(speed_rpm, dtype=float) / 60.0

    def power(self, speed_rpm):
        """Power delivered to the rotor, in lbf/s: P = 2ηṁu(V_j − u), zero at and beyond runaway."""
        u = self.bucket_speed_in_s(speed_rpm)
        v = self.jet_velocity_in_s()
        out = np.maximum(2.0 * self.efficiency * self.mass_flow() * u * (v - u), 0.0)
        return out if out.ndim else float(out)

    def runaway_speed_rpm(self) -> float:
        """Speed at which the bucket speed equals the jet velocity (u = V_j), rpm."""
        return self.jet_velocity_in_s() * 60.0 / (math.pi * self.bucket_diameter_in)


#: the drive turbine as designed (section 4.2.2), with the book's stated assumptions
DRIVE_TURBINE = DriveTurbine()

#: the maximum speed reached on the rig, rpm (section 5.4)
RIG_MAXIMUM_SPEED_RPM = 42500.0


def bearing_friction_power(speed_rpm, table: RigTable = TABLE_I, gas: GasProperties = AIR_20C, n_bearings: int = 2):
    """Petroff friction of the rig's ``n_bearings`` bearings (mean clearance), in lbf/s."""
    b = table.bearing(gas)
    return n_bearings * petroff_power_loss(speed_rpm, b.diameter_in, b.length_in, b.clearance_in, b.viscosity_reyn)


def turbine_balance_speed(turbine: DriveTurbine = DRIVE_TURBINE, table: RigTable = TABLE_I,
                          gas: GasProperties = AIR_20C, n_bearings: int = 2) -> float:
    """The speed (rpm) at which the turbine's power equals the bearings' Petroff friction (section 4.2.2).

    Above u = V_j/2 the turbine's power falls to zero at runaway while the
    friction rises as N², so there is one balance between the speed of peak
    power and runaway; found by :func:`scipy.optimize.brentq`.
    """
    from scipy.optimize import brentq

    n_run = turbine.runaway_speed_rpm()

    def f(n):
        return turbine.power(n) - bearing_friction_power(n, table, gas, n_bearings)

    lo = n_run / 2.0
    if f(lo) <= 0:
        raise ValueError("turbine_balance_speed: the bearings' friction exceeds the turbine's peak power")
    root, info = brentq(f, lo, n_run, xtol=1e-6, full_output=True)
    if not info.converged:
        raise ValueError(f"turbine_balance_speed: brentq did not converge ({info.flag})")
    return float(root)


def efficiency_for_speed(speed_rpm: float, turbine: DriveTurbine = DRIVE_TURBINE, table: RigTable = TABLE_I,
                         gas: GasProperties = AIR_20C, n_bearings: int = 2) -> float:
    """The turbine efficiency η for which the rotor would balance at ``speed_rpm`` on Petroff friction alone.

    η = n E(N) / (2ṁu(V_j − u)), the thesis' argument of section 5.4 ("the
    Petroff equation ... implies a much lower turbine efficiency than that
    assumed in the design").
    """
    n = units._positive("speed_rpm", speed_rpm, "rpm")
    ideal = replace(turbine, efficiency=1.0).power(n)
    if ideal <= 0:
        raise ValueError(f"speed_rpm {n:g} is at or beyond the turbine's runaway speed "
                         f"{turbine.runaway_speed_rpm():.0f} rpm")
    return float(bearing_friction_power(n, table, gas, n_bearings) / ideal)
