"""One toleranced design: its first onset and its verdict at the operating speed, found cheaply.

:func:`~gbcore.model.analysis.analyse` searches the whole (Λ, γ) window of every design afresh:
an impedance grid of some 17,500 film evaluations, marching squares on it and
a refinement of every suspect cell.  Designs of a tolerance study differ from
the nominal design by a few per cent, so their thresholds lie close to the
nominal ones.  :func:`evaluate` therefore

1. **continues** each threshold of the nominal design (eq. 3.2.4's mode
   function :math:`h_k(Λ, γ) = 0`, Lund's linearized film) to the design by a
   damped 2-D Newton solve from the nominal root, polished to the same
   tolerance as the full search (10⁻¹² relative);
2. **checks** that nothing else lies in the window: by the argument principle,
   the winding number of :math:`h_k` round the boundary of the window equals
   the sum over the roots inside of sign(det J) (−1 an onset, +1 a cessation);
   the boundary is sampled adaptively until no step turns the phase of
   :math:`h_k` by more than π/2;
3. **falls back** on :func:`~gbcore.model.analysis.analyse` itself (the full search) for the
   design whenever a continuation fails, two continued roots merge, a root
   leaves the window, or the winding numbers disagree with the roots found.

A pair of an onset and a cessation born inside the window leaves the winding
number unchanged and is the one thing step 2 cannot see; the tests hold this
path to :func:`~gbcore.model.analysis.analyse` on every design of a sample (10⁻⁶ relative).

The verdict at the operating speed counts onsets minus cessations below it,
as :func:`gbcore.theory.stability.is_stable` does for the full search.

Examples
--------
>>> from gbcore.model.bearing import Bearing
>>> from gbcore.model.tolerance.design import evaluate
>>> r = evaluate(Bearing.from_toml("examples/rig.toml"))
>>> round(r.onset_rpm)
35399
"""
from __future__ import annotations

import cmath
import math
from dataclasses import dataclass

import numpy as np

from ...theory import stability as _st
from ...theory.stability.mode_kernel import mode_function_point
from ..analysis import DEFAULT_GAMMA_RANGE, search_window

__all__ = ["DesignResult", "Start", "evaluate", "nominal_start", "RESULT_COLUMNS"]

#: points per side of the window's boundary for the winding number, to start with, and at most in all
BOUNDARY_POINTS = (24, 6000)
#: Newton iterations of a continuation, and its convergence tolerance (the full search's: 1e-12 relative)
NEWTON_ITERATIONS, NEWTON_TOL = 60, 1e-12


@dataclass(frozen=True)
class Start:
    """The nominal design's thresholds, from which every design's are continued: (Λ, γ, k) per threshold,
    k the whirl sense (0 forward, 1 backward); and the nominal design's Λ window (for reference).

    Examples
    --------
    The rig has one forward threshold near Λ = 0.59, γ = 0.25; a rough start is enough, the continuation
    polishes it:

    >>> from gbcore.model.bearing import Bearing
    >>> rig = Bearing.from_toml("examples/rig.toml")
    >>> start = Start(roots=((0.59, 0.25, 0),), lambda_range=(0.033, 1.66))
    >>> r = evaluate(rig, start)
    >>> r.path, round(r.onset_lambda, 4), round(r.onset_rpm)
    ('continued', 0.5864, 35399)
    """

    roots: tuple
    lambda_range: tuple


def nominal_start(analysis) -> Start:
    """The :class:`Start` of a nominal design from its :func:`~gbcore.model.analysis.analyse` result.

    Examples
    --------
    >>> import gbcore
    >>> start = nominal_start(gbcore.analyse(gbcore.Bearing.from_toml("examples/rig.toml")))
    >>> [(round(lam, 4), round(gam, 4), k) for lam, gam, k in start.roots]      # one forward threshold
    [(0.5864, 0.247, 0)]
    >>> tuple(round(x, 4) for x in start.lambda_range)
    (0.0331, 1.6566)
    """
    roots = tuple((float(t.compressibility), float(t.gamma), _st.WHIRL_SENSES.index(t.whirl))
                  for t in analysis.thresholds)
    return Start(roots, tuple(float(x) for x in analysis.lambda_range))


#: the columns of a design's result, in order (what the chunk files hold, with the sample index and factors)
RESULT_COLUMNS = ("onset_rpm", "onset_lambda", "onset_gamma", "onset_mode", "searched_to_rpm", "stable",
                  "margin_rpm", "eps0", "thresholds", "path", "error")


@dataclass(frozen=True)
class DesignResult:
    """What one design gives.

    Attributes
    ----------
    onset_rpm, onset_lambda, onset_gamma : float
        The first onset of whirl in the window (rpm, Λ, γ); NaN when there is none up to ``searched_to_rpm``
        (the onset is then censored: at least that speed).
    onset_mode : str
        "rotor" or "bearing" for the first onset ("" without one).
    searched_to_rpm : float
        The top of the window searched, rpm.
    stable : bool or None
        The verdict at the operating speed (None when the design failed).
    margin_rpm : float
        First onset above the operating speed minus that speed (stable) or last onset below minus the speed
        (unstable); NaN without one.
    eps0 : float
        ε₀ at the operating speed.
    thresholds : int
        How many thresholds lie in the window.
    path : str
        "continued" (the fast path) or "full" (:func:`~gbcore.model.analysis.analyse`), "failed" when neither could decide.
    error : str
        Why the design failed ("" otherwise).

    Examples
    --------
    The rig run at 40,000 rpm, above its onset at 35,399 rpm (no start given: the full search):

    >>> from gbcore.model.bearing import Bearing
    >>> r = evaluate(Bearing.from_toml("examples/rig.toml").with_(speed_rpm=40000.0))
    >>> r.path, r.stable, r.onset_mode, round(r.margin_rpm)
    ('full', False, 'rotor', -4601)
    >>> dict(zip(RESULT_COLUMNS, r.row()))["thresholds"]
    1
    """

    onset_rpm: float = math.nan
    onset_lambda: float = math.nan
    onset_gamma: float = math.nan
    onset_mode: str = ""
    searched_to_rpm: float = math.nan
    stable: bool | None = None
    margin_rpm: float = math.nan
    eps0: float = math.nan
    thresholds: int = 0
    path: str = "failed"
    error: str = ""

    def row(self) -> tuple:
        return tuple(getattr(self, c) for c in RESULT_COLUMNS)


class _Fallback(Exception):
    """The fast path cannot vouch for this design: use the full search."""


def _h(film, rotor, lam, gam):
    """(Z, h) at 1-D points: h (n, 2) the two mode functions; NaN where the film is undefined."""
    Z, bad = film.impedance_where_defined(lam, gam)
    with np.errstate(invalid="ignore"):
        h = _st.mode_functions(Z, lam, gam, rotor)
    return Z, h, bad


def _newton(film, rotor, k, lam, gam):
    """Λ, γ and the Jacobian J of (Re :math:`h_k`, Im :math:`h_k`) at the root of :math:`h_k` reached from (Λ, γ) by
    damped Newton.

    Each step takes Z̄ at the point and the four of a central-difference Jacobian in one call of the film's
    quick path (:meth:`gbcore.theory.stability.LoadedFilm.impedance_at`) and :math:`h_k` there in plain complex
    arithmetic (:func:`gbcore.theory.stability.mode_kernel.mode_function_point`), as the full search polishes.
    """
    span = (0.25 * lam, 0.25 * gam)
    for _ in range(NEWTON_ITERATIONS):
        hl, hg = 1e-6 * max(1.0, abs(lam)), 1e-6 * max(1.0, abs(gam))
        L = np.array([lam, lam + hl, lam - hl, lam, lam])
        G = np.array([gam, gam, gam, gam + hg, gam - hg])
        Z = film.impedance_at(L, G)
        h = [mode_function_point(Z[i], L[i], G[i], rotor, k) for i in range(5)]
        if not all(cmath.isfinite(v) for v in h):
            raise _Fallback("film undefined on the continuation path")
        dl, dg = (h[1] - h[2]) / (2 * hl), (h[3] - h[4]) / (2 * hg)
        a, b, c, d = dl.real, dg.real, dl.imag, dg.imag
        det = a * d - b * c
        if det == 0.0 or not math.isfinite(det):
            raise _Fallback("singular Jacobian")
        fr, fi = h[0].real, h[0].imag
        s0, s1 = (-d * fr + b * fi) / det, (c * fr - a * fi) / det
        shrink = max(1.0, abs(s0) / span[0], abs(s1) / span[1])
        lam, gam = lam + s0 / shrink, gam + s1 / shrink
        if not (lam > 0.0 and gam > 0.0):
            raise _Fallback("continuation left the quadrant")
        if shrink == 1.0 and abs(s0) < NEWTON_TOL * max(1.0, abs(lam)) and abs(s1) < NEWTON_TOL * max(1.0, abs(gam)):
            return lam, gam, det
    raise _Fallback("continuation did not converge")


def _boundary(window, t):
    """Points of the window's boundary, counter-clockwise in (Λ, γ), at t in [0, 4) (geometric along each side)."""
    (l0, l1), (g0, g1) = window
    side, u = np.divmod(t, 1.0)
    geo = lambda a, b, s: a * (b / a) ** s  # noqa: E731
    L = np.select([side == 0, side == 1, side == 2], [geo(l0, l1, u), np.full_like(u, l1), geo(l1, l0, u)],
                  np.full_like(u, l0))
    G = np.select([side == 0, side == 1, side == 2], [np.full_like(u, g0), geo(g0, g1, u), np.full_like(u, g1)],
                  geo(g1, g0, u))
    return L, G


def _window_windings(film, rotor, window) -> tuple[int, int]:
    """The winding numbers of the forward and backward mode functions round the window (counter-clockwise in (Λ, γ))."""
    t = np.linspace(0.0, 4.0, 4 * BOUNDARY_POINTS[0], endpoint=False)
    new_t, h = t, np.empty((0, 2), complex)
    while True:
        L, G = _boundary(window, new_t)
        _, hn, bad = _h(film, rotor, L, G)
        if np.any(bad) or not np.all(np.isfinite(hn)) or np.any(hn == 0):
            raise _Fallback("the film is undefined on the window's boundary, or a root lies on it")
        t, h = np.concatenate([t[:len(h)], new_t]), np.concatenate([h, hn])
        order = np.argsort(t, kind="stable")
        t, h = t[order], h[order]
        turn = np.angle(np.roll(h, -1, axis=0) / h)
        steep = np.nonzero(np.any(np.abs(turn) > 0.5 * np.pi, axis=1))[0]
        if not len(steep):
            w = np.rint(turn.sum(axis=0) / (2.0 * np.pi)).astype(int)
            return int(w[0]), int(w[1])
        if len(t) + len(steep) > BOUNDARY_POINTS[1]:
            raise _Fallback("the phase of h turns too fast along the window's boundary")
        nxt = np.append(t[1:], 4.0)
        new_t = 0.5 * (t[steep] + nxt[steep])


def _continued(bearing, start: Start):
    """The design's thresholds by continuation and the window check: (groups, film, rotor, window, roots)."""
    groups = bearing.groups()
    film = groups.loaded_film(bearing.film_model, bearing.increments)
    rotor = groups.rotor()
    lo, hi = search_window(groups, bearing.speed_rpm, bearing.max_speed_rpm)
    window = ((lo, hi), tuple(DEFAULT_GAMMA_RANGE))
    roots = []
    for lam0, gam0, k in start.roots:
        lam, gam, det = _newton(film, rotor, k, lam0, gam0)
        if not (lo <= lam <= hi and window[1][0] <= gam <= window[1][1]):
            raise _Fallback("a threshold left the window")
        if any(k == r[3] and abs(lam - r[0]) < 1e-7 * max(1, lam) and abs(gam - r[1]) < 1e-7 * max(1, gam)
               for r in roots):
            raise _Fallback("two thresholds merged")
        roots.append((lam, gam, det, k))
    expected = [sum(1 if r[2] > 0 else -1 for r in roots if r[3] == k) for k in range(2)]
    if list(_window_windings(film, rotor, window)) != expected:
        raise _Fallback("the winding numbers round the window disagree with the continued thresholds")
    return groups, film, rotor, (lo, hi), sorted(roots)


def _from_roots(bearing, groups, film, rotor, window, roots) -> DesignResult:
    """The result of a design from its thresholds (Λ, γ, det J, k), as :func:`~gbcore.model.analysis.analyse` forms its verdict."""
    onsets = [r for r in roots if r[2] < 0]
    lam_op = groups.compressibility(bearing.speed_rpm)
    unstable = sum(1 if r[2] < 0 else -1 for r in roots if r[0] < lam_op) > 0
    first = onsets[0] if onsets else None
    mode = ""
    if first is not None:
        Z = film.impedance(first[0], first[1])
        mode = _st.mode_shape(_st.null_vector(Z, first[0], first[1], rotor), rotor.mass_ratio).mode
    if unstable:
        nearest = max(r[0] for r in onsets if r[0] < lam_op)
    else:
        above = [r[0] for r in onsets if r[0] > lam_op]
        nearest = min(above) if above else None
    return DesignResult(
        onset_rpm=math.nan if first is None else groups.speed_rpm_at(first[0]),
        onset_lambda=math.nan if first is None else float(first[0]),
        onset_gamma=math.nan if first is None else float(first[1]), onset_mode=mode,
        searched_to_rpm=groups.speed_rpm_at(window[1]), stable=not unstable,
        margin_rpm=math.nan if nearest is None else groups.speed_rpm_at(nearest) - bearing.speed_rpm,
        eps0=float(film.eccentricity(lam_op)), thresholds=len(roots), path="continued")


def _full(bearing) -> DesignResult:
    """The result of a design from :func:`~gbcore.model.analysis.analyse` (the full search)."""
    from ..analysis import analyse

    a = analyse(bearing, synchronous=False)
    t, v = a.first_onset, a.verdict
    return DesignResult(
        onset_rpm=math.nan if t is None else float(t.speed_rpm),
        onset_lambda=math.nan if t is None else float(t.compressibility),
        onset_gamma=math.nan if t is None else float(t.gamma), onset_mode="" if t is None else t.mode,
        searched_to_rpm=float(a.search_rpm[1]), stable=bool(v.stable),
        margin_rpm=math.nan if v.margin_rpm is None else float(v.margin_rpm), eps0=float(v.eccentricity),
        thresholds=len(a.thresholds), path="full")


def evaluate(bearing, start: Start | None = None) -> DesignResult:
    """The first onset and the verdict at the operating speed of one design (``bearing``, with its
    ``speed_rpm``): continued from ``start`` (the nominal design's thresholds) where the window check allows,
    else by :func:`~gbcore.model.analysis.analyse`.  A design that neither can decide is returned with ``path="failed"`` and
    its ``error``; nothing is raised.

    Examples
    --------
    >>> import gbcore
    >>> from gbcore.model.tolerance.design import evaluate, nominal_start
    >>> rig = gbcore.Bearing.from_toml("examples/rig.toml")
    >>> start = nominal_start(gbcore.analyse(rig))
    >>> r = evaluate(rig.with_(clearance=1.02 * rig.clearance), start)
    >>> r.path, r.stable, round(r.onset_rpm)
    ('continued', True, 34583)
    """
    if start is not None:
        try:
            with np.errstate(over="raise", invalid="raise", divide="raise"):
                return _from_roots(bearing, *_continued(bearing, start))
        except (_Fallback, ValueError, FloatingPointError, ZeroDivisionError, OverflowError):
            pass
    try:
        with np.errstate(over="raise", invalid="raise", divide="raise"):
            return _full(bearing)
    except (ValueError, FloatingPointError, ZeroDivisionError, OverflowError) as exc:
        return DesignResult(path="failed", error=f"{type(exc).__name__}: {' '.join(str(exc).split())}")
