"""Stability boundaries at fixed C̄p, traced through folds (Figs 3.4.6-3.4.14).

Required support: Δ is a quadratic in S, so for any (Λ, γ) the support
impedances that make the system neutral are explicit
(:func:`gbcore.theory.stability.required_support`).  A stability
boundary at fixed C̄p is a curve in (Λ, γ, K̄p); it is followed here by
pseudo-arclength continuation, through folds, as the thesis' program "locked
on" to a boundary.

Examples
--------
>>> from gbcore.theory.film import FilmParameters
>>> from gbcore.theory.stability import LoadedFilm, trace_boundaries
>>> film = LoadedFilm(FilmParameters(5.0, 1.0, 1.0, line_feed_factor=1.5),
...                   load=0.2)
>>> curves = trace_boundaries(film, 524.9, 0.1, support_damping=10.0,
...                           kp_range=(5.0, 20.0),
...                          lambda_range=(0.5, 2.0), n_seeds=2)
>>> [(c.whirl, len(c.support_stiffness) > 2) for c in curves]
[('forward', True)]
"""
from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from ..checks import check_number as _check
from ..checks import check_range as _check_range
from ..film import check_lambda_range
from .loaded_film import LoadedFilm, impedance_at
from .system import WHIRL_SENSES, SupportedRotor, mode_shape, null_vector
from .mode_kernel import mode_function_point
from .records import PlanePoint, composes
from .thresholds import ImpedanceGrid, ThresholdSearchError, thresholds

# --------------------------------------------------------------------------- stability maps

@dataclass(frozen=True)
class BoundaryCurve:
    """A stability boundary at fixed C̄p, followed through the (K̄p, Λ) plane (Figs 3.4.6-3.4.14).

    Attributes
    ----------
    support_damping : float
        C̄p of the curve.
    whirl : str
        "forward" or "backward".
    support_stiffness, compressibility, gamma : ndarray
        K̄p, threshold Λ and threshold frequency ratio γ at each traced point,
        in tracing order (a fold in Λ appears as K̄p turning back).
    kind : ndarray of str
        "onset" or "cessation" at each point (whether the speed line at that
        K̄p becomes unstable or stable as Λ rises through the boundary).
    mode : ndarray of str
        "rotor" or "bearing" at each point (kinetic-energy share of the sleeve).
    ends : tuple of str
        Why the trace stopped at each end: "domain" (left the K̄p, Λ or γ
        window) or "gap" (the corrector failed; the map has a gap there, and
        plotting must not draw through it).

    Examples
    --------
    >>> from gbcore.theory.film import FilmParameters
    >>> from gbcore.theory.stability import LoadedFilm, trace_boundaries
    >>> film = LoadedFilm(FilmParameters(5.0, 1.0, 1.0, line_feed_factor=1.5), load=0.2)
    >>> curve = trace_boundaries(film, 524.9, 0.1, support_damping=10.0, kp_range=(8.0, 12.0),
    ...                          lambda_range=(0.8, 1.2), gamma_range=(0.3, 0.6), n_seeds=1)[0]
    >>> curve.whirl, curve.label, curve.ends, sorted(set(curve.kind.tolist()))
    ('forward', 'lower', ('domain', 'domain'), ['onset'])
    >>> row = curve.as_rows()[0]
    >>> row["cp"], row["mode"], round(row["kp"], 2), round(row["lambda"], 4)
    (10.0, 'rotor', 12.04, 0.9637)
    """

    support_damping: float
    whirl: str
    support_stiffness: np.ndarray
    compressibility: np.ndarray
    gamma: np.ndarray
    kind: np.ndarray
    mode: np.ndarray
    ends: tuple

    @property
    def label(self) -> str:
        """"lower" for a mainly rotor-mode boundary, "upper" for a bearing-mode one."""
        share_bearing = np.mean(self.mode == "bearing") if len(self.mode) else 0.0
        return "upper" if share_bearing > 0.5 else "lower"

    def as_rows(self) -> list[dict]:
        return [{"cp": self.support_damping, "kp": float(k), "lambda": float(l), "gamma": float(g),
                 "kind": str(t), "mode": str(m), "whirl": self.whirl, "boundary": self.label}
                for k, l, g, t, m in zip(self.support_stiffness, self.compressibility, self.gamma,
                                         self.kind, self.mode)]


@composes("point", PlanePoint)
@dataclass(frozen=True)
class Unresolved:
    """A place where the threshold search could not converge (a map marks it, never draws through it).

    ``compressibility`` and ``gamma`` read those of ``point``.

    Examples
    --------
    >>> u = Unresolved(3.0, PlanePoint(1.2, 0.45), "no convergence")
    >>> u.compressibility, u.gamma
    (1.2, 0.45)
    """

    support_stiffness: float
    point: PlanePoint
    message: str


@dataclass(frozen=True)
class BoundaryMap:
    """The traced boundaries at one C̄p, and the places the search could not resolve.

    Iterating over it (or indexing it) gives the :class:`BoundaryCurve` objects.

    Examples
    --------
    >>> from gbcore.theory.film import FilmParameters
    >>> from gbcore.theory.stability import LoadedFilm, trace_boundaries
    >>> film = LoadedFilm(FilmParameters(5.0, 1.0, 1.0, line_feed_factor=1.5), load=0.2)
    >>> found = trace_boundaries(film, 524.9, 0.1, support_damping=10.0, kp_range=(8.0, 12.0),
    ...                          lambda_range=(0.8, 1.2), gamma_range=(0.3, 0.6), n_seeds=1)
    >>> len(found), found.unresolved, [curve.whirl for curve in found]
    (1, (), ['forward'])
    """

    curves: tuple
    unresolved: tuple = ()

    def __iter__(self):
        return iter(self.curves)

    def __len__(self):
        return len(self.curves)

    def __getitem__(self, i):
        return self.curves[i]


class _Tracer:
    """Pseudo-arclength continuation of the curve :math:`h_k = 0` in y = (Λ, γ, log₁₀ K̄p)."""

    def __init__(self, film, rotor_mass, mass_ratio, cp, k, box, ds=0.01, ds_min=1e-4, ds_max=0.025):
        self.film, self.q, self.mb, self.cp, self.k = film, rotor_mass, mass_ratio, cp, k
        self.box = np.asarray(box, float)          # [[Λlo, Λhi], [γlo, γhi], [log Kp lo, hi]]
        self.w = 1.0 / (self.box[:, 1] - self.box[:, 0])
        self.ds, self.ds_min, self.ds_max = ds, ds_min, ds_max

    def _rotor(self, logkp):
        # the groups were checked once by trace_boundaries; here only K̄p moves, along the curve
        r = object.__new__(SupportedRotor)
        for name, value in (("rotor_mass", self.q), ("mass_ratio", self.mb), ("support_stiffness", 10.0 ** logkp),
                            ("support_damping", self.cp)):
            object.__setattr__(r, name, value)
        return r

    def residual(self, y):
        """(Re :math:`h_k`, Im :math:`h_k`) at y = (Λ, γ, log₁₀ K̄p): one film evaluation."""
        lam, gam, u = float(y[0]), float(y[1]), float(y[2])
        Z = impedance_at(self.film, lam, gam)
        h = mode_function_point(Z, lam, gam, self._rotor(u), self.k)
        return np.array([h.real, h.imag])

    def residual_and_jacobian(self, y):
        lam, gam, u = y
        hl, hg, hu = 1e-6 * max(1.0, lam), 1e-6 * max(1.0, gam), 1e-6
        L = np.array([lam, lam + hl, lam - hl, lam, lam])
        G = np.array([gam, gam, gam, gam + hg, gam - hg])
        Z = impedance_at(self.film, L, G)
        r = self._rotor(u)
        h0 = np.array([mode_function_point(Z[i], L[i], G[i], r, self.k) for i in range(5)])
        h_kp = np.array([mode_function_point(Z[0], L[0], G[0], self._rotor(uu), self.k) for uu in (u + hu, u - hu)])
        cols = [(h0[1] - h0[2]) / (2 * hl), (h0[3] - h0[4]) / (2 * hg), (h_kp[0] - h_kp[1]) / (2 * hu)]
        J = np.array([[c.real for c in cols], [c.imag for c in cols]])
        return np.array([h0[0].real, h0[0].imag]), J

    @staticmethod
    def tangent(J):
        t = np.cross(J[0], J[1])
        n = np.linalg.norm(t)
        return t / n if n > 0 else t

    def inside(self, y):
        return all(lo <= v <= hi for v, (lo, hi) in zip(y.tolist(), self.box.tolist()))

    def correct(self, y_pred, t, J0=None, tol=1e-10, max_iter=10, chord_iter=12):
        """Pseudo-arclength corrector from the predicted point.

        With ``J0`` (the Jacobian at the last point of the curve) a chord method is tried first: J0 is
        kept and only the residual is evaluated at each iteration (one film evaluation instead of five);
        if it does not converge in ``chord_iter`` iterations, Newton with a fresh Jacobian takes over.
        """
        tw = t * self.w**2
        if J0 is not None:
            A = np.vstack([J0, tw])
            y = y_pred.copy()
            try:
                lu = np.linalg.inv(A)
            except np.linalg.LinAlgError:
                lu = None
            if lu is not None:
                for _ in range(chord_iter):
                    f = self.residual(y)
                    dy = -lu @ np.array([f[0], f[1], np.dot(tw, y - y_pred)])
                    y = y + dy
                    if not _finite_positive(y):
                        break
                    if (np.abs(dy) * self.w).max() < tol:
                        f, J = self.residual_and_jacobian(y)
                        return y, J
        y = y_pred.copy()
        for _ in range(max_iter):
            f, J = self.residual_and_jacobian(y)
            A = np.vstack([J, tw])
            b = -np.concatenate([f, [np.dot(tw, y - y_pred)]])
            try:
                dy = np.linalg.solve(A, b)
            except np.linalg.LinAlgError:
                return None
            y = y + dy
            if not _finite_positive(y):
                return None
            if np.max(np.abs(dy) * self.w) < tol:
                f, J = self.residual_and_jacobian(y)
                return y, J
        return None

    def run(self, y0, direction, max_points=400):
        """Follow the curve from y0 (on it) in ``direction`` (+1/−1); returns (points, end reason)."""
        f, J = self.residual_and_jacobian(y0)
        t = self.tangent(J / self.w) * direction
        # metric: step in scaled coordinates; tangent computed in scaled space, mapped back
        pts = [y0]
        jacs = [J]
        ds = self.ds
        y = y0
        end = "domain"
        while len(pts) < max_points:
            ts = t / self.w                     # step direction in real coordinates
            ts = ts / np.linalg.norm(ts * self.w)
            res = self.correct(y + ds * ts, ts, jacs[-1])
            if res is None:
                ds /= 2
                if ds < self.ds_min:
                    end = "gap"
                    break
                continue
            y_new, J_new = res
            t_new = self.tangent(J_new / self.w)
            if np.dot(t_new, t) < 0:
                t_new = -t_new
            if not self.inside(y_new):
                pts.append(y_new)
                jacs.append(J_new)
                break
            pts.append(y_new)
            jacs.append(J_new)
            y, t = y_new, t_new
            ds = min(ds * 1.5, self.ds_max)
        return pts, jacs, end


def trace_boundaries(film: LoadedFilm, rotor_mass: float, mass_ratio: float, support_damping: float,
                     kp_range=(0.1, 100.0), lambda_range=(0.1, 10.0), gamma_range=(0.02, 1.5),
                     n_seeds: int = 6, grid: ImpedanceGrid | None = None) -> list[BoundaryCurve]:
    """Every stability boundary at fixed C̄p in the window, traced through folds (Figs 3.4.6-3.4.9).

    Seeds are the thresholds (:func:`thresholds`) on ``n_seeds`` speed lines
    at log-spaced K̄p; from each seed not already on a traced curve the curve
    :math:`h_k = 0` is followed both ways by pseudo-arclength continuation
    in (Λ, γ, log₁₀ K̄p) until it leaves the window or the corrector fails
    (recorded as a gap).  A fold — the boundary turning back in K̄p — is an
    ordinary point of the curve; the band it encloses is stable at all speeds.

    Returns
    -------
    BoundaryMap
        Iterable over the :class:`BoundaryCurve` objects; ``.unresolved``
        lists the speed lines whose threshold search did not converge
        somewhere (where, and why), which a plot must mark.

    Examples
    --------
    The boundary at C̄p = 10 crosses K̄p = 10 at the onset Λ = 0.979 that
    :func:`~gbcore.theory.stability.thresholds` finds on that speed line:

    >>> import numpy as np
    >>> from gbcore.theory.film import FilmParameters
    >>> from gbcore.theory.stability import LoadedFilm, trace_boundaries
    >>> film = LoadedFilm(FilmParameters(5.0, 1.0, 1.0, line_feed_factor=1.5), load=0.2)
    >>> curve = trace_boundaries(film, 524.9, 0.1, support_damping=10.0, kp_range=(8.0, 12.0),
    ...                          lambda_range=(0.8, 1.2), gamma_range=(0.3, 0.6), n_seeds=1)[0]
    >>> round(float(curve.support_stiffness.min()), 2), round(float(curve.support_stiffness.max()), 2)
    (7.97, 12.04)
    >>> round(float(np.interp(10.0, curve.support_stiffness[::-1], curve.compressibility[::-1])), 3)
    0.979
    """
    cp = _check("support_damping C̄p", support_damping)
    klo, khi = _check_range("kp_range", kp_range)
    lo, hi = check_lambda_range(lambda_range)
    glo, ghi = _check_range("gamma_range", gamma_range)
    if grid is None or grid.film is not film:
        grid = ImpedanceGrid.build(film, (lo, hi), (glo, ghi))
    box = [[lo, hi], [glo, ghi], [math.log10(klo), math.log10(khi)]]
    curves = []
    unresolved = []
    traced: list[tuple[int, np.ndarray]] = []
    w = 1.0 / (np.array(box)[:, 1] - np.array(box)[:, 0])
    for kp in np.geomspace(klo, khi, n_seeds):
        rotor = SupportedRotor(rotor_mass, mass_ratio, float(kp), cp)
        try:
            seeds = thresholds(film, rotor, (lo, hi), (glo, ghi), grid=grid)
        except ThresholdSearchError as exc:
            unresolved.append(Unresolved(float(kp), PlanePoint(exc.compressibility, exc.gamma), str(exc)))
            seeds = exc.found
        for th in seeds:
            k = WHIRL_SENSES.index(th.whirl)
            y0 = np.array([th.compressibility, th.gamma, math.log10(kp)])
            if any(kk == k and _distance_to_polyline(y0, pts, w) < 2e-3 for kk, pts in traced):
                continue
            tr = _Tracer(film, rotor_mass, mass_ratio, cp, k, box)
            back, jb, end_b = tr.run(y0, -1)
            fwd, jf, end_f = tr.run(y0, +1)
            pts = np.array(back[::-1] + fwd[1:])
            jacs = jb[::-1] + jf[1:]
            traced.append((k, pts))
            curves.append(_make_curve(film, rotor_mass, mass_ratio, cp, k, pts, jacs, (end_b, end_f)))
    return BoundaryMap(tuple(curves), tuple(unresolved))


def _finite_positive(y) -> bool:
    """Whether the point y = (Λ, γ, log₁₀ K̄p) is finite with Λ > 0 and γ > 0."""
    lam, gam, u = y.tolist()
    return math.isfinite(lam + gam + u) and lam > 0 and gam > 0


def _distance_to_polyline(y, pts, w) -> float:
    """Smallest scaled distance from point y to the polyline through pts (rows)."""
    p = np.asarray(pts) * w
    q = np.asarray(y) * w
    if len(p) == 1:
        return float(np.linalg.norm(p[0] - q))
    a, b = p[:-1], p[1:]
    ab = b - a
    t = np.clip(np.einsum("ij,ij->i", q - a, ab) / np.maximum(np.einsum("ij,ij->i", ab, ab), 1e-300), 0, 1)
    return float(np.min(np.linalg.norm(a + t[:, None] * ab - q, axis=1)))


def _make_curve(film, q, mb, cp, k, pts, jacs, ends) -> BoundaryCurve:
    kinds, modes = [], []
    for y, J in zip(pts, jacs):
        rotor = SupportedRotor(q, mb, 10.0 ** y[2], cp)
        kinds.append("onset" if np.linalg.det(J[:, :2]) < 0 else "cessation")
        Z = impedance_at(film, y[0], y[1])
        modes.append(mode_shape(null_vector(Z, y[0], y[1], rotor), mb).mode)
    return BoundaryCurve(cp, WHIRL_SENSES[k], 10.0 ** pts[:, 2], pts[:, 0], pts[:, 1],
                         np.array(kinds), np.array(modes), tuple(ends))
