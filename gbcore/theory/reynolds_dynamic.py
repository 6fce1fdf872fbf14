"""Dynamic coefficients of the full, nonlinear film: the steady Reynolds solution perturbed in frequency.

The film of :mod:`gbcore.theory.film` (Lund's linearized ph theory) is exact only as
ε₀ → 0.  Here the *full* steady finite-volume solution of :mod:`gbcore.theory.reynolds`
is perturbed instead: a small harmonic journal motion about the steady position, at
the whirl frequency ratio γ, gives a complex linear system for the perturbation
pressure on the same grid, and from it the film impedance Z̄ = K̄ + jγC̄ at any ε₀, Λ, γ,
in exactly the convention of :func:`gbcore.theory.film.film_impedance`.

The time-dependent Reynolds equation
------------------------------------
In fixed axes through the steady journal position (x along the steady line of centres
towards the journal displacement, y 90° ahead in the sense of rotation, θ from the
maximum film of the steady state in the sense of rotation), the dimensionless,
isothermal, compressible Reynolds equation (thesis eq. 2.1.11, fixed axes, τ = ωt) is

.. math::

    \\nabla\\!\\cdot\\!\\big(PH^3\\nabla P\\big) = \\Lambda\\,\\frac{\\partial (PH)}{\\partial\\theta}
    + 2\\Lambda\\,\\frac{\\partial (PH)}{\\partial\\tau},\\qquad
    H = 1 + e_x\\cos\\theta + e_y\\sin\\theta ,

with (:math:`e_x`, :math:`e_y`) the journal displacement relative to the bearing in clearances
(steady state: e = (ε₀, 0)), P = 1 at the end ζ = δ and the line-source feed of
eq. 2.3.16 at ζ = 0 (orifice: flow area fixed; inherent: curtain area ∝ H).  On the
finite-volume grid of :func:`gbcore.theory.reynolds.solve_reynolds` this is, per unit
cell area, R(P; e) + 2Λ d(P H)/dτ = 0 with R the steady residual.

The perturbation problem
------------------------
With e = (ε₀, 0) + δe :math:`e^{sτ}`, P = P₀ + δP :math:`e^{sτ}` and first order in δ,

.. math::

    \\big(J_P + 2\\Lambda s\\,\\mathrm{diag}(H_0)\\big)\\,\\delta P
    = -\\Big(\\frac{\\partial R}{\\partial e} + 2\\Lambda s\\,\\mathrm{diag}(P_0)\\,
    \\frac{\\partial H}{\\partial e}\\Big)\\,\\delta e ,

where :math:`J_P` is the steady solver's analytic Jacobian (it already holds the feed's
dependence on the hole pressure, choked or not, forward or reverse flow) and ∂R/∂e holds
the film thickness in the Couette and Poiseuille fluxes and, for inherent feed, in the
restrictor's curtain area.  The film force on the journal, ÷ :math:`p_a` LD, is
F = (1/2δ)∫∫P(cos θ, sin θ) dθ dζ (eqs 2.3.25b-2.3.26: F = −(:math:`f_r`, :math:`f_t`)), so that

.. math::

    \\bar Z(s) = -\\frac{\\partial F}{\\partial e},\\qquad \\bar Z(j\\gamma) = \\bar K + j\\gamma\\bar C .

**Python's 1j is the time unit j** (:math:`e^{jγτ}`), as in :mod:`gbcore.theory.film`.  s is the
Laplace exponent of :math:`e^{sτ}`: s = jγ is steady whirl, a complex s off the imaginary axis
is a growing or decaying whirl (used for the eigenvalues of the rotor system,
:func:`mode_eigenvalue`).  At γ = 0, K̄ is the derivative of the discrete steady force
(:math:`∂f_r/∂ε_0`, :math:`∂f_t/∂ε_0` in the first column, the rotation terms :math:`−f_t/ε_0`, :math:`f_r/ε_0`
in the second)
and C̄ is the exact limit dZ̄/ds at s = 0.

Everything is dimensionless in the thesis' groups.

Examples
--------
>>> from gbcore.theory.reynolds import ReynoldsBearing, ReynoldsGrid
>>> lin = linearize(ReynoldsBearing(1.0, 5.0, 1.0), 1.0, 0.0, ReynoldsGrid(24, 6))
>>> K, C = lin.coefficients(0.5)
>>> bool(abs(K[0, 0] - K[1, 1]) < 1e-9 and abs(K[0, 1] + K[1, 0]) < 1e-9)   # isotropic at ε₀ = 0
True

>>> from gbcore.theory.film import FilmParameters
>>> from gbcore.theory.reynolds import ReynoldsGrid
>>> from gbcore.theory.reynolds_dynamic import full_dynamic_coefficients
>>> p = FilmParameters(supply_pressure=5.0, length_to_diameter=1.0,
...                    feeding_parameter=1.0)
>>> K, C = full_dynamic_coefficients(p, 1.0, 0.2, [0.5], grid=ReynoldsGrid(24, 6))
>>> K.shape
(1, 2, 2)
"""
from __future__ import annotations

import dataclasses
import math
from dataclasses import dataclass, field

import numpy as np
import scipy.sparse as sp
from scipy.sparse.linalg import splu

from . import film as _film
from .stability.records import composes
from .stability.thresholds import Threshold
from .checks import check_number
from .reynolds import (ReynoldsBearing, ReynoldsConvergenceError, ReynoldsGrid, ReynoldsSolution, feed_source,
                       restrictor_flow, Mesh, newton_solve, residual_and_jacobian, solve_reynolds, solution_of, _newton)

__all__ = ["BOOK_GRID", "FilmLinearization", "FullFilm", "FullFilmThreshold", "bearing_of", "linearize",
           "full_dynamic_coefficients", "full_film_impedance", "general_mesh", "thickness_derivative",
           "force_rows", "solve_general", "polish_threshold", "full_film_thresholds", "mode_eigenvalue",
           "ModeEigenvalue", "least_stable_mode", "steady_from", "threshold_sweep", "ThresholdSweep", "gap_crossing", "half_grid", "extrapolate",
           "converged_threshold"]

#: the book's grid for the full-film dynamics (thresholds and orbits), coarser than the steady
#: comparison grid (96 × 24).  The scheme is second order: on this grid alone the design bearing's
#: threshold Λ is 0.5 % below its grid limit and an orbit's growth rate 2-3 % off, while the
#: threshold extrapolated from this grid and its half grid (:func:`converged_threshold`) agrees
#: with the one from 96 × 24 and 48 × 12 to 1e-5 (:func:`gbcore.verify.full_film.threshold_grid_convergence`).
BOOK_GRID = ReynoldsGrid(48, 12)


# --------------------------------------------------------------------------- parameters

def bearing_of(params) -> ReynoldsBearing:
    """The :class:`~gbcore.theory.reynolds.ReynoldsBearing` of a film (a ReynoldsBearing is returned as is).

    A :class:`gbcore.theory.film.FilmParameters` has a full-equation counterpart only for
    the clean reference theory with k = 1.4 (the full solver's restrictor); anything else
    is a ValueError.

    Examples
    --------
    >>> from gbcore.theory.film import PRINTOUT_HYPOTHESIS, FilmParameters
    >>> from gbcore.theory.reynolds_dynamic import bearing_of
    >>> b = bearing_of(FilmParameters(5.0, 1.0, 1.0, line_feed_factor=1.5))
    >>> b.supply_pressure, b.feed, b.line_feed_factor
    (5.0, 'orifice', 1.5)
    >>> bearing_of(b) is b
    True
    >>> bearing_of(FilmParameters(5.0, 1.0, 1.0, film_model=PRINTOUT_HYPOTHESIS))
    Traceback (most recent call last):
        ...
    ValueError: params.film_model = 'printout hypothesis (H1+H2)': the full Reynolds film models the clean theory only (valid: gbcore.theory.film.REFERENCE)
    """
    if isinstance(params, ReynoldsBearing):
        return params
    if not isinstance(params, _film.FilmParameters):
        raise ValueError(f"params must be a FilmParameters or a ReynoldsBearing; got {type(params).__name__}")
    if not params.film_model.is_reference:
        raise ValueError(f"params.film_model = {params.film_model.name!r}: the full Reynolds film models the clean "
                         "theory only (valid: gbcore.theory.film.REFERENCE)")
    if params.adiabatic_exponent != 1.4:
        raise ValueError(f"params.adiabatic_exponent = {params.adiabatic_exponent!r}: the full film uses k = 1.4 "
                         "(valid range: 1.4)")
    if params.discharge_coefficient > 1.0:
        raise ValueError(f"params.discharge_coefficient = {params.discharge_coefficient!r}: the full film needs "
                         "0 < C_D <= 1")
    return ReynoldsBearing(params.length_to_diameter, params.supply_pressure, params.feeding_parameter,
                           params.feed, params.discharge_coefficient, params.line_feed_factor)


def _grid(grid) -> ReynoldsGrid:
    if not isinstance(grid, ReynoldsGrid):
        raise ValueError(f"grid must be a ReynoldsGrid; got {type(grid).__name__}")
    return grid


# --------------------------------------------------------------------------- the discrete operators

def general_mesh(bearing: ReynoldsBearing, ex: float, ey: float, grid: ReynoldsGrid) -> Mesh:
    """The finite-volume mesh of :mod:`gbcore.theory.reynolds` with H = 1 + :math:`e_x` cos θ + :math:`e_y` sin θ.

    θ is measured from the steady maximum film (the −x direction); (:math:`e_x`, :math:`e_y`) is the journal
    displacement relative to the bearing in clearances, in the fixed (x, y) axes.

    Examples
    --------
    >>> from gbcore.theory.reynolds import ReynoldsBearing, ReynoldsGrid
    >>> from gbcore.theory.reynolds_dynamic import general_mesh
    >>> m = general_mesh(ReynoldsBearing(1.0, 5.0, 1.0), 0.3, 0.4, ReynoldsGrid(24, 6))
    >>> print(m.h[[0, 6, 12, 18]].round(4))           # H at θ = 0, π/2, π, 3π/2
    [1.3 1.4 0.7 0.6]
    """
    nt, nz = grid.n_theta, grid.n_zeta
    dth = 2.0 * math.pi / nt
    theta = dth * np.arange(nt)
    zeta = np.linspace(0.0, bearing.length_to_diameter, nz + 1)
    dz = zeta[1] - zeta[0]
    w = np.full(nz, dz)
    w[0] = 0.5 * dz
    tf = theta + 0.5 * dth
    return Mesh(theta, zeta, dth, dz, 1.0 + ex * np.cos(theta) + ey * np.sin(theta),
                 1.0 + ex * np.cos(tf) + ey * np.sin(tf), w)


def thickness_derivative(x: np.ndarray, bearing: ReynoldsBearing, m: Mesh, lam: float, flow) -> np.ndarray:
    """∂R/∂(:math:`e_x`, :math:`e_y`), shape (N, 2): the steady residual's dependence on the film thickness.

    R is the residual of :func:`gbcore.theory.reynolds.residual_and_jacobian` (flux divergence
    per unit cell area, unknowns ordered :math:`k = j n_θ + i`).  H enters the circumferential flux
    through its face values, the axial flux and (inherent feed only) the restrictor's
    curtain area through its node values; :math:`∂H/∂e_x` = cos θ, :math:`∂H/∂e_y` = sin θ.

    Examples
    --------
    The derivative agrees with the steady residual differenced in :math:`e_x`:

    >>> import numpy as np
    >>> from gbcore.theory.reynolds import (ReynoldsBearing, ReynoldsGrid, residual_and_jacobian,
    ...                                     restrictor_flow, solve_reynolds)
    >>> from gbcore.theory.reynolds_dynamic import general_mesh, thickness_derivative
    >>> b, g = ReynoldsBearing(1.0, 5.0, 1.0), ReynoldsGrid(24, 6)
    >>> x = solve_reynolds(b, 1.0, 0.3, g).pressure[:, :6].T.ravel()
    >>> flow = restrictor_flow(b)
    >>> d = thickness_derivative(x, b, general_mesh(b, 0.3, 0.0, g), 1.0, flow)
    >>> r = [residual_and_jacobian(x, b, general_mesh(b, e, 0.0, g), 1.0, flow, False)[0]
    ...      for e in (0.3 - 1e-6, 0.3 + 1e-6)]
    >>> d.shape, bool(abs((r[1] - r[0]) / 2e-6 - d[:, 0]).max() < 1e-6 * abs(d).max())
    ((144, 2), True)
    """
    nt, nz = m.theta.size, m.w.size
    P = np.ones((nt, nz + 1))
    P[:, :nz] = x.reshape(nz, nt).T
    Pu = P[:, :nz]
    Pn = np.roll(Pu, -1, axis=0)
    hf = m.hf[:, None]
    h = m.h[:, None]
    dF = lam * 0.5 * (Pu + Pn) - 3.0 * hf ** 2 * (Pn * Pn - Pu * Pu) / (2.0 * m.dtheta)   # dF_{i+1/2}/dhf_i
    dG = -3.0 * h ** 2 * (P[:, 1:] ** 2 - P[:, :-1] ** 2) / (2.0 * m.dzeta)             # dG_{j+1/2}/dh_i
    if bearing.feed == "inherent" and not bearing.hydrodynamic:
        s, _, _ = feed_source(bearing, m, P[:, 0], flow)
        ds = s / m.h
    else:
        ds = np.zeros(nt)
    dGin = np.concatenate([ds[:, None], dG[:, :-1]], axis=1)
    w = m.w[None, :]
    area = w * m.dtheta
    tf = m.theta + 0.5 * m.dtheta
    out = np.empty((nt * nz, 2))
    for k, (node, face) in enumerate(((np.cos(m.theta), np.cos(tf)), (np.sin(m.theta), np.sin(tf)))):
        Fk = dF * face[:, None]
        dR = (w * (Fk - np.roll(Fk, 1, axis=0)) + m.dtheta * (dG - dGin) * node[:, None]) / area
        out[:, k] = dR.T.ravel()
    return out


def force_rows(m: Mesh) -> tuple[np.ndarray, np.ndarray]:
    """(rows (2, N), end (2,)): the film force on the journal ÷ :math:`p_a` LD is F = rows @ x + end.

    F = (1/2δ) :math:`∫_0^δ ∫_0^{2π}` P (cos θ, sin θ) dθ dζ over the half bearing (= −(:math:`f_r`, :math:`f_t`) of eqs
    2.3.25b-2.3.26), with the rules of :func:`gbcore.theory.reynolds.film_forces`: periodic
    rectangle in θ, trapezoid in ζ; ``end`` is the ambient row P = 1 (zero to round-off).

    Examples
    --------
    The rows give the film force of a steady solution, −(:math:`f_r`, :math:`f_t`):

    >>> from gbcore.theory.reynolds import ReynoldsBearing, ReynoldsGrid, solve_reynolds
    >>> from gbcore.theory.reynolds_dynamic import force_rows, general_mesh
    >>> b, g = ReynoldsBearing(1.0, 5.0, 1.0), ReynoldsGrid(24, 6)
    >>> s = solve_reynolds(b, 1.0, 0.3, g)
    >>> rows, end = force_rows(general_mesh(b, 0.3, 0.0, g))
    >>> print((rows @ s.pressure[:, :6].T.ravel() + end).round(4))
    [-0.5255  0.0336]
    >>> round(s.radial_force, 4), round(s.tangential_force, 4)
    (0.5255, -0.0336)
    """
    nz = m.w.size
    delta = float(m.zeta[-1])
    wz = np.full(nz + 1, m.dzeta)
    wz[0] = wz[-1] = 0.5 * m.dzeta
    c, s = np.cos(m.theta), np.sin(m.theta)
    scale = m.dtheta / (2.0 * delta)
    rows = np.vstack([np.outer(wz[:nz], c).ravel(), np.outer(wz[:nz], s).ravel()]) * scale
    end = np.array([c.sum(), s.sum()]) * wz[-1] * scale
    return rows, end


def solve_general(bearing: ReynoldsBearing, compressibility: float, ex: float, ey: float, grid: ReynoldsGrid,
                  x0: np.ndarray, tol: float = 1e-12, max_iter: int = 30) -> np.ndarray:
    """Steady pressure unknowns (N,) at the displacement (:math:`e_x`, :math:`e_y`), by Newton from ``x0`` (a nearby
    solution).

    Used for the finite-difference checks of the dynamic coefficients: it solves the same
    discrete equations as :func:`gbcore.theory.reynolds.solve_reynolds`, on the mesh of
    :func:`general_mesh`.

    Examples
    --------
    The bearing is round: displaced along y instead of x, the journal feels the same force turned by 90°:

    >>> import math
    >>> from gbcore.theory.reynolds import ReynoldsBearing, ReynoldsGrid, solve_reynolds
    >>> from gbcore.theory.reynolds_dynamic import force_rows, general_mesh, solve_general
    >>> b, g = ReynoldsBearing(1.0, 5.0, 1.0), ReynoldsGrid(24, 6)
    >>> s = solve_reynolds(b, 1.0, 0.3, g)
    >>> x = solve_general(b, 1.0, 0.0, 0.3, g, s.pressure[:, :6].T.ravel())
    >>> rows, end = force_rows(general_mesh(b, 0.0, 0.3, g))
    >>> F = rows @ x + end
    >>> print(F.round(4), round(math.hypot(*F), 4), round(s.load, 4))
    [-0.0336 -0.5255] 0.5265 0.5265
    """
    m = general_mesh(bearing, ex, ey, grid)
    flow = None if bearing.hydrodynamic else restrictor_flow(bearing)
    scale = tol * max(1.0, bearing.supply_pressure ** 2, compressibility)
    x, _, _ = newton_solve(np.asarray(x0, float), bearing, m, compressibility, flow, scale, max_iter,
                      f"e = ({ex:g}, {ey:g})")
    return x


def steady_from(bearing: ReynoldsBearing, compressibility: float, eccentricity: float, grid: ReynoldsGrid,
                x0: np.ndarray | None = None, tol: float = 1e-10) -> ReynoldsSolution:
    """The steady solution of :func:`gbcore.theory.reynolds.solve_reynolds`, by Newton from a nearby solution ``x0``.

    The same discrete equations and tolerance; ``x0`` (the pressure unknowns of a solution
    at a nearby Λ, ε₀) saves the concentric start and the ε-continuation.  Falls back to
    :func:`~gbcore.theory.reynolds.solve_reynolds` when ``x0`` is None or Newton fails from it.

    Examples
    --------
    >>> from gbcore.theory.reynolds import ReynoldsBearing, ReynoldsGrid, solve_reynolds
    >>> from gbcore.theory.reynolds_dynamic import steady_from
    >>> b, g = ReynoldsBearing(1.0, 5.0, 1.0), ReynoldsGrid(24, 6)
    >>> near = solve_reynolds(b, 1.0, 0.3, g).pressure[:, :6].T.ravel()
    >>> s = steady_from(b, 1.0, 0.35, g, near)          # from ε = 0.3 to 0.35
    >>> round(s.load, 4), round(solve_reynolds(b, 1.0, 0.35, g).load, 4)
    (0.6302, 0.6302)
    """
    if x0 is None:
        return solve_reynolds(bearing, compressibility, eccentricity, grid, tol=tol)
    lam, eps = float(compressibility), float(eccentricity)
    m = general_mesh(bearing, eps, 0.0, grid)
    flow = None if bearing.hydrodynamic else restrictor_flow(bearing)
    scale = tol * max(1.0, bearing.supply_pressure ** 2, lam)
    try:
        x, y, its, norm = _newton(np.asarray(x0, float), bearing, m, lam, flow, scale, 30, f"ε = {eps:g}, Λ = {lam:g}")
    except ReynoldsConvergenceError:
        return solve_reynolds(bearing, lam, eps, grid, tol=tol)
    return solution_of(bearing, lam, eps, grid, m, x, y, its, norm)


# --------------------------------------------------------------------------- the linearized full film

@dataclass(frozen=True, eq=False)
class FilmLinearization:
    """The full film linearized about one steady state: the operators of the perturbation problem.

    Attributes
    ----------
    steady : ReynoldsSolution
        The steady full solution (e = (ε₀, 0)).
    jacobian : scipy.sparse.csc_matrix
        :math:`J_P` = ∂R/∂P (N × N) of the steady solver.
    thickness : ndarray (N, 2)
        ∂R/∂(:math:`e_x`, :math:`e_y`) (:func:`thickness_derivative`).
    film : ndarray (N,)
        H₀ at the unknown nodes.
    pressure : ndarray (N,)
        P₀ at the unknown nodes.
    modes : ndarray (N, 2)
        ∂H/∂(:math:`e_x`, :math:`e_y`) = (cos θ, sin θ) at the unknown nodes.
    rows : ndarray (2, N)
        Force rows of :func:`force_rows`.

    Examples
    --------
    Built by :func:`linearize`:

    >>> from gbcore.theory.reynolds import ReynoldsBearing, ReynoldsGrid
    >>> from gbcore.theory.reynolds_dynamic import linearize
    >>> lin = linearize(ReynoldsBearing(1.0, 5.0, 1.0), 1.0, 0.3, ReynoldsGrid(24, 6))
    >>> lin.jacobian.shape, lin.thickness.shape, lin.eccentricity
    ((144, 144), (144, 2), 0.3)
    >>> lin.perturbation(0.5j).shape                   # δP per unit δe_x and δe_y
    (144, 2)
    >>> print(lin.impedance(0.5j).round(4))            # Z̄ at γ = 0.5
    [[ 2.0316+0.1119j  0.1029-0.0354j]
     [-0.1128+0.0334j  1.7664+0.1015j]]
    """

    steady: ReynoldsSolution
    jacobian: sp.csc_matrix = field(repr=False)
    thickness: np.ndarray = field(repr=False)
    film: np.ndarray = field(repr=False)
    pressure: np.ndarray = field(repr=False)
    modes: np.ndarray = field(repr=False)
    rows: np.ndarray = field(repr=False)
    _lu0: list = field(default_factory=list, repr=False)
    _pattern: list = field(default_factory=list, repr=False)

    @property
    def compressibility(self) -> float:
        return self.steady.compressibility

    @property
    def eccentricity(self) -> float:
        return self.steady.eccentricity

    def _system(self, s):
        lam = self.compressibility
        pattern = self._diagonal()
        if pattern is None or s == 0:
            A = self.jacobian + sp.diags(2.0 * lam * s * self.film)
        else:                                   # J_P's own CSC arrays, s added on the diagonal: no sparse sum
            J, k = pattern
            data = J.data.astype(complex)
            data[k] += 2.0 * lam * s * self.film
            A = sp.csc_matrix((data, J.indices, J.indptr), shape=J.shape)
        b = -(self.thickness + 2.0 * lam * s * self.pressure[:, None] * self.modes)
        return A, b

    def _diagonal(self):
        """(:math:`J_P` in sorted CSC, the positions of its diagonal in ``data``), or None if a diagonal entry is not
        stored."""
        if not self._pattern:
            J = self.jacobian.tocsc(copy=True)
            J.sort_indices()
            n = J.shape[0]
            k = np.full(n, -1)
            for j in range(n):
                lo, hi = J.indptr[j], J.indptr[j + 1]
                hit = np.nonzero(J.indices[lo:hi] == j)[0]
                if hit.size:
                    k[j] = lo + hit[0]
            self._pattern.append((J, k) if np.all(k >= 0) else None)
        return self._pattern[0]

    def _lu(self, s):
        if s == 0.0:
            if not self._lu0:
                self._lu0.append(splu(self.jacobian.tocsc()))
            return self._lu0[0]
        A, _ = self._system(s)
        return splu(A.tocsc())

    def perturbation(self, s) -> np.ndarray:
        """δP per unit δe, shape (N, 2) (complex unless s = 0): column k answers a unit δe_k."""
        s = complex(s)
        if s == 0:
            _, b = self._system(0.0)
            return self._lu(0.0).solve(b)
        A, b = self._system(s)
        return splu(A.tocsc()).solve(b.astype(complex))

    def impedance(self, s) -> np.ndarray:
        """Z̄(s) = −∂F/∂e (2 × 2, complex) for the motion δe :math:`e^{sτ}`; s = jγ (Python 1j) is whirl at γ."""
        return -(self.rows @ self.perturbation(complex(s)))

    def impedance_and_derivative(self, s) -> tuple[np.ndarray, np.ndarray]:
        """Z̄(s) and dZ̄/ds (both 2 × 2 complex), with one factorisation."""
        s = complex(s)
        lam = self.compressibility
        if s == 0:
            _, b = self._system(0.0)
            lu = self._lu(0.0)
        else:
            A, b = self._system(s)
            lu = splu(A.tocsc())
            b = b.astype(complex)
        dx = lu.solve(b)
        # (A + sB) δx = b0 + s b1  →  (A + sB) δx' = b1 − B δx
        rhs = -2.0 * lam * (self.pressure[:, None] * self.modes + self.film[:, None] * dx)
        ddx = lu.solve(rhs)
        return -(self.rows @ dx).astype(complex), -(self.rows @ ddx).astype(complex)

    def impedances(self, s) -> np.ndarray:
        """Z̄(s) at many s (any shape), shape s.shape + (2, 2), complex: :meth:`impedance` at each.

        One sparse factorisation per s; at s = 0 the steady Jacobian's (cached).  (An
        eigendecomposition shared by every s was tried: on a loaded machine its dense
        O(N³) step cost more than the sparse solves it saves, already at N = 144.)
        """
        s = np.asarray(s, dtype=complex)
        out = np.empty(s.shape + (2, 2), dtype=complex)
        for idx in np.ndindex(s.shape):
            out[idx] = self.impedance(s[idx])
        return out

    def coefficients(self, gamma: float) -> tuple[np.ndarray, np.ndarray]:
        """(K̄, C̄), real 2 × 2, at the frequency ratio γ ≥ 0: Z̄(jγ) = K̄ + jγC̄.

        At γ = 0, C̄ is the exact limit dZ̄/ds (no small-γ differencing).
        """
        g = check_number("gamma γ (frequency ratio)", gamma)
        if g == 0.0:
            z, dz = self.impedance_and_derivative(0.0)
            return z.real.copy(), dz.real.copy()
        z = self.impedance(1j * g)
        return z.real.copy(), z.imag / g


def linearize(bearing, compressibility: float, eccentricity: float, grid: ReynoldsGrid = BOOK_GRID,
              steady: ReynoldsSolution | None = None) -> FilmLinearization:
    """Linearize the full film about its steady state at (Λ, ε₀) (thesis eq. 2.1.11 perturbed).

    Parameters
    ----------
    bearing : ReynoldsBearing or gbcore.theory.film.FilmParameters
        The bearing (a FilmParameters is converted by :func:`bearing_of`).
    compressibility : float
        Λ > 0 (Λ = 0 has no squeeze term and no dynamics).
    eccentricity : float
        ε₀ in [0, 1).
    grid : ReynoldsGrid
        Finite-volume grid (:data:`BOOK_GRID` by default).
    steady : ReynoldsSolution, optional
        A steady solution already computed at (Λ, ε₀) on ``grid``.

    Returns
    -------
    FilmLinearization

    Examples
    --------
    >>> from gbcore.theory.reynolds import ReynoldsBearing, ReynoldsGrid
    >>> from gbcore.theory.reynolds_dynamic import linearize
    >>> lin = linearize(ReynoldsBearing(1.0, 5.0, 1.0), 1.0, 0.3, ReynoldsGrid(24, 6))
    >>> K, C = lin.coefficients(0.5)
    >>> print(K.round(4))
    [[ 2.0316  0.1029]
     [-0.1128  1.7664]]
    >>> print(C.round(4))
    [[ 0.2238 -0.0707]
     [ 0.0668  0.2029]]
    """
    b = bearing_of(bearing)
    g = _grid(grid)
    lam = check_number("compressibility Λ", compressibility, low_open=True)
    eps = check_number("eccentricity ε₀", eccentricity, high=1.0, high_open=True)
    if steady is None:
        steady = solve_reynolds(b, lam, eps, g)
    elif (steady.grid != g or steady.bearing != b or steady.compressibility != lam
          or steady.eccentricity != eps):
        raise ValueError("steady must be the solution at the same bearing, Λ, ε₀ and grid")
    nz = g.n_zeta
    m = general_mesh(b, eps, 0.0, g)
    flow = None if b.hydrodynamic else restrictor_flow(b)
    x = steady.pressure[:, :nz].T.ravel()
    _, J = residual_and_jacobian(x, b, m, lam, flow)
    dR = thickness_derivative(x, b, m, lam, flow)
    rows, _ = force_rows(m)
    modes = np.column_stack([np.tile(np.cos(m.theta), nz), np.tile(np.sin(m.theta), nz)])
    return FilmLinearization(steady, J.tocsc(), dR, np.tile(m.h, nz), x.copy(), modes, rows)


def full_dynamic_coefficients(params, compressibility: float, eps0: float, gamma,
                              grid: ReynoldsGrid = BOOK_GRID) -> tuple[np.ndarray, np.ndarray]:
    """K̄ and C̄ of the full film (..., 2, 2) at (Λ, ε₀) for each γ, as :func:`gbcore.theory.film.dynamic_coefficients`.

    Same axes (x along the steady line of centres, y 90° ahead), same normalisation
    (K̄ = kC/(:math:`p_a` LD), C̄ = cCω/(:math:`p_a` LD)).

    Examples
    --------
    >>> from gbcore.theory.film import FilmParameters
    >>> from gbcore.theory.reynolds import ReynoldsGrid
    >>> from gbcore.theory.reynolds_dynamic import full_dynamic_coefficients
    >>> p = FilmParameters(supply_pressure=5.0, length_to_diameter=1.0, feeding_parameter=1.0,
    ...                    line_feed_factor=1.5)
    >>> K, C = full_dynamic_coefficients(p, 1.0, 0.3, 0.5, grid=ReynoldsGrid(24, 6))
    >>> print(K.round(4))
    [[ 1.825   0.1112]
     [-0.1365  1.7034]]
    >>> K, C = full_dynamic_coefficients(p, 1.0, 0.3, [0.0, 0.5], grid=ReynoldsGrid(24, 6))
    >>> K.shape, C.shape
    ((2, 2, 2), (2, 2, 2))
    """
    lin = linearize(params, compressibility, eps0, grid)
    gam = np.atleast_1d(np.asarray(gamma, dtype=float))
    K = np.empty(gam.shape + (2, 2))
    C = np.empty(gam.shape + (2, 2))
    for idx in np.ndindex(gam.shape):
        K[idx], C[idx] = lin.coefficients(float(gam[idx]))
    if np.ndim(gamma) == 0:
        return K[0], C[0]
    return K, C


def full_film_impedance(params, compressibility: float, eps0: float, gamma,
                        grid: ReynoldsGrid = BOOK_GRID) -> np.ndarray:
    """Z̄ = K̄ + jγC̄ of the full film (..., 2, 2), complex: **Python's 1j is the time unit j**.

    Examples
    --------
    >>> from gbcore.theory.film import FilmParameters
    >>> from gbcore.theory.reynolds import ReynoldsGrid
    >>> from gbcore.theory.reynolds_dynamic import full_film_impedance
    >>> p = FilmParameters(5.0, 1.0, 1.0, line_feed_factor=1.5)
    >>> Z = full_film_impedance(p, 1.0, 0.3, [0.0, 0.5], grid=ReynoldsGrid(24, 6))
    >>> Z.shape
    (2, 2, 2)
    >>> print(Z[1].round(4))                           # K̄ + jγC̄ at γ = 0.5
    [[ 1.825 +0.1431j  0.1112-0.0369j]
     [-0.1365+0.041j   1.7034+0.1093j]]
    """
    K, C = full_dynamic_coefficients(params, compressibility, eps0, gamma, grid)
    return K + 1j * np.asarray(gamma, dtype=float)[..., None, None] * C


# --------------------------------------------------------------------------- the full film on a speed line

@dataclass(frozen=True, eq=False)
class FullFilm:
    """The full film along a speed line, with the interface of :class:`gbcore.theory.stability.LoadedFilm`.

    ε₀(Λ) comes from the full steady load balance, the full film's W̄(ε₀; Λ) = W̄ (or is held fixed),
    and Z̄(Λ, γ) from :class:`FilmLinearization` at that ε₀, so that
    :func:`gbcore.theory.stability.thresholds` and everything built on it accept it.  Each
    new Λ costs a few steady solves and each (Λ, γ) a sparse complex solve: use it for
    polishing (:func:`polish_threshold`) rather than for the grid search.

    Parameters
    ----------
    params : gbcore.theory.film.FilmParameters
        The film (the clean film model); its ``increments`` only set the linearized
        starting guess of the load balance.
    load : float, optional
        W̄ = W/(:math:`p_a` LD) > 0.
    eps0 : float, optional
        A fixed ε₀ in [0, 1) instead.
    grid : ReynoldsGrid
        Finite-volume grid (:data:`BOOK_GRID`).

    Examples
    --------
    The design bearing at its load W̄ = 0.2: the full load balance gives ε₀ at each speed:

    >>> from gbcore.theory.film import FilmParameters
    >>> from gbcore.theory.reynolds import ReynoldsGrid
    >>> from gbcore.theory.reynolds_dynamic import FullFilm
    >>> p = FilmParameters(5.0, 1.0, 1.0, line_feed_factor=1.5)
    >>> f = FullFilm(p, load=0.2, grid=ReynoldsGrid(24, 6))
    >>> print(f.eccentricity([0.95, 1.0]).round(4))
    [0.1226 0.1225]
    >>> round(f.steady(1.0).load, 6)
    0.2
    >>> f.impedance(1.0, [0.3, 0.5]).shape
    (2, 2, 2)
    >>> FullFilm(p, load=0.2, eps0=0.1)
    Traceback (most recent call last):
        ...
    ValueError: FullFilm needs exactly one of load (W̄ > 0) or eps0 (ε₀ in [0, 1))
    """

    params: _film.FilmParameters
    load: float | None = None
    eps0: float | None = None
    grid: ReynoldsGrid = BOOK_GRID
    _eps: dict = field(default_factory=dict, repr=False)
    _lin: dict = field(default_factory=dict, repr=False)

    def __post_init__(self):
        bearing_of(self.params)
        _grid(self.grid)
        if (self.load is None) == (self.eps0 is None):
            raise ValueError("FullFilm needs exactly one of load (W̄ > 0) or eps0 (ε₀ in [0, 1))")
        if self.load is not None:
            check_number("load W̄", self.load, low_open=True)
        else:
            check_number("eps0 ε₀", self.eps0, high=1.0, high_open=True)

    @property
    def bearing(self) -> ReynoldsBearing:
        return bearing_of(self.params)

    # ---- steady state
    def _guess(self, lam: float) -> float:
        if len(self._eps) >= 2:             # the two nearest full-film balances, linear in log Λ
            (l0, e0), (l1, e1) = sorted(self._eps.items(), key=lambda kv: abs(math.log(kv[0] / lam)))[:2]
            if l0 != l1:
                t = math.log(lam / l0) / math.log(l1 / l0)
                if abs(t) <= 2.0:
                    return min(max(e0 + t * (e1 - e0), 1e-6), 0.98)
        lin = float(_film.eccentricity_for_load(self.params, lam, self.load).eccentricity)
        if not self._eps:
            return lin
        near = min(self._eps, key=lambda k: abs(k - lam))
        off = self._eps[near] - float(_film.eccentricity_for_load(self.params, near, self.load).eccentricity)
        return min(max(lin + off, 1e-6), 0.98)

    def _start(self, lam: float):
        """Pressure unknowns of the cached solution nearest Λ (a Newton start), or None."""
        if not self._lin:
            return None
        near = min(self._lin, key=lambda k: abs(k - lam))
        return self._lin[near].pressure

    def _balance(self, lam: float) -> float:
        """ε₀ with the full film's W̄(ε₀; Λ) = W̄: Newton's first step with dW̄/dε₀ from the γ = 0 coefficients, then
        secant.

        dW̄/dε₀ = (:math:`f_r` Z̄xx(0) + :math:`f_t` Z̄yx(0))/W̄ at the starting ε₀; later steps update it by
        the secant through the last two points (while the step is large enough for it to
        be meaningful).  The linearization at the final ε₀ is kept for :meth:`impedance`.
        """
        w_target = float(self.load)
        b = self.bearing
        eps = self._guess(lam)
        x0 = self._start(lam)
        dw = None
        lin = None
        prev = None
        for _ in range(40):
            sol = steady_from(b, lam, eps, self.grid, x0, tol=1e-12)
            x0 = sol.pressure[:, :self.grid.n_zeta].T.ravel()
            w = sol.load
            err = w - w_target
            if dw is None:
                lin = linearize(b, lam, eps, self.grid, steady=sol)
                z0 = lin.impedance(0.0).real
                fr, ft = sol.radial_force, sol.tangential_force
                dw = (fr * z0[0, 0] + ft * z0[1, 0]) / w if w > 0 else math.hypot(z0[0, 0], z0[1, 0])
            elif prev is not None and abs(eps - prev[0]) > 1e-7:
                dw = (w - prev[1]) / (eps - prev[0])
            if not (dw > 0 and math.isfinite(dw)):
                raise ValueError(f"full-film load balance failed at Λ = {lam:g}, W̄ = {w_target:g} "
                                 f"(dW̄/dε₀ = {dw:g} at ε₀ = {eps:g})")
            new = eps - err / dw
            if abs(err) <= 1e-10 * max(1.0, w_target) or abs(new - eps) <= 1e-14:
                if lin is None or lin.eccentricity != eps:
                    lin = linearize(b, lam, eps, self.grid, steady=sol)
                self._lin[lam] = lin
                return eps
            if new >= 0.995:
                new = 0.5 * (eps + 0.995)
            if new <= 0.0:
                new = 0.5 * eps
            prev = (eps, w)
            eps = new
            if eps > 0.99:
                break
        raise ValueError(f"the full film cannot carry load W̄ = {w_target:g} at Λ = {lam:g} "
                         f"(ε₀ would reach 1; P̄s = {self.params.supply_pressure:g})")

    def _ecc(self, lam: float) -> float:
        if self.eps0 is not None:
            return float(self.eps0)
        if lam not in self._eps:
            self._eps[lam] = self._balance(lam)
        return self._eps[lam]

    def eccentricity(self, compressibility) -> np.ndarray:
        """ε₀ at each Λ (array in, array out), from the full steady load balance (cached)."""
        lam = np.asarray(compressibility, dtype=float)
        out = np.array([self._ecc(check_number("compressibility Λ", float(v), low_open=True))
                        for v in lam.ravel()])
        return out.reshape(lam.shape)

    def linearization(self, compressibility: float) -> FilmLinearization:
        """The :class:`FilmLinearization` at Λ and its ε₀ (cached)."""
        lam = check_number("compressibility Λ", float(compressibility), low_open=True)
        eps = self._ecc(lam)
        lin = self._lin.get(lam)
        if lin is None or lin.eccentricity != eps:
            sol = steady_from(self.bearing, lam, eps, self.grid, self._start(lam))
            lin = linearize(self.bearing, lam, eps, self.grid, steady=sol)
            self._lin[lam] = lin
        return lin

    def steady(self, compressibility: float) -> ReynoldsSolution:
        """The steady full solution at Λ and its ε₀."""
        return self.linearization(compressibility).steady

    def impedance_where_defined(self, compressibility, gamma):
        """Z̄ at broadcast (Λ, γ), NaN where the full film has no load-carrying steady state, and the mask of those points.

        The interface of :meth:`gbcore.theory.stability.LoadedFilm.impedance_where_defined`, so that
        :class:`gbcore.theory.stability.ImpedanceGrid` and :func:`gbcore.theory.stability.search_thresholds`
        search the full film itself.  Each distinct Λ costs one load balance (cached) and one Schur form
        shared by all its γ (:meth:`FilmLinearization.impedances`).
        """
        lam, gam = np.broadcast_arrays(np.asarray(compressibility, float), np.asarray(gamma))
        out = np.full(lam.shape + (2, 2), np.nan, dtype=complex)
        bad = np.zeros(lam.shape, dtype=bool)
        for v in np.unique(lam):
            sel = lam == v
            try:
                lin = self.linearization(float(v))
            except ValueError:                    # no load balance (ReynoldsConvergenceError is one too)
                bad[sel] = True
                continue
            out[sel] = lin.impedances(1j * gam[sel].astype(complex))
        return out, bad

    def impedance(self, compressibility, gamma) -> np.ndarray:
        """Z̄ = K̄ + jγC̄ (..., 2, 2) at broadcast (Λ, γ); Python's 1j is the time unit j.

        γ may be complex: Z̄ is then the Laplace-domain impedance at s = jγ (used by
        :func:`mode_eigenvalue`).
        """
        lam, gam = np.broadcast_arrays(np.asarray(compressibility, float), np.asarray(gamma))
        out = np.empty(lam.shape + (2, 2), dtype=complex)
        for idx in np.ndindex(lam.shape):
            out[idx] = self.linearization(float(lam[idx])).impedance(1j * complex(gam[idx]))
        return out


# --------------------------------------------------------------------------- thresholds of the full film

@composes("threshold", Threshold)
@dataclass(frozen=True)
class FullFilmThreshold:
    """A threshold of the full film (see :func:`polish_threshold` and :func:`full_film_thresholds`).

    Attributes
    ----------
    threshold : gbcore.theory.stability.Threshold
        The threshold's own record (its fields read through this one: ``compressibility``, ``gamma``, ``kind``
        — "onset" when det J < 0 of (Re h, Im h) in (Λ, γ), else "cessation" —, ``whirl``, ``mode``,
        ``branch``, ``sleeve_energy_share``, ``eccentricity``, ε₀ of the full load balance, and ``residual``,
        :math:`|h|` at the polished root).
    linearized_compressibility, linearized_gamma, linearized_eccentricity : float
        The linearized threshold it is compared with (the one it started from, or for a threshold
        found by the full film's own search the nearest linearized one of its whirl sense and kind;
        NaN when there is none).
    gap_percent : float
        100 (:math:`Λ_{lin}/Λ_{full}` − 1): positive when the linearized theory puts the threshold too high.
    iterations : int
        Newton iterations.
    grid : tuple
        (:math:`n_θ`, :math:`n_ζ`) of the full film (of the finer grid when extrapolated).
    extrapolated : bool
        True when Λ, γ and ε₀ are Richardson-extrapolated from this grid and the grid of
        half the spacing (:func:`extrapolate`): the scheme is second order, so the
        extrapolated value removes the leading grid error.
    grid_compressibility : tuple
        Λ on each grid used, finest first.

    Examples
    --------
    >>> from gbcore.theory.film import FilmParameters
    >>> from gbcore.theory.reynolds import ReynoldsGrid
    >>> from gbcore.theory.stability import SupportedRotor
    >>> p = FilmParameters(5.0, 1.0, 1.0, line_feed_factor=1.5)      # the design bearing
    >>> rotor = SupportedRotor(524.9, 0.1, 10.0, 10.0)
    >>> from gbcore.theory.reynolds_dynamic import FullFilm, polish_threshold
    >>> from gbcore.theory.stability import LoadedFilm, thresholds
    >>> (start,) = thresholds(LoadedFilm(p, load=0.2), rotor, (0.9, 1.05), (0.1, 0.8))
    >>> t = polish_threshold(FullFilm(p, load=0.2, grid=ReynoldsGrid(24, 6)), rotor, start)
    >>> t.kind, t.whirl, round(t.compressibility, 4), round(t.linearized_compressibility, 4)
    ('onset', 'forward', 0.9558, 0.9795)
    >>> d = t.as_dict()
    >>> d["film"], d["grid"], round(d["gap_percent"], 2)
    ('full', [24, 6], 2.48)
    """

    threshold: Threshold
    linearized_compressibility: float
    linearized_gamma: float
    linearized_eccentricity: float
    gap_percent: float
    iterations: int
    grid: tuple
    extrapolated: bool = False
    grid_compressibility: tuple = ()

    @classmethod
    def of(cls, compressibility, gamma, kind, whirl, mode, branch, sleeve_energy_share, eccentricity, residual,
           *rest, **kw) -> "FullFilmThreshold":
        """A full-film threshold from the fields of its :class:`~gbcore.theory.stability.Threshold` and its own."""
        return cls(Threshold(compressibility, gamma, kind, whirl, mode, branch, sleeve_energy_share, eccentricity,
                             residual), *rest, **kw)

    def as_dict(self) -> dict:
        """The keys of ``Threshold.as_dict()`` (:class:`gbcore.theory.stability.Threshold`), plus the linearized
        counterpart and the gap (None when the full-film threshold has no linearized counterpart)."""
        return {"lambda": self.compressibility, "gamma": self.gamma, "kind": self.kind,
                "mode": f"{self.mode}/{self.branch}", "whirl": self.whirl,
                "sleeve_energy_share": self.sleeve_energy_share, "eps0": self.eccentricity,
                "residual": self.residual, "film": "full",
                "lambda_linearized": _finite_or_none(self.linearized_compressibility),
                "gamma_linearized": _finite_or_none(self.linearized_gamma),
                "eps0_linearized": _finite_or_none(self.linearized_eccentricity),
                "gap_percent": _finite_or_none(self.gap_percent),
                "grid": list(self.grid), "extrapolated": self.extrapolated,
                "lambda_on_grids": [float(v) for v in self.grid_compressibility]}


def _finite_or_none(v):
    v = float(v)
    return v if math.isfinite(v) else None


def _mode_values(film, rotor, k, lam, gam, hl, hg):
    """:math:`h_k` at (Λ, γ), (Λ + hl, γ), (Λ, γ ± hg); Z̄(γ ± hg) = Z̄ ± j hg dZ̄/ds, exact to O(hg²) (Z̄ is analytic
    in s)."""
    from .stability.system import mode_functions

    z, dz = film.linearization(lam).impedance_and_derivative(1j * gam)
    zl = film.linearization(lam + hl).impedance(1j * gam)
    Z = np.array([z, zl, z + 1j * hg * dz, z - 1j * hg * dz])
    lams = np.array([lam, lam + hl, lam, lam])
    gams = np.array([gam, gam, gam + hg, gam - hg])
    return mode_functions(Z, lams, gams, rotor)[:, k]


def polish_threshold(film: FullFilm, rotor, start, tol: float = 1e-7, max_iter: int = 25,
                     step_lambda: float = 1e-4, step_gamma: float = 1e-5, linearized=None) -> FullFilmThreshold:
    """A threshold of the full film, by 2-D Newton in (Λ, γ) from a linearized threshold.

    Solves :math:`h_k(Λ, γ) = 0` for the mode function :math:`h_k` of
    :func:`gbcore.theory.stability.mode_functions` (k the whirl sense of ``start``) with the
    full film's impedance (ε₀ from the full load balance at each Λ); the Jacobian of
    (Re h, Im h) is by differences: forward in Λ (each Λ costs a load balance; relative
    step ``step_lambda``), central in γ (relative step ``step_gamma``, with Z̄(γ ± h) from
    Z̄ and dZ̄/ds at γ, so that it costs no further solve).  The threshold is an onset when det J < 0, a cessation when
    det J > 0, as in :mod:`gbcore.theory.stability.thresholds`.

    Parameters
    ----------
    film : FullFilm
    rotor : gbcore.theory.stability.SupportedRotor
    start : gbcore.theory.stability.Threshold
        The linearized threshold (from :func:`gbcore.theory.stability.thresholds`), or any
        object with ``compressibility``, ``gamma`` and ``whirl`` (a :class:`FullFilmThreshold`
        of another grid, for example).
    tol : float
        Relative step size at which Newton stops.
    linearized : gbcore.theory.stability.Threshold, optional
        The linearized threshold to compare with (default: ``start``).

    Raises
    ------
    ValueError
        When Newton does not converge (the message gives the last iterate).

    Examples
    --------
    >>> from gbcore.theory.film import FilmParameters
    >>> from gbcore.theory.reynolds import ReynoldsGrid
    >>> from gbcore.theory.stability import SupportedRotor
    >>> p = FilmParameters(5.0, 1.0, 1.0, line_feed_factor=1.5)      # the design bearing
    >>> rotor = SupportedRotor(524.9, 0.1, 10.0, 10.0)
    >>> from gbcore.theory.reynolds_dynamic import FullFilm, polish_threshold
    >>> from gbcore.theory.stability import LoadedFilm, thresholds
    >>> (start,) = thresholds(LoadedFilm(p, load=0.2), rotor, (0.9, 1.05), (0.1, 0.8))
    >>> round(float(start.compressibility), 4)         # the linearized film's onset
    0.9795
    >>> t = polish_threshold(FullFilm(p, load=0.2, grid=ReynoldsGrid(24, 6)), rotor, start)
    >>> t.kind, round(t.compressibility, 4), round(t.gamma, 4), round(t.eccentricity, 4)
    ('onset', 0.9558, 0.4579, 0.1226)
    """
    from .stability.system import WHIRL_SENSES, mode_shape, null_vector

    if not isinstance(film, FullFilm):
        raise ValueError(f"film must be a FullFilm; got {type(film).__name__}")
    k = WHIRL_SENSES.index(start.whirl)
    lam, gam = float(start.compressibility), float(start.gamma)
    J = None
    for it in range(1, max_iter + 1):
        hl = step_lambda * lam
        hg = step_gamma * max(gam, 0.05)
        h = _mode_values(film, rotor, k, lam, gam, hl, hg)
        f = np.array([h[0].real, h[0].imag])
        dl = (h[1] - h[0]) / hl
        dg = (h[2] - h[3]) / (2 * hg)
        J = np.array([[dl.real, dg.real], [dl.imag, dg.imag]])
        try:
            step = np.linalg.solve(J, -f)
        except np.linalg.LinAlgError:
            raise ValueError(f"full-film threshold: singular Jacobian at Λ = {lam:.6g}, γ = {gam:.6g}") from None
        shrink = max(1.0, abs(step[0]) / (0.15 * lam), abs(step[1]) / (0.15 * gam))
        step = step / shrink
        lam, gam = lam + step[0], gam + step[1]
        if not (lam > 0 and gam > 0):
            raise ValueError(f"full-film threshold: Newton left the domain (Λ = {lam:.6g}, γ = {gam:.6g})")
        if shrink == 1.0 and abs(step[0]) <= tol * lam and abs(step[1]) <= tol * gam:
            break
    else:
        raise ValueError(f"full-film threshold: Newton did not converge in {max_iter} iterations from "
                         f"Λ = {start.compressibility:.6g}, γ = {start.gamma:.6g} (last Λ = {lam:.6g}, "
                         f"γ = {gam:.6g})")
    Z = film.impedance(lam, gam)
    from .stability.system import mode_functions

    res = float(abs(mode_functions(Z, lam, gam, rotor)[k]))
    shape = mode_shape(null_vector(Z, lam, gam, rotor), rotor.mass_ratio)
    kind = "onset" if np.linalg.det(J) < 0 else "cessation"
    ref = start if linearized is None else linearized
    ref_lam, ref_gam, ref_eps = _reference(ref)
    return FullFilmThreshold.of(float(lam), float(gam), kind, WHIRL_SENSES[k], shape.mode, shape.branch,
                             shape.sleeve_energy_share, float(film.eccentricity(lam)), res,
                             ref_lam, ref_gam, ref_eps, 100.0 * (ref_lam / lam - 1.0), it,
                             (film.grid.n_theta, film.grid.n_zeta), False, (float(lam),))


def _reference(t):
    if isinstance(t, FullFilmThreshold):
        return t.linearized_compressibility, t.linearized_gamma, t.linearized_eccentricity
    return float(t.compressibility), float(t.gamma), float(t.eccentricity)


def half_grid(grid: ReynoldsGrid) -> ReynoldsGrid:
    """The grid of twice the spacing (:math:`n_θ/2`, :math:`n_ζ/2`); ValueError if that is below the solver's minimum.

    Examples
    --------
    >>> from gbcore.theory.reynolds import ReynoldsGrid
    >>> from gbcore.theory.reynolds_dynamic import half_grid
    >>> half_grid(ReynoldsGrid(48, 12))
    ReynoldsGrid(n_theta=24, n_zeta=6)
    >>> half_grid(ReynoldsGrid(24, 6))
    Traceback (most recent call last):
        ...
    ValueError: grid 24 × 6 has no coarser grid of twice the spacing for the extrapolation (valid: even n_theta >= 48 and even n_zeta >= 12)
    """
    g = _grid(grid)
    if g.n_theta % 2 or g.n_zeta % 2 or g.n_theta // 2 < 24 or g.n_zeta // 2 < 6:
        raise ValueError(f"grid {g.n_theta} × {g.n_zeta} has no coarser grid of twice the spacing for the "
                         "extrapolation (valid: even n_theta >= 48 and even n_zeta >= 12)")
    return ReynoldsGrid(g.n_theta // 2, g.n_zeta // 2)


def extrapolate(fine: FullFilmThreshold, coarse: FullFilmThreshold) -> FullFilmThreshold:
    """Richardson extrapolation of a threshold from two grids of spacing h and 2h (second-order scheme).

    :math:`Λ = Λ_h + (Λ_h − Λ_{2h})/3`, and the same for γ and ε₀; kind, whirl and mode are those of
    the fine grid, and the two grids must agree on them.

    Examples
    --------
    >>> from gbcore.theory.film import FilmParameters
    >>> from gbcore.theory.reynolds import ReynoldsGrid
    >>> from gbcore.theory.stability import SupportedRotor
    >>> p = FilmParameters(5.0, 1.0, 1.0, line_feed_factor=1.5)      # the design bearing
    >>> rotor = SupportedRotor(524.9, 0.1, 10.0, 10.0)
    >>> from gbcore.theory.reynolds_dynamic import FullFilm, extrapolate, polish_threshold
    >>> from gbcore.theory.stability import LoadedFilm, thresholds
    >>> (start,) = thresholds(LoadedFilm(p, load=0.2), rotor, (0.9, 1.05), (0.1, 0.8))
    >>> fine = polish_threshold(FullFilm(p, load=0.2, grid=ReynoldsGrid(48, 12)), rotor, start)
    >>> coarse = polish_threshold(FullFilm(p, load=0.2, grid=ReynoldsGrid(24, 6)), rotor, fine,
    ...                           linearized=start)
    >>> t = extrapolate(fine, coarse)
    >>> round(fine.compressibility, 4), round(coarse.compressibility, 4), round(t.compressibility, 4)
    (0.97, 0.9558, 0.9747)
    >>> t.extrapolated, t.grid
    (True, (48, 12))
    """
    if (fine.kind, fine.whirl) != (coarse.kind, coarse.whirl):
        raise ValueError(f"the two grids disagree on the threshold ({fine.kind}/{fine.whirl} against "
                         f"{coarse.kind}/{coarse.whirl}): no extrapolation")
    lam = fine.compressibility + (fine.compressibility - coarse.compressibility) / 3.0
    gam = fine.gamma + (fine.gamma - coarse.gamma) / 3.0
    eps = fine.eccentricity + (fine.eccentricity - coarse.eccentricity) / 3.0
    return dataclasses.replace(fine, threshold=dataclasses.replace(fine.threshold, compressibility=lam, gamma=gam,
                                                                   eccentricity=eps),
                               gap_percent=100.0 * (fine.linearized_compressibility / lam - 1.0),
                               iterations=fine.iterations + coarse.iterations, extrapolated=True,
                               grid_compressibility=(fine.compressibility, coarse.compressibility))


def converged_threshold(params, rotor, start, *, load: float | None = None, eps0: float | None = None,
                        grid: ReynoldsGrid = BOOK_GRID) -> FullFilmThreshold:
    """The full-film threshold on ``grid`` and on its half grid, Richardson-extrapolated (:func:`extrapolate`).

    ``start`` is the linearized threshold; the coarse grid starts from the fine grid's root.

    Examples
    --------
    >>> from gbcore.theory.film import FilmParameters
    >>> from gbcore.theory.reynolds import ReynoldsGrid
    >>> from gbcore.theory.stability import SupportedRotor
    >>> p = FilmParameters(5.0, 1.0, 1.0, line_feed_factor=1.5)      # the design bearing
    >>> rotor = SupportedRotor(524.9, 0.1, 10.0, 10.0)
    >>> from gbcore.theory.reynolds_dynamic import converged_threshold
    >>> from gbcore.theory.stability import LoadedFilm, thresholds
    >>> (start,) = thresholds(LoadedFilm(p, load=0.2), rotor, (0.9, 1.05), (0.1, 0.8))
    >>> t = converged_threshold(p, rotor, start, load=0.2, grid=ReynoldsGrid(48, 12))
    >>> round(t.compressibility, 4), [round(v, 4) for v in t.grid_compressibility]
    (0.9747, [0.97, 0.9558])
    >>> round(t.gap_percent, 2)          # the linearized onset is half a per cent high
    0.48
    """
    fine = polish_threshold(FullFilm(params, load=load, eps0=eps0, grid=grid), rotor, start)
    coarse = polish_threshold(FullFilm(params, load=load, eps0=eps0, grid=half_grid(grid)), rotor, fine,
                              linearized=start)
    return extrapolate(fine, coarse)


def full_film_thresholds(params, rotor, lambda_range, gamma_range=(0.02, 1.5), *, load: float | None = None,
                         eps0: float | None = None, grid: ReynoldsGrid = BOOK_GRID,
                         increments: int = 100, extrapolate: bool = True, scan=None) -> list[FullFilmThreshold]:
    """Every threshold of the full film in ``lambda_range``, found by a search of the full film itself.

    :func:`gbcore.theory.full_film_search.search_full_film`: the full film's mode functions are
    scanned over the (Λ, γ) window on the grid of twice the spacing of ``grid`` (marching squares,
    refinement of suspect cells, winding numbers), each root is polished onto ``grid`` by Newton
    (:func:`polish_threshold`) and Richardson-extrapolated; the linearized thresholds
    (:func:`gbcore.theory.stability.thresholds` with ``increments`` axial steps) are polished too,
    as a cross-check, and give each root its linearized counterpart.  A window that holds a
    full-film threshold and no linearized one finds it.  This is what
    ``python -m gbcore threshold --film full`` computes.

    Parameters
    ----------
    params : gbcore.theory.film.FilmParameters
        The clean film model.
    rotor : gbcore.theory.stability.SupportedRotor
    lambda_range, gamma_range : (float, float)
        The window searched (as :func:`gbcore.theory.stability.thresholds`).
    load, eps0 : float
        Exactly one: the load W̄ (ε₀ from the load balance of each film) or a fixed ε₀.
    grid : ReynoldsGrid
        Grid of the full film.
    increments : int
        m of the linearized film whose thresholds seed the polish.
    extrapolate : bool
        Richardson-extrapolate each threshold from ``grid`` and its half grid (default) instead of
        reporting ``grid`` alone.
    scan : gbcore.theory.full_film_search.FullFilmScan, optional
        Films and grids shared between supports (then the film arguments are taken from it).

    Returns
    -------
    list of FullFilmThreshold, sorted by Λ.

    Raises
    ------
    gbcore.theory.stability.ThresholdSearchError
        When part of the window could not be searched (no load-carrying steady state) or resolved:
        the message says where, and ``.found`` holds the thresholds that were resolved.

    Examples
    --------
    >>> from gbcore.theory.film import FilmParameters
    >>> from gbcore.theory.reynolds import ReynoldsGrid
    >>> from gbcore.theory.stability import SupportedRotor
    >>> p = FilmParameters(5.0, 1.0, 1.0, line_feed_factor=1.5)      # the design bearing
    >>> rotor = SupportedRotor(524.9, 0.1, 10.0, 10.0)
    >>> from gbcore.theory.reynolds_dynamic import full_film_thresholds
    >>> (t,) = full_film_thresholds(p, rotor, (0.95, 1.0), (0.4, 0.5), eps0=0.12,
    ...                             grid=ReynoldsGrid(24, 6), extrapolate=False)
    >>> t.kind, t.whirl, round(t.compressibility, 4), round(t.gamma, 4)
    ('onset', 'forward', 0.9549, 0.4582)
    """
    from .full_film_search import search_full_film
    from .stability import ThresholdSearchError

    r = search_full_film(params, rotor, lambda_range, gamma_range, load=load, eps0=eps0, grid=grid,
                         increments=increments, extrapolate=extrapolate, scan=scan)
    if not r.complete:
        where = r.undefined[0] if r.undefined else r.lambda_range
        raise ThresholdSearchError("full-film threshold search: " + "; ".join(r.problems()), 0.5 * sum(where), None,
                                   r.thresholds)
    return list(r.thresholds)


# --------------------------------------------------------------------------- eigenvalues of the linear system

@dataclass(frozen=True)
class ModeEigenvalue:
    """A root s of Δ(s) = 0, the rotor system (3.2.4) with the full film's Laplace-domain impedance Z̄(s).

    Attributes
    ----------
    s : complex
        :math:`e^{sτ}` (τ = ωt); Python's 1j is the time unit j.  Re s > 0 grows.
    whirl_ratio : float
        Im s = ν/ω (γ of the mode).
    growth_per_period : float
        2π Re s / Im s: the logarithm of the amplitude ratio over one whirl period.
    vector : ndarray (4,), complex
        (X₁, Y₁, X₂, Y₂), sleeve then journal, normalised.
    residual : float
        Smallest over largest singular value of the 4 × 4 matrix at s (0 at an exact root).

    Examples
    --------
    >>> from gbcore.theory.film import FilmParameters
    >>> from gbcore.theory.reynolds import ReynoldsGrid
    >>> from gbcore.theory.stability import SupportedRotor
    >>> p = FilmParameters(5.0, 1.0, 1.0, line_feed_factor=1.5)      # the design bearing
    >>> rotor = SupportedRotor(524.9, 0.1, 10.0, 10.0)
    >>> from gbcore.theory.reynolds_dynamic import FullFilm, mode_eigenvalue
    >>> lin = FullFilm(p, load=0.2, grid=ReynoldsGrid(24, 6)).linearization(0.9)
    >>> me = mode_eigenvalue(lin, rotor, 0.46j)
    >>> round(me.whirl_ratio, 4), round(me.growth_per_period, 4), me.vector.shape
    (0.4862, -0.0107, (4,))
    >>> bool(me.residual < 1e-12)
    True
    """

    s: complex
    whirl_ratio: float
    growth_per_period: float
    vector: np.ndarray = field(repr=False)
    residual: float = 0.0


def _laplace_matrix(Z, lam, s, rotor):
    from .stability.system import system_matrix

    return system_matrix(Z, lam, -1j * s, rotor)


def mode_eigenvalue(lin: FilmLinearization, rotor, s0: complex, tol: float = 1e-12,
                    max_iter: int = 40) -> ModeEigenvalue:
    """The eigenvalue s nearest ``s0`` of the rotor-sleeve-support system on the linearized full film.

    Δ(s) = det of the 4 × 4 matrix of eq. 3.2.4 with γ² → −s², jγ → s and Z̄ → Z̄(s)
    (:meth:`FilmLinearization.impedance_and_derivative`); Δ is analytic in s, and Newton's
    method uses dΔ/ds from dZ̄/ds and the exact s-derivatives of the inertia and support
    terms.  The eigenvalues are exactly those of the time-domain system that
    :mod:`gbcore.theory.transient` integrates, linearized about the steady state.

    Examples
    --------
    On this coarse grid the full film's onset lies at Λ = 0.956: the whirl mode decays just below it
    and grows just above it.

    >>> from gbcore.theory.film import FilmParameters
    >>> from gbcore.theory.reynolds import ReynoldsGrid
    >>> from gbcore.theory.stability import SupportedRotor
    >>> p = FilmParameters(5.0, 1.0, 1.0, line_feed_factor=1.5)      # the design bearing
    >>> rotor = SupportedRotor(524.9, 0.1, 10.0, 10.0)
    >>> from gbcore.theory.reynolds_dynamic import FullFilm, mode_eigenvalue
    >>> f = FullFilm(p, load=0.2, grid=ReynoldsGrid(24, 6))
    >>> for lam in (0.9, 1.0):
    ...     s = mode_eigenvalue(f.linearization(lam), rotor, 0.46j).s
    ...     print(lam, f"{s.real:.2e}", round(s.imag, 4))
    0.9 -8.29e-04 0.4862
    1.0 5.89e-04 0.4377
    """
    from .stability.system import determinant

    lam = lin.compressibility
    s = complex(s0)

    def delta(s, Z):
        return determinant(Z, lam, -1j * s, rotor)

    for _ in range(max_iter):
        Z, dZ = lin.impedance_and_derivative(s)
        d0 = delta(s, Z)
        # dΔ/ds by the chain rule through Z (linear in dZ) and through s in M, S: complex differencing
        hs = 1e-7 * max(1.0, abs(s))
        dd_s = (delta(s + hs, Z) - delta(s - hs, Z)) / (2 * hs)
        e = 1e-7
        dd_z = (delta(s, Z + e * dZ) - delta(s, Z - e * dZ)) / (2 * e)
        ds = -d0 / (dd_s + dd_z)
        s = s + ds
        if abs(ds) <= tol * max(1.0, abs(s)):
            break
    else:
        raise ValueError(f"mode_eigenvalue: Newton did not converge from s0 = {complex(s0):.6g}")
    Z = lin.impedance(s)
    A = _laplace_matrix(Z, lam, s, rotor)
    if rotor.rigid:
        _, sv, vh = np.linalg.svd(A[2:, 2:])
        v = np.concatenate([[0.0, 0.0], vh[-1].conj()])
    else:
        _, sv, vh = np.linalg.svd(A)
        v = vh[-1].conj()
    v = v / np.linalg.norm(v)
    growth = float(2 * math.pi * s.real / abs(s.imag)) if s.imag else math.nan
    return ModeEigenvalue(complex(s), float(abs(s.imag)), growth, v, float(sv[-1] / sv[0]))


def least_stable_mode(lin: FilmLinearization, rotor) -> ModeEigenvalue | None:
    """The whirl mode (Im s > 0) with the largest growth rate, or None if none is found.

    Candidates are the eigenvalues of the constant-coefficient 8 × 8 system
    (:func:`gbcore.theory.stability.state_matrix`) with the full film's K̄, C̄ at γ = 0.5
    and 1; each is polished onto Δ(s) = 0 with the frequency-dependent Z̄(s)
    (:func:`mode_eigenvalue`).

    Examples
    --------
    >>> from gbcore.theory.film import FilmParameters
    >>> from gbcore.theory.reynolds import ReynoldsGrid
    >>> from gbcore.theory.stability import SupportedRotor
    >>> p = FilmParameters(5.0, 1.0, 1.0, line_feed_factor=1.5)      # the design bearing
    >>> rotor = SupportedRotor(524.9, 0.1, 10.0, 10.0)
    >>> from gbcore.theory.reynolds_dynamic import FullFilm, least_stable_mode
    >>> lin = FullFilm(p, load=0.2, grid=ReynoldsGrid(24, 6)).linearization(1.0)
    >>> me = least_stable_mode(lin, rotor)             # above this grid's onset Λ = 0.956
    >>> bool(me.s.real > 0), round(me.whirl_ratio, 4)
    (True, 0.4377)
    """
    from .stability.system import state_matrix

    lam = lin.compressibility
    cands = []
    for g in (0.5, 1.0):
        K, C = lin.coefficients(g)
        if rotor.rigid:
            m0 = lam ** 2 * rotor.rotor_mass / 72.0
            A = np.block([[np.zeros((2, 2)), np.eye(2)], [-K / m0, -C / m0]])
        else:
            A = state_matrix(K, C, lam, rotor)
        cands += [s for s in np.linalg.eigvals(A) if s.imag > 1e-6]
    tried, best = set(), None
    for s0 in sorted(cands, key=lambda s: -s.real):
        key = (round(s0.real, 3), round(s0.imag, 3))
        if key in tried:
            continue
        tried.add(key)
        try:
            me = mode_eigenvalue(lin, rotor, s0)
        except ValueError:
            continue
        if me.whirl_ratio > 1e-6 and (best is None or me.s.real > best.s.real):
            best = me
    return best


# --------------------------------------------------------------------------- the error map

@dataclass(frozen=True)
class ThresholdSweep:
    """Full-film against linearized threshold along a load sweep (the chapter's error map).

    Attributes
    ----------
    label : str
    load : ndarray
        W̄ of each point.
    eccentricity_full, eccentricity_linearized : ndarray
        ε₀ at the threshold, from each film's own load balance.
    lambda_full, lambda_linearized : ndarray
        Threshold Λ (onset) of each film.
    gamma_full, gamma_linearized : ndarray
        Threshold γ.
    gap_percent : ndarray
        100 (:math:`Λ_{lin}/Λ_{full}` − 1).
    grid : tuple
        (:math:`n_θ`, :math:`n_ζ`).
    extrapolated : bool
        Whether the full-film values are Richardson-extrapolated from ``grid`` and its half grid.

    Examples
    --------
    Returned by :func:`threshold_sweep`:

    >>> from gbcore.theory.film import FilmParameters
    >>> from gbcore.theory.reynolds import ReynoldsGrid
    >>> from gbcore.theory.stability import SupportedRotor
    >>> p = FilmParameters(5.0, 1.0, 1.0, line_feed_factor=1.5)      # the design bearing
    >>> rotor = SupportedRotor(524.9, 0.1, 10.0, 10.0)
    >>> from gbcore.theory.reynolds_dynamic import threshold_sweep
    >>> sw = threshold_sweep(p, rotor, [0.2], (0.9, 1.05), (0.1, 0.8), grid=ReynoldsGrid(24, 6),
    ...                      extrapolate=False)
    >>> print(sw.lambda_full.round(4), sw.lambda_linearized.round(4), sw.eccentricity_full.round(4))
    [0.9558] [0.9796] [0.1226]
    >>> sw.grid, sw.extrapolated
    ((24, 6), False)
    """

    label: str
    load: np.ndarray
    eccentricity_full: np.ndarray
    eccentricity_linearized: np.ndarray
    lambda_full: np.ndarray
    lambda_linearized: np.ndarray
    gamma_full: np.ndarray
    gamma_linearized: np.ndarray
    gap_percent: np.ndarray
    grid: tuple
    extrapolated: bool = False


def threshold_sweep(params, rotor, loads, lambda_range=(0.2, 3.0), gamma_range=(0.02, 1.5),
                    grid: ReynoldsGrid = BOOK_GRID, increments: int = 100, label: str = "",
                    extrapolate: bool = True) -> ThresholdSweep:
    """The first onset of the full and of the linearized film at each load W̄ (both films' own ε₀).

    At each W̄ the linearized onset (:func:`gbcore.theory.stability.thresholds`, m =
    ``increments``) is polished onto the full film (:func:`polish_threshold`), by default on
    ``grid`` and its half grid with Richardson extrapolation (:func:`converged_threshold`).
    Points where the linearized film has no onset in ``lambda_range`` are NaN.

    Examples
    --------
    The gap between the two films grows with the load (here on a coarse grid, without extrapolation):

    >>> from gbcore.theory.film import FilmParameters
    >>> from gbcore.theory.reynolds import ReynoldsGrid
    >>> from gbcore.theory.stability import SupportedRotor
    >>> p = FilmParameters(5.0, 1.0, 1.0, line_feed_factor=1.5)      # the design bearing
    >>> rotor = SupportedRotor(524.9, 0.1, 10.0, 10.0)
    >>> from gbcore.theory.reynolds_dynamic import threshold_sweep
    >>> sw = threshold_sweep(p, rotor, [0.1, 0.4], (0.7, 1.3), (0.1, 0.8), grid=ReynoldsGrid(24, 6),
    ...                      extrapolate=False)
    >>> print(sw.eccentricity_full.round(4), sw.lambda_full.round(4), sw.lambda_linearized.round(4))
    [0.0618 0.2395] [0.9413 1.0309] [0.9578 1.1814]
    >>> print(sw.gap_percent.round(1))
    [ 1.8 14.6]
    """
    from .stability import LoadedFilm, thresholds

    p = dataclasses.replace(params, increments=int(increments))
    rows = []
    for w in np.atleast_1d(np.asarray(loads, float)):
        lf = LoadedFilm(p, load=float(w))
        onset = next((t for t in thresholds(lf, rotor, lambda_range, gamma_range) if t.kind == "onset"), None)
        if onset is None:
            rows.append((w,) + (math.nan,) * 7)
            continue
        if extrapolate:
            r = converged_threshold(p, rotor, onset, load=float(w), grid=grid)
        else:
            r = polish_threshold(FullFilm(p, load=float(w), grid=grid), rotor, onset)
        rows.append((w, r.eccentricity, onset.eccentricity, r.compressibility, onset.compressibility, r.gamma,
                     onset.gamma, r.gap_percent))
    a = np.array(rows, dtype=float).T
    return ThresholdSweep(label, a[0], a[1], a[2], a[3], a[4], a[5], a[6], a[7], (grid.n_theta, grid.n_zeta),
                          bool(extrapolate))


def gap_crossing(sweep: ThresholdSweep, percent: float = 5.0) -> float:
    """The full-film ε₀ at which the absolute gap first reaches ``percent`` along a sweep (linear interpolation), or inf.

    Examples
    --------
    >>> import numpy as np
    >>> from gbcore.theory.reynolds_dynamic import ThresholdSweep, gap_crossing
    >>> e = np.array([0.1, 0.2, 0.3])
    >>> sw = ThresholdSweep("example", e, e, e, np.ones(3), np.ones(3), np.ones(3), np.ones(3),
    ...                     np.array([1.0, 3.0, 7.0]), (24, 6))       # gaps of 1, 3 and 7 %
    >>> round(gap_crossing(sw, 5.0), 4)
    0.25
    >>> gap_crossing(sw, 10.0)
    inf
    """
    p = check_number("percent", percent, low_open=True)
    e, g = sweep.eccentricity_full, np.abs(sweep.gap_percent)
    ok = np.isfinite(e) & np.isfinite(g)
    e, g = e[ok], g[ok]
    order = np.argsort(e)
    e, g = e[order], g[order]
    for i in range(len(e)):
        if g[i] >= p:
            if i == 0:
                return float(e[0])
            t = (p - g[i - 1]) / (g[i] - g[i - 1])
            return float(e[i - 1] + t * (e[i] - e[i - 1]))
    return math.inf
