"""The O-ring dynamic tests of chapter 5.1 (inch-lbf-s units).

Unit system: inch-lbf-s throughout (lengths in in, forces in lbf, weights in lbf
converted to masses with :data:`gbcore.model.units.GRAVITY_IN_S2`, stiffness in
lbf/in, damping in lbf s/in, frequencies in c/s = Hz).

.. rubric:: Contents

* :class:`LeverApparatus` — the hinged beam of section 5.1.2 reduced to a
  single-degree-of-freedom system at the O-ring (equivalent mass, force and
  displacement); :data:`THESIS_APPARATUS` is the geometry reconstructed from the
  worked example of section 5.1.3.
* the three reductions of section 5.1.1: :func:`damping_from_bandwidth`
  (eq. 5.1.1), :func:`damping_from_energy` (eq. 5.1.2) and
  :func:`stiffness_from_resonance` (eq. 5.1.3), and
  :func:`reduce_resonance_curve`, which applies them to a measured curve;
* the forced response of the apparatus (:func:`forced_response`,
  :func:`apparatus_response`) on a support model of :mod:`gbcore.model.supports`,
  so that a resonance curve can be synthesised and reduced again;
* the points and frequency law of Fig. 5.1.3 (:func:`fig513_points`, :func:`frequency_laws`);
* a Monte-Carlo study of the two damping reductions under measurement error
  (:func:`reduction_error_study`);
* the O-ring table of section 6.1 recomputed for the rig (:func:`oring_table_rows`).

Examples
--------
>>> from gbcore.thesis.oring_tests import damping_from_bandwidth
>>> from gbcore.thesis.oring_tests import stiffness_from_resonance
>>> # equivalent mass, lbf s²/in
>>> m = 0.05
>>> k = stiffness_from_resonance(m, 250.0)          # at a 250 Hz resonance
>>> c = damping_from_bandwidth(m, 30.0)             # of a 30 Hz bandwidth
>>> round(k), round(c, 2)                           # lbf/in, lbf s/in
(123370, 9.42)
"""
from __future__ import annotations

import math
from dataclasses import dataclass, field, replace

import numpy as np

from ..model import units
from ..theory.checks import check_non_negative, check_positive
from ..model.bearing import Bearing
from ..model.supports import (ORING_TABLE, VITON_60, PowerLaw, PowerLawSupport, SupportModel, fit_power_law,
                              oring, support_parameters)
from .cases import RIG_BEARING

_TWO_PI = 2.0 * math.pi




def oring_table_rows(bearing: Bearing = RIG_BEARING) -> list[dict]:
    """The section 6.1 table (and the 6.3 Viton row) recomputed: K̄p, C̄p from k and c.

    Returns one dict per material with the printed and recomputed values and the
    loss factor η = cω/k at the tabulated frequency (inch-lbf-s inputs).

    Examples
    --------
    The recomputed K̄p and C̄p of the rig bearing against the values the thesis prints:

    >>> rows = oring_table_rows()
    >>> [(r["material"], round(r["kp"], 2), r["thesis_kp"], round(r["cp"], 1), r["thesis_cp"]) for r in rows[1:3]]
    [('nitrile 60', 3.06, 3.06, 72.5, 72.4), ('nitrile 75', 2.79, 2.8, 83.2, 83.3)]
    >>> rows[-1]["material"], round(rows[-1]["loss_factor"], 2)
    ('viton 60', 1.15)
    """
    rows = []
    for p in (*ORING_TABLE.values(), VITON_60):
        kp, cp = support_parameters(p.stiffness_lbf_in, p.damping_lbf_s_in, bearing)
        rows.append({"material": p.material, "frequency_hz": p.frequency_hz,
                     "stiffness_lbf_in": p.stiffness_lbf_in, "damping_lbf_s_in": p.damping_lbf_s_in,
                     "kp": kp, "cp": cp, "thesis_kp": p.thesis_kp, "thesis_cp": p.thesis_cp,
                     "loss_factor": p.loss_factor(), "c_over_k_s": p.damping_to_stiffness_s(),
                     "source": p.source})
    return rows


# =========================================================================== the apparatus

@dataclass(frozen=True)
class LeverApparatus:
    """The hinged-beam apparatus of section 5.1.2 (Fig. 5.1.1), inch-lbf-s units.

    A rigid beam pivots (on ball bearings) about a hinge.  At arm ``a`` from the
    hinge the O-ring acts as a spring k and viscous damper c; the loading weight
    (plus an allowance for the beam's and drive's moment of inertia) sits at arm
    ``mass_arm_in``; the vibration generator applies P₀ sin ωt at
    ``drive_arm_in``; the displacement is read at ``pickup_arm_in``.  For small
    rotations θ the beam is one degree of freedom; taking the O-ring deflection
    x = aθ as coordinate,

        :math:`M_{eq}` ẍ + c ẋ + k x = :math:`F_{eq}` sin ωt,
        :math:`M_{eq}` = (W/g)(:math:`l_m`/a)²,   :math:`F_{eq}` = P₀ :math:`l_d`/a,
        :math:`x_{pickup}` = x :math:`l_p`/a

    (Lagrange's equations with kinetic energy ½(W/g)(:math:`l_m` θ̇)² and virtual work
    P₀ :math:`l_d` δθ).

    Attributes
    ----------
    oring_arm_in : float
        a, hinge to O-ring, in.
    mass_arm_in : float
        Hinge to the loading mass, in.
    drive_arm_in : float
        Hinge to the line of the drive force, in.
    pickup_arm_in : float
        Hinge to the displacement reading, in.
    loading_weight_lbf : float
        The loading weight (10, 4 or 2 lbf for the nitrile tests), lbf.
    added_weight_lbf : float
        Weight at ``mass_arm_in`` equivalent to the moment of inertia of beam and
        drive (1.55 lb in section 5.1.3), lbf.
    force_lbf : float
        Amplitude P₀ of the drive force, held constant in a test, lbf.

    Examples
    --------
    The apparatus of the worked example, and the same beam with the 4 lbf loading weight:

    >>> a = THESIS_APPARATUS
    >>> a.weight_lbf, round(a.equivalent_mass(), 5), a.equivalent_force()
    (11.55, 0.05056, 0.915)
    >>> light = a.with_weight(4.0)
    >>> light.weight_lbf, round(light.equivalent_mass(), 5)
    (5.55, 0.02429)
    """

    oring_arm_in: float
    mass_arm_in: float
    drive_arm_in: float
    pickup_arm_in: float
    loading_weight_lbf: float
    added_weight_lbf: float
    force_lbf: float

    def __post_init__(self) -> None:
        for name in ("oring_arm_in", "mass_arm_in", "drive_arm_in", "pickup_arm_in",
                     "loading_weight_lbf", "force_lbf"):
            check_positive(name, getattr(self, name))
        check_non_negative("added_weight_lbf", self.added_weight_lbf, "lbf")

    @property
    def weight_lbf(self) -> float:
        """Total weight M at the mass arm (loading + inertia allowance), lbf (the thesis' M)."""
        return self.loading_weight_lbf + self.added_weight_lbf

    def equivalent_mass(self) -> float:
        """Mass at the O-ring :math:`M_{eq}` = (M/g)(:math:`l_m`/a)², lbf s²/in."""
        return units.mass_from_weight(self.weight_lbf) * (self.mass_arm_in / self.oring_arm_in) ** 2

    def equivalent_force(self) -> float:
        """Drive force referred to the O-ring :math:`F_{eq}` = P₀ :math:`l_d`/a, lbf."""
        return self.force_lbf * self.drive_arm_in / self.oring_arm_in

    def oring_displacement(self, pickup_amplitude_in):
        """O-ring deflection amplitude x = :math:`x_{pickup}` a/:math:`l_p` from the reading at the pickup, in."""
        return np.asarray(pickup_amplitude_in, dtype=float) * self.oring_arm_in / self.pickup_arm_in

    def pickup_displacement(self, oring_amplitude_in):
        """Reading at the pickup :math:`x_{pickup}` = x :math:`l_p`/a from the O-ring deflection, in."""
        return np.asarray(oring_amplitude_in, dtype=float) * self.pickup_arm_in / self.oring_arm_in

    def with_weight(self, loading_weight_lbf: float, force_lbf: float | None = None) -> "LeverApparatus":
        """The same beam with another loading weight (and optionally drive force)."""
        return replace(self, loading_weight_lbf=loading_weight_lbf,
                       force_lbf=self.force_lbf if force_lbf is None else force_lbf)


#: The third dimension printed in the worked example of section 5.1.3 ("c = 10.6 in").
#: It enters none of the three printed calculations; see :data:`THESIS_APPARATUS`.
APPARATUS_DIMENSION_C_IN = 10.6

#: The apparatus as reconstructed from the worked example of section 5.1.3 (60° nitrile):
#: a = 6.0 in, b = 1.8 in, M = 10 + 1.55 lb, P₀ = 0.915 lbf.  Both eq. 5.1.1 (6.8 lbf s/in)
#: and eq. 5.1.3 (12,800 lbf/in) use the factor 1.69 = ((a + b)/a)², which places the mass
#: at a + b = 7.8 in (any other combination of a, b, c misses one of the two numbers by
#: more than its rounding).  The energy calculation (eq. 5.1.2) applies P₀ and the
#: amplitude with no lever factor, i.e. as acting at the O-ring, so drive and pickup are
#: put at a.  The printed c = 10.6 in enters no calculation (it may be the drive-rod arm;
#: the notebook shows what that alternative implies).
THESIS_APPARATUS = LeverApparatus(
    oring_arm_in=6.0, mass_arm_in=6.0 + 1.8, drive_arm_in=6.0, pickup_arm_in=6.0,
    loading_weight_lbf=10.0, added_weight_lbf=1.55, force_lbf=0.915,
)


# =========================================================================== section 5.1.1

def damping_from_bandwidth(equivalent_mass: float, bandwidth_hz: float) -> float:
    """Equivalent viscous damping from the half-power bandwidth, c = M Δω (eq. 5.1.1).

    Parameters
    ----------
    equivalent_mass : float
        Mass at the O-ring :math:`M_{eq}`, lbf s²/in.
    bandwidth_hz : float
        Δf between the two frequencies where the amplitude is 1/√2 of its peak, c/s
        (Δω = 2π Δf).

    Returns
    -------
    float
        c, lbf s/in.  Exact for the half-power bandwidth of the *velocity* response of a
        viscous oscillator; for the displacement response it is correct to O(ζ²).

    Examples
    --------
    The worked example of section 5.1.3: a bandwidth of 21.5 c/s on the apparatus (thesis: 6.8 lbf s/in):

    >>> round(damping_from_bandwidth(THESIS_APPARATUS.equivalent_mass(), 21.5), 2)
    6.83
    """
    return check_positive("equivalent_mass", equivalent_mass, "lbf s²/in") * _TWO_PI * check_positive(
        "bandwidth_hz", bandwidth_hz, "c/s")


def damping_from_energy(equivalent_force: float, oring_amplitude_in: float, resonance_hz: float) -> float:
    """Equivalent viscous damping from the energy balance at resonance, c = P₀/(ω₀ x₀) (eq. 5.1.2).

    At resonance the work of the force per cycle, π P₀ x₀, is dissipated by the
    damper, π c ω₀ x₀².

    Parameters
    ----------
    equivalent_force : float
        Force amplitude at the O-ring, lbf.
    oring_amplitude_in : float
        Displacement amplitude (half the peak-to-peak) of the O-ring at resonance, in.
    resonance_hz : float
        f₀ (ω₀ = 2π f₀), c/s.

    Examples
    --------
    The worked example of section 5.1.3: 0.915 lbf, half the 8.1 × 10⁻⁴ in peak-to-peak reading, 80 c/s:

    >>> round(damping_from_energy(0.915, 8.1e-4 / 2, 80.0), 2)
    4.49
    """
    return check_positive("equivalent_force", equivalent_force, "lbf") / (
        _TWO_PI * check_positive("resonance_hz", resonance_hz, "c/s") * check_positive("oring_amplitude_in", oring_amplitude_in, "in"))


def stiffness_from_resonance(equivalent_mass: float, resonance_hz: float) -> float:
    """Stiffness from the natural frequency, k = M :math:`ω_n^2` (eq. 5.1.3); M in lbf s²/in, f in c/s, k in lbf/in.

    Examples
    --------
    The worked example of section 5.1.3, resonance at 80 c/s (thesis: 12,800 lbf/in):

    >>> round(stiffness_from_resonance(THESIS_APPARATUS.equivalent_mass(), 80.0), -2)
    12800.0
    """
    return check_positive("equivalent_mass", equivalent_mass, "lbf s²/in") * (_TWO_PI * check_positive(
        "resonance_hz", resonance_hz, "c/s")) ** 2


# =========================================================================== forced response

@dataclass(frozen=True)
class ForcedResponse:
    """Steady response to a constant-amplitude harmonic force (inch-lbf-s).

    Attributes
    ----------
    frequency_hz : ndarray
    amplitude_in : ndarray
        Displacement amplitude (half peak-to-peak), in.
    phase_rad : ndarray
        Lag of the displacement behind the force, rad, in [0, π].

    Examples
    --------
    The 60° nitrile ring of the worked example, swept from 60 to 100 c/s: the displacement peaks a little
    below the natural frequency (80.1 c/s), lagging the force by less than 90°:

    >>> import numpy as np
    >>> r = forced_response(np.arange(60.0, 101.0), 12800.0, 6.8, THESIS_APPARATUS.equivalent_mass(), 0.915)
    >>> i = np.argmax(r.amplitude_in)
    >>> float(r.frequency_hz[i]), round(float(r.amplitude_in[i]) * 1e4, 3), round(float(np.degrees(r.phase_rad[i])), 1)
    (79.0, 2.697, 84.2)
    """

    frequency_hz: np.ndarray = field(repr=False)
    amplitude_in: np.ndarray = field(repr=False)
    phase_rad: np.ndarray = field(repr=False)


def forced_response(frequency_hz, stiffness_lbf_in, damping_lbf_s_in, equivalent_mass: float,
                    force_lbf: float) -> ForcedResponse:
    """Response x = F/(k − Mω² + iωc) of the single-degree-of-freedom system at the O-ring.

    Parameters
    ----------
    frequency_hz : array_like
        Drive frequencies, c/s (> 0).
    stiffness_lbf_in, damping_lbf_s_in : float or array_like
        k (lbf/in) and c (lbf s/in), scalars or arrays broadcastable to ``frequency_hz``
        (frequency-dependent models).
    equivalent_mass : float
        M, lbf s²/in.
    force_lbf : float
        Force amplitude F, lbf.

    Examples
    --------
    Below, near and above the natural frequency of the worked example (amplitude in 10⁻⁴ in, lag in
    degrees):

    >>> import numpy as np
    >>> r = forced_response([50.0, 80.0, 120.0], 12800.0, 6.8, THESIS_APPARATUS.equivalent_mass(), 0.915)
    >>> np.round(r.amplitude_in * 1e4, 3), np.round(np.degrees(r.phase_rad), 1)
    (array([1.13 , 2.677, 0.546]), array([ 15.3,  89.6, 162.2]))
    """
    f = np.asarray(frequency_hz, dtype=float)
    if f.size == 0 or np.any(~np.isfinite(f)) or np.any(f <= 0):
        raise ValueError("frequency_hz must be finite and > 0 (c/s)")
    k = np.broadcast_to(np.asarray(stiffness_lbf_in, dtype=float), f.shape)
    c = np.broadcast_to(np.asarray(damping_lbf_s_in, dtype=float), f.shape)
    if np.any(~np.isfinite(k)) or np.any(k <= 0):
        raise ValueError("stiffness_lbf_in must be finite and > 0 (lbf/in)")
    if np.any(~np.isfinite(c)) or np.any(c < 0):
        raise ValueError("damping_lbf_s_in must be finite and >= 0 (lbf s/in)")
    m = check_positive("equivalent_mass", equivalent_mass, "lbf s²/in")
    F = check_positive("force_lbf", force_lbf, "lbf")
    w = _TWO_PI * f
    x = F / (k - m * w**2 + 1j * w * c)
    return ForcedResponse(f, np.abs(x), -np.angle(x))


def apparatus_response(frequency_hz, support: SupportModel,
                       apparatus: LeverApparatus = THESIS_APPARATUS) -> ForcedResponse:
    """Resonance curve of the apparatus: the amplitude read at the pickup and its phase lag.

    ``support`` gives k(f) and c(f) of the O-ring (lbf/in, lbf s/in); frequencies in c/s.

    Examples
    --------
    A viscous ring with the worked example's k and c on :data:`THESIS_APPARATUS` (amplitude at the
    pickup in 10⁻⁴ in, lag in degrees); at the natural frequency the lag is 90°:

    >>> import numpy as np
    >>> from gbcore.model.supports import ViscousSupport
    >>> ring = ViscousSupport(12800.0, 6.8)
    >>> fn = resonance_frequency(ring, THESIS_APPARATUS.equivalent_mass())
    >>> r = apparatus_response([70.0, fn, 90.0], ring)
    >>> np.round(r.amplitude_in * 1e4, 3), np.round(np.degrees(r.phase_rad), 1)
    (array([2.153, 2.674, 1.79 ]), array([ 44.7,  90. , 131.2]))
    """
    f = np.asarray(frequency_hz, dtype=float)
    r = forced_response(f, support.stiffness(f), support.damping(f), apparatus.equivalent_mass(),
                        apparatus.equivalent_force())
    return ForcedResponse(r.frequency_hz, apparatus.pickup_displacement(r.amplitude_in), r.phase_rad)


def resonance_frequency(support: SupportModel, equivalent_mass: float,
                        bracket_hz: tuple[float, float] = (0.1, 1.0e5)) -> float:
    """Undamped natural frequency :math:`f_n`: the root of k(f) = M (2π f)² (c/s).

    This is also the frequency of 90° phase lag.  Raises ValueError if k(f) − Mω²
    does not change sign in ``bracket_hz``.

    Examples
    --------
    >>> from gbcore.model.supports import ViscousSupport
    >>> m = THESIS_APPARATUS.equivalent_mass()
    >>> round(resonance_frequency(ViscousSupport(12800.0, 6.8), m), 2)
    80.08
    >>> resonance_frequency(ViscousSupport(12800.0, 6.8), m, bracket_hz=(100.0, 200.0))
    Traceback (most recent call last):
    ...
    ValueError: resonance_frequency: k(f) - M(2πf)² keeps one sign on (100.0, 200.0) c/s; no natural frequency there
    """
    m = check_positive("equivalent_mass", equivalent_mass, "lbf s²/in")

    def g(f: float) -> float:
        return float(support.stiffness(np.asarray(f))) - m * (_TWO_PI * f) ** 2

    from scipy.optimize import brentq

    lo, hi = bracket_hz
    if g(lo) * g(hi) > 0:
        raise ValueError(f"resonance_frequency: k(f) - M(2πf)² keeps one sign on {bracket_hz} c/s; "
                         "no natural frequency there")
    return brentq(g, lo, hi, xtol=1e-10, rtol=1e-12)


# =========================================================================== reduction of a curve

class ResonanceCurveError(ValueError):
    """A resonance curve that cannot honestly be reduced to k and c.

    ``reason`` is ``"too_few_points"`` or ``"no_clear_peak"``.

    Examples
    --------
    Three readings are not a resonance curve:

    >>> try:
    ...     reduce_resonance_curve([70.0, 80.0, 90.0], [2.2e-4, 2.7e-4, 1.8e-4])
    ... except ResonanceCurveError as exc:
    ...     print(exc.reason, "-", exc, "-", isinstance(exc, ValueError))
    too_few_points - a resonance curve needs at least 5 points; got 3 - True
    """

    def __init__(self, reason: str, message: str):
        super().__init__(message)
        self.reason = reason


#: the fewest points :func:`reduce_resonance_curve` accepts
MIN_CURVE_POINTS = 5


@dataclass(frozen=True)
class ResonanceReduction:
    """k and c of one O-ring from one resonance curve by the methods of section 5.1.1 (inch-lbf-s).

    Attributes
    ----------
    resonance_hz : float
        Frequency of peak amplitude f₀, c/s (taken as the natural frequency, as in the thesis).
    peak_amplitude_in : float
        Peak amplitude at the pickup (half peak-to-peak), in.
    lower_hz, upper_hz, bandwidth_hz : float
        Half-power frequencies (amplitude = peak/√2) and Δf, c/s.
    stiffness_lbf_in : float
        k = :math:`M_{eq}` ω₀² (eq. 5.1.3).
    damping_bandwidth_lbf_s_in : float
        c = :math:`M_{eq}` Δω (eq. 5.1.1).
    damping_energy_lbf_s_in : float
        c = :math:`F_{eq}`/(ω₀ x₀) (eq. 5.1.2), x₀ the O-ring amplitude at the peak.
    n_points : int

    Examples
    --------
    The reduction of the noise-free curve of a viscous ring (k = 12,800 lbf/in, c = 6.8 lbf s/in):

    >>> from gbcore.model.supports import ViscousSupport
    >>> r = reduce_model(ViscousSupport(12800.0, 6.8))
    >>> round(r.bandwidth_hz, 2), round(r.energy_to_bandwidth, 3), r.as_dict()["status"]
    (21.81, 0.99, 'reduced')
    """

    resonance_hz: float
    peak_amplitude_in: float
    lower_hz: float
    upper_hz: float
    bandwidth_hz: float
    stiffness_lbf_in: float
    damping_bandwidth_lbf_s_in: float
    damping_energy_lbf_s_in: float
    n_points: int

    @property
    def energy_to_bandwidth(self) -> float:
        """Ratio of the energy-method damping to the bandwidth-method damping."""
        return self.damping_energy_lbf_s_in / self.damping_bandwidth_lbf_s_in

    def as_dict(self) -> dict:
        return {"status": "reduced", "resonance_hz": self.resonance_hz,
                "peak_amplitude_in": self.peak_amplitude_in, "lower_hz": self.lower_hz,
                "upper_hz": self.upper_hz, "bandwidth_hz": self.bandwidth_hz,
                "stiffness_lbf_in": self.stiffness_lbf_in,
                "damping_bandwidth_lbf_s_in": self.damping_bandwidth_lbf_s_in,
                "damping_energy_lbf_s_in": self.damping_energy_lbf_s_in,
                "energy_to_bandwidth": self.energy_to_bandwidth, "n_points": self.n_points}


def _crossing(f1: float, a1: float, f2: float, a2: float, level: float) -> float:
    """Frequency where the straight line through (f1, a1), (f2, a2) reaches ``level``."""
    return f1 + (level - a1) * (f2 - f1) / (a2 - a1)


def reduce_resonance_curve(frequency_hz, amplitude, apparatus: LeverApparatus = THESIS_APPARATUS,
                           amplitude_kind: str = "peak", peak_fit: str = "parabola") -> ResonanceReduction:
    """Reduce a measured resonance curve to k and c by eqs 5.1.1-5.1.3.

    Parameters
    ----------
    frequency_hz : array_like
        Drive frequencies, c/s (any order; distinct, > 0).
    amplitude : array_like
        Displacement readings at the pickup, in (≥ 0).
    apparatus : LeverApparatus
        Geometry, weights and force of the test.
    amplitude_kind : {"peak", "peak_to_peak"}
        Whether ``amplitude`` is the single amplitude or the peak-to-peak reading of a
        Wayne-Kerr meter (section 4.4.1); only the energy method depends on it.
    peak_fit : {"parabola", "sample"}
        The peak is the largest reading (``"sample"``) or the vertex of the parabola
        through it and its two neighbours (``"parabola"``, default), as a smooth
        curve drawn through the points would give.

    Raises
    ------
    ResonanceCurveError
        With ``reason="too_few_points"`` for fewer than :data:`MIN_CURVE_POINTS` points;
        with ``reason="no_clear_peak"`` when the largest reading is at either end of the
        range or the response does not fall to 1/√2 of its peak on both sides (as the
        thesis found for Viton: the response "continues to increase down to 15 c/s").
    ValueError
        For malformed input.

    Examples
    --------
    A curve of 21 readings from 60 to 100 c/s of a viscous ring (k = 12,800 lbf/in, c = 6.8 lbf s/in) on
    the apparatus, reduced again:

    >>> import numpy as np
    >>> from gbcore.model.supports import ViscousSupport
    >>> f = np.linspace(60.0, 100.0, 21)
    >>> amplitude = apparatus_response(f, ViscousSupport(12800.0, 6.8)).amplitude_in
    >>> r = reduce_resonance_curve(f, amplitude)
    >>> round(r.resonance_hz, 1), round(r.stiffness_lbf_in, -1), round(r.damping_bandwidth_lbf_s_in, 2)
    (78.6, 12330.0, 6.95)

    Cut off above the peak, the curve no longer falls to 1/√2 of it on both sides:

    >>> reduce_resonance_curve(f[:12], amplitude[:12])
    Traceback (most recent call last):
    ...
    gbcore.thesis.oring_tests.ResonanceCurveError: no clear peak: the response does not fall to 1/√2 of its peak above the maximum at 78.61 c/s
    """
    if amplitude_kind not in ("peak", "peak_to_peak"):
        raise ValueError(f"amplitude_kind must be 'peak' or 'peak_to_peak'; got {amplitude_kind!r}")
    if peak_fit not in ("parabola", "sample"):
        raise ValueError(f"peak_fit must be 'parabola' or 'sample'; got {peak_fit!r}")
    f = np.asarray(frequency_hz, dtype=float).ravel()
    a = np.asarray(amplitude, dtype=float).ravel()
    if f.shape != a.shape:
        raise ValueError(f"frequency_hz and amplitude must have the same length; got {f.size} and {a.size}")
    if np.any(~np.isfinite(f)) or np.any(f <= 0):
        raise ValueError("frequency_hz must be finite and > 0 (c/s)")
    if np.any(~np.isfinite(a)) or np.any(a < 0):
        raise ValueError("amplitude must be finite and >= 0 (in)")
    n = f.size
    if n < MIN_CURVE_POINTS:
        raise ResonanceCurveError("too_few_points", f"a resonance curve needs at least {MIN_CURVE_POINTS} "
                                  f"points; got {n}")
    order = np.argsort(f)
    f, a = f[order], a[order]
    if np.any(np.diff(f) <= 0):
        raise ValueError("frequency_hz must not repeat a frequency")
    if amplitude_kind == "peak_to_peak":
        a = a / 2.0
    i = int(np.argmax(a))
    if i == 0 or i == n - 1:
        end = "lowest" if i == 0 else "highest"
        raise ResonanceCurveError("no_clear_peak", f"no clear peak: the largest amplitude is at the {end} "
                                  f"frequency measured ({f[i]:g} c/s)")
    f0, a0 = f[i], a[i]
    if peak_fit == "parabola":
        coef = np.polyfit(f[i - 1:i + 2] - f[i], a[i - 1:i + 2], 2)
        if coef[0] < 0:
            df = -coef[1] / (2.0 * coef[0])
            df = min(max(df, f[i - 1] - f[i]), f[i + 1] - f[i])
            f0, a0 = f[i] + df, max(float(np.polyval(coef, df)), a[i])
    level = a0 / math.sqrt(2.0)
    below_lo = np.nonzero(a[:i] < level)[0]
    below_hi = np.nonzero(a[i + 1:] < level)[0]
    if below_lo.size == 0 or below_hi.size == 0:
        side = "below" if below_lo.size == 0 else "above"
        raise ResonanceCurveError("no_clear_peak", f"no clear peak: the response does not fall to 1/√2 of "
                                  f"its peak {side} the maximum at {f0:.4g} c/s")
    j = int(below_lo[-1])
    lower = _crossing(f[j], a[j], f[j + 1], a[j + 1], level)
    m = int(i + 1 + below_hi[0])
    upper = _crossing(f[m - 1], a[m - 1], f[m], a[m], level)
    bw = upper - lower
    meq = apparatus.equivalent_mass()
    return ResonanceReduction(
        resonance_hz=float(f0), peak_amplitude_in=float(a0), lower_hz=float(lower), upper_hz=float(upper),
        bandwidth_hz=float(bw), stiffness_lbf_in=stiffness_from_resonance(meq, f0),
        damping_bandwidth_lbf_s_in=damping_from_bandwidth(meq, bw),
        damping_energy_lbf_s_in=damping_from_energy(apparatus.equivalent_force(),
                                                    float(apparatus.oring_displacement(a0)), f0),
        n_points=int(n))


# =========================================================================== the worked example

@dataclass(frozen=True)
class WorkedExample:
    """The readings of the worked example of section 5.1.3 (60° nitrile), inch-lbf-s.

    Attributes
    ----------
    apparatus : LeverApparatus
    bandwidth_hz : float
        Half-power bandwidth read from the curve, 21.5 c/s.
    resonance_hz : float
        Peak (taken as natural) frequency, 80 c/s.
    amplitude_peak_to_peak_in : float
        Peak reading 8.1 × 10⁻⁴ in; a Wayne-Kerr meter reads peak-to-peak (section
        4.4.1), and the printed arithmetic of eq. 5.1.2, 2 × 0.915 × 10⁴/(8.1 × 2π × 80),
        halves it.

    Examples
    --------
    The three printed results of section 5.1.3 (6.8 and 4.25 lbf s/in, 12,800 lbf/in):

    >>> w = WorkedExample()
    >>> round(w.damping_bandwidth(), 2), round(w.damping_energy(), 2), round(w.stiffness(), -2)
    (6.83, 4.49, 12800.0)
    """

    apparatus: LeverApparatus = THESIS_APPARATUS
    bandwidth_hz: float = 21.5
    resonance_hz: float = 80.0
    amplitude_peak_to_peak_in: float = 8.1e-4

    def damping_bandwidth(self) -> float:
        """c by eq. 5.1.1, lbf s/in (thesis: 6.8)."""
        return damping_from_bandwidth(self.apparatus.equivalent_mass(), self.bandwidth_hz)

    def damping_energy(self) -> float:
        """c by eq. 5.1.2, lbf s/in (thesis prints 4.25; its printed arithmetic gives 4.49)."""
        x = float(self.apparatus.oring_displacement(self.amplitude_peak_to_peak_in / 2.0))
        return damping_from_energy(self.apparatus.equivalent_force(), x, self.resonance_hz)

    def stiffness(self) -> float:
        """k by eq. 5.1.3, lbf/in (thesis: 12,800)."""
        return stiffness_from_resonance(self.apparatus.equivalent_mass(), self.resonance_hz)


#: The worked example of section 5.1.3.
WORKED_EXAMPLE = WorkedExample()


# =========================================================================== Fig. 5.1.3 data

@dataclass(frozen=True)
class TrendPoint:
    """One (frequency, k, c) point of one O-ring that the thesis prints (inch-lbf-s).

    Examples
    --------
    >>> p = TrendPoint("nitrile 60", 80.0, 12800.0, 6.8, "section 5.1.3 worked example")
    >>> p.material, f"{p.damping_lbf_s_in / p.stiffness_lbf_in:.2e}"     # c/k, s
    ('nitrile 60', '5.31e-04')
    """

    material: str
    frequency_hz: float
    stiffness_lbf_in: float | None
    damping_lbf_s_in: float | None
    source: str


def fig513_points() -> list[TrendPoint]:
    """The points of Fig. 5.1.3 that the text gives: the worked example (80 c/s), the table
    of section 6.1 (128-167 c/s) and the Viton damping of section 6.3 (250 c/s; its
    stiffness was not measured there and is left out).

    Examples
    --------
    >>> pts = fig513_points()
    >>> len(pts), [(p.material, p.frequency_hz) for p in pts[:2]]
    (6, [('nitrile 60', 80.0), ('silicon 75', 128.0)])
    >>> pts[-1].material, pts[-1].stiffness_lbf_in, pts[-1].damping_lbf_s_in
    ('viton 60', None, 11.6)
    """
    pts = [TrendPoint("nitrile 60", 80.0, 12800.0, 6.8, "section 5.1.3 worked example")]
    pts += [TrendPoint(p.material, p.frequency_hz, p.stiffness_lbf_in, p.damping_lbf_s_in, p.source)
            for p in ORING_TABLE.values()]
    pts.append(TrendPoint("viton 60", VITON_60.frequency_hz, None, VITON_60.damping_lbf_s_in,
                          "section 6.3 (damping only)"))
    return pts


def frequency_laws(material: str = "nitrile 60") -> tuple[PowerLaw, PowerLaw, int]:
    """Power laws k(f), c(f) through the thesis' points for one material; returns (k law, c law, dof).

    Only 60° nitrile has two frequencies (80 and 158 c/s), so only it can be fitted;
    with two parameters and two points the residual dof is zero.  The reference
    frequency is the geometric mean of the points.

    Examples
    --------
    60° nitrile's stiffness rises and its damping falls with frequency between 80 and 158 c/s:

    >>> k, c, dof = frequency_laws("nitrile 60")
    >>> round(k.exponent, 3), round(c.exponent, 3), round(k.reference_hz, 1), dof
    (0.443, -0.339, 112.4, 0)
    >>> frequency_laws("viton 60")
    Traceback (most recent call last):
    ...
    ValueError: material 'viton 60' has 0 (f, k, c) point(s) in the thesis; a frequency law needs >= 2 (only 'nitrile 60' has two)
    """
    pts = [p for p in fig513_points() if p.material == material and p.stiffness_lbf_in is not None]
    if len(pts) < 2:
        raise ValueError(f"material {material!r} has {len(pts)} (f, k, c) point(s) in the thesis; "
                         "a frequency law needs >= 2 (only 'nitrile 60' has two)")
    f = [p.frequency_hz for p in pts]
    klaw, dof = fit_power_law(f, [p.stiffness_lbf_in for p in pts])
    claw, _ = fit_power_law(f, [p.damping_lbf_s_in for p in pts], reference_hz=klaw.reference_hz)
    return klaw, claw, dof


def support_at(material: str) -> PowerLawSupport:
    """A frequency-dependent model of a tabulated O-ring (inch-lbf-s).

    k and c pass through the material's tabulated point with the frequency exponents
    of 60° nitrile (:func:`frequency_laws`), the only material whose trend the thesis
    gives numbers for; for the other materials the exponents are an assumption.

    Examples
    --------
    75° nitrile through its tabulated point (155 c/s), and at 250 c/s:

    >>> import numpy as np
    >>> ring = support_at("nitrile 75")
    >>> np.round(ring.stiffness([155.0, 250.0])), np.round(ring.damping([155.0, 250.0]), 2)
    (array([15800., 19523.]), array([6.2 , 5.27]))
    """
    p = oring(material)
    klaw, claw, _ = frequency_laws()
    return PowerLawSupport(PowerLaw(p.frequency_hz, p.stiffness_lbf_in, klaw.exponent),
                           PowerLaw(p.frequency_hz, p.damping_lbf_s_in, claw.exponent))


# =========================================================================== measurement-error study

@dataclass(frozen=True)
class ReductionStudy:
    """Outcome of :func:`reduction_error_study` (inch-lbf-s).

    Attributes
    ----------
    true_resonance_hz, true_stiffness_lbf_in, true_damping_lbf_s_in : float
        The model's natural frequency and its k and c there.
    damping_bandwidth, damping_energy, stiffness : ndarray
        Reductions of each synthetic curve that could be reduced.
    n_curves, n_failed : int
        Curves synthesised, and curves reported as not reducible.

    Examples
    --------
    A small study of a viscous ring (k = 12,800 lbf/in, c = 6.8 lbf s/in):

    >>> from gbcore.model.supports import ViscousSupport
    >>> st = reduction_error_study(ViscousSupport(12800.0, 6.8), n_curves=20, n_points=11, seed=0)
    >>> round(st.true_resonance_hz, 2), st.true_damping_lbf_s_in, st.damping_bandwidth.shape, st.n_failed
    (80.08, 6.8, (20,), 0)
    >>> round(st.summary()["energy_cv"], 3)
    0.042
    """

    true_resonance_hz: float
    true_stiffness_lbf_in: float
    true_damping_lbf_s_in: float
    damping_bandwidth: np.ndarray = field(repr=False)
    damping_energy: np.ndarray = field(repr=False)
    stiffness: np.ndarray = field(repr=False)
    n_curves: int = 0
    n_failed: int = 0

    def summary(self) -> dict:
        """Means and scatter of the two damping estimates relative to the true c."""
        cb = self.damping_bandwidth / self.true_damping_lbf_s_in
        ce = self.damping_energy / self.true_damping_lbf_s_in
        ratio = self.damping_energy / self.damping_bandwidth
        return {"bandwidth_mean": float(cb.mean()), "bandwidth_cv": float(cb.std(ddof=1) / cb.mean()),
                "energy_mean": float(ce.mean()), "energy_cv": float(ce.std(ddof=1) / ce.mean()),
                "ratio_mean": float(ratio.mean()), "fraction_energy_below": float(np.mean(ratio < 1.0)),
                "stiffness_mean": float((self.stiffness / self.true_stiffness_lbf_in).mean()),
                "n_reduced": int(cb.size), "n_failed": self.n_failed}


def reduction_error_study(support: SupportModel, apparatus: LeverApparatus = THESIS_APPARATUS, *,
                          n_curves: int = 400, n_points: int = 15, span: float = 0.4,
                          amplitude_error: float = 0.03, frequency_error_hz: float = 0.0,
                          force_error: float = 0.0, amplitude_bias: float = 0.0,
                          peak_fit: str = "parabola", seed: int = 0) -> ReductionStudy:
    """Synthesise noisy resonance curves and reduce each by eqs 5.1.1-5.1.3.

    Each curve samples the apparatus response at ``n_points`` equally spaced
    frequencies over :math:`f_n` (1 ± span), :math:`f_n` the natural frequency of the model on the
    apparatus.  Readings are corrupted as an experimenter's would be:

    * each amplitude reading by an independent relative error N(0, ``amplitude_error``)
      (meter reading), plus a common calibration error ``amplitude_bias`` (relative);
    * each frequency reading by N(0, ``frequency_error_hz``) c/s;
    * the force actually applied differs from the nominal P₀ by a per-curve relative
      error N(0, ``force_error``) (holding a constant force on an oscilloscope).

    Only the energy method (eq. 5.1.2) uses the absolute force and amplitude.
    Curves that cannot be reduced (no clear peak) are counted in ``n_failed``.
    Units: inch-lbf-s; the random stream is ``numpy.random.default_rng(seed)``.

    Examples
    --------
    Twenty curves of a viscous ring with 3 % reading error, then with the meter also reading 10 % high:
    only the energy method sees the calibration error:

    >>> from gbcore.model.supports import ViscousSupport
    >>> ring = ViscousSupport(12800.0, 6.8)
    >>> s = reduction_error_study(ring, n_curves=20, n_points=11, seed=0).summary()
    >>> round(s["bandwidth_mean"], 2), round(s["energy_mean"], 2), s["n_reduced"]
    (1.05, 1.02, 20)
    >>> s = reduction_error_study(ring, n_curves=20, n_points=11, seed=0, amplitude_bias=0.1).summary()
    >>> round(s["bandwidth_mean"], 2), round(s["energy_mean"], 2)
    (1.05, 0.92)
    """
    if isinstance(n_curves, bool) or int(n_curves) != n_curves or n_curves < 2:
        raise ValueError(f"n_curves must be a whole number >= 2; got {n_curves!r}")
    if isinstance(n_points, bool) or int(n_points) != n_points or n_points < MIN_CURVE_POINTS:
        raise ValueError(f"n_points must be a whole number >= {MIN_CURVE_POINTS}; got {n_points!r}")
    if not 0.0 < span < 1.0:
        raise ValueError(f"span must be in (0, 1); got {span!r}")
    for name, v in (("amplitude_error", amplitude_error), ("frequency_error_hz", frequency_error_hz),
                    ("force_error", force_error)):
        check_non_negative(name, v)
    if not (math.isfinite(amplitude_bias) and amplitude_bias > -1.0):
        raise ValueError(f"amplitude_bias must be > -1; got {amplitude_bias!r}")
    rng = np.random.default_rng(seed)
    fn = resonance_frequency(support, apparatus.equivalent_mass())
    f_true = fn * np.linspace(1.0 - span, 1.0 + span, int(n_points))
    base = apparatus_response(f_true, support, apparatus).amplitude_in
    cb, ce, kk = [], [], []
    failed = 0
    for _ in range(int(n_curves)):
        force_scale = 1.0 + force_error * rng.standard_normal()
        amp = base * force_scale * (1.0 + amplitude_bias) * (1.0 + amplitude_error * rng.standard_normal(base.size))
        f_read = f_true + frequency_error_hz * rng.standard_normal(f_true.size)
        try:
            r = reduce_resonance_curve(f_read, np.abs(amp), apparatus, peak_fit=peak_fit)
        except ValueError:  # ResonanceCurveError, or frequency readings out of order and repeated
            failed += 1
            continue
        cb.append(r.damping_bandwidth_lbf_s_in)
        ce.append(r.damping_energy_lbf_s_in)
        kk.append(r.stiffness_lbf_in)
    if len(cb) < 2:
        raise ValueError(f"reduction_error_study: only {len(cb)} of {n_curves} curves could be reduced")
    return ReductionStudy(fn, float(support.stiffness(np.asarray(fn))), float(support.damping(np.asarray(fn))),
                          np.array(cb), np.array(ce), np.array(kk), int(n_curves), failed)


def reduce_model(support: SupportModel, apparatus: LeverApparatus = THESIS_APPARATUS,
                 n_points: int = 801, span: float = 0.6) -> ResonanceReduction:
    """Reduce the noise-free resonance curve of a support model (inch-lbf-s).

    The curve is sampled at ``n_points`` frequencies over :math:`f_n` (1 ± span), :math:`f_n` from
    :func:`resonance_frequency`; comparing the result with ``support.damping(f_n)``
    and ``support.stiffness(f_n)`` shows the intrinsic bias of eqs 5.1.1-5.1.3 for
    that model.  Raises :class:`ResonanceCurveError` if the curve has no clear peak.

    Examples
    --------
    A viscous ring of c = 6.8 lbf s/in: both damping methods come within 2 %, the stiffness (read at the
    displacement peak, below :math:`f_n`) about 4 % low:

    >>> from gbcore.model.supports import HystereticSupport, ViscousSupport
    >>> r = reduce_model(ViscousSupport(12800.0, 6.8))
    >>> round(r.damping_bandwidth_lbf_s_in, 2), round(r.damping_energy_lbf_s_in, 2), round(r.stiffness_lbf_in, -1)
    (6.93, 6.86, 12340.0)

    A hysteretic ring (η = 0.5, equivalent c = 12.72 lbf s/in at :math:`f_n` = 80.1 c/s): the energy method gives
    it back, the bandwidth method reads 3.5 % high:

    >>> r = reduce_model(HystereticSupport(12800.0, 0.5))
    >>> round(r.damping_energy_lbf_s_in, 2), round(r.damping_bandwidth_lbf_s_in, 2)
    (12.72, 13.17)
    """
    if not 0.0 < span < 1.0:
        raise ValueError(f"span must be in (0, 1); got {span!r}")
    fn = resonance_frequency(support, apparatus.equivalent_mass())
    f = fn * np.linspace(1.0 - span, 1.0 + span, int(n_points))
    return reduce_resonance_curve(f, apparatus_response(f, support, apparatus).amplitude_in, apparatus)
