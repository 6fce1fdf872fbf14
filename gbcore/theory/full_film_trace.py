"""Threshold curves of the full film traced through the (K̄p, Λ, γ) space, and their folds in K̄p located exactly.

The full film's thresholds at fixed C̄p lie on curves :math:`h_k` (Λ, γ; K̄p) = 0 (the mode
functions of the 4 × 4 system (3.2.4), :func:`gbcore.theory.stability.mode_functions`,
with the full film's impedance Z̄(Λ, γ) of :class:`gbcore.theory.reynolds_dynamic.FullFilm`).
As for the linearized film (:func:`gbcore.theory.stability.trace_boundaries`) each curve is
followed by pseudo-arclength continuation in (Λ, γ, log₁₀ K̄p), so that it passes a fold in
K̄p — a boundary turning back, such as the crossover of section 3.4.3 or the K̄p below which a
damped support is stable at all speeds — as an ordinary point.  The support enters the system
analytically; only the film costs (a load balance per new Λ, cached by Λ on the films of the
shared :class:`gbcore.theory.full_film_search.FullFilmScan`).

Three steps:

1. Seeds: the full film's own search (:func:`gbcore.theory.full_film_search.search_full_film`)
   on a few speed lines; each root not on a curve already traced starts one.
2. Trace: each curve is followed on the scanned (coarse) film both ways until it leaves the
   window.
3. Report: at every requested K̄p where the traced curve passes, the threshold is polished at
   that K̄p onto the fine grid and Richardson-extrapolated exactly as the search does (so the
   numbers are those of a separate search at that K̄p); at every fold in K̄p the fold is
   located on each grid as the extremum of K̄p(Λ) along the curve (dK̄p/ds = 0, a 1-D
   optimization in Λ, each Λ a 2-D Newton in (γ, log K̄p)) and the two grids' folds are
   Richardson-extrapolated.  The fold is a value of the curve, not of one speed line: between the
   coarse and fine grids' folds one grid has two roots and the other none, so the extrapolation
   of thresholds at fixed K̄p is not defined there.

Everything is dimensionless in the thesis' groups.

Examples
--------
One curve of the design bearing (P̄s = 5, C̄p = 10) traced over K̄p = 5-20 and reported at both ends:

>>> from gbcore.theory.full_film_search import FullFilmScan
>>> from gbcore.verify.full_film import design_case
>>> c = design_case()
>>> scan = FullFilmScan.build(c.params, (0.8, 1.3), (0.1, 0.8), load=c.load)
>>> (curve,) = trace_full_film(scan, 524.9, 0.1, 10.0, (5.0, 20.0), [5.0, 20.0], n_seeds=1)
>>> [(float(k), round(t.compressibility, 3)) for k, t in zip(curve.support_stiffness, curve.thresholds)]
[(20.0, 0.943), (5.0, 1.163)]
>>> curve.folds, curve.ends          # no fold in this window: the curve leaves it at both ends
((), ('domain', 'domain'))
"""
from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from . import full_film_search as ffs
from . import reynolds_dynamic as rd
from .checks import check_number, check_range

__all__ = ["FullFilmFold", "FullFilmCurve", "FullFilmTrace", "trace_full_film", "fold_on"]

#: speed lines whose full-film search seeds the tracing (log-spaced over the K̄p window)
N_SEEDS = 4
#: relative step in Λ of the corrector's forward difference (a load balance solved to 1e-10 in W̄)
STEP_LAMBDA = 1e-5
#: the tracer's largest step (scaled by the window, as the linearized tracer's 0.025): the path only guides
DS_MAX = 0.05
#: scaled distance under which a seed lies on a curve already traced
ON_CURVE = 2e-3


@dataclass(frozen=True)
class FullFilmFold:
    """A fold in K̄p of a full-film threshold curve: where dK̄p/ds = 0 and two thresholds of one speed line meet.

    Attributes
    ----------
    support_stiffness, compressibility, gamma : float
        K̄p, Λ and γ of the fold, Richardson-extrapolated from the two grids' folds.
    turn : str
        "min" when the curve reaches its smallest K̄p there (it turns back to stiffer supports), "max"
        when its largest.
    whirl : str
    grid_support_stiffness : tuple
        K̄p of the fold on the fine grid and on the scanned one.

    Examples
    --------
    The fold of one grid's curve as the tracer records it (see :func:`fold_on`):

    >>> import math
    >>> from gbcore.theory.film import FilmParameters
    >>> from gbcore.theory.reynolds import ReynoldsGrid
    >>> from gbcore.theory.reynolds_dynamic import FullFilm
    >>> film = FullFilm(FilmParameters(5.0, 1.0, 1.0, line_feed_factor=1.5), eps0=0.1,
    ...                 grid=ReynoldsGrid(24, 6))
    >>> from gbcore.theory.full_film_trace import FullFilmFold, fold_on
    >>> lam, gam, kp = fold_on(film, 524.9, 0.1, 1.0, "forward", (4.0, 6.5), 0.05, math.log10(0.47), "min")
    >>> fold = FullFilmFold(kp, lam, gam, "min", "forward", (kp,))
    >>> d = fold.as_dict()
    >>> d["turn"], round(d["kp"], 4), round(d["lambda"], 3), round(d["gamma"], 4)
    ('min', 0.4705, 4.849, 0.0455)
    """

    support_stiffness: float
    compressibility: float
    gamma: float
    turn: str
    whirl: str
    grid_support_stiffness: tuple

    def as_dict(self) -> dict:
        """The fold as plain numbers (JSON-ready): ``kp``, ``lambda``, ``gamma``, ``turn``, ``whirl``, ``kp_on_grids``."""
        return {"kp": float(self.support_stiffness), "lambda": float(self.compressibility), "gamma": float(self.gamma),
                "turn": self.turn, "whirl": self.whirl,
                "kp_on_grids": [float(k) for k in self.grid_support_stiffness]}


@dataclass(frozen=True)
class FullFilmCurve:
    """One threshold curve of the full film at fixed C̄p.

    Attributes
    ----------
    support_damping : float
    whirl : str
    path : ndarray, shape (n, 3)
        The traced points (Λ, γ, K̄p) on the scanned film, in tracing order.
    path_modes : tuple of str
        "rotor" or "bearing" at each traced point (kinetic-energy share of the sleeve, on the scanned film).
    support_stiffness : ndarray
        The requested K̄p at which the curve's thresholds were polished, in order along the curve
        (a K̄p appears twice on a curve that folds between them).
    thresholds : tuple of FullFilmThreshold
        The threshold at each of those K̄p (fine grid, Richardson-extrapolated as by the search; with no
        linearized counterpart: a linearized search at every K̄p would cost more than the polish).
    folds : tuple of FullFilmFold
        Its folds in K̄p, in order along the curve.
    ends : tuple of str
        Why the trace stopped at each end: "domain" (left the window) or "gap" (the corrector failed).
    positions, fold_positions : ndarray
        Where each threshold and each fold lies along ``path`` (a fractional index: 2.5 is halfway from
        point 2 to point 3), to draw the curve through both in order.
    edges : tuple of (position, K̄p, Λ)
        Where the curve leaves the window through one of its Λ bounds (on the fine grid at that Λ,
        extrapolated as the folds): the ends of the curve as drawn.
    unresolved : tuple of str
        Points of the curve that could not be polished onto the fine grid, or folds that could not be
        located, each in words.

    Examples
    --------
    The curve of the design bearing at C̄p = 10, traced over K̄p = 10-40 (a coarse grid, ε₀ held at 0.12):

    >>> from gbcore.theory.film import FilmParameters
    >>> from gbcore.theory.full_film_search import FullFilmScan
    >>> from gbcore.theory.full_film_trace import trace_full_film
    >>> from gbcore.theory.reynolds import ReynoldsGrid
    >>> p = FilmParameters(5.0, 1.0, 1.0, line_feed_factor=1.5)      # the design bearing
    >>> scan = FullFilmScan.build(p, (0.9, 1.0), (0.4, 0.55), eps0=0.12, grid=ReynoldsGrid(24, 6),
    ...                           extrapolate=False)
    >>> (curve,) = trace_full_film(scan, 524.9, 0.1, 10.0, (10.0, 40.0), [10.0, 40.0], n_seeds=1)
    >>> curve.whirl, curve.label, curve.ends
    ('forward', 'lower', ('domain', 'domain'))
    >>> kp, lam = curve.line()         # the curve as drawn: through both thresholds, along the traced path between
    >>> len(kp) > 10, float(kp[0]), float(kp[-1]), float(lam[0].round(4)), float(lam[-1].round(4))
    (True, 40.0, 10.0, 0.9244, 0.9549)
    """

    support_damping: float
    whirl: str
    path: np.ndarray
    path_modes: tuple
    support_stiffness: np.ndarray
    thresholds: tuple
    folds: tuple
    ends: tuple
    positions: np.ndarray
    fold_positions: np.ndarray
    edges: tuple = ()
    unresolved: tuple = ()

    def line(self) -> tuple:
        """(K̄p, Λ) of the curve as drawn: through its thresholds, folds and edges in order along it, and between
        them along the traced path.

        The path is traced on the scanned (coarse) film, the thresholds and folds are polished onto the fine grid
        and extrapolated: between two of them the line follows the path's shape, shifted (in log K̄p and Λ)
        by the polished points' offsets from the path, interpolated along it, so that it passes through every
        polished point exactly and bends as the traced curve bends, not in straight segments.
        """
        pts = sorted([(p, t.compressibility, k) for p, t, k in zip(self.positions, self.thresholds,
                                                                      self.support_stiffness)]
                     + [(p, f.compressibility, f.support_stiffness) for p, f in zip(self.fold_positions, self.folds)]
                     + [(p, lam, k) for p, k, lam in self.edges])
        pos = np.array([p for p, _, _ in pts], dtype=float)
        lam = np.array([v for _, v, _ in pts], dtype=float)
        kp = np.array([k for _, _, k in pts], dtype=float)
        path = np.asarray(self.path, dtype=float)
        if len(pts) >= 2 and len(path) >= 2 and np.all(np.diff(pos) > 0):
            index = np.arange(len(path), dtype=float)
            path_lam, path_logk = path[:, 0], np.log10(path[:, 2])
            inner = index[(index > pos[0]) & (index < pos[-1]) & ~np.isin(index, pos)]
            shift_lam = lam - np.interp(pos, index, path_lam)
            shift_logk = np.log10(kp) - np.interp(pos, index, path_logk)
            inner_lam = path_lam[inner.astype(int)] + np.interp(inner, pos, shift_lam)
            inner_kp = 10.0 ** (path_logk[inner.astype(int)] + np.interp(inner, pos, shift_logk))
            order = np.argsort(np.concatenate([pos, inner]), kind="stable")
            lam = np.concatenate([lam, inner_lam])[order]
            kp = np.concatenate([kp, inner_kp])[order]
        return kp, lam

    @property
    def label(self) -> str:
        """"upper" for a mainly bearing-mode curve, "lower" for a rotor-mode one (over the traced points, as the
        linearized maps)."""
        return "upper" if np.mean([m == "bearing" for m in self.path_modes]) > 0.5 else "lower"


@dataclass(frozen=True)
class FullFilmTrace:
    """Every traced threshold curve of the full film at one C̄p, and the seeds' searches.

    Iterating over it gives the :class:`FullFilmCurve` objects.

    Examples
    --------
    >>> from gbcore.theory.film import FilmParameters
    >>> from gbcore.theory.full_film_search import FullFilmScan
    >>> from gbcore.theory.full_film_trace import trace_full_film
    >>> from gbcore.theory.reynolds import ReynoldsGrid
    >>> p = FilmParameters(5.0, 1.0, 1.0, line_feed_factor=1.5)      # the design bearing
    >>> scan = FullFilmScan.build(p, (0.9, 1.0), (0.4, 0.55), eps0=0.12, grid=ReynoldsGrid(24, 6),
    ...                           extrapolate=False)
    >>> tr = trace_full_film(scan, 524.9, 0.1, 10.0, (10.0, 40.0), [10.0, 40.0], n_seeds=1)
    >>> len(tr), tr.seeds, tr.complete, tr.problems()
    (1, (10.0,), True, [])
    >>> [(c.whirl, len(c.thresholds)) for c in tr]
    [('forward', 2)]
    """

    support_damping: float
    curves: tuple
    seeds: tuple
    seed_searches: tuple

    def __iter__(self):
        return iter(self.curves)

    def __len__(self):
        return len(self.curves)

    @property
    def complete(self) -> bool:
        """True when every seed search was complete, every curve ended at the window and nothing was unresolved."""
        return (all(s.complete for s in self.seed_searches) and not any(c.unresolved for c in self.curves)
                and all(e == "domain" for c in self.curves for e in c.ends))

    def problems(self) -> list[str]:
        out = [f"K̄p = {k:.4g}: {p}" for k, s in zip(self.seeds, self.seed_searches) for p in s.problems()]
        for c in self.curves:
            out += [f"the {c.whirl} curve: {u}" for u in c.unresolved]
            out += [f"the {c.whirl} curve ends in a gap (continuation failed) near K̄p = {c.path[i, 2]:.4g}"
                    for e, i in zip(c.ends, (0, -1)) if e == "gap"]
        return out


def _rotor(q, mb, kp, cp):
    from .stability import SupportedRotor

    r = object.__new__(SupportedRotor)                # checked once by trace_full_film; only K̄p moves
    for name, value in (("rotor_mass", q), ("mass_ratio", mb), ("support_stiffness", kp), ("support_damping", cp)):
        object.__setattr__(r, name, value)
    return r


def _h(film, lam, gam, rotor, k):
    from .stability.mode_kernel import mode_function_point

    return mode_function_point(film.linearization(lam).impedance(1j * gam), lam, gam, rotor, k)


class _FullFilmTracer:
    """The linearized tracer's continuation (:func:`gbcore.theory.stability.trace_boundaries`) on a full film.

    The residual is one film evaluation; the Jacobian takes Z̄ and dZ̄/ds at the point (one
    factorization: γ exactly), a forward difference in Λ (one more load balance) and differences in
    log K̄p (no film cost).
    """

    def __init__(self, film, q, mb, cp, k, box):
        from .stability.boundaries import _Tracer

        self.film, self.q, self.mb, self.cp, self.k = film, q, mb, cp, k
        self._t = _Tracer(film, q, mb, cp, k, box, ds_max=DS_MAX)
        self._t.residual = self.residual
        self._t.residual_and_jacobian = self.residual_and_jacobian
        default = self._t.correct
        # the path only guides the polish at each reported K̄p and brackets each fold: a scaled 1e-6 suffices
        self._t.correct = lambda y, t, J0=None: default(y, t, J0, tol=1e-6)

    def residual(self, y):
        h = _h(self.film, float(y[0]), float(y[1]), _rotor(self.q, self.mb, 10.0 ** float(y[2]), self.cp), self.k)
        return np.array([h.real, h.imag])

    def residual_and_jacobian(self, y):
        from .stability.mode_kernel import mode_function_point

        lam, gam, u = float(y[0]), float(y[1]), float(y[2])
        hl, hg, hu = STEP_LAMBDA * lam, 1e-5 * max(gam, 0.05), 1e-6
        z, dz = self.film.linearization(lam).impedance_and_derivative(1j * gam)
        r = _rotor(self.q, self.mb, 10.0 ** u, self.cp)
        h0 = mode_function_point(z, lam, gam, r, self.k)
        hl1 = mode_function_point(self.film.linearization(lam + hl).impedance(1j * gam), lam + hl, gam, r, self.k)
        hgp = mode_function_point(z + 1j * hg * dz, lam, gam + hg, r, self.k)
        hgm = mode_function_point(z - 1j * hg * dz, lam, gam - hg, r, self.k)
        hup = mode_function_point(z, lam, gam, _rotor(self.q, self.mb, 10.0 ** (u + hu), self.cp), self.k)
        hum = mode_function_point(z, lam, gam, _rotor(self.q, self.mb, 10.0 ** (u - hu), self.cp), self.k)
        cols = [(hl1 - h0) / hl, (hgp - hgm) / (2 * hg), (hup - hum) / (2 * hu)]
        return np.array([h0.real, h0.imag]), np.array([[c.real for c in cols], [c.imag for c in cols]])

    def run(self, y0, direction):
        return self._t.run(np.asarray(y0, float), direction)


def _at_lambda(film, lam, gam, u, q, mb, cp, k, tol=1e-12, max_iter=30):
    """(γ, log₁₀ K̄p) of the curve at a fixed Λ: 2-D Newton in (γ, u), one factorization per iterate."""
    from .stability.mode_kernel import mode_function_point

    lin = film.linearization(lam)
    for _ in range(max_iter):
        hg, hu = 1e-6 * max(gam, 0.05), 1e-6
        z, dz = lin.impedance_and_derivative(1j * gam)
        r = _rotor(q, mb, 10.0 ** u, cp)
        h0 = mode_function_point(z, lam, gam, r, k)
        dg = (mode_function_point(z + 1j * hg * dz, lam, gam + hg, r, k)
              - mode_function_point(z - 1j * hg * dz, lam, gam - hg, r, k)) / (2 * hg)
        du = (mode_function_point(z, lam, gam, _rotor(q, mb, 10.0 ** (u + hu), cp), k)
              - mode_function_point(z, lam, gam, _rotor(q, mb, 10.0 ** (u - hu), cp), k)) / (2 * hu)
        J = np.array([[dg.real, du.real], [dg.imag, du.imag]])
        try:
            dgam, du_ = np.linalg.solve(J, [-h0.real, -h0.imag])
        except np.linalg.LinAlgError:
            break
        shrink = max(1.0, abs(dgam) / (0.2 * gam), abs(du_) / 0.3)
        gam, u = gam + dgam / shrink, u + du_ / shrink
        if not gam > 0:
            break
        if shrink == 1.0 and abs(dgam) <= tol * gam and abs(du_) <= tol:
            return gam, u
    raise ValueError(f"the curve could not be followed at Λ = {lam:.6g} (Newton in γ and K̄p did not converge)")


def fold_on(film, q, mb, cp, whirl, lam_bracket, gamma, log_kp, turn):
    """(Λ, γ, K̄p) of a fold in K̄p of one full film's threshold curve, in a Λ bracket containing it.

    K̄p(Λ) along the curve (a 2-D Newton in γ and log₁₀ K̄p at each Λ) has its extremum at the fold,
    found by bounded Brent minimization in Λ to a relative 10⁻⁹; ``turn`` says which ("min" or "max").
    Raises ValueError when the extremum lies on the bracket's edge (no fold inside it).

    Examples
    --------
    The design bearing on a soft support with little damping (C̄p = 1): its lower threshold curve turns
    back at K̄p = 0.47, below which this branch has no threshold at all:

    >>> import math
    >>> from gbcore.theory.film import FilmParameters
    >>> from gbcore.theory.reynolds import ReynoldsGrid
    >>> from gbcore.theory.reynolds_dynamic import FullFilm
    >>> film = FullFilm(FilmParameters(5.0, 1.0, 1.0, line_feed_factor=1.5), eps0=0.1,
    ...                 grid=ReynoldsGrid(24, 6))
    >>> from gbcore.theory.full_film_trace import fold_on
    >>> lam, gam, kp = fold_on(film, 524.9, 0.1, 1.0, "forward", (4.0, 6.5), 0.05, math.log10(0.47), "min")
    >>> round(lam, 3), round(float(gam), 4), round(float(kp), 4)
    (4.849, 0.0455, 0.4705)
    >>> fold_on(film, 524.9, 0.1, 1.0, "forward", (5.5, 6.5), 0.05, math.log10(0.47), "min")
    Traceback (most recent call last):
        ...
    ValueError: no fold in K̄p of the forward curve for Λ in [5.5, 6.5]
    """
    from scipy.optimize import minimize_scalar

    from .stability.system import WHIRL_SENSES

    k = WHIRL_SENSES.index(whirl)
    sign = 1.0 if turn == "min" else -1.0
    lo, hi = sorted(lam_bracket)
    state = {"g": float(gamma), "u": float(log_kp)}

    def f(lam):
        g, u = _at_lambda(film, float(lam), state["g"], state["u"], q, mb, cp, k)
        state["g"], state["u"] = g, u
        return sign * u

    r = minimize_scalar(f, bounds=(lo, hi), method="bounded", options={"xatol": 1e-9 * lo, "maxiter": 80})
    lam = float(r.x)
    if not r.success or min(lam - lo, hi - lam) <= 1e-6 * lam:
        raise ValueError(f"no fold in K̄p of the {whirl} curve for Λ in [{lo:.6g}, {hi:.6g}]")
    g, u = _at_lambda(film, lam, state["g"], state["u"], q, mb, cp, k)
    return lam, g, 10.0 ** u


def _fold(scan, q, mb, cp, whirl, path, i) -> FullFilmFold:
    """The fold near traced point i (an extremum of log K̄p along the path), on both grids, extrapolated."""
    turn = "min" if path[i, 2] < path[i - 1, 2] else "max"
    lam_c, gam_c, kp_c = fold_on(scan.coarse, q, mb, cp, whirl, (path[i - 1, 0], path[i + 1, 0]), path[i, 1],
                                 math.log10(path[i, 2]), turn)
    if scan.coarse is scan.fine:
        return FullFilmFold(kp_c, lam_c, gam_c, turn, whirl, (kp_c,))
    # the fine grid's fold lies within the grids' error (a few per cent in Λ) of the coarse one's
    lam_f, gam_f, kp_f = fold_on(scan.fine, q, mb, cp, whirl, (lam_c / 1.08, lam_c * 1.08), gam_c,
                                 math.log10(kp_c), turn)
    if not scan.extrapolate:
        return FullFilmFold(kp_f, lam_f, gam_f, turn, whirl, (kp_f, kp_c))
    return FullFilmFold(kp_f + (kp_f - kp_c) / 3.0, lam_f + (lam_f - lam_c) / 3.0, gam_f + (gam_f - gam_c) / 3.0,
                        turn, whirl, (kp_f, kp_c))


def _crossings(path, log_kp):
    """Indices i and fractions t where the path's log K̄p passes log_kp between points i and i + 1."""
    u = np.log10(path[:, 2]) - log_kp
    out = []
    for i in range(len(u) - 1):
        if u[i] == 0.0 or u[i] * u[i + 1] < 0.0:
            out.append((i, u[i] / (u[i] - u[i + 1]) if u[i] != u[i + 1] else 0.0))
    return out


def _distance(y, pts, w) -> float:
    from .stability.boundaries import _distance_to_polyline

    return _distance_to_polyline(y, pts, w)


def trace_full_film(scan: ffs.FullFilmScan, rotor_mass: float, mass_ratio: float, support_damping: float,
                    kp_range=(0.1, 100.0), support_stiffness=None, *, n_seeds: int = N_SEEDS) -> FullFilmTrace:
    """Every threshold curve of the full film at fixed C̄p in the scan's window, traced through its folds.

    Parameters
    ----------
    scan : gbcore.theory.full_film_search.FullFilmScan
        The bearing, load and (Λ, γ) window, with its films and scanned impedance grid (shared by
        every C̄p and K̄p).
    rotor_mass, mass_ratio, support_damping : float
        Q, m̄ and C̄p.
    kp_range : (float, float)
        The K̄p window the curves are traced in.
    support_stiffness : array_like, optional
        The K̄p at which each curve's thresholds are reported (polished and extrapolated as by
        :func:`gbcore.theory.full_film_search.search_full_film`); default 12 log-spaced over ``kp_range``;
        empty for the curves and their folds alone.
    n_seeds : int
        Speed lines searched for the seeds (log-spaced over ``kp_range``).

    Returns
    -------
    FullFilmTrace

    Examples
    --------
    The design bearing at C̄p = 10 on a coarse grid with ε₀ held at 0.12: one curve, reported at
    K̄p = 10 and 40 (the module's example traces it on the book's grids at the design load):

    >>> from gbcore.theory.film import FilmParameters
    >>> from gbcore.theory.full_film_search import FullFilmScan
    >>> from gbcore.theory.full_film_trace import trace_full_film
    >>> from gbcore.theory.reynolds import ReynoldsGrid
    >>> p = FilmParameters(5.0, 1.0, 1.0, line_feed_factor=1.5)
    >>> scan = FullFilmScan.build(p, (0.9, 1.0), (0.4, 0.55), eps0=0.12, grid=ReynoldsGrid(24, 6),
    ...                           extrapolate=False)
    >>> (curve,) = trace_full_film(scan, 524.9, 0.1, 10.0, (10.0, 40.0), [10.0, 40.0], n_seeds=1)
    >>> [(float(k), round(t.compressibility, 4), t.kind) for k, t in zip(curve.support_stiffness,
    ...                                                                  curve.thresholds)]
    [(40.0, 0.9244, 'onset'), (10.0, 0.9549, 'onset')]
    >>> curve.folds                    # no fold in K̄p between 10 and 40
    ()
    """
    from .stability import SupportedRotor

    cp = check_number("support_damping C̄p", support_damping)
    klo, khi = check_range("kp_range", kp_range)
    SupportedRotor(rotor_mass, mass_ratio, klo, cp)
    n_seeds = int(n_seeds)
    if n_seeds < 1:
        raise ValueError(f"n_seeds must be at least 1; got {n_seeds}")
    kps = (np.geomspace(klo, khi, 12) if support_stiffness is None
           else np.sort(np.atleast_1d(np.asarray(support_stiffness, float))))
    if kps.size and (not np.all(np.isfinite(kps)) or kps.min() <= 0):
        raise ValueError(f"support_stiffness must be K̄p > 0; got {support_stiffness!r}")
    (lo, hi), (glo, ghi) = scan.lambda_range, scan.gamma_range
    box = [[lo, hi], [glo, ghi], [math.log10(klo), math.log10(khi)]]
    w = 1.0 / (np.array(box)[:, 1] - np.array(box)[:, 0])
    from .stability.system import WHIRL_SENSES

    seeds = np.geomspace(klo, khi, n_seeds)
    searches, paths = [], []
    for kp in seeds:
        rotor = SupportedRotor(rotor_mass, mass_ratio, float(kp), cp)
        s = ffs.search_full_film(None, rotor, scan=scan)
        searches.append(s)
        for t in s.thresholds:
            k = WHIRL_SENSES.index(t.whirl)
            try:
                c = rd.polish_threshold(scan.coarse, rotor, t) if scan.coarse is not scan.fine else t
            except ValueError:
                continue                          # reported by the search's own polish when it matters
            y0 = np.array([c.compressibility, c.gamma, math.log10(kp)])
            if any(kk == k and _distance(y0, p, w) < ON_CURVE for kk, p, _ in paths):
                continue
            tr = _FullFilmTracer(scan.coarse, rotor_mass, mass_ratio, cp, k, box)
            back, _, end_b = tr.run(y0, -1)
            fwd, _, end_f = tr.run(y0, +1)
            pts = np.array(back[::-1] + fwd[1:])
            paths.append((k, pts, (end_b, end_f)))
    curves = tuple(_report(scan, rotor_mass, mass_ratio, cp, WHIRL_SENSES[k], pts, ends, kps)
                   for k, pts, ends in paths)
    return FullFilmTrace(float(cp), curves, tuple(float(k) for k in seeds), tuple(searches))


def _report(scan, q, mb, cp, whirl, pts, ends, kps) -> FullFilmCurve:
    from .stability import SupportedRotor

    path = np.column_stack([pts[:, 0], pts[:, 1], 10.0 ** pts[:, 2]])
    unresolved, at, found, where = [], [], [], []
    hits = sorted(((i + t, kp) for kp in kps for i, t in _crossings(path, math.log10(kp))), key=lambda h: h[0])
    for pos, kp in hits:
        i, t = int(pos), pos - int(pos)
        j = min(i + 1, len(path) - 1)
        lam, gam = (1 - t) * path[i, 0] + t * path[j, 0], (1 - t) * path[i, 1] + t * path[j, 1]
        rotor = SupportedRotor(q, mb, float(kp), cp)
        start = ffs._no_reference()
        start.compressibility, start.gamma, start.whirl = lam, gam, whirl
        try:
            coarse = rd.polish_threshold(scan.coarse, rotor, start)
            r = ffs._onto_fine(scan, rotor, coarse, start)
        except ValueError as exc:
            unresolved.append(f"at K̄p = {kp:.6g} near Λ = {lam:.6g} the threshold could not be polished onto the "
                              f"fine grid ({exc})")
            continue
        if any(k2 == kp and ffs._same(r, q2) for k2, q2 in zip(at, found)):
            continue
        at.append(float(kp))
        found.append(r)
        where.append(float(pos))
    folds, fold_where = [], []
    u = pts[:, 2]
    for i in range(1, len(u) - 1):
        if (u[i] - u[i - 1]) * (u[i + 1] - u[i]) < 0:
            try:
                folds.append(_fold(scan, q, mb, cp, whirl, path, i))
                fold_where.append(float(i))
            except ValueError as exc:
                unresolved.append(f"the fold near K̄p = {path[i, 2]:.6g}, Λ = {path[i, 0]:.6g} could not be "
                                  f"located ({exc})")
    edges = []
    (lo, hi) = scan.lambda_range
    for i, j in ((0, 1), (len(path) - 1, len(path) - 2)):
        bound = lo if path[i, 0] < lo else hi if path[i, 0] > hi else None
        if bound is None or len(path) < 2:
            continue
        try:
            edges.append(_edge(scan, q, mb, cp, whirl, path[j], path[i], bound, float(i)))
        except ValueError as exc:
            unresolved.append(f"where the curve leaves the window at Λ = {bound:g} ({exc})")
    from .stability.system import mode_shape, null_vector

    modes = []
    for lam, gam, kp in path:
        r = _rotor(q, mb, float(kp), cp)
        modes.append(mode_shape(null_vector(scan.coarse.impedance(lam, gam), lam, gam, r), mb).mode)
    return FullFilmCurve(float(cp), whirl, path, tuple(modes), np.array(at), tuple(found), tuple(folds), tuple(ends),
                         np.array(where), np.array(fold_where), tuple(edges), tuple(unresolved))


def _edge(scan, q, mb, cp, whirl, inside, outside, lam, position) -> tuple:
    """(position, K̄p, Λ) of the curve at the window's bound Λ = ``lam``, between two traced points."""
    from .stability.system import WHIRL_SENSES

    k = WHIRL_SENSES.index(whirl)
    t = (lam - inside[0]) / (outside[0] - inside[0])
    gam = inside[1] + t * (outside[1] - inside[1])
    u = math.log10(inside[2]) + t * (math.log10(outside[2]) - math.log10(inside[2]))
    gc, uc = _at_lambda(scan.coarse, lam, gam, u, q, mb, cp, k)
    if scan.coarse is scan.fine:
        return position, 10.0 ** uc, lam
    gf, uf = _at_lambda(scan.fine, lam, gc, uc, q, mb, cp, k)
    kf, kc = 10.0 ** uf, 10.0 ** uc
    return position, (kf + (kf - kc) / 3.0 if scan.extrapolate else kf), lam
