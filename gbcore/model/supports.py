"""Bearing supports: rubber O-ring properties and frequency-dependent support models (inch-lbf-s units).

* the O-ring properties the thesis measured (:class:`ORingProperties`): the table
  of section 6.1 (:data:`ORING_TABLE`) and the 60° Viton values of section 6.3
  (:data:`VITON_60`), looked up by :func:`oring`; each gives the dimensionless
  support K̄p, C̄p of a bearing through :mod:`gbcore.model.units`;
* support models as functions of frequency (:class:`ViscousSupport`,
  :class:`HystereticSupport`, :class:`PowerLawSupport`) and the frequency law
  :class:`PowerLaw` (:func:`fit_power_law`).

The table lists, for each O-ring material, the synchronous whirl frequency at
which its dynamic properties were read off Fig. 5.1.3, and the stiffness and
damping of **one** O-ring; each rig bearing sits in **two** O-rings, so the
support of one bearing has twice these values.

Examples
--------
>>> from gbcore.model.supports import oring
>>> p = oring("viton 60")
>>> p.material, p.stiffness_lbf_in, p.damping_lbf_s_in
('viton 60', 15800.0, 11.6)
"""
from __future__ import annotations

import math
from dataclasses import dataclass
from typing import TYPE_CHECKING, Protocol

import numpy as np

from ..theory.checks import check_non_negative, check_positive
from . import units

if TYPE_CHECKING:
    from .bearing import Bearing

#: O-rings per bearing in the thesis' rig (chapter 4): the support is two in parallel.
ORINGS_PER_BEARING = 2

_TWO_PI = 2.0 * math.pi



# =========================================================================== the table

@dataclass(frozen=True)
class ORingProperties:
    """Dynamic properties of one O-ring at one frequency (inch-lbf-s units).

    Attributes
    ----------
    material : str
        Material and Shore hardness, e.g. ``"nitrile 60"``.
    frequency_hz : float
        Frequency (c/s) at which the properties hold.
    stiffness_lbf_in : float
        Radial stiffness of one O-ring, lbf/in.
    damping_lbf_s_in : float or None
        Equivalent viscous damping of one O-ring, lbf s/in.
    thesis_kp, thesis_cp : float or None
        The dimensionless support values the thesis prints for this material.
    source : str
        Where the thesis states the values.

    Examples
    --------
    The 75° Nitrile ring of the section 6.1 table, and the support of one rig bearing (two rings):

    >>> from gbcore.thesis.cases import RIG_BEARING
    >>> p = oring("nitrile 75")
    >>> p.frequency_hz, p.stiffness_lbf_in, p.damping_lbf_s_in
    (155.0, 15800.0, 6.2)
    >>> round(p.support_stiffness(RIG_BEARING), 3), p.thesis_kp, round(p.support_damping(RIG_BEARING), 1), p.thesis_cp
    (2.795, 2.8, 83.2, 83.3)
    >>> round(p.loss_factor(), 3), f"{p.damping_to_stiffness_s():.2e}"
    (0.382, '3.92e-04')
    """

    material: str
    frequency_hz: float
    stiffness_lbf_in: float
    damping_lbf_s_in: float
    thesis_kp: float | None = None
    thesis_cp: float | None = None
    source: str = ""

    def support_stiffness(self, bearing: "Bearing",
                          n_rings: int = ORINGS_PER_BEARING) -> float:
        """Dimensionless support stiffness K̄p of ``n_rings`` O-rings in parallel."""
        return bearing.support_stiffness_parameter(units.si_from_lbf_per_in(n_rings * self.stiffness_lbf_in))

    def support_damping(self, bearing: "Bearing",
                        n_rings: int = ORINGS_PER_BEARING) -> float:
        """Dimensionless support damping C̄p of ``n_rings`` O-rings in parallel."""
        return bearing.support_damping_parameter(units.si_from_lbf_s_per_in(n_rings * self.damping_lbf_s_in))

    def loss_factor(self) -> float:
        """Loss factor η = c ω / k of the equivalent viscous O-ring at ``frequency_hz``."""
        return loss_factor(self.stiffness_lbf_in, self.damping_lbf_s_in, self.frequency_hz)

    def damping_to_stiffness_s(self) -> float:
        """Ratio c/k in seconds (the quantity section 4.1 compares with 0.9 × 10⁻⁴ to 5.6 × 10⁻⁴ s)."""
        return self.damping_lbf_s_in / self.stiffness_lbf_in


#: The O-ring table of section 6.1 (properties at the synchronous whirl frequency, 65 psig).
ORING_TABLE: dict[str, ORingProperties] = {
    p.material: p for p in (
        ORingProperties("silicon 75", 128.0, 5400.0, 0.83, 0.95, 11.1, "thesis section 6.1 table"),
        ORingProperties("nitrile 60", 158.0, 17300.0, 5.40, 3.06, 72.4, "thesis section 6.1 table"),
        ORingProperties("nitrile 75", 155.0, 15800.0, 6.20, 2.80, 83.3, "thesis section 6.1 table"),
        ORingProperties("nitrile 90", 167.0, 29000.0, 6.40, 5.13, 86.0, "thesis section 6.1 table"),
    )
}

#: 60° Viton, section 6.3: stiffness "clearly comparable with that of the 75° Nitrile"
#: (so 15,800 lbf/in, K̄p = 2.80), damping 11.6 lbf s/in at 250 c/s, C̄p = 156.
VITON_60 = ORingProperties("viton 60", 250.0, 15800.0, 11.6, 2.80, 156.0, "thesis section 6.3")


def oring(material: str) -> ORingProperties:
    """Look up a material of the section 6.1 table, or ``"viton 60"`` (section 6.3).

    Case, spaces and a degree sign do not matter.

    Examples
    --------
    >>> p = oring("Nitrile 90°")
    >>> p.material, p.stiffness_lbf_in, p.frequency_hz
    ('nitrile 90', 29000.0, 167.0)
    >>> oring("butyl 70")
    Traceback (most recent call last):
    ...
    ValueError: material must be one of ['nitrile 60', 'nitrile 75', 'nitrile 90', 'silicon 75', 'viton 60']; got 'butyl 70'
    """
    key = " ".join(material.lower().replace("°", " ").split())
    table = dict(ORING_TABLE)
    table[VITON_60.material] = VITON_60
    if key not in table:
        raise ValueError(f"material must be one of {sorted(table)}; got {material!r}")
    return table[key]


def support_parameters(stiffness_lbf_in: float, damping_lbf_s_in: float,
                       bearing: "Bearing",
                       n_rings: int = ORINGS_PER_BEARING) -> tuple[float, float]:
    """Dimensionless support (K̄p, C̄p) of ``n_rings`` identical O-rings in parallel.

    K̄p = n k C/(:math:`p_a` L D) and C̄p = 2 n c C³/(μ R² L D) (section 4.1), formed by
    :func:`gbcore.model.units.support_stiffness_parameter` and
    :func:`gbcore.model.units.support_damping_parameter` with the bearing's data
    (the rig's is :data:`gbcore.thesis.cases.RIG_BEARING`).

    Parameters
    ----------
    stiffness_lbf_in, damping_lbf_s_in : float
        Stiffness (lbf/in) and equivalent viscous damping (lbf s/in) of **one** O-ring.
    bearing : gbcore.model.bearing.Bearing
    n_rings : int
        O-rings per bearing (2 in the rig).

    Examples
    --------
    One 75° Nitrile ring's measured values on the rig bearing, two rings (the rig) and one:

    >>> from gbcore.thesis.cases import RIG_BEARING
    >>> [round(x, 3) for x in support_parameters(15800.0, 6.2, RIG_BEARING)]
    [2.795, 83.184]
    >>> [round(x, 3) for x in support_parameters(15800.0, 6.2, RIG_BEARING, n_rings=1)]
    [1.397, 41.592]
    """
    if isinstance(n_rings, bool) or int(n_rings) != n_rings or n_rings < 1:
        raise ValueError(f"n_rings must be a whole number >= 1; got {n_rings!r}")
    k = check_non_negative("stiffness_lbf_in", stiffness_lbf_in, "lbf/in")
    c = check_non_negative("damping_lbf_s_in", damping_lbf_s_in, "lbf s/in")
    return (bearing.support_stiffness_parameter(units.si_from_lbf_per_in(n_rings * k)),
            bearing.support_damping_parameter(units.si_from_lbf_s_per_in(n_rings * c)))


def loss_factor(stiffness_lbf_in: float, damping_lbf_s_in: float, frequency_hz: float) -> float:
    """Loss factor η = c ω / k of an equivalent viscous element at frequency f (inch-lbf-s).

    At the resonance of a mass on that element the damping is η/2 of critical.

    Examples
    --------
    One 60° Viton ring at 250 c/s (section 6.3): its damping ratio at resonance is about 0.58:

    >>> eta = loss_factor(15800.0, 11.6, 250.0)
    >>> round(eta, 3), round(eta / 2, 3)
    (1.153, 0.577)
    """
    return check_non_negative("damping_lbf_s_in", damping_lbf_s_in, "lbf s/in") * _TWO_PI * check_positive(
        "frequency_hz", frequency_hz, "c/s") / check_positive("stiffness_lbf_in", stiffness_lbf_in, "lbf/in")


def springpot_exponent(loss_factor_value: float) -> float:
    """Log-slope d ln k'/d ln ω that linear viscoelasticity links to a loss factor η.

    For a fractional (springpot) element k*(ω) ∝ (iω)^n the loss factor is
    tan(nπ/2) at every frequency, so n = (2/π) arctan η.  More generally the
    Kramers-Kronig relations tie a slowly varying loss factor to a storage-stiffness
    slope of about (2/π) η; a measured stiffness that rises much faster than this
    is not explained by the measured loss alone.

    Examples
    --------
    The 75° Nitrile ring's loss factor, 0.382 at 155 c/s, allows a stiffness rising about as :math:`f^{0.23}`:

    >>> round(springpot_exponent(0.382), 3)
    0.232
    >>> springpot_exponent(0.0)          # no loss, no dispersion
    0.0
    """
    eta = check_non_negative("loss_factor", loss_factor_value)
    return 2.0 / math.pi * math.atan(eta)


# =========================================================================== support models

class SupportModel(Protocol):
    """An O-ring model: stiffness and equivalent viscous damping as functions of frequency.

    Any object with ``stiffness(frequency_hz)`` (lbf/in) and ``damping(frequency_hz)`` (lbf s/in) will do.

    Examples
    --------
    A viscous and a hysteretic ring alike at 250 c/s part company at half that frequency:

    >>> models = [ViscousSupport(15800.0, 11.6), HystereticSupport(15800.0, 1.153)]
    >>> def eta(m: SupportModel, f):
    ...     return round(loss_factor(float(m.stiffness(f)), float(m.damping(f)), f), 3)
    >>> [eta(m, 250.0) for m in models], [eta(m, 125.0) for m in models]
    ([1.153, 1.153], [0.577, 1.153])
    """

    def stiffness(self, frequency_hz): ...

    def damping(self, frequency_hz): ...


@dataclass(frozen=True)
class PowerLaw:
    """A power law y(f) = ``value`` × (f/``reference_hz``) to the power ``exponent`` (units of ``value``; f in c/s).

    Examples
    --------
    A stiffness of 15,000 lbf/in at 200 c/s, rising as :math:`f^{0.3}`:

    >>> import numpy as np
    >>> law = PowerLaw(200.0, 15000.0, 0.3)
    >>> np.round(law([100.0, 200.0, 400.0]), 1)
    array([12183.8, 15000. , 18467.2])
    """

    reference_hz: float
    value: float
    exponent: float

    def __post_init__(self) -> None:
        check_positive("reference_hz", self.reference_hz, "c/s")
        check_positive("value", self.value)
        if not math.isfinite(self.exponent):
            raise ValueError(f"exponent must be finite; got {self.exponent!r}")

    def __call__(self, frequency_hz):
        f = np.asarray(frequency_hz, dtype=float)
        return self.value * (f / self.reference_hz) ** self.exponent


@dataclass(frozen=True)
class ViscousSupport:
    """Linear spring k (lbf/in) and viscous damper c (lbf s/in), independent of frequency.

    Examples
    --------
    >>> s = ViscousSupport(15800.0, 11.6)       # one 60° Viton ring (section 6.3)
    >>> s.stiffness([100.0, 250.0]), s.damping([100.0, 250.0])
    (array([15800., 15800.]), array([11.6, 11.6]))
    """

    stiffness_lbf_in: float
    damping_lbf_s_in: float

    def __post_init__(self) -> None:
        check_positive("stiffness_lbf_in", self.stiffness_lbf_in, "lbf/in")
        check_non_negative("damping_lbf_s_in", self.damping_lbf_s_in, "lbf s/in")

    def stiffness(self, frequency_hz):
        return np.full(np.shape(frequency_hz), self.stiffness_lbf_in)

    def damping(self, frequency_hz):
        return np.full(np.shape(frequency_hz), self.damping_lbf_s_in)


@dataclass(frozen=True)
class HystereticSupport:
    """Hysteretic (structural) damping: complex stiffness k(1 + iη), inch-lbf-s.

    The equivalent viscous damping is c(f) = η k/ω, falling as 1/f.

    Examples
    --------
    >>> import numpy as np
    >>> s = HystereticSupport(15800.0, 0.5)
    >>> s.stiffness([100.0, 250.0]), np.round(s.damping([100.0, 250.0]), 3)
    (array([15800., 15800.]), array([12.573,  5.029]))
    """

    stiffness_lbf_in: float
    loss_factor: float

    def __post_init__(self) -> None:
        check_positive("stiffness_lbf_in", self.stiffness_lbf_in, "lbf/in")
        check_non_negative("loss_factor", self.loss_factor)

    def stiffness(self, frequency_hz):
        return np.full(np.shape(frequency_hz), self.stiffness_lbf_in)

    def damping(self, frequency_hz):
        f = np.asarray(frequency_hz, dtype=float)
        return self.loss_factor * self.stiffness_lbf_in / (_TWO_PI * f)


@dataclass(frozen=True)
class PowerLawSupport:
    """Frequency-dependent O-ring: k(f) and c(f) each a :class:`PowerLaw` (lbf/in, lbf s/in).

    Examples
    --------
    Stiffness rising as :math:`f^{0.3}` and damping falling as :math:`f^{-0.5}` about 200 c/s:

    >>> import numpy as np
    >>> s = PowerLawSupport(PowerLaw(200.0, 15000.0, 0.3), PowerLaw(200.0, 10.0, -0.5))
    >>> np.round(s.stiffness([100.0, 400.0]), 1), np.round(s.damping([100.0, 400.0]), 3)
    (array([12183.8, 18467.2]), array([14.142,  7.071]))
    """

    stiffness_law: PowerLaw
    damping_law: PowerLaw

    def stiffness(self, frequency_hz):
        return self.stiffness_law(frequency_hz)

    def damping(self, frequency_hz):
        return self.damping_law(frequency_hz)


def fit_power_law(frequency_hz, values, reference_hz: float | None = None) -> tuple[PowerLaw, int]:
    """Least-squares fit of ln y = ln :math:`y_{ref}` + n ln(f/:math:`f_{ref}`); returns the law and its residual dof.

    Parameters
    ----------
    frequency_hz, values : array_like
        At least two points at two distinct frequencies (c/s); values > 0.
    reference_hz : float, optional
        :math:`f_{ref}` (default: geometric mean of the frequencies).

    Returns
    -------
    (PowerLaw, int)
        The fitted law and the residual degrees of freedom (points − 2; zero means the
        two parameters are determined by the data, not tested by it).

    Examples
    --------
    Three stiffnesses that follow :math:`f^{0.3}` exactly:

    >>> import numpy as np
    >>> f = np.array([100.0, 200.0, 400.0])
    >>> law, dof = fit_power_law(f, 15000.0 * (f / 200.0) ** 0.3)
    >>> round(law.reference_hz, 6), round(law.value, 1), round(law.exponent, 3), dof
    (200.0, 15000.0, 0.3, 1)
    """
    f = np.asarray(frequency_hz, dtype=float).ravel()
    y = np.asarray(values, dtype=float).ravel()
    if f.shape != y.shape:
        raise ValueError(f"frequency_hz and values must have the same length; got {f.size} and {y.size}")
    if f.size < 2 or np.unique(f).size < 2:
        raise ValueError(f"fit_power_law needs points at >= 2 distinct frequencies; got {np.unique(f).size}")
    if np.any(~np.isfinite(f)) or np.any(f <= 0) or np.any(~np.isfinite(y)) or np.any(y <= 0):
        raise ValueError("frequency_hz and values must be finite and > 0")
    fref = float(np.exp(np.mean(np.log(f)))) if reference_hz is None else check_positive("reference_hz", reference_hz)
    n, lny = np.polyfit(np.log(f / fref), np.log(y), 1)
    return PowerLaw(fref, float(np.exp(lny)), float(n)), int(f.size - 2)
