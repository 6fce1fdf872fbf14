"""Whirl orbits in time: the transient Reynolds equation coupled to the rotor, sleeve and support.

The thesis finds thresholds from the linearized equations of motion (3.2.4) only.  Here
the same system is integrated in time, nonlinearly:

* the film: the time-dependent, isothermal, compressible Reynolds equation (thesis
  eq. 2.1.11 in fixed axes, τ = ωt),

  .. math::

      2\\Lambda\\,\\frac{\\partial (PH)}{\\partial\\tau} = \\nabla\\!\\cdot\\!\\big(PH^3\\nabla P\\big)
      - \\Lambda\\,\\frac{\\partial (PH)}{\\partial\\theta},\\qquad
      H = 1 + e_x\\cos\\theta + e_y\\sin\\theta ,

  by the method of lines on the finite-volume grid of :mod:`gbcore.theory.reynolds`
  (the same cells, fluxes and line-source feed of eq. 2.3.16, whose quasi-static
  restrictor flow follows the instantaneous hole pressure and, for inherent feed, the
  instantaneous film thickness), e = journal-to-sleeve displacement in clearances;
* the rotor and sleeve (eqs 3.2.1-3.2.3 in the time domain, the form of
  :func:`gbcore.theory.stability.state_matrix`), displacements in clearances from the
  steady equilibrium, in the fixed axes x (steady line of centres) and y (90° ahead):

  .. math::

      \\frac{\\Lambda^2 Q}{72}X_2'' &= F(P) - F_0,\\\\
      \\bar m\\frac{\\Lambda^2 Q}{72}X_1'' + \\frac{\\Lambda\\bar C_p}{12}X_1' + \\bar K_p X_1 &= -(F(P) - F_0),

  with F the film force on the journal ÷ :math:`p_a LD` (the pressure integral) and F₀ its
  steady value, which the static load balances; e = (ε₀ + X₂ − X₁, Y₂ − Y₁).

The state (pressures, displacements, velocities) is integrated with scipy's stiff BDF
(or Radau) method and the analytic sparse Jacobian.  The run starts on the least
stable mode of the linearized system (:func:`gbcore.theory.reynolds_dynamic.mode_eigenvalue`)
at a small amplitude, so that the growth rate it shows is that of one mode from the
start and can be set against the eigenvalue.  Contact (:math:`1 - |e|` reaching a small film
``contact_film``) stops the run and is reported as such.

Everything is dimensionless in the thesis' groups.

Examples
--------
The steady equilibrium is a fixed point of the integrated system:

>>> from gbcore.theory.film import FilmParameters
>>> from gbcore.theory.reynolds import ReynoldsGrid
>>> from gbcore.theory.reynolds_dynamic import FullFilm
>>> from gbcore.theory.stability import SupportedRotor
>>> film = FullFilm(FilmParameters(5.0, 1.0, 1.0, "orifice", 1.5), load=0.2, grid=ReynoldsGrid(24, 6))
>>> system = OrbitSystem(film, SupportedRotor(524.9, 0.1, 10.0, 10.0), 1.0)
>>> bool(abs(system.rhs(0.0, system.equilibrium())).max() < 1e-9)
True

>>> from gbcore.theory.film import FilmParameters
>>> from gbcore.theory.reynolds import ReynoldsGrid
>>> from gbcore.theory.reynolds_dynamic import FullFilm
>>> from gbcore.theory.stability import SupportedRotor
>>> from gbcore.theory.transient import orbit
>>> film = FullFilm(FilmParameters(5.0, 1.0, 1.0, line_feed_factor=1.5),
...                 load=0.2, grid=ReynoldsGrid(24, 6))
>>> o = orbit(film, SupportedRotor(524.9, 0.1, 10.0, 10.0), compressibility=1.2,
...           periods=6.0)
>>> # above the onset (Λ = 0.979) the orbit grows
>>> o.outcome, round(float(o.whirl_ratio), 2)
('grows', 0.36)
"""
from __future__ import annotations

import math
import time
from dataclasses import dataclass, field

import numpy as np
import scipy.sparse as sp
from scipy.integrate import solve_ivp

from .checks import check_choice, check_integer, check_number
from .feeding import flow_of_deficit
from .reynolds import ReynoldsGrid, residual_and_jacobian
from .reynolds_dynamic import (FullFilm, ModeEigenvalue, force_rows, general_mesh, least_stable_mode,
                               thickness_derivative)

__all__ = ["Orbit", "OrbitSystem", "orbit", "convergence", "OrbitConvergence", "MAX_N_THETA", "MAX_N_ZETA",
           "MAX_PERIODS"]

#: largest grids and run lengths accepted (the cost of a run grows with n_θ n_ζ × periods)
MAX_N_THETA = 192
MAX_N_ZETA = 48
MAX_PERIODS = 2000


# --------------------------------------------------------------------------- the right-hand side

def restrictor_flow_fast(discharge_coefficient: float, k: float = 1.4):
    """``f(r) -> (M, dM/dr)`` of :func:`gbcore.theory.feeding.flow_function` (clean theory, k = 1.4), unchecked.

    The same formulas as :func:`gbcore.theory.reynolds.restrictor_flow` without the input
    validation of the public functions (the integrator calls it at every stage).

    Examples
    --------
    The same numbers as :func:`gbcore.theory.reynolds.restrictor_flow`:

    >>> import numpy as np
    >>> from gbcore.theory.transient import restrictor_flow_fast
    >>> M, slope = restrictor_flow_fast(1.0)([0.4, 0.9])      # r = P_d/P̄_s: choked, then subcritical
    >>> print(np.round(M, 4), np.round(slope, 4))
    [0.6847 0.4226] [ 0.     -1.8595]
    """
    cd = float(discharge_coefficient)

    def f(r):
        r = np.minimum(np.asarray(r, dtype=float), 1.0 - 1e-13)
        return flow_of_deficit(1.0 - r, cd, k)

    return f


class OrbitSystem:
    """The method-of-lines system y' = f(y) of the film, rotor and sleeve, with its sparse Jacobian.

    y = (P − P₀ at the N unknown nodes, X₁, Y₁, X₂, Y₂, X₁', Y₁', X₂', Y₂'): the pressure as
    its departure from the steady solution P₀ (so that the integrator's relative tolerance
    acts on the whirl's pressure field, not on the supply pressure), displacements in
    clearances from the steady equilibrium at ε₀ (sleeve 1, journal 2).  A rigid support
    (K̄p = ∞) keeps the sleeve at rest.

    Examples
    --------
    >>> from gbcore.theory.film import FilmParameters
    >>> from gbcore.theory.reynolds import ReynoldsGrid
    >>> from gbcore.theory.reynolds_dynamic import FullFilm
    >>> from gbcore.theory.stability import SupportedRotor
    >>> p = FilmParameters(5.0, 1.0, 1.0, line_feed_factor=1.5)      # the design bearing
    >>> rotor = SupportedRotor(524.9, 0.1, 10.0, 10.0)
    >>> film = FullFilm(p, load=0.2, grid=ReynoldsGrid(24, 6))
    >>> from gbcore.theory.transient import OrbitSystem
    >>> system = OrbitSystem(film, rotor, 1.2)
    >>> y = system.equilibrium()                       # 144 pressures, 4 displacements, 4 velocities
    >>> y.shape, system.jacobian(0.0, y).shape
    ((152,), (152, 152))
    >>> round(system.min_film(y), 4), round(1.0 - system.eps0, 4)
    (0.8782, 0.8782)
    """

    def __init__(self, film: FullFilm, rotor, compressibility: float):
        self.film = film
        self.rotor = rotor
        self.lam = lam = float(compressibility)
        self.bearing = film.bearing
        self.grid = film.grid
        self.eps0 = float(film.eccentricity(lam))
        self.lin = film.linearization(lam)
        nt, nz = self.grid.n_theta, self.grid.n_zeta
        self.n = nt * nz
        self.flow = None if self.bearing.hydrodynamic else restrictor_flow_fast(self.bearing.discharge_coefficient)
        m = general_mesh(self.bearing, self.eps0, 0.0, self.grid)
        self.theta = m.theta
        self.rows, self.end = force_rows(m)
        self.x0 = self.lin.pressure.copy()
        self.F0 = self.rows @ self.x0 + self.end
        self.cos = np.tile(np.cos(m.theta), nz)
        self.sin = np.tile(np.sin(m.theta), nz)
        self.m0 = lam ** 2 * rotor.rotor_mass / 72.0
        self.rigid = rotor.rigid
        if not self.rigid and rotor.mass_ratio <= 0.0:
            raise ValueError("mass_ratio m̄ must be > 0 for a flexible support in the transient (valid range: > 0; "
                             "a massless sleeve makes the sleeve equations algebraic)")
        self.mb = rotor.mass_ratio * self.m0
        self.kp = 0.0 if self.rigid else rotor.support_stiffness
        self.cp = lam * rotor.support_damping / 12.0
        self.n_f = 0
        self.n_jac = 0

    # --- geometry
    def relative(self, y):
        """(e, ė): the journal-to-sleeve displacement (from the bearing centre) and its rate."""
        q, v = y[self.n:self.n + 4], y[self.n + 4:]
        if self.rigid:
            return np.array([self.eps0 + q[2], q[3]]), np.array([v[2], v[3]])
        e = np.array([self.eps0 + q[2] - q[0], q[3] - q[1]])
        de = np.array([v[2] - v[0], v[3] - v[1]])
        return e, de

    def min_film(self, y) -> float:
        """:math:`1 - |e|`: the smallest film thickness round the bearing, in clearances."""
        e, _ = self.relative(y)
        return 1.0 - math.hypot(e[0], e[1])

    def pressure(self, y) -> np.ndarray:
        """P at the unknown nodes (N,)."""
        return self.x0 + y[:self.n]

    def _parts(self, y, want_jac):
        e, de = self.relative(y)
        m = general_mesh(self.bearing, e[0], e[1], self.grid)
        x = self.x0 + y[:self.n]
        r, J = residual_and_jacobian(x, self.bearing, m, self.lam, self.flow, want_jac)
        H = np.tile(m.h, self.grid.n_zeta)
        Hd = de[0] * self.cos + de[1] * self.sin
        return m, x, r, J, H, Hd

    def rhs(self, t, y):
        """y' (film: 2Λ d(PH)/dτ = −R; rotor and sleeve: eqs 3.2.2 with the film force)."""
        self.n_f += 1
        _, x, r, _, H, Hd = self._parts(y, False)
        dx = (-r / (2.0 * self.lam) - x * Hd) / H
        q, v = y[self.n:self.n + 4], y[self.n + 4:]
        F = self.rows @ x + self.end - self.F0
        acc = np.empty(4)
        acc[2:] = F / self.m0
        if self.rigid:
            acc[:2] = 0.0
        else:
            acc[:2] = (-F - self.cp * v[:2] - self.kp * q[:2]) / self.mb
        out = np.empty_like(y)
        out[:self.n] = dx
        out[self.n:self.n + 4] = v if not self.rigid else np.concatenate([[0.0, 0.0], v[2:]])
        out[self.n + 4:] = acc
        return out

    def jacobian(self, t, y):
        """∂y'/∂y, sparse (CSC): the film block from the steady solver's analytic Jacobian."""
        self.n_jac += 1
        n = self.n
        m, x, r, J, H, Hd = self._parts(y, True)
        invH = 1.0 / H
        dx = (-r / (2.0 * self.lam) - x * Hd) * invH
        Jc = J.tocoo()
        dR = thickness_derivative(x, self.bearing, m, self.lam, self.flow)
        modes = np.column_stack([self.cos, self.sin])
        de = (-dR / (2.0 * self.lam)) * invH[:, None] - (dx * invH)[:, None] * modes      # ∂ẋ/∂e
        dv = -(x * invH)[:, None] * modes                                                  # ∂ẋ/∂ė
        # e = (ε0 + X2 − X1, Y2 − Y1): columns X1, Y1 get −, X2, Y2 get + (a rigid support: no sleeve)
        cq = np.hstack([np.zeros((n, 2)) if self.rigid else -de, de])
        cv = np.hstack([np.zeros((n, 2)) if self.rigid else -dv, dv])
        idx = np.arange(n)
        rows = [Jc.row, idx]
        cols = [Jc.col, idx]
        vals = [Jc.data * invH[Jc.row] * (-0.5 / self.lam), -Hd * invH]
        dense = np.hstack([cq, cv])                                                       # (n, 8)
        rows.append(np.repeat(idx, 8))
        cols.append(np.tile(n + np.arange(8), n))
        vals.append(dense.ravel())
        # q' = v
        for k in range(4):
            if self.rigid and k < 2:
                continue
            rows.append(np.array([n + k]))
            cols.append(np.array([n + 4 + k]))
            vals.append(np.array([1.0]))
        # v' = accelerations: the film force rows, and the support on the sleeve
        acc_x = np.zeros((4, n))
        acc_x[2:] = self.rows / self.m0
        if not self.rigid:
            acc_x[:2] = -self.rows / self.mb
        rows.append(np.repeat(n + 4 + np.arange(4), n))
        cols.append(np.tile(idx, 4))
        vals.append(acc_x.ravel())
        if not self.rigid:
            for k in range(2):
                rows += [np.array([n + 4 + k]), np.array([n + 4 + k])]
                cols += [np.array([n + k]), np.array([n + 4 + k])]
                vals += [np.array([-self.kp / self.mb]), np.array([-self.cp / self.mb])]
        size = n + 8
        return sp.csc_matrix((np.concatenate(vals), (np.concatenate(rows), np.concatenate(cols))),
                             shape=(size, size))

    def equilibrium(self) -> np.ndarray:
        """The steady state: y = 0."""
        return np.zeros(self.n + 8)


# --------------------------------------------------------------------------- results

@dataclass(frozen=True)
class Orbit:
    """A whirl orbit integrated in time (see :func:`orbit`).

    Attributes
    ----------
    compressibility : float
        Λ.
    eccentricity : float
        ε₀ of the steady equilibrium (full load balance).
    growth_per_period : float
        Logarithm of the amplitude ratio over one whirl period, fitted to the RMS amplitude of
        each whirl period over the late part of the run (positive: the whirl grows); a run
        of fewer than four periods (contact) is fitted over all of them, one of fewer than
        two by a regression of log|q| on τ.  NaN only when the run produced no motion.
    whirl_ratio : float
        Measured whirl frequency over the rotation frequency, ν/ω (the γ of the orbit).
    whirl : str
        "forward" or "backward" (sense of the journal orbit).
    amplitude : float
        Journal orbit amplitude at the end: largest distance from the equilibrium over the
        last whirl period, in clearances.
    sleeve_amplitude : float
        The same for the sleeve.
    min_film : float
        Smallest film thickness :math:`1 - |e|` reached (:math:`H_{min}` in clearances).
    outcome : str
        "decays", "grows", "limit cycle", "contact" or "failed".
    valid : bool
        True when the run reached its end (or contact) without a solver failure and the
        growth rate was fitted over at least four periods.
    message : str
        What happened, in words.
    periods : float
        Whirl periods integrated.
    linear : ModeEigenvalue or None
        The eigenvalue of the linearized system the run started on.
    time, journal, sleeve : ndarray
        Sampled orbit: τ (n,), journal (n, 2) and sleeve (n, 2) displacements from the
        equilibrium, in clearances.
    amplitude_history : ndarray
        RMS amplitude of (X₁, Y₁, X₂, Y₂) over each whirl period.
    steps, rhs_evaluations, jacobian_evaluations : int
        Work of the integrator (``steps`` counts its LU factorisations).
    wall_time : float
        Seconds.

    Examples
    --------
    Returned by :func:`orbit`; here below the onset, where the whirl decays:

    >>> from gbcore.theory.film import FilmParameters
    >>> from gbcore.theory.reynolds import ReynoldsGrid
    >>> from gbcore.theory.reynolds_dynamic import FullFilm
    >>> from gbcore.theory.stability import SupportedRotor
    >>> p = FilmParameters(5.0, 1.0, 1.0, line_feed_factor=1.5)      # the design bearing
    >>> rotor = SupportedRotor(524.9, 0.1, 10.0, 10.0)
    >>> film = FullFilm(p, load=0.2, grid=ReynoldsGrid(24, 6))
    >>> from gbcore.theory.transient import orbit
    >>> o = orbit(film, rotor, compressibility=0.8, periods=4.5, rtol=1e-4)
    >>> o.outcome, o.valid, o.whirl
    ('decays', True, 'forward')
    >>> f"{o.growth_per_period:.3f}", f"{o.linear_growth_per_period:.3f}"    # time run and eigenvalue
    ('-0.030', '-0.030')
    >>> o.time.shape, o.journal.shape
    ((145,), (145, 2))
    """

    compressibility: float
    eccentricity: float
    growth_per_period: float
    whirl_ratio: float
    whirl: str
    amplitude: float
    sleeve_amplitude: float
    min_film: float
    outcome: str
    valid: bool
    message: str
    periods: float
    linear: ModeEigenvalue | None = field(repr=False)
    time: np.ndarray = field(repr=False)
    journal: np.ndarray = field(repr=False)
    sleeve: np.ndarray = field(repr=False)
    amplitude_history: np.ndarray = field(repr=False)
    steps: int = 0
    rhs_evaluations: int = 0
    jacobian_evaluations: int = 0
    wall_time: float = 0.0
    grid: tuple = ()

    @property
    def linear_growth_per_period(self) -> float:
        """2π Re s / Im s of the linear eigenvalue (NaN if none)."""
        return self.linear.growth_per_period if self.linear is not None else math.nan

    def as_dict(self, samples: bool = False) -> dict:
        """A JSON-safe dict (non-finite numbers become None)."""
        def num(v):
            v = float(v)
            return v if math.isfinite(v) else None

        out = {"lambda": num(self.compressibility), "eps0": num(self.eccentricity),
               "growth_per_period": num(self.growth_per_period), "whirl_ratio": num(self.whirl_ratio),
               "whirl": self.whirl, "amplitude": num(self.amplitude), "sleeve_amplitude": num(self.sleeve_amplitude),
               "min_film": num(self.min_film), "outcome": self.outcome, "valid": bool(self.valid),
               "message": self.message, "periods": num(self.periods),
               "linear_growth_per_period": num(self.linear_growth_per_period),
               "linear_whirl_ratio": None if self.linear is None else num(self.linear.whirl_ratio),
               "grid": list(self.grid), "steps": int(self.steps)}
        if samples:
            out["orbit"] = {"tau": [num(v) for v in self.time],
                            "journal": [[num(a), num(b)] for a, b in self.journal],
                            "sleeve": [[num(a), num(b)] for a, b in self.sleeve]}
        return out


# --------------------------------------------------------------------------- the run

def _start_vector(system: OrbitSystem, amplitude: float, start: str):
    """Initial state on the least stable linear mode (or a circular forward journal whirl) and the mode."""
    lin = system.lin
    mode = least_stable_mode(system.lin, system.rotor) if start == "mode" else None
    n = system.n
    y = system.equilibrium()
    if mode is not None:
        v = mode.vector
        # journal orbit Re(X₂ e^{jφ}), Re(Y₂ e^{jφ}): its semi-major axis is the largest singular value
        j2 = np.array([[v[2].real, -v[2].imag], [v[3].real, -v[3].imag]])
        size = max(np.linalg.svd(j2, compute_uv=False)[0], 1e-300)
        a = amplitude / size
        vv = v * a
        q = vv.real
        qd = (mode.s * vv).real
        de = np.array([vv[2] - vv[0], vv[3] - vv[1]])
        dP = lin.perturbation(mode.s) @ de
        y[:n] += dP.real
        y[n:n + 4] = q
        y[n + 4:] = qd
    else:
        # circular forward whirl of the journal at the film's natural frequency guess
        g = 0.5
        y[n + 2] = amplitude
        y[n + 7] = amplitude * g
    return y, mode


def _largest_amplitude(system: OrbitSystem, mode, amplitude: float, contact_film: float) -> float:
    """The largest initial journal amplitude whose linear orbit keeps the film above ``contact_film``.

    The starting orbit of amplitude a is e(φ) = (ε₀, 0) + a·Re(d :math:`e^{jφ}`) with d the relative
    displacement of the mode per unit journal amplitude (a circular whirl of the journal
    for ``start="circular"``); the film is :math:`1 - |e|` at its thinnest.
    """
    phi = np.linspace(0.0, 2.0 * math.pi, 721)
    if mode is not None:
        v = mode.vector
        scale = max(np.linalg.svd(np.array([[v[2].real, -v[2].imag], [v[3].real, -v[3].imag]]),
                                  compute_uv=False)[0], 1e-300)
        d = np.array([v[2] - v[0], v[3] - v[1]]) / scale
        if system.rigid:
            d = np.array([v[2], v[3]]) / scale
        orb = (d[:, None] * np.exp(1j * phi)[None, :]).real
    else:
        orb = np.vstack([np.cos(phi), np.sin(phi)])

    def thinnest(a):
        return 1.0 - float(np.max(np.hypot(system.eps0 + a * orb[0], a * orb[1])))

    lo, hi = 0.0, 1.0
    if thinnest(hi) > contact_film:
        return 1.0
    for _ in range(60):
        mid = 0.5 * (lo + hi)
        if thinnest(mid) > contact_film:
            lo = mid
        else:
            hi = mid
    return lo


def _fit(time_s, q, period, late: float):
    """Per-period RMS of (X₁, Y₁, X₂, Y₂) and the fitted log growth per period over the late part."""
    t0, t1 = time_s[0], time_s[-1]
    # (whole periods of the measured whirl: a run asked for n periods of the starting mode holds n of them even
    # when the measured whirl comes out slower by a part in a million, so a short count is not rounded down)
    nper = int(math.floor((t1 - t0) / period + 1e-4))
    amps = []
    for k in range(nper):
        sel = (time_s >= t0 + k * period - 1e-12) & (time_s < t0 + (k + 1) * period - 1e-12)
        if np.count_nonzero(sel) < 4:
            break
        amps.append(math.sqrt(float(np.mean(np.sum(q[sel] ** 2, axis=1)))))
    amps = np.array(amps)
    k0 = int(math.floor(late * len(amps)))
    use = np.arange(k0, len(amps))
    if len(use) < 4:            # a short run (contact early): fit what there is, and say so by the count
        use = np.arange(len(amps))
    use = use[amps[use] > 0]
    if len(use) < 2:
        # less than two whirl periods (contact almost at once): regress log|q| on τ over the run instead
        r = np.sqrt(np.sum(q ** 2, axis=1))
        ok = r > 0
        if np.count_nonzero(ok) < 4 or time_s[ok][-1] <= time_s[ok][0]:
            return amps, math.nan, 0
        rate = np.polyfit(time_s[ok], np.log(r[ok]), 1)[0]
        return amps, float(rate * period), 0
    slope = np.polyfit(use.astype(float), np.log(amps[use]), 1)[0]
    return amps, float(slope), len(use)


def orbit(film: FullFilm, rotor, compressibility: float, periods: float = 50.0, amplitude: float = 0.01, *,
          start: str = "mode", method: str = "BDF", rtol: float = 1e-5, samples_per_period: int = 32,
          contact_film: float = 0.02, late: float = 0.5, settle_tolerance: float = 2e-3) -> Orbit:
    """Integrate a whirl orbit of the rotor-sleeve-support system on the full, transient film.

    Parameters
    ----------
    film : gbcore.theory.reynolds_dynamic.FullFilm
        The bearing, its load (ε₀ from the full load balance) and the grid.
    rotor : gbcore.theory.stability.SupportedRotor
        Q, m̄, K̄p, C̄p (eqs 3.2.1-3.2.4); m̄ > 0 unless the support is rigid.
    compressibility : float
        Λ (the speed), > 0.
    periods : float
        Length of the run in whirl periods 2π/γ (γ of the starting mode), in (0, 2000].
    amplitude : float
        Initial journal orbit amplitude in clearances, 0 < amplitude < 1, and small enough
        that the initial film stays above ``contact_film``.
    start : {"mode", "circular"}
        "mode": start on the least stable mode of the linearized system (its pressure
        field included); "circular": a circular forward journal whirl from the steady film.
    method : {"BDF", "Radau"}
        scipy's stiff integrator (both use the analytic sparse Jacobian).
    rtol : float
        Relative tolerance of the integrator; the absolute tolerance is 0.01 × rtol × amplitude on
        every component (the pressures are integrated as departures from the steady film).
    samples_per_period : int
        Output samples per whirl period (dense output).
    contact_film : float
        The film thickness (clearances) taken as contact; the run stops there.
    late : float
        The growth rate is fitted over the periods after this fraction of the run.
    settle_tolerance : float
        A grown orbit whose growth per period is below this over the late part is a
        limit cycle.

    Returns
    -------
    Orbit
        Never NaN-ridden: a solver failure or contact ends the run and is reported in
        ``outcome`` and ``message``.

    Raises
    ------
    ValueError
        For bad input, naming the parameter and its valid range.

    Examples
    --------
    Above the onset the orbit grows at the rate of the linearized system's eigenvalue:

    >>> from gbcore.theory.film import FilmParameters
    >>> from gbcore.theory.reynolds import ReynoldsGrid
    >>> from gbcore.theory.reynolds_dynamic import FullFilm
    >>> from gbcore.theory.stability import SupportedRotor
    >>> p = FilmParameters(5.0, 1.0, 1.0, line_feed_factor=1.5)      # the design bearing
    >>> rotor = SupportedRotor(524.9, 0.1, 10.0, 10.0)
    >>> film = FullFilm(p, load=0.2, grid=ReynoldsGrid(24, 6))
    >>> from gbcore.theory.transient import orbit
    >>> o = orbit(film, rotor, compressibility=1.2, periods=4.5, rtol=1e-4)
    >>> o.outcome, o.valid, len(o.amplitude_history)        # four whole whirl periods fitted
    ('grows', True, 4)
    >>> round(o.growth_per_period, 4), round(o.linear_growth_per_period, 4)
    (0.0471, 0.0463)
    """
    from .stability.system import SupportedRotor

    if not isinstance(film, FullFilm):
        raise ValueError(f"film must be a FullFilm; got {type(film).__name__}")
    if not isinstance(rotor, SupportedRotor):
        raise ValueError(f"rotor must be a SupportedRotor; got {type(rotor).__name__}")
    lam = check_number("compressibility Λ", compressibility, low_open=True)
    per = check_number("periods", periods, low=0.0, high=float(MAX_PERIODS), low_open=True)
    amp = check_number("amplitude", amplitude, low=0.0, high=1.0, low_open=True, high_open=True)
    check_choice("start", start, ("mode", "circular"))
    check_choice("method", method, ("BDF", "Radau"))
    rt = check_number("rtol", rtol, low=1e-10, high=1e-2)
    spp = check_integer("samples_per_period", samples_per_period, low=8, high=512)
    hc = check_number("contact_film", contact_film, low=0.0, high=0.5, low_open=True)
    late = check_number("late", late, low=0.0, high=0.9)
    g = film.grid
    if g.n_theta > MAX_N_THETA or g.n_zeta > MAX_N_ZETA:
        raise ValueError(f"grid {g.n_theta} × {g.n_zeta} is too fine for a transient run (valid range: n_theta <= "
                         f"{MAX_N_THETA}, n_zeta <= {MAX_N_ZETA})")
    wall = time.perf_counter()
    system = OrbitSystem(film, rotor, lam)
    y0, mode = _start_vector(system, amp, start)
    h0 = system.min_film(y0)
    a_max = _largest_amplitude(system, mode, amp, hc)
    if amp >= a_max:
        raise ValueError(f"amplitude = {amp:g}: the initial whirl would come within the contact film "
                         f"{hc:g} of the bearing (valid range: 0 < amplitude < {a_max:.3g} at ε₀ = "
                         f"{system.eps0:.3f})")
    gam = mode.whirl_ratio if mode is not None else 0.5
    period = 2.0 * math.pi / gam
    t_end = per * period
    n_out = int(math.ceil(per * spp)) + 1
    t_eval = np.linspace(0.0, t_end, n_out)
    n = system.n
    atol = 0.01 * rt * amp

    def contact(t, y):
        return system.min_film(y) - hc

    contact.terminal = True
    contact.direction = -1
    message = ""
    try:
        with np.errstate(divide="raise", invalid="raise", over="raise"):
            sol = solve_ivp(system.rhs, (0.0, t_end), y0, method=method, t_eval=t_eval, jac=system.jacobian,
                            rtol=rt, atol=atol, events=contact)
        ok = sol.status >= 0
        message = sol.message
    except (FloatingPointError, ValueError, np.linalg.LinAlgError, ArithmeticError) as exc:
        sol, ok, message = None, False, f"integration failed: {exc}"
    except Exception as exc:  # SuperLU raises RuntimeError on a singular matrix
        sol, ok, message = None, False, f"integration failed: {type(exc).__name__}: {exc}"
    wall = time.perf_counter() - wall
    if sol is None or sol.t.size < 2:
        empty = np.zeros((0, 2))
        return Orbit(lam, system.eps0, math.nan, math.nan, "forward", math.nan, math.nan, h0, "failed", False,
                     message or "no output", 0.0, mode, np.zeros(0), empty, empty, np.zeros(0), 0, system.n_f,
                     system.n_jac, wall, (g.n_theta, g.n_zeta))
    Y = sol.y
    finite = np.all(np.isfinite(Y), axis=0)
    if not np.all(finite):
        last = int(np.argmin(finite))
        Y, tt = Y[:, :last], sol.t[:last]
        ok = False
        message = "the integration produced non-finite values and was stopped"
    else:
        tt = sol.t
    contact_hit = sol.status == 1 and len(sol.t_events[0]) > 0
    q = Y[n:n + 4].T
    journal, sleeve = q[:, 2:], q[:, :2]
    e = np.column_stack([system.eps0 + journal[:, 0] - sleeve[:, 0], journal[:, 1] - sleeve[:, 1]])
    hmin = float(min(h0, np.min(1.0 - np.hypot(e[:, 0], e[:, 1])))) if len(e) else h0
    if contact_hit:
        ye = sol.y_events[0][0]
        hmin = min(hmin, system.min_film(ye))
    # measured whirl frequency over the last half (angle of the dominant body's orbit)
    body = journal if np.max(np.abs(journal)) >= np.max(np.abs(sleeve)) else sleeve
    half = tt >= tt[-1] * 0.5 if len(tt) > 8 else np.ones(len(tt), bool)
    ang = np.unwrap(np.arctan2(body[half, 1], body[half, 0]))
    if len(ang) > 2 and tt[half][-1] > tt[half][0]:
        rate = (ang[-1] - ang[0]) / (tt[half][-1] - tt[half][0])
    else:
        rate = math.nan
    whirl_ratio = abs(rate) if math.isfinite(rate) else math.nan
    whirl = "forward" if not math.isfinite(rate) or rate >= 0 else "backward"
    fit_period = 2.0 * math.pi / whirl_ratio if whirl_ratio and math.isfinite(whirl_ratio) and whirl_ratio > 0 \
        else period
    amps, growth, n_fit = _fit(tt, q, fit_period, late)
    last = tt >= tt[-1] - fit_period
    amp_j = float(np.max(np.hypot(journal[last, 0], journal[last, 1]))) if np.any(last) else math.nan
    amp_s = float(np.max(np.hypot(sleeve[last, 0], sleeve[last, 1]))) if np.any(last) else math.nan
    done_periods = float(tt[-1] / fit_period) if fit_period > 0 else 0.0
    if contact_hit:
        outcome = "contact"
        message = (f"contact: the film closed to H = {hc:g} at τ = {sol.t_events[0][0]:.4g} "
                   f"(after {sol.t_events[0][0] / period:.1f} whirl periods)")
        valid = ok and n_fit >= 4
    elif not ok:
        outcome, valid = "failed", False
    else:
        valid = n_fit >= 4 and math.isfinite(growth)
        if not valid:
            outcome = "failed"
            message = "too few whirl periods to fit a growth rate (need at least 4 in the late part)"
        elif growth < -settle_tolerance:
            outcome = "decays"
        elif growth > settle_tolerance:
            outcome = "grows"
        else:
            outcome = "limit cycle" if amp_j > 2.0 * amp else ("grows" if growth > 0 else "decays")
        if valid:
            message = f"{outcome}: {growth:+.4g} per whirl period over the last {n_fit} periods"
    return Orbit(lam, system.eps0, growth,
                 whirl_ratio, whirl, amp_j, amp_s, hmin, outcome, bool(valid), message, done_periods, mode, tt,
                 journal, sleeve, amps, int(getattr(sol, "nlu", 0)), system.n_f, system.n_jac,
                 wall, (g.n_theta, g.n_zeta))


# --------------------------------------------------------------------------- convergence

@dataclass(frozen=True)
class OrbitConvergence:
    """Growth per period of the same orbit on several grids and integrator tolerances.

    Attributes
    ----------
    grids : tuple of (n_θ, n_ζ)
    grid_growth : ndarray
        Growth per period on each grid (at ``rtol`` of the reference).
    grid_linear : ndarray
        The linear eigenvalue's growth per period on each grid.
    rtols : ndarray
    rtol_growth : ndarray
        Growth per period at each integrator tolerance (on the middle grid of ``grids``, where
        :func:`convergence` runs the tolerance study).

    Examples
    --------
    Returned by :func:`convergence`:

    >>> from gbcore.theory.film import FilmParameters
    >>> from gbcore.theory.reynolds import ReynoldsGrid
    >>> from gbcore.theory.reynolds_dynamic import FullFilm
    >>> from gbcore.theory.stability import SupportedRotor
    >>> p = FilmParameters(5.0, 1.0, 1.0, line_feed_factor=1.5)      # the design bearing
    >>> rotor = SupportedRotor(524.9, 0.1, 10.0, 10.0)
    >>> from gbcore.theory.transient import convergence
    >>> c = convergence(p, rotor, 1.2, 0.2, grids=((24, 6),), rtols=(1e-5,), periods=4.5)
    >>> c.grids, c.grid_growth.round(4), c.grid_linear.round(4)
    (((24, 6),), array([0.0467]), array([0.0463]))
    """

    compressibility: float
    grids: tuple
    grid_growth: np.ndarray
    grid_linear: np.ndarray
    rtols: np.ndarray
    rtol_growth: np.ndarray


def convergence(params, rotor, compressibility: float, load: float, grids=((24, 6), (48, 12), (96, 24)),
                rtols=(1e-4, 1e-5, 1e-6), periods: float = 20.0, amplitude: float = 0.01) -> OrbitConvergence:
    """Grid and time-step convergence of an orbit's growth rate (for the chapter's convergence check).

    The growth per period of :func:`orbit` on each grid (at the finest ``rtols`` value) and
    with each integrator tolerance (on the middle grid), with the linear eigenvalue of each
    grid beside it.

    Examples
    --------
    The growth rate measured in time approaches the eigenvalue's as the integrator's tolerance tightens
    (one coarse grid, to keep it short):

    >>> from gbcore.theory.film import FilmParameters
    >>> from gbcore.theory.reynolds import ReynoldsGrid
    >>> from gbcore.theory.reynolds_dynamic import FullFilm
    >>> from gbcore.theory.stability import SupportedRotor
    >>> p = FilmParameters(5.0, 1.0, 1.0, line_feed_factor=1.5)      # the design bearing
    >>> rotor = SupportedRotor(524.9, 0.1, 10.0, 10.0)
    >>> from gbcore.theory.transient import convergence
    >>> c = convergence(p, rotor, 1.2, 0.2, grids=((24, 6),), rtols=(1e-4, 1e-5), periods=4.5)
    >>> print(c.rtol_growth.round(4), c.grid_linear.round(4))
    [0.0471 0.0467] [0.0463]
    """
    rt_ref = float(min(rtols))
    g_growth, g_lin = [], []
    films = {}
    for nt, nz in grids:
        ff = FullFilm(params, load=load, grid=ReynoldsGrid(int(nt), int(nz)))
        films[(nt, nz)] = ff
        o = orbit(ff, rotor, compressibility, periods, amplitude, rtol=rt_ref)
        g_growth.append(o.growth_per_period)
        g_lin.append(o.linear_growth_per_period)
    mid = tuple(grids[len(grids) // 2])
    r_growth = [orbit(films[mid], rotor, compressibility, periods, amplitude, rtol=float(r)).growth_per_period
                for r in rtols]
    return OrbitConvergence(float(compressibility), tuple(tuple(g) for g in grids), np.array(g_growth),
                            np.array(g_lin), np.array(rtols, float), np.array(r_growth))
