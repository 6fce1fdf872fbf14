"""External pressurisation: orifice and inherent feeding of a hybrid journal bearing (dimensionless).

Thesis section 2.3.2-2.3.3 (eqs 2.3.16-2.3.25a) and the nomenclature's orifice
flow function.  Everything here is dimensionless in the thesis' groups:
pressures are ratios to ambient (P = p/:math:`p_a`), the supply pressure ratio is
P̄s = :math:`p_s/p_a` (absolute pressures), and the feeding parameter :math:`Λ_s` is

* orifice compensation:  :math:`Λ_s` = 6 μ N a² √(ℜT) / (:math:`p_a` C³),
* inherent compensation: :math:`Λ_s` = 6 μ N d √(ℜT) / (:math:`p_a` C²),

(see :mod:`gbcore.model.units`).  The N discrete feed holes in the central plane
are replaced by a line source at ζ = 0 (the thesis' "line feed"), with a
correction factor λ for the pressure peaks at the holes (2.3.25a).

Flow balance at the feed plane (2.3.16, 2.3.19, 2.3.24)::

    -[H³ ∂(P²)/∂ζ]_(ζ=0+) = Λ_s P̄_s M(P_d/P̄_s) × (1 for an orifice, H for inherent)

with M the orifice flow function (isentropic nozzle; sub-critical and
super-critical, i.e. choked, branches), :math:`P_d` the pressure just downstream of
the restrictor (at the hole) and H = h/C.  The concentric solution is
P₀² = P₀c² − (P₀c² − 1) ζ/δ (2.3.23) with δ = L/D the dimensionless
half-length (ζ = z/R runs from the feed plane ζ = 0 to the end ζ = δ).

The hydrodynamic (self-acting) bearing is the case P̄s = 1: there is no flow
and P₀ ≡ 1.

Examples
--------
>>> from gbcore.theory.feeding import feed_plane_solution
>>> f = feed_plane_solution(supply_pressure=5.0, length_to_diameter=1.0,
...                         feeding_parameter=1.0)
>>> round(f.feed_plane_pressure, 4), f.choked
(2.1032, True)
"""
from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from .checks import check_array, check_choice, check_integer, check_number, check_positive

#: feed types understood by :func:`feed_plane_solution`
FEED_TYPES = ("orifice", "inherent")


# --------------------------------------------------------------------------- orifice flow function

def critical_pressure_ratio(adiabatic_exponent: float = 1.4) -> float:
    """Critical (choking) pressure ratio r* = :math:`(2/(k+1))^{k/(k−1)}` (thesis nomenclature; 0.5283 for k = 1.4).

    Examples
    --------
    Air (k = 1.4) and a monatomic gas such as helium (k = 5/3):

    >>> round(critical_pressure_ratio(), 4), round(critical_pressure_ratio(5 / 3), 4)
    (0.5283, 0.4871)
    """
    k = check_number("adiabatic_exponent k", adiabatic_exponent, low=1.0, low_open=True)
    return (2.0 / (k + 1.0)) ** (k / (k - 1.0))


def choked_flow(discharge_coefficient: float = 1.0, adiabatic_exponent: float = 1.4,
                without_sqrt_k: bool = False) -> float:
    """Super-critical (choked) value of the flow function, M* (thesis nomenclature).

    M* = :math:`C_D √(k (2/(k+1))^{(k+1)/(k−1)})` = 0.6847 :math:`C_D` for k = 1.4: the
    maximum of the sub-critical formula, so M is continuous at r*.

    Parameters
    ----------
    discharge_coefficient : float
        Orifice discharge coefficient :math:`C_D` (> 0).
    adiabatic_exponent : float
        k (> 1); 1.4 for air.
    without_sqrt_k : bool
        The choked-flow hypothesis about the thesis' program (the book's page on
        the thesis program): the choked value written without √k,
        :math:`C_D (2/(k+1))^{(k+1)/(2(k−1))}` = 0.5787 :math:`C_D`.
        Not physical (M is then discontinuous at r*); never the default.

    Examples
    --------
    >>> round(choked_flow(), 4), round(choked_flow(discharge_coefficient=0.8), 4)
    (0.6847, 0.5478)
    >>> round(choked_flow(without_sqrt_k=True), 4)
    0.5787
    """
    cd = check_positive("discharge_coefficient C_D", discharge_coefficient)
    k = check_number("adiabatic_exponent k", adiabatic_exponent, low=1.0, low_open=True)
    base = (2.0 / (k + 1.0)) ** ((k + 1.0) / (2.0 * (k - 1.0)))
    return cd * base * (1.0 if without_sqrt_k else math.sqrt(k))


def subcritical_flow(deficit, discharge_coefficient: float, adiabatic_exponent: float):
    """M and dM/dr of the sub-critical branch of :func:`flow_function` at r = 1 − ``deficit``, unchecked.

    :math:`r^{2/k} − r^{(k+1)/k} = r^{2/k} (1 − r^{(k−1)/k})` is computed from log(1 − u) with
    ``log1p`` and ``expm1``, so that it does not cancel as r → 1 (the supply pressure just
    above ambient), where M ≈ :math:`C_D` √(2u) → 0 and dM/dr → −∞.  The public functions call it
    after checking their arguments; :func:`flow_of_deficit` adds the choked branch.

    Parameters
    ----------
    deficit : float or array
        u = 1 − r, in [0, 1 − r*] (not checked).
    discharge_coefficient, adiabatic_exponent : float
        :math:`C_D` (> 0) and k (> 1), not checked.

    Returns
    -------
    (M, dM/dr) : ndarrays of the shape of ``deficit`` (dM/dr = −∞ at u = 0).

    Examples
    --------
    >>> m, slope = subcritical_flow(2e-20, 1.0, 1.4)
    >>> round(float(m) / 2e-10, 12), round(float(slope) * 2e-10, 12)
    (1.0, -1.0)
    """
    cd, k = discharge_coefficient, adiabatic_exponent
    u = np.asarray(deficit, dtype=float)
    with np.errstate(divide="ignore", invalid="ignore"):
        log_r = np.log1p(-u)
        gap = -np.expm1(log_r * ((k - 1.0) / k))                  # 1 − r^((k−1)/k) >= 0
        m = cd * np.sqrt(2.0 * k / (k - 1.0) * np.exp(log_r * (2.0 / k)) * gap)
        slope = (cd**2 * k / (k - 1.0) * np.exp(log_r * (2.0 / k - 1.0))
                 * (2.0 / k - (k + 1.0) / k * (1.0 - gap)) / m)
    return m, np.where(u > 0.0, slope, -np.inf)


def flow_of_deficit(deficit, discharge_coefficient: float, adiabatic_exponent: float, without_sqrt_k: bool = False):
    """M and dM/dr of :func:`flow_function` at r = 1 − ``deficit``, both branches, unchecked.

    Sub-critical (:func:`subcritical_flow`) while the deficit is below 1 − r*, choked (M*,
    :func:`choked_flow`, and slope 0) from there on: the one place that chooses the branch by
    the deficit, for the callers that work in it (the feed-plane solution, the full film's
    feed line, the orbit integrator's fast flow).

    Examples
    --------
    >>> m, slope = flow_of_deficit([1e-6, 0.9], 1.0, 1.4)
    >>> bool(m[1] == choked_flow(1.0, 1.4)), float(slope[1])
    (True, 0.0)
    """
    u = np.asarray(deficit, dtype=float)
    choked = u >= 1.0 - critical_pressure_ratio(adiabatic_exponent)
    m, slope = subcritical_flow(np.where(choked, 0.0, u), discharge_coefficient, adiabatic_exponent)
    return (np.where(choked, choked_flow(discharge_coefficient, adiabatic_exponent, without_sqrt_k), m),
            np.where(choked, 0.0, slope))


def flow_function(pressure_ratio, discharge_coefficient: float = 1.0, adiabatic_exponent: float = 1.4,
                  without_sqrt_k: bool = False):
    """Dimensionless orifice flow M(r), r = :math:`p_d/p_s` (thesis nomenclature, "orifice flow factor").

    Sub-critical (r > r*): M = :math:`C_D √(2k/(k−1) (r^{2/k} − r^{(k+1)/k}))`;
    super-critical (choked, r ≤ r*): M = M* (see :func:`choked_flow`).
    The mass flow through one restrictor is :math:`C_D A p_s` M/√(ℜT) with A the
    restrictor area; M(1) = 0.

    Parameters
    ----------
    pressure_ratio : float or array
        r = :math:`P_d` / P̄s, in [0, 1].
    discharge_coefficient, adiabatic_exponent, without_sqrt_k
        See :func:`choked_flow`.

    Returns
    -------
    float or ndarray, the shape of ``pressure_ratio``.

    Examples
    --------
    No flow without a pressure drop; constant (choked) flow below r* = 0.5283:

    >>> import numpy as np
    >>> flow_function(1.0)
    0.0
    >>> np.round(flow_function([0.2, 0.5, 0.6, 0.95]), 4)
    array([0.6847, 0.6847, 0.6769, 0.3076])
    """
    r = check_array("pressure_ratio r = p_d/p_s", pressure_ratio, low=0.0, high=1.0)
    cd = check_positive("discharge_coefficient C_D", discharge_coefficient)
    k = check_number("adiabatic_exponent k", adiabatic_exponent, low=1.0, low_open=True)
    rstar = critical_pressure_ratio(k)
    sub = r > rstar
    m, _ = subcritical_flow(np.where(sub, 1.0 - r, 0.0), cd, k)
    out = np.where(sub, m, choked_flow(cd, k, without_sqrt_k))
    return out if out.ndim else float(out)


def flow_function_slope(pressure_ratio, discharge_coefficient: float = 1.0,
                        adiabatic_exponent: float = 1.4):
    """dM/dr of :func:`flow_function` (zero when choked, r ≤ r*; thesis eq. 2.3.17's M₀').

    Sub-critical: dM/dr = :math:`C_D^2 k/(k−1) ((2/k) r^{2/k−1} − ((k+1)/k) r^{1/k}) / M`,
    which is 0 at r = r* (the maximum of M) and −∞ at r = 1.

    Returns
    -------
    float or ndarray (≤ 0), the shape of ``pressure_ratio``.

    Examples
    --------
    >>> import numpy as np
    >>> np.round(flow_function_slope([0.3, 0.6, 0.9, 1.0]), 4)
    array([ 0.    , -0.2198, -1.8595,    -inf])
    """
    r = check_array("pressure_ratio r = p_d/p_s", pressure_ratio, low=0.0, high=1.0)
    cd = check_positive("discharge_coefficient C_D", discharge_coefficient)
    k = check_number("adiabatic_exponent k", adiabatic_exponent, low=1.0, low_open=True)
    rstar = critical_pressure_ratio(k)
    sub = r > rstar
    _, slope = subcritical_flow(np.where(sub, 1.0 - r, 0.0), cd, k)
    out = np.where(sub, slope, 0.0)
    return out if out.ndim else float(out)


# --------------------------------------------------------------------------- line-feed correction

def line_feed_factor(number_of_holes: int, hole_radius_to_journal_radius: float,
                     length_to_diameter: float) -> float:
    """Line-feed correction factor λ by sources and sinks (thesis 2.3.25a, as the book reconstructs it).

    A row of N point sources of the P² potential, spaced 2π/N round the
    feed plane, is compared with the line source of the same total strength:
    far from the row the two fields coincide, and at the edge of a hole of
    radius a the point sources give

        :math:`P_d^2` − 1 = λ (:math:`P_c^2` − 1),   λ = 1 − (2/(N δ)) ln[2 sinh(N a/(2R))],

    with :math:`P_c` the line-source pressure at ζ = 0 and δ = L/D.  The thesis prints
    only the fragment "λ = … ln … sinh"; this closed form is derived in the book
    (image sources beyond the bearing ends are exponentially small and omitted).

    Parameters
    ----------
    number_of_holes : int
        N (≥ 1).
    hole_radius_to_journal_radius : float
        a/R (> 0; for an inherent restrictor a is half the hole diameter d).
    length_to_diameter : float
        δ = L/D (> 0).

    Returns
    -------
    float
        λ (> 1 for small holes).  For the rig (N = 8, d = 0.0135 in, R = 0.5 in,
        L/D = 1) this gives 1.556 against the thesis' 1.46.

    Examples
    --------
    The rig's eight holes of diameter 0.0135 in in a journal of radius 0.5 in (a/R = 0.0135):

    >>> round(line_feed_factor(8, 0.0135, 1.0), 4)
    1.5563
    >>> line_feed_factor(2, 3.0, 0.2)
    Traceback (most recent call last):
    ...
    ValueError: line-feed factor λ = -13.99 <= 0 for N = 2, a/R = 3.0, L/D = 0.2: holes too large for the source/sink model
    """
    check_integer("number_of_holes N", number_of_holes)
    a = check_positive("hole_radius_to_journal_radius a/R", hole_radius_to_journal_radius)
    d = check_positive("length_to_diameter L/D", length_to_diameter)
    n = int(number_of_holes)
    lam = 1.0 - 2.0 / (n * d) * math.log(2.0 * math.sinh(n * a / 2.0))
    if lam <= 0.0:
        raise ValueError(f"line-feed factor λ = {lam:.4g} <= 0 for N = {n}, a/R = {a!r}, L/D = {d!r}: "
                         "holes too large for the source/sink model")
    return lam


# --------------------------------------------------------------------------- concentric feed-plane solution

@dataclass(frozen=True)
class FeedPlaneSolution:
    """Concentric (ε → 0) feed-plane state, the zeroth-order solution (2.3.19, 2.3.23-2.3.25a).

    Attributes
    ----------
    feed_plane_pressure : float
        P₀c, line-source pressure at ζ = 0 (ratio to ambient).
    hole_pressure : float
        :math:`P_{d0}`, pressure just downstream of the restrictor, :math:`P_{d0}^2` − 1 = λ (P₀c² − 1).
    pressure_ratio : float
        r₀ = :math:`P_{d0}` / P̄s.
    choked : bool
        Whether r₀ ≤ r* (super-critical flow).
    flow : float
        M₀ = M(r₀).
    flow_slope : float
        M₀' = dM/dr at r₀ (0 when choked).
    source_strength : float
        S = ½ :math:`Λ_s` P̄s M₀ = −P₀ P₀'(0) = (P₀c² − 1)/(2δ).
    restrictor_stiffness : float
        q = −½ :math:`Λ_s` M₀' (≥ 0; 0 when choked or without feed).
    corrected_restrictor_stiffness : float
        q' = λ (P₀c/:math:`P_{d0}`) q, the q of the first-order conditions (2.3.20-2.3.22).
    feed : str
        "orifice" or "inherent".

    Examples
    --------
    A sub-critical orifice feed, its boundary constants and the concentric pressure along the half-length:

    >>> import numpy as np
    >>> f = feed_plane_solution(supply_pressure=2.0, length_to_diameter=1.0, feeding_parameter=0.5)
    >>> f.choked, round(f.feed_plane_pressure, 4), round(f.restrictor_stiffness, 4)
    (False, 1.2899, 0.0915)
    >>> np.round(f.boundary_constants(), 4)
    array([0.2138, 0.071 ])
    >>> np.round(f.concentric_pressure([0.0, 0.5, 1.0], length_to_diameter=1.0), 4)
    array([1.2899, 1.1541, 1.    ])
    """

    feed_plane_pressure: float
    hole_pressure: float
    pressure_ratio: float
    choked: bool
    flow: float
    flow_slope: float
    source_strength: float
    restrictor_stiffness: float
    corrected_restrictor_stiffness: float
    feed: str

    def boundary_constants(self) -> tuple[float, float]:
        """(a, a₁) of the feed-plane condition u'(0) = a + a₁ u(0) for u = P₀ G₀, P₀ G₁ (2.3.39).

        a = :math:`S_o` − q' P₀c with :math:`S_o` = S for an orifice and 0 for inherent
        compensation (the H of the curtain area cancels the H of the outflow),
        a₁ = q'/P₀c.  For G₂ the constant a is 0 and a₁ is the same.
        """
        s_o = self.source_strength if self.feed == "orifice" else 0.0
        qq = self.corrected_restrictor_stiffness
        return s_o - qq * self.feed_plane_pressure, qq / self.feed_plane_pressure

    def concentric_pressure(self, zeta, length_to_diameter: float):
        """P₀(ζ) = √(P₀c² − (P₀c² − 1) ζ/δ) (2.3.23), for 0 ≤ ζ ≤ δ."""
        d = check_positive("length_to_diameter L/D", length_to_diameter)
        z = np.asarray(zeta, dtype=float)
        p0c2 = self.feed_plane_pressure ** 2
        return np.sqrt(p0c2 - (p0c2 - 1.0) * z / d)


def feed_plane_solution(supply_pressure: float, length_to_diameter: float, feeding_parameter: float,
                        feed: str = "orifice", line_feed_factor: float = 1.0,
                        discharge_coefficient: float = 1.0, adiabatic_exponent: float = 1.4,
                        choked_without_sqrt_k: bool = False) -> FeedPlaneSolution:
    """Concentric feed-plane pressure P₀c and hole pressure :math:`P_{d0}` from the flow balance (2.3.24, 2.3.25a).

    Solves (:math:`P_{d0}^2` − 1)/(λ δ) = :math:`Λ_s` P̄s M(:math:`P_{d0}`/P̄s) with P₀c² = 1 + (:math:`P_{d0}^2` − 1)/λ
    (λ = 1: no line-feed correction, :math:`P_{d0}` = P₀c, eq. 2.3.24).  The thesis did
    this "by trial and error"; here the choked branch is closed-form and the
    sub-critical branch is bracketed and solved with :func:`scipy.optimize.brentq`.
    The left side increases and the right side decreases with :math:`P_{d0}`, so the root
    is unique (with the clean flow function).

    Parameters
    ----------
    supply_pressure : float
        P̄s = :math:`p_s/p_a` (≥ 1).  P̄s = 1 is the hydrodynamic bearing: no flow, P₀c = 1.
    length_to_diameter : float
        δ = L/D (> 0).
    feeding_parameter : float
        :math:`Λ_s` (≥ 0), see the module's introduction.
    feed : {"orifice", "inherent"}
    line_feed_factor : float
        λ (> 0), see :func:`line_feed_factor`.
    discharge_coefficient : float
        :math:`C_D` (> 0).
    adiabatic_exponent : float
        k (> 1).
    choked_without_sqrt_k : bool
        The choked-flow hypothesis about the thesis' program (see :func:`choked_flow`).  Because M is then
        discontinuous at r*, the choked root is taken whenever it exists.

    Returns
    -------
    FeedPlaneSolution

    Examples
    --------
    A high supply pressure chokes the orifice; a low one does not, and the restrictor then has a stiffness:

    >>> hi = feed_plane_solution(supply_pressure=5.0, length_to_diameter=1.0, feeding_parameter=1.0)
    >>> hi.choked, round(hi.feed_plane_pressure, 4), round(hi.pressure_ratio, 4)
    (True, 2.1032, 0.4206)
    >>> lo = feed_plane_solution(supply_pressure=2.0, length_to_diameter=1.0, feeding_parameter=0.5)
    >>> lo.choked, round(lo.feed_plane_pressure, 4), round(lo.restrictor_stiffness, 4)
    (False, 1.2899, 0.0915)
    >>> feed_plane_solution(1.0, 1.0, 1.0).feed_plane_pressure    # hydrodynamic: no flow
    1.0
    """
    ps = check_number("supply_pressure P̄_s (absolute, ratio to ambient)", supply_pressure, low=1.0)
    d = check_positive("length_to_diameter L/D", length_to_diameter)
    lam_s = check_number("feeding_parameter Λ_s", feeding_parameter)
    check_choice("feed", feed, FEED_TYPES)
    lam = check_positive("line_feed_factor λ", line_feed_factor)
    cd = check_positive("discharge_coefficient C_D", discharge_coefficient)
    k = check_number("adiabatic_exponent k", adiabatic_exponent, low=1.0, low_open=True)

    if ps == 1.0 or lam_s == 0.0:
        # no pressure difference or no restrictor: no flow, P_0 ≡ 1 (hydrodynamic)
        return FeedPlaneSolution(1.0, 1.0, 1.0 / ps, False, 0.0, 0.0, 0.0, 0.0, 0.0, feed)

    rstar = critical_pressure_ratio(k)
    mstar = choked_flow(cd, k, choked_without_sqrt_k)
    pd_choked = math.sqrt(1.0 + lam * d * lam_s * ps * mstar)
    if pd_choked / ps <= rstar:
        pd0 = pd_choked
        r0 = pd0 / ps
        rise = pd0 * pd0 - 1.0
        m0, m0p = mstar, 0.0
    else:
        # Sub-critical: solved for the deficit u = 1 − r = (P̄_s − P_d)/P̄_s, with P_d² − 1 = (P̄_s² − 1) − P̄_s² u (2 − u),
        # so that neither side cancels when P̄_s is just above 1 (there u ~ (P̄_s − 1)², and M'(r) ~ −1/(P̄_s − 1)).
        from scipy.optimize import brentq

        ps2_rise = (ps - 1.0) * (ps + 1.0)

        def flow(u: float) -> float:
            return float(flow_of_deficit(u, cd, k, choked_without_sqrt_k)[0])

        def balance(u: float) -> float:
            return (ps2_rise - ps * ps * u * (2.0 - u)) / (lam * d) - lam_s * ps * flow(u)

        u_hi = min(1.0 - rstar, (ps - 1.0) / ps)      # P_d = max(r* P̄_s, 1)
        if balance(u_hi) > 0.0:  # only with the discontinuous flow without √k: no sub-critical root either
            raise ValueError(
                f"feed-plane flow balance has no root for P̄_s = {ps}, Λ_s = {lam_s}, λ = {lam} "
                "(choked_without_sqrt_k makes M discontinuous at r*)")
        u0, info = brentq(balance, 0.0, u_hi, xtol=1e-300, rtol=4 * np.finfo(float).eps, full_output=True)
        if not info.converged:
            raise ValueError(f"feed-plane flow balance did not converge (brentq: {info.flag})")
        r0 = 1.0 - u0
        pd0 = ps * r0
        rise = ps2_rise - ps * ps * u0 * (2.0 - u0)
        m0, m0p = (float(x) for x in subcritical_flow(u0, cd, k))
    choked = r0 <= rstar
    if choked:
        m0, m0p = mstar, 0.0
    p0c = math.sqrt(1.0 + rise / lam)
    s = 0.5 * lam_s * ps * m0
    q = 0.0 if choked else -0.5 * lam_s * m0p
    qq = lam * p0c / pd0 * q
    return FeedPlaneSolution(p0c, pd0, r0, bool(choked), float(m0), float(m0p), s, q, qq, feed)
