"""The full, nonlinear, steady Reynolds equation of a finite hybrid gas journal bearing.

This module solves, without linearization, the steady form of the
dimensionless, isothermal, compressible Reynolds equation (thesis eq. 2.1.11
with ∂/∂τ = 0 and φ̇ = 0)

.. math::

    \\frac{\\partial}{\\partial\\theta}\\Big(PH^3\\frac{\\partial P}{\\partial\\theta}\\Big)
    + \\frac{\\partial}{\\partial\\zeta}\\Big(PH^3\\frac{\\partial P}{\\partial\\zeta}\\Big)
    = \\Lambda\\frac{\\partial (PH)}{\\partial\\theta},\\qquad H = 1+\\varepsilon\\cos\\theta ,

on the half bearing :math:`0\\le\\zeta\\le\\delta` (δ = L/D, ζ = z/R measured from the
central feed plane), with ambient pressure :math:`P=1` at the end :math:`\\zeta=\\delta`
and, at the feed plane :math:`\\zeta=0`, either symmetry (hydrodynamic bearing) or the
mass balance of a **line source** (thesis eq. 2.3.16),

.. math::

    -\\Big[H^3\\frac{\\partial (P^2)}{\\partial\\zeta}\\Big]_{\\zeta=0^+}
    = \\Lambda_s\\bar P_s\\,M\\!\\big(P_d/\\bar P_s\\big)\\times
      \\begin{cases}1 & \\text{orifice}\\\\ H & \\text{inherent (curtain area} \\propto h)\\end{cases}

with :math:`P_d^2-1 = \\lambda\\,(P_c^2-1)` pointwise in θ (:math:`P_c = P(\\theta, 0)`, λ the
line-feed factor of eq. 2.3.25a; λ = 1 is the bare line source; for λ > 1 there is no real
:math:`P_d` where :math:`P_c < \\sqrt{1-1/\\lambda}`, and a film that asks for one has no solution
in this model: the solver says so).  The discrete feed holes are
replaced by a continuous line source, exactly the idealisation of the linearized ph theory
(section 2.3.2), so that the two can be compared on equal terms: the gap between them is the
linearization alone.  Discrete holes are *not* modelled here.

Everything is dimensionless in the thesis' groups (:math:`P = p/p_a`, H = h/C, Λ, :math:`Λ_s`, P̄s, δ);
θ is measured from the line of centres at the maximum film, positive in the direction of
rotation.  Flow rates are in units of :math:`p_a^2 C^3 / (12 μ ℜT)` (mass flow per unit time).

Discretisation
--------------
Finite volumes on a uniform (θ, ζ) node grid: ``n_theta`` nodes around the (periodic)
circumference, ``n_zeta`` intervals across 0 ≤ ζ ≤ δ; the feed-plane nodes own half
cells.  The mass flux is
:math:`\\mathbf q = (\\Lambda PH - \\tfrac12H^3\\partial_\\theta P^2,\\; -\\tfrac12H^3\\partial_\\zeta P^2)`;
the diffusive parts are central differences of
:math:`P^2` (exact for the concentric hydrostatic solution, whose :math:`P^2` is linear
in ζ), the Couette part :math:`\\Lambda PH` is central (face average of P, H exact at the
face).  The scheme is conservative, so the feed flow equals the end flow to the Newton
tolerance, and second-order accurate.  The nonlinear equations are solved by Newton's method
on the analytic sparse Jacobian (:func:`scipy.sparse.linalg.spsolve`) with a backtracking
line search, from the concentric solution, with automatic continuation in ε if a direct
step fails; on the feed line the unknown is not P but a variable that goes as the square
root of the restrictor's pressure deficit where that is small (:func:`feed_in_deficit`), in
which the source is smooth where a restrictor's flow stops.

Examples
--------
>>> from gbcore.theory.reynolds import ReynoldsBearing, ReynoldsGrid
>>> from gbcore.theory.reynolds import solve_reynolds
>>> b = ReynoldsBearing(length_to_diameter=1.0, supply_pressure=5.0,
...                     feeding_parameter=1.0)
>>> s = solve_reynolds(b, compressibility=1.0, eccentricity=0.2,
...                    grid=ReynoldsGrid(36, 12))
>>> round(s.load, 4), round(s.attitude_angle, 4)
(0.337, 0.0661)
"""
from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np

from .checks import check_number
from .feeding import FEED_TYPES, feed_plane_solution, flow_function, flow_function_slope, flow_of_deficit

__all__ = [
    "ReynoldsBearing", "ReynoldsGrid", "ReynoldsSolution", "ReynoldsConvergenceError",
    "solve_reynolds", "concentric_feed_pressure", "concentric_profile", "end_flow",
    "film_forces",
]



class ReynoldsConvergenceError(ValueError, RuntimeError):
    """Newton's method did not converge; the message names the residual reached and where.

    Examples
    --------
    It is a ValueError, raised for example when Newton's method is given too few iterations:

    >>> from gbcore.theory.reynolds import (ReynoldsBearing, ReynoldsConvergenceError, ReynoldsGrid,
    ...                                     solve_reynolds)
    >>> b = ReynoldsBearing(length_to_diameter=1.0, supply_pressure=5.0, feeding_parameter=1.0)
    >>> try:
    ...     solve_reynolds(b, 1.0, 0.3, ReynoldsGrid(24, 6), max_iter=1, max_continuation=0)
    ... except ReynoldsConvergenceError as exc:
    ...     print(isinstance(exc, ValueError), str(exc).split(";")[0])
    True Newton did not converge (ε = 0.3, Λ = 1) in 1 iterations
    """


# --------------------------------------------------------------------------- parameters

#: the ranges the solver accepts (far beyond any bearing's: the thesis' P̄s ≤ 10, Λ ≤ 40, L/D = 1)
MAX_SUPPLY_PRESSURE = 1.0e4
MAX_FEEDING_PARAMETER = 1.0e4
MAX_LINE_FEED_FACTOR = 100.0
MAX_LENGTH_TO_DIAMETER = 20.0
MAX_COMPRESSIBILITY = 1.0e4



@dataclass(frozen=True)
class ReynoldsBearing:
    """A finite journal bearing with a central line feed, in the thesis' dimensionless groups.

    Parameters
    ----------
    length_to_diameter : float
        δ = L/D (> 0); the half bearing spans 0 ≤ ζ ≤ δ (ζ = z/R).
    supply_pressure : float
        P̄s = :math:`p_s/p_a` (absolute), ≥ 1.
    feeding_parameter : float
        :math:`Λ_s` (≥ 0), orifice: :math:`6 μ N a^2 √(ℜT)/(p_a C^3)`; inherent: :math:`6 μ N d √(ℜT)/(p_a C^2)`.
        :math:`Λ_s` = 0 (or P̄s = 1) is the hydrodynamic (self-acting) bearing: the feed plane is
        then a plane of symmetry without flow.
    feed : {"orifice", "inherent"}
        Orifice (flow area fixed) or inherent compensation (curtain area π d h ∝ H).
    discharge_coefficient : float
        :math:`C_D` of the restrictor, :math:`0 < C_D ≤ 1`.
    line_feed_factor : float
        λ of eq. 2.3.25a (> 0): hole pressure from the line-source pressure by
        :math:`P_d^2 − 1 = λ (P_c^2 − 1)`.  λ = 1 is the bare line source.

    Examples
    --------
    >>> from gbcore.theory.reynolds import ReynoldsBearing
    >>> b = ReynoldsBearing(length_to_diameter=1.0, supply_pressure=5.0, feeding_parameter=1.0)
    >>> b.feed, b.hydrodynamic
    ('orifice', False)
    >>> ReynoldsBearing(length_to_diameter=1.0).hydrodynamic        # no feed: self-acting
    True
    >>> ReynoldsBearing(1.0, supply_pressure=0.5)
    Traceback (most recent call last):
        ...
    ValueError: supply_pressure (P̄s = p_s/p_a, absolute) must be a number in [1, 10000]; got 0.5
    """

    length_to_diameter: float
    supply_pressure: float = 1.0
    feeding_parameter: float = 0.0
    feed: str = "orifice"
    discharge_coefficient: float = 1.0
    line_feed_factor: float = 1.0

    def __post_init__(self):
        check_number("length_to_diameter", self.length_to_diameter, low=0.0, low_open=True, high=MAX_LENGTH_TO_DIAMETER)
        check_number("supply_pressure (P̄s = p_s/p_a, absolute)", self.supply_pressure, low=1.0,
                     high=MAX_SUPPLY_PRESSURE)
        check_number("feeding_parameter", self.feeding_parameter, high=MAX_FEEDING_PARAMETER)
        if self.feed not in FEED_TYPES:
            raise ValueError(f"feed = {self.feed!r} is not one of {FEED_TYPES}")
        check_number("discharge_coefficient", self.discharge_coefficient, low=0.0, high=1.0, low_open=True)
        check_number("line_feed_factor", self.line_feed_factor, low=0.0, low_open=True, high=MAX_LINE_FEED_FACTOR)

    @property
    def hydrodynamic(self) -> bool:
        """True when there is no feed flow (:math:`Λ_s` = 0 or P̄s = 1)."""
        return self.feeding_parameter == 0.0 or self.supply_pressure == 1.0


@dataclass(frozen=True)
class ReynoldsGrid:
    """Finite-volume grid on the half bearing.

    Parameters
    ----------
    n_theta : int
        Nodes around the circumference (periodic), ≥ 24.
    n_zeta : int
        Intervals across 0 ≤ ζ ≤ δ, ≥ 6.  Fewer cannot resolve the pressure drop away
        from the feed plane (the feed-plane node owns a half cell of width Δζ/2, and the
        hydrostatic profile P₀ = √(P₀c² − (P₀c²−1)ζ/δ) is steepest there).

    Examples
    --------
    >>> from gbcore.theory.reynolds import ReynoldsGrid
    >>> ReynoldsGrid()
    ReynoldsGrid(n_theta=72, n_zeta=24)
    >>> ReynoldsGrid(12, 6)
    Traceback (most recent call last):
        ...
    ValueError: n_theta = 12: grid too coarse to resolve the film and the feed plane (valid range: whole number >= 24)
    """

    n_theta: int = 72
    n_zeta: int = 24

    def __post_init__(self):
        for name, v, lo in (("n_theta", self.n_theta, 24), ("n_zeta", self.n_zeta, 6)):
            if isinstance(v, bool) or not isinstance(v, (int, np.integer)) or v < lo:
                raise ValueError(
                    f"{name} = {v!r}: grid too coarse to resolve the film and the feed plane "
                    f"(valid range: whole number >= {lo})")


# --------------------------------------------------------------------------- feed flow

def restrictor_flow(bearing: ReynoldsBearing):
    """Return ``f(r) -> (M, dM/dr)``: the restrictor flow function of :mod:`gbcore.theory.feeding`.

    Examples
    --------
    >>> import numpy as np
    >>> from gbcore.theory.reynolds import ReynoldsBearing, restrictor_flow
    >>> flow = restrictor_flow(ReynoldsBearing(1.0, 5.0, 1.0))
    >>> M, slope = flow([0.4, 0.9])            # r = P_d/P̄_s: choked, then subcritical
    >>> print(np.round(M, 4), np.round(slope, 4))
    [0.6847 0.4226] [ 0.     -1.8595]
    """

    cd = bearing.discharge_coefficient

    def f(r):
        r = np.minimum(np.asarray(r, dtype=float), 1.0 - 1e-13)  # dM/dr is -inf at r = 1 exactly
        return (np.asarray(flow_function(r, cd), dtype=float),
                np.asarray(flow_function_slope(r, cd), dtype=float))

    return f


def concentric_feed_pressure(bearing: ReynoldsBearing) -> float:
    """Feed-plane (line-source) pressure P₀c of the concentric bearing, eqs 2.3.24-2.3.25a.

    Solves :math:`(P_{d0}^2-1)/(\\lambda\\delta) = \\Lambda_s\\bar P_s M(P_{d0}/\\bar P_s)` with
    :math:`P_{0c}^2 = 1 + (P_{d0}^2-1)/\\lambda` (the inherent restrictor has the same
    concentric equation, since H = 1).  Returns 1 for a hydrodynamic bearing.  Taken from
    :func:`gbcore.theory.feeding.feed_plane_solution`, so that both theories share one flow model.

    Examples
    --------
    >>> from gbcore.theory.reynolds import ReynoldsBearing, concentric_feed_pressure
    >>> round(concentric_feed_pressure(ReynoldsBearing(1.0, 5.0, 1.0)), 4)
    2.1032
    >>> concentric_feed_pressure(ReynoldsBearing(1.0))                 # hydrodynamic
    1.0
    """
    if bearing.hydrodynamic:
        return 1.0

    return float(feed_plane_solution(
        bearing.supply_pressure, bearing.length_to_diameter, bearing.feeding_parameter,
        feed=bearing.feed, line_feed_factor=bearing.line_feed_factor,
        discharge_coefficient=bearing.discharge_coefficient).feed_plane_pressure)


def concentric_profile(bearing: ReynoldsBearing, zeta) -> np.ndarray:
    """Closed-form concentric pressure P₀(ζ) = √(P₀c² − (P₀c² − 1) ζ/δ) (eq. 2.3.23).

    Examples
    --------
    >>> import numpy as np
    >>> from gbcore.theory.reynolds import ReynoldsBearing, concentric_profile
    >>> b = ReynoldsBearing(1.0, 5.0, 1.0)
    >>> print(np.round(concentric_profile(b, [0.0, 0.5, 1.0]), 4))   # feed plane, middle, end
    [2.1032 1.6468 1.    ]
    """
    z = np.asarray(zeta, dtype=float)
    pc2 = concentric_feed_pressure(bearing) ** 2
    return np.sqrt(pc2 - (pc2 - 1.0) * z / bearing.length_to_diameter)


# --------------------------------------------------------------------------- discretisation

@dataclass(frozen=True)
class Mesh:
    """The finite-volume mesh of one film: nodes in θ and ζ, cell widths and the film thickness H at nodes and faces.

    Examples
    --------
    Built by :func:`concentric_mesh`:

    >>> from gbcore.theory.reynolds import ReynoldsBearing, ReynoldsGrid, concentric_mesh
    >>> m = concentric_mesh(ReynoldsBearing(1.0, 5.0, 1.0), 0.5, ReynoldsGrid(24, 6))
    >>> m.theta.shape, m.zeta.shape, round(float(m.dzeta), 4)
    ((24,), (7,), 0.1667)
    >>> print(m.w[:2].round(4))                   # the feed-plane row owns a half cell
    [0.0833 0.1667]
    """

    theta: np.ndarray      # (nt,)
    zeta: np.ndarray       # (nz+1,)
    dtheta: float
    dzeta: float
    h: np.ndarray          # H at nodes (nt,)
    hf: np.ndarray         # H at faces i+1/2 (nt,)
    w: np.ndarray          # axial cell widths of the unknown rows (nz,)


def concentric_mesh(bearing: ReynoldsBearing, eps: float, grid: ReynoldsGrid) -> Mesh:
    """The :class:`Mesh` of ``grid`` with the journal displaced by ε along the line of centres, H = 1 + ε cos θ.

    Examples
    --------
    >>> from gbcore.theory.reynolds import ReynoldsBearing, ReynoldsGrid, concentric_mesh
    >>> m = concentric_mesh(ReynoldsBearing(1.0, 5.0, 1.0), 0.5, ReynoldsGrid(24, 6))
    >>> print(m.h[[0, 6, 12]].round(4))           # H at θ = 0, π/2, π
    [1.5 1.  0.5]
    """
    nt, nz = grid.n_theta, grid.n_zeta
    dth = 2.0 * math.pi / nt
    theta = dth * np.arange(nt)
    zeta = np.linspace(0.0, bearing.length_to_diameter, nz + 1)
    dz = zeta[1] - zeta[0]
    w = np.full(nz, dz)
    w[0] = 0.5 * dz
    return Mesh(theta, zeta, dth, dz, 1.0 + eps * np.cos(theta),
                 1.0 + eps * np.cos(theta + 0.5 * dth), w)


def feed_source(bearing: ReynoldsBearing, m: Mesh, pc: np.ndarray, flow):
    """Line-source flow per radian into the half bearing, s(θ), and ds/dP_c.

    Examples
    --------
    At the concentric solution the source is uniform round the feed line; its total is the feed flow:

    >>> import numpy as np
    >>> from gbcore.theory.reynolds import (ReynoldsBearing, ReynoldsGrid, concentric_feed_pressure,
    ...                                     concentric_mesh, feed_source, restrictor_flow)
    >>> b = ReynoldsBearing(1.0, 5.0, 1.0)
    >>> m = concentric_mesh(b, 0.0, ReynoldsGrid(24, 6))
    >>> s, ds, pd = feed_source(b, m, np.full(24, concentric_feed_pressure(b)), restrictor_flow(b))
    >>> round(float(s[0]), 4), round(float(s.sum() * m.dtheta), 4)
    (1.7118, 10.7557)
    """
    if bearing.hydrodynamic:
        z = np.zeros_like(pc)
        return z, z, pc.copy()
    ps, lam = bearing.supply_pressure, bearing.line_feed_factor
    pd2 = 1.0 + lam * (pc * pc - 1.0)
    if np.any(pd2 <= 0.0):
        raise ReynoldsConvergenceError("the hole pressure became imaginary (P_d² <= 0) during "
                                       "the Newton iteration")
    pd = np.sqrt(pd2)
    fwd = pd <= ps
    # forward flow, supply -> film: s = ½ Λs P̄s M(P_d/P̄s)
    Mf, dMf = flow(np.where(fwd, pd / ps, 0.5))
    # reverse flow, film -> supply, where the film pressure exceeds the supply: the same
    # isentropic restrictor with upstream and downstream exchanged, s = -½ Λs P_d M(P̄s/P_d)
    rho = np.where(fwd, 0.5, ps / pd)
    Mr, dMr = flow(rho)
    flux = np.where(fwd, ps * Mf, -pd * Mr)
    dflux = np.where(fwd, dMf, -(Mr - rho * dMr))          # d(flux)/dP_d
    area = m.h if bearing.feed == "inherent" else np.ones_like(pc)
    s = 0.5 * bearing.feeding_parameter * flux * area
    ds = 0.5 * bearing.feeding_parameter * dflux * area * lam * pc / pd
    return s, ds, pd


def fluxes(P: np.ndarray, m: Mesh, lam: float):
    """Circumferential flux through faces i+1/2 (nt, nz+1) and axial flux through j+1/2 (nt, nz).

    Examples
    --------
    The concentric hydrostatic film carries the feed's flow axially, the same through every face, and
    nothing round the bearing when the journal does not turn:

    >>> import numpy as np
    >>> from gbcore.theory.reynolds import (ReynoldsBearing, ReynoldsGrid, concentric_mesh,
    ...                                     concentric_profile, fluxes)
    >>> b = ReynoldsBearing(1.0, 5.0, 1.0)
    >>> m = concentric_mesh(b, 0.0, ReynoldsGrid(24, 6))
    >>> P = np.tile(concentric_profile(b, m.zeta), (24, 1))
    >>> F, G = fluxes(P, m, 0.0)
    >>> F.shape, G.shape, float(abs(F).max())
    ((24, 7), (24, 6), 0.0)
    >>> print(G[0].round(4))
    [1.7118 1.7118 1.7118 1.7118 1.7118 1.7118]
    """
    Pn = np.roll(P, -1, axis=0)
    hf = m.hf[:, None]
    F = lam * hf * 0.5 * (P + Pn) - hf ** 3 * (Pn * Pn - P * P) / (2.0 * m.dtheta)
    G = -(m.h[:, None] ** 3) * (P[:, 1:] ** 2 - P[:, :-1] ** 2) / (2.0 * m.dzeta)
    return F, G


def residual_and_jacobian(x: np.ndarray, bearing, m: Mesh, lam: float, flow, want_jac=True, feed_unknown=None):
    """Mass-balance residual of every cell of the discretised eq. 2.1.11 (steady) and its sparse Jacobian in P.

    ``x`` holds P at the unknown nodes; ``flow`` is :func:`restrictor_flow` (None for a hydrodynamic
    bearing); with ``want_jac`` False only the residual is formed.  ``feed_unknown``, if given, is
    ``(s, ds/dq, dP_c/dq)``: the feed-plane source and its derivatives in another unknown q of the
    feed-plane nodes, in place of :func:`feed_source`'s (``x`` still holds P there; the Jacobian's
    feed-plane columns are then derivatives in q: the Newton solver's q is the v of
    :func:`feed_in_deficit`).

    Examples
    --------
    The closed-form concentric profile satisfies the discrete equations (the scheme is exact for it):

    >>> import numpy as np
    >>> from gbcore.theory.reynolds import (ReynoldsBearing, ReynoldsGrid, concentric_mesh,
    ...                                     concentric_profile, residual_and_jacobian, restrictor_flow)
    >>> b = ReynoldsBearing(1.0, 5.0, 1.0)
    >>> m = concentric_mesh(b, 0.0, ReynoldsGrid(24, 6))
    >>> x = np.repeat(concentric_profile(b, m.zeta[:6]), 24)     # unknown k = j*n_theta + i
    >>> r, J = residual_and_jacobian(x, b, m, 0.0, restrictor_flow(b))
    >>> r.shape, J.shape, bool(abs(r).max() < 1e-12)
    ((144,), (144, 144), True)
    """
    nt, nz = m.theta.size, m.w.size
    P = np.ones((nt, nz + 1))
    P[:, :nz] = x.reshape(nz, nt).T  # unknown ordering: k = j*nt + i
    F, G = fluxes(P, m, lam)
    if feed_unknown is None:
        s, ds, _ = feed_source(bearing, m, P[:, 0], flow)
    else:
        s, ds_dq, dpc_dq = feed_unknown
        ds = np.zeros(nt)                                      # the source's own term is added in q below
    w = m.w[None, :]
    # cell balances, normalised by the cell area so that the residual is the PDE's
    Gin = np.concatenate([s[:, None], G[:, :-1]], axis=1)        # flux into each cell from below
    R = w * (F[:, :nz] - np.roll(F[:, :nz], 1, axis=0)) + m.dtheta * (G - Gin)
    area = w * m.dtheta
    R = R / area
    r = R.T.ravel()
    if not want_jac:
        return r, None
    # --- analytic Jacobian
    hf = m.hf[:, None]
    Pu = P[:, :nz]
    Pn = np.roll(Pu, -1, axis=0)
    a = lam * hf * 0.5 + hf ** 3 * Pu / m.dtheta          # dF_{i+1/2}/dP_i
    b = lam * hf * 0.5 - hf ** 3 * Pn / m.dtheta          # dF_{i+1/2}/dP_{i+1}
    h3 = m.h[:, None] ** 3
    c = h3 * Pu / m.dzeta                                  # dG_{j+1/2}/dP_j
    d = -h3 * P[:, 1:] / m.dzeta                           # dG_{j+1/2}/dP_{j+1}
    idx = np.arange(nt * nz).reshape(nz, nt).T             # idx[i, j]
    ip = np.roll(idx, -1, axis=0)
    im = np.roll(idx, 1, axis=0)
    diag = w * (a - np.roll(b, 1, axis=0)) + m.dtheta * c
    diag[:, 1:] -= m.dtheta * d[:, :-1]
    diag[:, 0] -= m.dtheta * ds
    rows = [idx, idx, idx]
    cols = [idx, ip, im]
    vals = [diag, w * b, -w * np.roll(a, 1, axis=0)]
    # axial neighbours
    rows += [idx[:, :-1], idx[:, 1:]]
    cols += [idx[:, 1:], idx[:, :-1]]
    vals += [m.dtheta * d[:, :-1], -m.dtheta * c[:, :-1]]
    R_rows = np.concatenate([r_.ravel() for r_ in rows])
    R_cols = np.concatenate([c_.ravel() for c_ in cols])
    # scale each row by 1/area of its cell
    inv_area = np.repeat(1.0 / (m.w * m.dtheta), nt)      # by unknown index k = j*nt + i
    V = np.concatenate([v.ravel() for v in vals]) * inv_area[R_rows]
    if feed_unknown is not None:                               # chain rule: feed-plane columns times dP_c/dq
        scale = np.ones(nt * nz)
        scale[:nt] = dpc_dq                                    # the feed-plane nodes are k < nt
        feed = np.arange(nt)
        V = np.concatenate([V * scale[R_cols], -m.dtheta * ds_dq * inv_area[:nt]])
        R_rows, R_cols = np.concatenate([R_rows, feed]), np.concatenate([R_cols, feed])
    from scipy.sparse import csc_matrix          # imported where used: the command line starts without scipy

    J = csc_matrix((V, (R_rows, R_cols)), shape=(nt * nz, nt * nz))
    return r, J


# --------------------------------------------------------------------------- solution

@dataclass(frozen=True)
class ReynoldsSolution:
    """Steady solution of the full Reynolds equation (dimensionless, thesis groups).

    Attributes
    ----------
    theta, zeta : ndarray
        Node coordinates (θ from the maximum film in the direction of rotation; ζ = z/R
        from the feed plane to the end ζ = δ).
    pressure : ndarray, shape (``n_theta``, ``n_zeta`` + 1)
        :math:`P = p/p_a` at the nodes; the last column is the ambient end, P = 1.
    radial_force, tangential_force : float
        :math:`f_r`, :math:`f_t` of eqs 2.3.25b-2.3.26: film force on the journal ÷ :math:`p_a` L D along θ = 0
        (restoring, positive) and along θ = π/2.
    load : float
        W̄ = √(:math:`f_r^2 + f_t^2`) (load per bearing ÷ :math:`p_a` L D).
    attitude_angle : float
        φ₀ = atan2(:math:`−f_t`, :math:`f_r`), radians: the angle by which the line of centres lags the
        load line in the direction of rotation (positive for a hydrodynamic film).
        Undefined, and NaN, for the concentric bearing (ε = 0), which carries no load.
    feed_flow, end_flow : float
        Mass flow into the half bearing from the line source and out through its end,
        in units of :math:`p_a^2 C^3/(12 μ ℜT)`.
    hole_pressure : ndarray
        :math:`P_d(θ)` downstream of the restrictor (equal to :math:`P_c` when λ = 1).
    iterations : int
        Newton iterations of the last continuation step.
    residual_norm : float
        Max-norm of the scaled residual at exit.

    Examples
    --------
    >>> from gbcore.theory.reynolds import ReynoldsBearing, ReynoldsGrid, solve_reynolds
    >>> s = solve_reynolds(ReynoldsBearing(1.0), compressibility=1.0, eccentricity=0.2,
    ...                    grid=ReynoldsGrid(24, 6))              # a self-acting bearing
    >>> s.pressure.shape, round(s.load, 4), round(s.attitude_angle, 4)
    ((24, 7), 0.0733, 1.2617)
    >>> s.feed_flow
    0.0
    """

    bearing: ReynoldsBearing
    compressibility: float
    eccentricity: float
    grid: ReynoldsGrid
    theta: np.ndarray = field(repr=False)
    zeta: np.ndarray = field(repr=False)
    pressure: np.ndarray = field(repr=False)
    radial_force: float
    tangential_force: float
    load: float
    attitude_angle: float
    feed_flow: float
    end_flow: float
    hole_pressure: np.ndarray = field(repr=False)
    iterations: int
    residual_norm: float


def film_forces(pressure: np.ndarray, theta: np.ndarray, zeta: np.ndarray) -> tuple[float, float]:
    """:math:`f_r`, :math:`f_t` of eqs 2.3.25b-2.3.26 from a nodal pressure field on the half bearing.

    :math:`f_r = -\\frac{1}{2\\delta}\\int_0^\\delta\\!\\int_0^{2\\pi} P\\cos\\theta`,
    :math:`f_t = -\\frac{1}{2\\delta}\\int_0^\\delta\\!\\int_0^{2\\pi} P\\sin\\theta`:
    the periodic rectangle rule in θ (spectrally accurate), the trapezoidal rule in ζ.

    Examples
    --------
    A pressure field P = 1 − 0.1 cos θ, uniform along the bearing, pushes the journal along θ = 0 with
    :math:`f_r = 0.05π`:

    >>> import numpy as np
    >>> from gbcore.theory.reynolds import film_forces
    >>> theta = np.linspace(0.0, 2 * np.pi, 24, endpoint=False)
    >>> zeta = np.linspace(0.0, 1.0, 7)
    >>> P = (1.0 - 0.1 * np.cos(theta))[:, None] * np.ones(7)
    >>> fr, ft = film_forces(P, theta, zeta)
    >>> round(fr, 4), round(0.05 * np.pi, 4), bool(abs(ft) < 1e-12)
    (0.1571, 0.1571, True)
    """
    dth = 2.0 * math.pi / theta.size
    delta = float(zeta[-1])
    ring_c = -(np.cos(theta)[:, None] * pressure).sum(axis=0) * dth
    ring_s = -(np.sin(theta)[:, None] * pressure).sum(axis=0) * dth
    return (float(np.trapezoid(ring_c, zeta)) / (2.0 * delta),
            float(np.trapezoid(ring_s, zeta)) / (2.0 * delta))


def end_flow(pressure: np.ndarray, theta: np.ndarray, zeta: np.ndarray, eccentricity: float) -> float:
    """Mass flow out through the end ζ = δ of the half bearing, from the nodal pressure field.

    The discrete flux of the last axial faces,
    :math:`\\sum_i -\\tfrac12 H_i^3 (P_{i,n}^2 - P_{i,n-1}^2)/\\Delta\\zeta\\,\\Delta\\theta`, in units of
    :math:`p_a^2 C^3/(12 μ ℜT)`.

    Examples
    --------
    The concentric hydrostatic film lets out what the feed lets in (compare :func:`feed_source`):

    >>> import numpy as np
    >>> from gbcore.theory.reynolds import ReynoldsBearing, concentric_profile, end_flow
    >>> b = ReynoldsBearing(1.0, 5.0, 1.0)
    >>> theta = np.linspace(0.0, 2 * np.pi, 24, endpoint=False)
    >>> zeta = np.linspace(0.0, 1.0, 7)
    >>> P = np.tile(concentric_profile(b, zeta), (24, 1))
    >>> round(end_flow(P, theta, zeta, 0.0), 4)
    10.7557
    """
    dth = 2.0 * math.pi / theta.size
    dz = zeta[-1] - zeta[-2]
    h3 = (1.0 + eccentricity * np.cos(theta)) ** 3
    return float(np.sum(-h3 * (pressure[:, -1] ** 2 - pressure[:, -2] ** 2) / (2.0 * dz)) * dth)


#: the restrictor's pressure deficit below which the feed plane's unknown goes as its square root (:func:`feed_in_deficit`)
DEFICIT_SCALE = 1e-4


def feed_in_deficit(bearing: ReynoldsBearing, m: Mesh, v: np.ndarray, adiabatic_exponent: float = 1.4):
    r"""The feed plane of a fed bearing as functions of the unknown v that Newton's method iterates there.

    The pressure deficit across the restrictor is u = 1 − :math:`P_d`/P̄s, negative where the film
    pressure exceeds the supply and the flow reverses.  Near u = 0 the flow function goes as
    M ≈ :math:`C_D` √(2u) (:func:`gbcore.theory.feeding.subcritical_flow`): in P its slope is infinite
    where the flow stops, and Newton's method on P steps past that point and back without end.
    That is where the film settles when P̄s is near ambient: at ε = 0 the hole pressure is
    2 × 10⁻¹⁴ below P̄s = 1 + 10⁻⁷ (L/D = 1, :math:`Λ_s` = 1), and at ε > 0 the flow reverses round part of
    the feed line.  The unknown is v with (d = :data:`DEFICIT_SCALE` = 10⁻⁴)

    .. math:: u = \frac{v|v|}{|v| + d}:

    :math:`u \approx v|v|/d` for :math:`|v| \ll d` (so :math:`M \approx C_D\sqrt{2/d}\,|v|`: the source is
    smooth, with the same slope from both sides, where the flow stops), and :math:`u \approx v \mp d`, as
    smooth in P as P itself, for :math:`|v| \gg d`.

    Parameters
    ----------
    bearing : ReynoldsBearing
        A fed bearing (not :attr:`~ReynoldsBearing.hydrodynamic`).
    m : Mesh
        The mesh (H at the feed-plane nodes, for the inherent restrictor).
    v : ndarray, shape (``n_theta``,)
        The unknown at the feed-plane nodes (u < 1: :math:`P_d` > 0).
    adiabatic_exponent : float
        k of the restrictor flow (1.4, as :func:`restrictor_flow`).

    Returns
    -------
    tuple of ndarray
        (:math:`P_c`, :math:`dP_c/dv`, s, ds/dv, :math:`P_d`), each of shape (``n_theta``,): the line-source
        pressure (the film's pressure at the feed plane), the source per radian into the half bearing
        (as :func:`feed_source`) and the hole pressure.

    Raises
    ------
    ReynoldsConvergenceError
        If :math:`P_d ≤ 0` or :math:`P_c^2 ≤ 0` (a Newton step beyond the physical range).

    Examples
    --------
    At the concentric solution the source is the restrictor flow of :func:`feed_source`:

    >>> b = ReynoldsBearing(1.0, 5.0, 1.0)
    >>> m = concentric_mesh(b, 0.0, ReynoldsGrid(24, 6))
    >>> pc = np.full(24, concentric_feed_pressure(b))
    >>> s_v = feed_in_deficit(b, m, deficit_of(b, pc))[2]
    >>> s_p = feed_source(b, m, pc, restrictor_flow(b))[0]
    >>> bool(np.allclose(s_v, s_p, rtol=1e-12, atol=0.0))
    True
    """
    ps, lam, cd, k = (bearing.supply_pressure, bearing.line_feed_factor, bearing.discharge_coefficient,
                      adiabatic_exponent)
    v = np.asarray(v, dtype=float)
    a = np.abs(v)
    d = DEFICIT_SCALE
    u = v * a / (a + d)
    du = a * (a + 2.0 * d) / (a + d) ** 2                    # du/dv
    if np.any(u >= 1.0):
        raise ReynoldsConvergenceError("the hole pressure became zero or negative (P_d <= 0) during "
                                       "the Newton iteration")
    pd = ps * (1.0 - u)
    pd_minus_1 = (ps - 1.0) - ps * u
    pc2 = 1.0 + pd_minus_1 * (pd + 1.0) / lam                # P_c² − 1 = (P_d² − 1)/λ
    if np.any(pc2 <= 0.0):
        raise ReynoldsConvergenceError("the line-source pressure became imaginary (P_c² <= 0) during "
                                       "the Newton iteration")
    pc = np.sqrt(pc2)
    dpd = -ps * du
    dpc = pd * dpd / (lam * pc)
    fwd = u >= 0.0
    # the restrictor's own deficit: u forward (supply -> film), 1 − P̄s/P_d = −u/(1 − u) reversed
    w = np.where(fwd, u, -u / (1.0 - u))
    dw = np.where(fwd, du, -du / (1.0 - u) ** 2)             # dw/dv (negative when reversed)
    M, slope = flow_of_deficit(w, cd, k)
    # dM/dv = −dM/dr · dw/dv, which tends to ±C_D √(2/d) where the flow stops (−dM/dr = +inf, dw/dv = 0)
    with np.errstate(invalid="ignore"):
        dM = np.where(w > 0.0, -slope * dw, np.where(fwd, cd, -cd) * math.sqrt(2.0 / d))
    flux = np.where(fwd, ps * M, -pd * M)
    dflux = np.where(fwd, ps * dM, -(dpd * M + pd * dM))
    area = m.h if bearing.feed == "inherent" else np.ones_like(v)
    half = 0.5 * bearing.feeding_parameter
    return pc, dpc, half * flux * area, half * dflux * area, pd


def deficit_of(bearing: ReynoldsBearing, pc: np.ndarray) -> np.ndarray:
    """The unknown v of :func:`feed_in_deficit` at line-source pressures :math:`P_c` (its inverse, for a start).

    Examples
    --------
    >>> import numpy as np
    >>> from gbcore.theory.reynolds import ReynoldsBearing, deficit_of
    >>> b = ReynoldsBearing(1.0, 5.0, 1.0)
    >>> print(deficit_of(b, [2.1032, 5.0]).round(4))     # v = 0 where P_c reaches the supply
    [0.5795 0.    ]
    """
    pd = np.sqrt(1.0 + bearing.line_feed_factor * (np.asarray(pc, dtype=float) ** 2 - 1.0))
    u = 1.0 - pd / bearing.supply_pressure
    a = np.abs(u)
    return np.sign(u) * 0.5 * (a + np.sqrt(a * a + 4.0 * a * DEFICIT_SCALE))


def _newton(x0, bearing, m, lam, flow, tol, max_iter, where):
    """:func:`newton_solve`, also returning the unknowns it iterates on (see there)."""
    from scipy.sparse.linalg import spsolve       # imported where used: the command line starts without scipy

    nt = m.theta.size
    fed = flow is not None

    def state(y):
        """(P at the unknown nodes, residual, Jacobian in y) at the iterate y; raises beyond the physical range."""
        if not fed:
            r, J = residual_and_jacobian(y, bearing, m, lam, None)
            return y, r, J
        pc, dpc, src, dsrc, _ = feed_in_deficit(bearing, m, y[:nt])
        x = y.copy()
        x[:nt] = pc
        r, J = residual_and_jacobian(x, bearing, m, lam, flow, feed_unknown=(src, dsrc, dpc))
        return x, r, J

    y = x0.copy()
    if fed:
        y[:nt] = deficit_of(bearing, x0[:nt])
    x, r, J = state(y)
    norm = float(np.max(np.abs(r)))
    merit = float(np.dot(r, r))
    limit = max(tol, roundoff_floor(J, y))
    for it in range(1, max_iter + 1):
        if norm <= limit:
            return x, y, it - 1, norm
        dy = spsolve(J, -r)
        if not np.all(np.isfinite(dy)):
            raise ReynoldsConvergenceError(f"Newton step is not finite ({where}); "
                                           f"max residual {norm:.3e}")
        t = 1.0
        while True:
            yt = y + t * dy
            try:
                xt, rt, Jt = state(yt)
                ok = np.all(xt > 0.0)
                nt_ = float(np.max(np.abs(rt))) if ok else math.inf
                mt = float(np.dot(rt, rt)) if ok else math.inf
            except ReynoldsConvergenceError:
                nt_ = mt = math.inf
            if mt < (1.0 - 2e-4 * t) * merit or (nt_ < math.inf and nt_ <= max(tol, roundoff_floor(Jt, yt))):
                break
            t *= 0.5
            if t < 1e-4:
                raise ReynoldsConvergenceError(
                    f"Newton line search failed ({where}) after {it} iterations; "
                    f"max residual {norm:.3e} > tolerance {limit:.1e}")
        y, x, r, J, norm, merit = yt, xt, rt, Jt, nt_, mt
        limit = max(tol, roundoff_floor(J, y))
    if norm <= limit:
        return x, y, max_iter, norm
    raise ReynoldsConvergenceError(
        f"Newton did not converge ({where}) in {max_iter} iterations; max residual "
        f"{norm:.3e} > tolerance {limit:.1e}")


#: the residual is resolved to this many machine epsilons of the size of the terms it is the sum of
ROUNDOFF_EPSILONS = 16.0


def roundoff_floor(J, y) -> float:
    """The smallest residual Newton can resolve at the iterate ``y``: the round-off of the residual's own terms.

    Each entry of the residual is a sum of flux terms (about :math:`Σ_j |J_{ij} y_j|` in size) that nearly cancel;
    round-off leaves ``ROUNDOFF_EPSILONS`` machine epsilons of that size in the sum.  On a short bearing the
    axial terms grow as 1/Δζ² (L/D = 0.05 on 24 axial intervals: about 3 × 10⁶, a floor of 1.1 × 10⁻⁸), so
    that a fixed tolerance of 10⁻¹⁰ cannot be met there however good the solution; the stopping test is the larger
    of the requested tolerance and this floor, which for L/D ≥ 0.5 lies far below it (about 3 × 10⁻¹¹).

    Examples
    --------
    >>> import numpy as np
    >>> from gbcore.theory.reynolds import (ReynoldsBearing, ReynoldsGrid, concentric_mesh,
    ...                                     concentric_profile, residual_and_jacobian, restrictor_flow,
    ...                                     roundoff_floor)
    >>> b = ReynoldsBearing(1.0, 5.0, 1.0)
    >>> m = concentric_mesh(b, 0.0, ReynoldsGrid(24, 6))
    >>> x = np.repeat(concentric_profile(b, m.zeta[:6]), 24)
    >>> r, J = residual_and_jacobian(x, b, m, 0.0, restrictor_flow(b))
    >>> f"{roundoff_floor(J, x):.1e}"             # far below the default tolerance 1e-10
    '3.0e-12'
    """
    return ROUNDOFF_EPSILONS * float(np.finfo(float).eps) * float(np.max(abs(J) @ np.abs(y)))


def newton_solve(x0, bearing, m, lam, flow, tol, max_iter, where):
    """Newton's method with a backtracking line search on :func:`residual_and_jacobian`, from ``x0``.

    A step is halved until the residual's sum of squares falls (Armijo's condition), and the
    iteration stops when the residual's largest entry is within ``tol``.  (A line search on that
    largest entry stalled in steps of a few per cent where the flow through the feed line reverses
    with the supply just above ambient.)  ``x0`` and the result hold P at the unknown nodes.  For a fed bearing the feed-plane nodes are
    iterated in the unknown v of :func:`feed_in_deficit` instead of :math:`P_c`, in which the feed's source
    is smooth where the flow through the restrictor stops.  Returns ``(x, iterations, max residual)``;
    raises :class:`ReynoldsConvergenceError` naming the residual reached and ``where`` when it does not
    converge.

    Examples
    --------
    From the concentric profile to the film at ε = 0.3:

    >>> import numpy as np
    >>> from gbcore.theory.reynolds import (ReynoldsBearing, ReynoldsGrid, concentric_mesh,
    ...                                     concentric_profile, newton_solve, restrictor_flow)
    >>> b = ReynoldsBearing(1.0, 5.0, 1.0)
    >>> m = concentric_mesh(b, 0.3, ReynoldsGrid(24, 6))
    >>> x0 = np.repeat(concentric_profile(b, m.zeta[:6]), 24)
    >>> x, iterations, residual = newton_solve(x0, b, m, 1.0, restrictor_flow(b), 1e-10, 30, "ε = 0.3")
    >>> iterations, bool(residual < 1e-10), round(float(x.max()), 4)
    (5, True, 2.9581)
    """
    x, _, its, norm = _newton(x0, bearing, m, lam, flow, tol, max_iter, where)
    return x, its, norm


def _line_feed_floor(bearing: ReynoldsBearing) -> float:
    """The lowest line-source pressure with a real hole pressure, √(1 − 1/λ) (0 for λ ≤ 1 or no feed)."""
    lam = bearing.line_feed_factor
    return 0.0 if bearing.hydrodynamic or lam <= 1.0 else math.sqrt(1.0 - 1.0 / lam)


def solve_reynolds(bearing: ReynoldsBearing, compressibility: float, eccentricity: float,
                   grid: ReynoldsGrid = ReynoldsGrid(), *, tol: float = 1e-10,
                   max_iter: int = 30, max_continuation: int = 64) -> ReynoldsSolution:
    """Solve the steady nonlinear Reynolds equation (2.1.11, steady) with a central line feed.

    Parameters
    ----------
    bearing : ReynoldsBearing
        Geometry and feeding (dimensionless).
    compressibility : float
        Λ = 6 μ ω/:math:`p_a` (R/C)² ≥ 0.
    eccentricity : float
        ε = e/C, 0 ≤ ε < 1.
    grid : ReynoldsGrid
        Finite-volume grid.
    tol : float
        Newton tolerance on the max-norm of the residual (the PDE's flux divergence per
        unit area, times max(1, P̄s², Λ)), relative to the residual's scale: never below the
        round-off of the residual's own terms (:func:`roundoff_floor`), which on a short bearing
        (its axial terms grow as 1/Δζ²) exceeds 10⁻¹⁰.
    max_iter : int
        Newton iterations per continuation step.
    max_continuation : int
        Most ε-continuation steps before giving up.

    Returns
    -------
    ReynoldsSolution

    Raises
    ------
    ValueError
        Bad input (ε ≥ 1, Λ < 0, ...), naming the parameter and its valid range.
    ReynoldsConvergenceError
        (a ValueError) when Newton's method does not converge; the message gives the residual.

    Examples
    --------
    >>> from gbcore.theory.reynolds import ReynoldsBearing, ReynoldsGrid, solve_reynolds
    >>> b = ReynoldsBearing(length_to_diameter=1.0, supply_pressure=5.0, feeding_parameter=1.0)
    >>> s = solve_reynolds(b, compressibility=1.0, eccentricity=0.2, grid=ReynoldsGrid(24, 6))
    >>> round(s.load, 4), round(s.attitude_angle, 4)
    (0.3354, 0.0661)
    >>> round(s.feed_flow, 4), round(s.end_flow, 4)           # the scheme conserves mass
    (10.7557, 10.7557)
    """
    if not isinstance(bearing, ReynoldsBearing):
        raise ValueError(f"bearing must be a ReynoldsBearing; got {type(bearing).__name__}")
    if not isinstance(grid, ReynoldsGrid):
        raise ValueError(f"grid must be a ReynoldsGrid; got {type(grid).__name__}")
    lam = check_number("compressibility Λ", compressibility, high=MAX_COMPRESSIBILITY)
    eps = check_number("eccentricity ε (ε >= 1: the journal touches the bearing)", eccentricity, low=0.0, high=1.0,
                       high_open=True)
    flow = None if bearing.hydrodynamic else restrictor_flow(bearing)
    scale_tol = tol * max(1.0, bearing.supply_pressure ** 2, lam)
    nt, nz = grid.n_theta, grid.n_zeta

    # concentric start: closed form (2.3.23), polished by Newton on this grid
    m0 = concentric_mesh(bearing, 0.0, grid)
    p0 = concentric_profile(bearing, m0.zeta[:nz])
    x = np.tile(p0[:, None], (1, nt)).ravel()
    x, y, its, norm = _newton(x, bearing, m0, lam, flow, scale_tol, max_iter, "ε = 0")
    if eps == 0.0:
        m = m0
    else:
        done, step, n_steps = 0.0, eps, 0
        while done < eps:
            target = min(eps, done + step)
            m = concentric_mesh(bearing, target, grid)
            try:
                xn, yn, its, norm = _newton(x, bearing, m, lam, flow, scale_tol, max_iter,
                                            f"ε = {target:.6g}, Λ = {lam:g}")
            except ReynoldsConvergenceError as exc:
                n_steps += 1
                if n_steps > max_continuation or step < 1e-4:
                    floor = _line_feed_floor(bearing)
                    if x[:nt].min() < floor * (1.0 + 1e-2):
                        raise ReynoldsConvergenceError(
                            f"{exc}: at ε = {done:.6g} the film at the feed line is down to P_c = {x[:nt].min():.4g}, "
                            f"where the hole pressure of the line-feed relation P_d² = 1 + λ(P_c² − 1) reaches zero "
                            f"(λ = {bearing.line_feed_factor:g} > 1 has no real P_d below P_c = √(1 − 1/λ) = {floor:.4g}): "
                            "the line-feed correction does not reach a film this far below ambient") from exc
                    raise
                step *= 0.5
                continue
            x, y, done = xn, yn, target
            step *= 2.0                     # a step that converged: try a longer one next
            n_steps += 1
            if n_steps > max_continuation:
                raise ReynoldsConvergenceError(
                    f"ε-continuation needed more than {max_continuation} steps "
                    f"(reached ε = {done:.6g} of {eps:.6g}); max residual {norm:.3e}")
    return solution_of(bearing, lam, eps, grid, m, x, y, its, norm)


def solution_of(bearing: ReynoldsBearing, lam: float, eps: float, grid: ReynoldsGrid, m: Mesh, x: np.ndarray,
                y: np.ndarray, iterations: int, residual_norm: float) -> ReynoldsSolution:
    """The :class:`ReynoldsSolution` of a converged Newton state (P at the unknown nodes ``x``, its unknowns ``y``).

    The feed flow and the hole pressure come from the unknowns Newton converged in (:func:`feed_in_deficit`),
    which the feed-line pressure :math:`P_c` holds to round-off only: near ambient supply the deficit is ~10⁻¹⁴.

    Examples
    --------
    The record of the concentric film (which carries no load, so has no attitude angle):

    >>> import numpy as np
    >>> from gbcore.theory.reynolds import (ReynoldsBearing, ReynoldsGrid, concentric_mesh,
    ...                                     concentric_profile, deficit_of, solution_of)
    >>> b, grid = ReynoldsBearing(1.0, 5.0, 1.0), ReynoldsGrid(24, 6)
    >>> m = concentric_mesh(b, 0.0, grid)
    >>> x = np.repeat(concentric_profile(b, m.zeta[:6]), 24)
    >>> y = x.copy()
    >>> y[:24] = deficit_of(b, x[:24])          # the feed line's unknown
    >>> s = solution_of(b, 0.0, 0.0, grid, m, x, y, 0, 0.0)
    >>> round(s.load, 4), s.attitude_angle, round(s.feed_flow, 4)
    (0.0, nan, 10.7557)
    """
    nt, nz = grid.n_theta, grid.n_zeta
    P = np.ones((nt, nz + 1))
    P[:, :nz] = x.reshape(nz, nt).T
    fr, ft = film_forces(P, m.theta, m.zeta)
    if bearing.hydrodynamic:
        s, _, pd = feed_source(bearing, m, P[:, 0], None)
    else:
        _, _, s, _, pd = feed_in_deficit(bearing, m, y[:nt])
    return ReynoldsSolution(
        bearing=bearing, compressibility=lam, eccentricity=eps, grid=grid,
        theta=m.theta, zeta=m.zeta, pressure=P, radial_force=fr, tangential_force=ft,
        load=math.hypot(fr, ft),
        attitude_angle=math.atan2(-ft, fr) if eps > 0.0 else math.nan,
        feed_flow=float(np.sum(s) * m.dtheta),
        end_flow=end_flow(P, m.theta, m.zeta, eps), hole_pressure=pd,
        iterations=iterations, residual_norm=residual_norm)
