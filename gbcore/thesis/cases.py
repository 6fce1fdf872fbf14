"""The thesis' cases, defined once: the design bearing of section 3.4 and the rig of chapters 4-6.

* :data:`DESIGN_BEARING` — the design bearing of section 3.4 in physical units
  (L = D = 1 in, C = 0.001 in, 2.96 lb of rotor and a 0.296 lb sleeve per bearing),
  and :func:`design_groups` — its groups **as the thesis prints them** (P̄s, :math:`Λ_s` = 1,
  λ = 1.5, :math:`C_D` = 1, W̄ = 0.2, m̄ = 0.1, Q = 524.9; Fig. 3.3.1 and section 3.4) on a
  given support: the inputs of every chapter-3 computation;
* :data:`TABLE_I` — Table I of the thesis, the test rig, with the unit of every field;
  :data:`RIG_BEARING` — one rig bearing in physical units; :data:`RIG_GROUPS` — its
  groups as section 6.1 prints them (:math:`Λ_s` = 0.82, W̄ = 0.195, λ = 1.46, Q = 1920,
  m̄ = 0.385, :math:`C_D` = 0.6 of section 6.2), the inputs of the thesis' chapter-6 curves.

Nothing here is computed: these are the thesis' data.  Groups computed from the
physical data (``DESIGN_BEARING.groups()``) are compared with the printed ones in
the ledger.

Examples
--------
>>> from gbcore.thesis.cases import TABLE_I, design_groups
>>> # section 3.4's design bearing
>>> g = design_groups()
>>> g.supply_pressure, g.load, g.rotor_mass, TABLE_I.rotor_weight_lbf
(5.0, 0.2, 524.9, 5.7)
"""
from __future__ import annotations

from dataclasses import dataclass

from ..model import units
from ..model.bearing import AIR, Bearing, Gas, Groups, Support
from ..model.supports import ORINGS_PER_BEARING
from ..theory.checks import check_non_negative, check_positive

# =========================================================================== the design bearing (section 3.4)

#: The design bearing of section 3.4 (and the printout of Fig. 3.3.1): L = D = 1 in, C = 0.001 in,
#: rotor 2.96 lb per bearing, sleeve 0.296 lb, orifice feed with :math:`Λ_s` = 1 (given dimensionlessly),
#: λ = 1.5, :math:`C_D` = 1, supplied at P̄s = 5 (58.8 psig).
DESIGN_BEARING = Bearing.from_inch(
    diameter=1.0, length=1.0, clearance=0.001, rotor_mass=2.96, sleeve_mass=0.296, supply_gauge_psi=58.8,
    feed="orifice", feeding_parameter=1.0, line_feed_factor=1.5, discharge_coefficient=1.0,
    title="the design bearing of section 3.4", source="thesis section 3.4")

#: The groups of the design bearing as the printout of Fig. 3.3.1 prints them
#: (PRESSURE 5.0, L/D 1.0, FEED PARAM 1.0, LOAD PARAM 0.20, MASS RATIO 0.10, MASS PARAM 524.9).
DESIGN_SUPPLY_PRESSURE = 5.0
DESIGN_LOAD = 0.20
DESIGN_MASS_RATIO = 0.10
DESIGN_ROTOR_MASS = 524.9
#: Film and feeding data of the design bearing stated in section 3.4: :math:`Λ_s` = 1.0, λ = 1.5, :math:`C_D` = 1.0,
#: 10 axial increments.
DESIGN_FEEDING_PARAMETER = 1.0
DESIGN_LINE_FEED_FACTOR = 1.5
DESIGN_DISCHARGE_COEFFICIENT = 1.0
DESIGN_AXIAL_INCREMENTS = 10


def design_groups(supply_pressure: float = DESIGN_SUPPLY_PRESSURE, support_stiffness: float = 10.0,
                  support_damping: float = 10.0, mass_ratio: float = DESIGN_MASS_RATIO,
                  line_feed_factor: float = DESIGN_LINE_FEED_FACTOR) -> Groups:
    """The design bearing's groups as printed, at a supply pressure ratio P̄s, on a support (K̄p, C̄p).

    P̄s = 1 is the self-acting bearing of the maps (no feed: :math:`Λ_s` = 0).  The
    speed scale (rpm per unit Λ) is that of :data:`DESIGN_BEARING`.

    Examples
    --------
    >>> g = design_groups()
    >>> g.rotor_mass, g.load, g.supply_pressure
    (524.9, 0.2, 5.0)
    """
    hydro = supply_pressure == 1.0
    return Groups(supply_pressure=supply_pressure, length_to_diameter=1.0,
                  feeding_parameter=0.0 if hydro else DESIGN_FEEDING_PARAMETER, feed="orifice",
                  line_feed_factor=1.0 if hydro else line_feed_factor,
                  discharge_coefficient=DESIGN_DISCHARGE_COEFFICIENT, load=DESIGN_LOAD,
                  rotor_mass=DESIGN_ROTOR_MASS, mass_ratio=mass_ratio, support_stiffness=support_stiffness,
                  support_damping=support_damping, rpm_per_compressibility=DESIGN_BEARING.speed_rpm_at(1.0),
                  source="thesis section 3.4 and Fig. 3.3.1 (as printed)")


# =========================================================================== the rig (Table I, section 6.1)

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

    Examples
    --------
    The thesis' table (:data:`TABLE_I`), the numbers derived from it, and one rig bearing at 45 psig in groups
    (section 6.1 prints :math:`Λ_s` = 0.82, W̄ = 0.195, Q = 1920 from rounder data):

    >>> round(TABLE_I.mean_clearance_in, 6), TABLE_I.rotor_weight_per_bearing_lbf
    (0.0013, 2.85)
    >>> round(TABLE_I.conical_weight_per_bearing_lbf(), 4)
    0.8688
    >>> TABLE_I.rows()[0]["description"], len(TABLE_I.rows())
    ('bearing diameter D', 16)
    >>> g = TABLE_I.bearing(gauge_psi=45.0).groups()
    >>> round(g.feeding_parameter, 3), round(g.load, 3), round(g.rotor_mass)
    (0.78, 0.194, 1878)
    >>> import dataclasses
    >>> dataclasses.replace(TABLE_I, feed_holes=0)
    Traceback (most recent call last):
    ...
    ValueError: RigTable.feed_holes must be a whole number >= 1; got 0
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
                check_positive(f"RigTable.{name}", v, unit)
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
        bearing, (:math:`I_t` − :math:`I_p`) θ̈ = −2k(l/2)²θ for synchronous forward whirl, so
        each bearing sees the mass (:math:`I_t` − :math:`I_p`)/(2(l/2)²).  Table I gives no
        polar moment :math:`I_p`; ``polar_inertia_lb_in2`` = 0 (the default) neglects the
        gyroscopic stiffening.
        """
        ip = check_non_negative("polar_inertia_lb_in2", polar_inertia_lb_in2, "lb in²")
        it = self.rotor_transverse_inertia_lb_in2
        if ip >= it:
            raise ValueError(f"polar_inertia_lb_in2 must be below the transverse inertia {it:g} lb in² "
                             f"(synchronous conical whirl would not exist); got {polar_inertia_lb_in2!r}")
        half = self.bearing_spacing_in / 2.0
        return (it - ip) / (2.0 * half**2)

    def bearing(self, gas: Gas = AIR, gauge_psi: float = 0.0, support: Support | None = None,
                discharge_coefficient: float = 0.6, line_feed_factor: float | None = None) -> Bearing:
        """One rig bearing as a :class:`gbcore.model.bearing.Bearing`: the mean clearance, half the rotor,
        the feed holes of the table, :math:`C_D` = 0.6 (section 6.2), at a supply pressure (psig) on a support."""
        return Bearing.from_inch(
            diameter=self.bearing_diameter_in, length=self.bearing_length_in, clearance=self.mean_clearance_in,
            rotor_mass=self.rotor_weight_per_bearing_lbf, sleeve_mass=self.bearing_weight_lbf,
            supply_gauge_psi=gauge_psi, feed=self.feed, feed_holes=self.feed_holes,
            feed_hole_diameter=self.feed_hole_diameter_in, discharge_coefficient=discharge_coefficient,
            line_feed_factor=line_feed_factor, support=support,
            title="one bearing of the thesis' test rig (Table I)", source=self.source).with_(gas=gas)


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


#: One rig bearing in physical units (Table I; mean clearance; :math:`C_D` = 0.6), on a rigid support, unpressurised:
#: use ``TABLE_I.bearing(...)`` or :meth:`~gbcore.model.bearing.Bearing.with_` for a supply pressure and a support.
RIG_BEARING = TABLE_I.bearing()

#: The groups of one rig bearing as section 6.1 prints them (:math:`Λ_s` = 0.82, W̄ = 0.195, λ = 1.46, Q = 1920,
#: m̄ = 0.385), with :math:`C_D` = 0.6 of section 6.2, inherent feed, L/D = 1: the inputs of the thesis' own
#: chapter-6 computations.  Supply pressure (here 45 psig) and support (here rigid) are set per case
#: with :meth:`~gbcore.model.bearing.Groups.with_`; the speed scale is that of :data:`RIG_BEARING`.
RIG_GROUPS = Groups(supply_pressure=units.supply_pressure_ratio(45.0), length_to_diameter=1.0,
                    feeding_parameter=0.82, feed="inherent", line_feed_factor=1.46, discharge_coefficient=0.6,
                    load=0.195, rotor_mass=1920.0, mass_ratio=0.385, support_stiffness=float("inf"),
                    support_damping=0.0, rpm_per_compressibility=RIG_BEARING.speed_rpm_at(1.0),
                    source="thesis section 6.1 (C_D = 0.6 from section 6.2)")
