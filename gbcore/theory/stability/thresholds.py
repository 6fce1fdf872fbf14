"""Every threshold of translatory whirl on a speed line (section 3.3, done robustly).

Stability from analyticity: Z̄(jγ) is the boundary value of the film's
Laplace-domain impedance Z̄(s), analytic in s = α + jγ, so at a root
dΔ/ds = −j ∂Δ/∂γ and the root's growth rate changes with Λ as
Re(ds/dΛ) = −det J / abs(∂Δ/∂γ)², J the Jacobian of (Re Δ, Im Δ) in (Λ, γ).
A threshold is an *onset* (unstable above) when det J < 0, a *cessation*
when det J > 0.  No sign convention for Δ has to be guessed.

Every root: thresholds for a given support are zeros of the mode functions
:math:`h_k` in the (Λ, γ) plane.  The zero set of Im :math:`h_k` is found by marching squares
on a grid (the film impedance on that grid is computed once, vectorised, and
reused for every support), every cell where Re :math:`h_k` changes sign along it is
polished by a 2-D Newton solve, and duplicates are merged.  Cells where both
zero lines pass but no solver converges are refined, and a finest cell is
reported as unresolved only if the winding number of h round it (the argument
principle: the number of roots inside, counted by kind) is not zero.  Folds and several
branches of Im Δ = 0 are therefore never confused, unlike the thesis' "step γ
upward until Im Δ changes sign" (kept as
:func:`gbcore.thesis.printout.thesis_procedure`).

The mode of each threshold is read off the null vector of the 4×4 matrix:
``whirl`` forward or backward (sense of the journal orbit), ``mode`` rotor or
bearing (whether the sleeve carries more or less than half of the kinetic
energy), ``branch`` lower or upper (journal and sleeve in phase or in
anti-phase).

Examples
--------
>>> from gbcore.theory.film import FilmParameters
>>> from gbcore.theory.stability import LoadedFilm, SupportedRotor
>>> from gbcore.theory.stability import search_thresholds
>>> film = LoadedFilm(FilmParameters(5.0, 1.0, 1.0, line_feed_factor=1.5),
...                   load=0.2)
>>> rotor = SupportedRotor(524.9, 0.1, 10.0, 10.0)
>>> s = search_thresholds(film, rotor, (0.4, 2.5))
>>> [round(float(t.gamma), 3) for t in s.thresholds], s.unresolved
([0.448], ())
"""
from __future__ import annotations

import math
from dataclasses import dataclass
from functools import cached_property

import numpy as np

from ..checks import check_number as _check
from ..checks import check_range as _check_range
from ..film import MAX_GAMMA, MAX_WINDOW_RATIO, check_lambda_range
from .loaded_film import LoadedFilm, impedance_at
from .mode_kernel import mode_function_point
from .system import (WHIRL_SENSES, SupportedRotor, mode_functions, mode_functions_of_eigen_impedances,
                     mode_impedances, mode_shape, null_vector)
from .validity import SearchValidity, runs, validity_along

# --------------------------------------------------------------------------- thresholds

@dataclass(frozen=True)
class Threshold:
    """A neutral-stability point of the system on a speed line.

    Attributes
    ----------
    compressibility : float
        Λ at the threshold.
    gamma : float
        γ = ν/ω, the whirl frequency ratio there (whirl ratio 1/γ).
    kind : str
        "onset" (unstable just above this Λ) or "cessation" (stable just above).
    whirl, mode, branch, sleeve_energy_share
        See :class:`ModeShape`.
    eccentricity : float
        ε₀ at the threshold.
    residual : float
        abs(Δ) at the polished root relative to the scale of its terms.

    Examples
    --------
    >>> from gbcore.theory.film import FilmParameters
    >>> from gbcore.theory.stability import LoadedFilm, SupportedRotor, thresholds
    >>> film = LoadedFilm(FilmParameters(5.0, 1.0, 1.0, line_feed_factor=1.5), load=0.2)
    >>> t = thresholds(film, SupportedRotor(524.9, 0.1, 10.0, 10.0), (0.4, 2.5))[0]
    >>> t.kind, t.whirl, t.mode, round(float(t.compressibility), 3), round(float(t.gamma), 3)
    ('onset', 'forward', 'rotor', 0.979, 0.448)
    """

    compressibility: float
    gamma: float
    kind: str
    whirl: str
    mode: str
    branch: str
    sleeve_energy_share: float
    eccentricity: float
    residual: float

    def as_dict(self) -> dict:
        return {"lambda": self.compressibility, "gamma": self.gamma, "kind": self.kind,
                "mode": f"{self.mode}/{self.branch}", "whirl": self.whirl,
                "sleeve_energy_share": self.sleeve_energy_share, "eps0": self.eccentricity,
                "residual": self.residual}


def _polish(film: LoadedFilm, rotor: SupportedRotor, k: int, lam0: float, gam0: float, scale,
            tol: float = 1e-12, max_iter: int = 40):
    """2-D Newton on (Re :math:`h_k`, Im :math:`h_k`) = 0 from (Λ₀, γ₀); returns (Λ, γ, J) or None if it does not
    converge.

    A step longer than ``scale`` (ΔΛ, Δγ: a few grid cells) is shortened, so that Newton stays near
    the root its cell holds.
    """
    lam, gam = float(lam0), float(gam0)
    span = np.asarray(scale, float)
    for _ in range(max_iter):
        hl = 1e-6 * max(1.0, abs(lam))
        hg = 1e-6 * max(1.0, abs(gam))
        L = np.array([lam, lam + hl, lam - hl, lam, lam])
        G = np.array([gam, gam, gam, gam + hg, gam - hg])
        Z = impedance_at(film, L, G)
        h = np.array([mode_function_point(Z[i], L[i], G[i], rotor, k) for i in range(5)])
        if not np.all(np.isfinite(h)):
            return None
        f = np.array([h[0].real, h[0].imag])
        dl = (h[1] - h[2]) / (2 * hl)
        dg = (h[3] - h[4]) / (2 * hg)
        J = np.array([[dl.real, dg.real], [dl.imag, dg.imag]])
        try:
            step = np.linalg.solve(J, -f)
        except np.linalg.LinAlgError:
            return None
        shrink = max(1.0, float(np.max(np.abs(step) / span)))
        step = step / shrink
        lam, gam = lam + step[0], gam + step[1]
        if not (gam > 0.0 and lam > 0.0):
            return None
        if shrink == 1.0 and abs(step[0]) < tol * max(1.0, abs(lam)) and abs(step[1]) < tol * max(1.0, abs(gam)):
            return lam, gam, J
    return None


def _polish_hybrid(film, rotor, k, lam0, gam0, tol=1e-13):
    """Fallback: MINPACK's hybrid method (scipy.optimize.root, 'hybr') from the same start."""
    from scipy.optimize import root

    def f(x):
        if x[0] <= 0 or x[1] <= 0:
            return [1.0, 1.0]
        h = mode_functions(film.impedance(x[0], x[1]), x[0], x[1], rotor)[k]
        return [h.real, h.imag] if np.isfinite(h) else [1.0, 1.0]

    try:
        sol = root(f, [lam0, gam0], method="hybr", options={"xtol": tol, "maxfev": 200})
    except ValueError:
        return None
    if not sol.success or np.max(np.abs(sol.fun)) > 1e-10:
        return None
    lam, gam = sol.x
    hl, hg = 1e-6 * max(1.0, lam), 1e-6 * max(1.0, gam)
    fl = (np.array(f([lam + hl, gam])) - np.array(f([lam - hl, gam]))) / (2 * hl)
    fg = (np.array(f([lam, gam + hg])) - np.array(f([lam, gam - hg]))) / (2 * hg)
    return float(lam), float(gam), np.column_stack([fl, fg])


def _zero_crossings(values, axis):
    """Boolean mask of grid edges along ``axis`` where ``values`` changes sign."""
    a = np.take(values, range(values.shape[axis] - 1), axis=axis)
    b = np.take(values, range(1, values.shape[axis]), axis=axis)
    return (np.sign(a) != np.sign(b)) & np.isfinite(a) & np.isfinite(b)


def check_gamma_range(gamma_range) -> tuple[float, float]:
    """A window of γ for a search, ``(lo, hi)`` with 0 < lo < hi ≤ ``MAX_GAMMA`` and hi/lo ≤ ``MAX_WINDOW_RATIO``.

    The grid of the search is geometric (:func:`grid_lines`): its size grows as log(hi/lo), so the ratio is
    bounded as for Λ (:func:`gbcore.theory.film.check_lambda_range`).

    Examples
    --------
    >>> from gbcore.theory.stability import check_gamma_range
    >>> check_gamma_range((0.02, 1.5))
    (0.02, 1.5)
    >>> check_gamma_range((1.5, 0.02))
    Traceback (most recent call last):
    ...
    ValueError: gamma_range must be a pair (LO, HI) with 0 < LO < HI <= 10000, HI/LO <= 1e+13, both finite; got (1.5, 0.02)
    """
    return _check_range("gamma_range", gamma_range, high=MAX_GAMMA, max_ratio=MAX_WINDOW_RATIO)


#: largest ratio of neighbouring grid lines in Λ and in γ (the grids are geometric: 4 % and 2.5 % apart)
LAMBDA_RATIO = 1.04
GAMMA_RATIO = 1.025
#: fewest grid lines in Λ and γ, however narrow the window
MIN_LINES = (41, 61)


def grid_lines(lo: float, hi: float, ratio: float, fewest: int) -> np.ndarray:
    """Geometric grid lines from ``lo`` to ``hi``, neighbours at most ``ratio`` apart (at least ``fewest``).

    The resolution follows the window: a window ten times wider gets about
    log(10)/log(ratio) more lines, never a coarser spacing.

    Examples
    --------
    >>> import numpy as np
    >>> from gbcore.theory.stability import grid_lines
    >>> np.round(grid_lines(1.0, 2.0, ratio=1.2, fewest=3), 4)
    array([1.    , 1.1892, 1.4142, 1.6818, 2.    ])
    >>> grid_lines(1.0, 2.0, ratio=1.04, fewest=5).size, grid_lines(1.0, 20.0, ratio=1.04, fewest=5).size
    (19, 78)
    """
    n = max(int(fewest), int(math.ceil(math.log(hi / lo) / math.log(ratio))) + 1)
    return np.geomspace(lo, hi, n)


@dataclass(frozen=True, eq=False)
class ImpedanceGrid:
    """Z̄ of a :class:`LoadedFilm` on a (Λ, γ) grid, computed once and reused for every support.

    The grid lines are geometric in Λ and γ (:func:`grid_lines`), so that the
    cells are equally fine relative to Λ and γ over any window.  ``undefined``
    marks the nodes where the film cannot represent the state (it cannot carry
    the load, or the march is ill-conditioned); Z̄ is NaN there.

    Examples
    --------
    One grid serves the searches for several supports:

    >>> from gbcore.theory.stability import ImpedanceGrid, thresholds
    >>> from gbcore.theory.film import FilmParameters
    >>> from gbcore.theory.stability import LoadedFilm, SupportedRotor
    >>> film = LoadedFilm(FilmParameters(5.0, 1.0, 1.0, line_feed_factor=1.5), load=0.2)
    >>> rotor = SupportedRotor(524.9, 0.1, 10.0, 10.0)
    >>> grid = ImpedanceGrid.build(film, (0.4, 2.5))
    >>> grid.impedance.shape, bool(grid.undefined.any()), grid.eigen_impedances.shape
    ((48, 176, 2, 2), False, (48, 176, 2))
    >>> [round(float(t.compressibility), 3) for kp in (10.0, 20.0)
    ...  for t in thresholds(film, SupportedRotor(524.9, 0.1, kp, 10.0), (0.4, 2.5), grid=grid)]
    [0.979, 0.947]
    """

    film: LoadedFilm
    compressibility: np.ndarray
    gamma: np.ndarray
    impedance: np.ndarray
    undefined: np.ndarray

    @cached_property
    def eigen_impedances(self) -> np.ndarray:
        """The film's eigen-impedances (forward, backward) on the grid, (nΛ, nγ, 2)
        (:func:`gbcore.theory.stability.mode_impedances`): computed on first use, shared by every support."""
        with np.errstate(invalid="ignore"):      # NaN where the film is undefined stays NaN, silently
            return mode_impedances(self.impedance)

    @classmethod
    def build(cls, film: LoadedFilm, lambda_range, gamma_range=(0.02, 1.5)) -> "ImpedanceGrid":
        lo, hi = check_lambda_range(lambda_range)
        glo, ghi = check_gamma_range(gamma_range)
        lam = grid_lines(lo, hi, LAMBDA_RATIO, MIN_LINES[0])
        gam = grid_lines(glo, ghi, GAMMA_RATIO, MIN_LINES[1])
        Z, bad = film.impedance_where_defined(lam[:, None], gam[None, :])
        return cls(film, lam, gam, Z, bad)


def _root_cells(h, lam, gam):
    """Cells of the grid where the zero line of Im h crosses with Re h changing sign along it.

    Marching squares: the crossings of Im h = 0 with the cell edges, with the
    linearly interpolated Re h there; a cell holds a root when two of its
    crossings have opposite Re signs.  Returns (cell, guess) pairs, the guess
    the point between the crossings of lowest and highest Re h where the
    interpolated Re h vanishes.  Vectorised over the grid, and over any leading
    axes: ``h`` (..., nΛ, nγ) with grid lines ``lam`` (..., nΛ) and ``gam``
    (..., nγ); a cell is then the index tuple (..., i, j).
    """
    im, re = h.imag, h.real
    lam = np.asarray(lam, float)
    gam = np.asarray(gam, float)
    # sign changes of Im h along the edges along Λ, (..., nΛ-1, nγ), and along γ, (..., nΛ, nγ-1)
    with np.errstate(invalid="ignore"):
        s = np.sign(im)
    hit0 = (s[..., :-1, :] != s[..., 1:, :]) & np.isfinite(im[..., :-1, :]) & np.isfinite(im[..., 1:, :])
    hit1 = (s[..., :, :-1] != s[..., :, 1:]) & np.isfinite(im[..., :, :-1]) & np.isfinite(im[..., :, 1:])
    # a root needs two crossings on the cell's edges: look only at such cells
    count = (hit0[..., :, :-1].astype(np.int8) + hit0[..., :, 1:] + hit1[..., :-1, :] + hit1[..., 1:, :])
    cand = np.argwhere(count >= 2)
    if not len(cand):
        return []
    *lead, i, j = (c for c in cand.T)
    lead = tuple(lead)

    def edge(along_lambda: bool, ii, jj):
        """Re h, Λ and γ where Im h = 0 on the edges starting at nodes (ii, jj); NaN without a crossing."""
        di, dj = (1, 0) if along_lambda else (0, 1)
        a, b = im[(*lead, ii, jj)], im[(*lead, ii + di, jj + dj)]
        hit = (hit0 if along_lambda else hit1)[(*lead, ii, jj)]
        with np.errstate(divide="ignore", invalid="ignore"):
            t = np.where(hit, a / (a - b), np.nan)
        ra, rb = re[(*lead, ii, jj)], re[(*lead, ii + di, jj + dj)]
        la, ga = lam[(*lead, ii)], gam[(*lead, jj)]
        if along_lambda:
            x, y = la + t * (lam[(*lead, ii + 1)] - la), np.where(hit, ga, np.nan)
        else:
            x, y = np.where(hit, la, np.nan), ga + t * (gam[(*lead, jj + 1)] - ga)
        return ra + t * (rb - ra), x, y

    # the four edges of cell (i, j): bottom (γ_j), top (γ_j+1), left (Λ_i), right (Λ_i+1)
    e = [edge(True, i, j), edge(True, i, j + 1), edge(False, i, j), edge(False, i + 1, j)]
    R = np.stack([r for r, _, _ in e], axis=-1)
    X = np.stack([x for _, x, _ in e], axis=-1)
    Y = np.stack([y for _, _, y in e], axis=-1)
    lo = np.where(np.isnan(R), np.inf, R)
    hi = np.where(np.isnan(R), -np.inf, R)
    keep = (lo.min(-1) < 0.0) & (hi.max(-1) > 0.0)
    if not np.any(keep):
        return []
    cells, R, X, Y, lo, hi = cand[keep], R[keep], X[keep], Y[keep], lo[keep], hi[keep]
    ia, ib = np.argmin(lo, axis=-1), np.argmax(hi, axis=-1)
    rows = np.arange(len(cells))
    ra, rb = R[rows, ia], R[rows, ib]
    w = ra / (ra - rb)
    gx = X[rows, ia] + w * (X[rows, ib] - X[rows, ia])
    gy = Y[rows, ia] + w * (Y[rows, ib] - Y[rows, ia])
    return [(tuple(int(c) for c in cell), (float(x), float(y))) for cell, x, y in zip(cells, gx, gy)]


#: a node is "close to a zero line" of Re h or Im h when |value| is below this fraction of the cell's range
NEAR_ZERO = 0.15


def _suspect_cells(h):
    """Cells where a root could hide from the marching squares: (cell, strong) pairs.

    ``strong``: Re h and Im h both change sign among the cell's four corners
    (both zero lines cross it, whatever the edge pattern).  Weak: at one
    corner both are small against their variation over the cell (a zero line
    close to a cell boundary, where the edge test can be fooled).  Like
    ``_root_cells``, vectorised over leading axes.
    """
    re, im = h.real, h.imag
    corners = lambda a: np.stack([a[..., :-1, :-1], a[..., 1:, :-1], a[..., :-1, 1:], a[..., 1:, 1:]])  # noqa: E731
    cr, ci = corners(re), corners(im)
    finite = np.all(np.isfinite(cr), axis=0) & np.all(np.isfinite(ci), axis=0)
    both = (cr.min(0) < 0) & (cr.max(0) > 0) & (ci.min(0) < 0) & (ci.max(0) > 0)
    span_r = cr.max(0) - cr.min(0)
    span_i = ci.max(0) - ci.min(0)
    near = np.any((np.abs(cr) <= NEAR_ZERO * span_r) & (np.abs(ci) <= NEAR_ZERO * span_i), axis=0)
    return [(tuple(int(i) for i in c), bool(both[tuple(c)])) for c in np.argwhere((both | near) & finite)]


class ThresholdSearchError(ValueError):
    """The search could not resolve part of the window: says where, and carries the roots found elsewhere.

    Examples
    --------
    A self-acting bearing cannot carry the load at Λ = 10⁻⁶ (the journal would touch the bush), so no
    threshold can be looked for there:

    >>> from gbcore.theory.film import FilmParameters
    >>> from gbcore.theory.stability import LoadedFilm, SupportedRotor, ThresholdSearchError, thresholds
    >>> self_acting = LoadedFilm(FilmParameters(1.0, 1.0, 0.0), load=0.2)
    >>> try:
    ...     thresholds(self_acting, SupportedRotor(524.9, 0.1, 10.0, 10.0), (1e-6, 1e-5))
    ... except ThresholdSearchError as exc:
    ...     print(f"{exc.compressibility:.3g}", exc.gamma, exc.found)
    ...     print(exc)
    5.5e-06 None []
    threshold search: the film cannot represent the state (no load-carrying equilibrium, or the march is ill-conditioned) for Λ in [1e-06, 1e-05]: not searched there
    """

    def __init__(self, message, compressibility, gamma, found=()):
        super().__init__(message)
        self.compressibility = compressibility
        self.gamma = gamma
        self.found = list(found)


#: refinements of a suspect cell (each divides it 5 × 5) before it is reported as unresolved
MAX_DEPTH = 3


def _candidates(h, lam, gam):
    """The cells of a grid (or of a batch of grids) to look at: {cell: (guess, newton_first, strong)}.

    Cells the marching squares mark are polished first, from their guess;
    suspect cells (``_suspect_cells``) are refined first, their guess the centre.
    """
    marked = {c: (g, True, True) for c, g in _root_cells(h, lam, gam)}
    for c, is_strong in _suspect_cells(h):
        if c not in marked:
            *n, i, j = c
            marked[c] = ((0.5 * (lam[(*n, i)] + lam[(*n, i + 1)]), 0.5 * (gam[(*n, j)] + gam[(*n, j + 1)])),
                         False, is_strong)
    return marked


def _resolve_cells(film, rotor, k, cells, depth: int = MAX_DEPTH):
    """The roots of :math:`h_k` in some cells: Newton from each guess, and where that fails a finer look inside.

    ``cells`` holds (Λ cell, γ cell, guess, newton_first, strong) tuples.  A
    cell the marching squares mark is polished first (``newton_first``); a cell
    that is only suspect, or whose polish fails, is looked at on a 6 × 6 finer
    grid of itself, down to ``MAX_DEPTH`` levels, and its finer cells are
    treated the same way.  The levels go breadth first, so that the finer grids
    of all the cells of one level take one call of the film.  At the last level a
    cell whose Newton step fails is first asked whether h winds round its boundary
    (``_windings``): if not, it holds no root (the zero lines of a nearly neutral
    mode can run together through many cells without crossing), and nothing more
    is spent on it; if it does, or the winding cannot be determined, the step is
    retried with MINPACK's hybrid method, and a cell that defeats it too is
    unresolved if h winds round it, or if it looks as if it holds a root (both
    zero lines cross it: ``strong``) and its winding is undetermined.  Returns
    (roots, unresolved): the roots found (Λ, γ, J) and the finest cells that hold
    a root no solver converged to, or whose winding number could not be determined.
    """
    roots, unresolved, failed = [], [], []
    while cells:
        refine = []
        for lam_cell, gam_cell, guess, first, strong in cells:
            if first or depth == 0:
                scale = (2.0 * (lam_cell[1] - lam_cell[0]), 2.0 * (gam_cell[1] - gam_cell[0]))
                res = _polish(film, rotor, k, guess[0], guess[1], scale)
                if res is not None:
                    roots.append(res)
                    continue
                if depth == 0:
                    failed.append(((lam_cell, gam_cell), guess, strong))
                    continue
            refine.append((lam_cell, gam_cell))
        if not refine:
            break
        lam = np.array([np.linspace(*lc, 6) for lc, _ in refine])
        gam = np.array([np.linspace(*gc, 6) for _, gc in refine])
        L = np.broadcast_to(lam[:, :, None], (len(refine), 6, 6))
        G = np.broadcast_to(gam[:, None, :], (len(refine), 6, 6))
        Z, bad = film.impedance_where_defined(L, G)
        bad_cell = np.any(bad, axis=(1, 2))
        unresolved += [refine[i] for i in np.nonzero(bad_cell)[0]]
        good = np.nonzero(~bad_cell)[0]
        h = mode_functions(Z[good], L[good], G[good], rotor)[..., k]
        lam, gam = lam[good], gam[good]
        cells = [((lam[n, i], lam[n, i + 1]), (gam[n, j], gam[n, j + 1]), g, first, is_strong)
                 for (n, i, j), (g, first, is_strong) in sorted(_candidates(h, lam, gam).items())]
        depth -= 1
    # a finest cell that defeats Newton holds a root only if h winds round its boundary: only then (or when the
    # winding cannot be determined) is the hybrid method tried, and a cell that defeats it too is unresolved
    windings = _windings(film, rotor, k, [c for c, _, _ in failed])
    for (cell, guess, strong), w in zip(failed, windings):
        if w == 0:
            continue
        res = _polish_hybrid(film, rotor, k, guess[0], guess[1])
        if res is not None:
            roots.append(res)
        elif w is not None or strong:
            unresolved.append(cell)
    return roots, unresolved


#: boundary points of a cell for the winding number: to start with, and at most (refined where the phase turns)
WINDING_POINTS = (32, 4096)


def _boundary(lam_cell, gam_cell, t):
    """Points of a cell's boundary, counter-clockwise in (Λ, γ) from (:math:`Λ_{lo}`, :math:`γ_{lo}`), at parameter t
    in [0, 4)."""
    (l0, l1), (g0, g1) = lam_cell, gam_cell
    side, u = np.divmod(t, 1.0)
    L = np.select([side == 0, side == 1, side == 2], [l0 + (l1 - l0) * u, np.full_like(u, l1), l1 - (l1 - l0) * u],
                  np.full_like(u, l0))
    G = np.select([side == 0, side == 1, side == 2], [np.full_like(u, g0), g0 + (g1 - g0) * u, np.full_like(u, g1)],
                  g1 - (g1 - g0) * u)
    return L, G


def _windings(film, rotor, k, cells) -> list:
    """The winding number of :math:`h_k` round each cell's boundary (counter-clockwise in (Λ, γ)), or None.

    By the argument principle for maps of the plane it is the sum, over the
    roots inside, of sign(det J): +1 for a cessation, −1 for an onset.  A cell
    round which h does not wind holds no simple root (or a pair of opposite
    kinds: a fold narrower than the cell).  The boundary is sampled at 32
    points, and every step along which the phase of h turns by more than π/2 is
    halved, up to 4096 points; None when that is not enough, or when h vanishes
    or is undefined on the boundary.
    """
    out = []
    for cell in cells:
        t = np.linspace(0.0, 4.0, WINDING_POINTS[0], endpoint=False)
        h = np.empty(0, complex)
        new_t, w = t, None
        while True:
            L, G = _boundary(*cell, new_t)
            Z, bad = film.impedance_where_defined(L, G)
            if np.any(bad):
                break
            hn = mode_functions(Z, L, G, rotor)[..., k]
            if not np.all(np.isfinite(hn)) or np.any(hn == 0):
                break
            t, h = np.concatenate([t[:len(h)], new_t]), np.concatenate([h, hn])
            order = np.argsort(t)
            t, h = t[order], h[order]
            turn = np.angle(np.roll(h, -1) / h)
            steep = np.nonzero(np.abs(turn) > 0.5 * np.pi)[0]
            if not len(steep):
                w = int(round(float(np.sum(turn)) / (2.0 * np.pi)))
                break
            if len(t) + len(steep) > WINDING_POINTS[1]:
                break
            nxt = np.append(t[1:], 4.0)
            new_t = 0.5 * (t[steep] + nxt[steep])
        out.append(w)
    return out


@dataclass(frozen=True)
class ThresholdSearch:
    """Everything :func:`search_thresholds` finds in a window.

    Attributes
    ----------
    thresholds : tuple of Threshold
        Every threshold resolved, by Λ.
    unresolved : tuple of ((:math:`Λ_{lo}`, :math:`Λ_{hi}`), (:math:`γ_{lo}`, :math:`γ_{hi}`))
        Cells where, after every refinement, h winds round the boundary (a root is inside) but no
        solver converged to it, or where the winding number could not be determined.
    undefined : tuple of (:math:`Λ_{lo}`, :math:`Λ_{hi}`)
        Λ intervals of grid nodes where the film cannot represent the state (it cannot carry the load,
        or the thesis' march is ill-conditioned): not searched.
    lambda_range, gamma_range : tuple
        The window.
    validity : SearchValidity or None
        Whether ε₀ stays where the linearized film holds on every Λ line searched, and where it does not
        (:func:`gbcore.theory.stability.validity.validity_along`): a window searched beyond it has not shown
        that the bearing is stable, whatever was found.

    Examples
    --------
    >>> from gbcore.theory.stability import search_thresholds
    >>> from gbcore.theory.film import FilmParameters
    >>> from gbcore.theory.stability import LoadedFilm, SupportedRotor
    >>> film = LoadedFilm(FilmParameters(5.0, 1.0, 1.0, line_feed_factor=1.5), load=0.2)
    >>> rotor = SupportedRotor(524.9, 0.1, 10.0, 10.0)
    >>> s = search_thresholds(film, rotor, (0.4, 2.5))
    >>> s.complete, s.problems(), s.validity.valid, s.lambda_range
    (True, [], True, (0.4, 2.5))
    >>> [(t.kind, t.whirl) for t in s.checked().thresholds]
    [('onset', 'forward')]
    """

    thresholds: tuple
    unresolved: tuple
    undefined: tuple
    lambda_range: tuple
    gamma_range: tuple
    validity: SearchValidity | None = None

    @property
    def complete(self) -> bool:
        """True when the whole window was searched and every candidate resolved."""
        return not self.unresolved and not self.undefined

    def checked(self) -> "ThresholdSearch":
        """This search, or ThresholdSearchError when part of its window was not searched or not resolved."""
        if not self.complete:
            where = self.undefined[0] if self.undefined else self.unresolved[0][0]
            gam = None if self.undefined else 0.5 * sum(self.unresolved[0][1])
            raise ThresholdSearchError("threshold search: " + "; ".join(self.problems()), 0.5 * sum(where), gam,
                                       self.thresholds)
        return self

    def problems(self) -> list[str]:
        """One sentence per part of the window that was not searched or not resolved."""
        out = [f"the film cannot represent the state (no load-carrying equilibrium, or the march is "
               f"ill-conditioned) for Λ in [{a:.4g}, {b:.4g}]: not searched there" for a, b in self.undefined]
        out += [f"a threshold in Λ [{lc[0]:.6g}, {lc[1]:.6g}], γ [{gc[0]:.6g}, {gc[1]:.6g}] (or a cell that could "
                f"not be decided) did not converge even on a refined grid" for lc, gc in self.unresolved]
        return out


def _intervals(values: np.ndarray, mask: np.ndarray) -> tuple:
    """Contiguous runs of ``values`` where ``mask`` holds, as (first, last) pairs."""
    return tuple((float(values[a]), float(values[b])) for a, b in runs(mask))


def search_thresholds(film: LoadedFilm, rotor: SupportedRotor, lambda_range, gamma_range=(0.02, 1.5),
                      grid: ImpedanceGrid | None = None) -> ThresholdSearch:
    """Every threshold of translatory whirl in a (Λ, γ) window, and what could not be searched.

    The film impedance is computed on a geometric grid whose resolution follows
    the window (:class:`ImpedanceGrid`; pass ``grid`` to reuse one that covers
    the window).  For each whirl sense k the candidate cells are those where
    marching squares find the zero line of Im :math:`h_k` crossed by Re :math:`h_k` = 0
    (``_root_cells``), and those where both zero lines pass or pass close to
    a corner (``_suspect_cells``).  Each candidate is polished by 2-D Newton;
    one that does not converge is looked at again on a 5 × 5 finer grid of its
    cell, up to ``MAX_DEPTH`` times, and a finest cell that still defeats the
    solvers is reported unless the winding number of h round it is zero (no
    root inside, by the argument principle).  Roots are classified (onset or
    cessation from det J, see the module's introduction; mode from the null vector)
    and de-duplicated.

    Returns
    -------
    ThresholdSearch

    Examples
    --------
    A window partly outside what the film can represent is reported, not called stable:

    >>> from gbcore.theory.film import FilmParameters
    >>> from gbcore.theory.stability import LoadedFilm, SupportedRotor, search_thresholds
    >>> self_acting = LoadedFilm(FilmParameters(1.0, 1.0, 0.0), load=0.2)
    >>> s = search_thresholds(self_acting, SupportedRotor(524.9, 0.1, 10.0, 10.0), (1e-6, 1e-5))
    >>> s.complete, s.thresholds, s.undefined
    (False, (), ((1e-06, 1e-05),))
    """
    lo, hi = check_lambda_range(lambda_range)
    glo, ghi = check_gamma_range(gamma_range)
    if grid is None or grid.film is not film or grid.compressibility[0] > lo * (1 + 1e-12) \
            or grid.compressibility[-1] < hi * (1 - 1e-12) or grid.gamma[0] > glo * (1 + 1e-12) \
            or grid.gamma[-1] < ghi * (1 - 1e-12):
        grid = ImpedanceGrid.build(film, (lo, hi), (glo, ghi))
    lam, gam = grid.compressibility, grid.gamma
    il = np.nonzero((lam >= lo * (1 - 1e-12)) & (lam <= hi * (1 + 1e-12)))[0]
    ig = np.nonzero((gam >= glo * (1 - 1e-12)) & (gam <= ghi * (1 + 1e-12)))[0]
    # keep the grid lines just outside the window too, so that a root near its edge has a cell
    il = np.arange(max(il[0] - 1, 0), min(il[-1] + 2, lam.size))
    ig = np.arange(max(ig[0] - 1, 0), min(ig[-1] + 2, gam.size))
    lam, gam = lam[il], gam[ig]
    z = grid.eigen_impedances[np.ix_(il, ig)]
    bad = grid.undefined[np.ix_(il, ig)]
    L, G = np.meshgrid(lam, gam, indexing="ij")
    with np.errstate(invalid="ignore"):          # NaN where the film is undefined stays NaN, silently
        h = mode_functions_of_eigen_impedances(z, L, G, rotor)
    if np.any(~np.isfinite(h) & ~bad[..., None]):
        raise ValueError(f"the rotor–support system overflows floating point in this window (rotor_mass Q = "
                         f"{rotor.rotor_mass:g}, K̄p = {rotor.support_stiffness:g}, C̄p = {rotor.support_damping:g}): "
                         "the inputs lie outside the range the theory can compute")
    found, unresolved = [], []
    for k in range(2):
        cells = [((lam[ci], lam[ci + 1]), (gam[cj], gam[cj + 1]), guess, first, is_strong)
                 for (ci, cj), (guess, first, is_strong) in sorted(_candidates(h[..., k], lam, gam).items())]
        roots, unres = _resolve_cells(film, rotor, k, cells)
        unresolved += [u for u in unres if u[0][1] >= lo and u[0][0] <= hi and u[1][1] >= glo and u[1][0] <= ghi]
        for lr, gr, J in roots:
            if not (lo - 1e-9 <= lr <= hi + 1e-9 and glo - 1e-9 <= gr <= ghi + 1e-9):
                continue
            if any(abs(lr - f[0]) < 1e-7 * max(1, lr) and abs(gr - f[1]) < 1e-7 * max(1, gr) and k == f[3]
                   for f in found):
                continue
            found.append((lr, gr, J, k))
    out = []
    for lr, gr, J, k in sorted(found):
        Zr = film.impedance(lr, gr)
        hr = mode_functions(Zr, lr, gr, rotor)[k]
        shape = mode_shape(null_vector(Zr, lr, gr, rotor), rotor.mass_ratio)
        kind = "onset" if np.linalg.det(J) < 0 else "cessation"
        out.append(Threshold(lr, gr, kind, WHIRL_SENSES[k], shape.mode, shape.branch,
                             shape.sleeve_energy_share, float(film.eccentricity(lr)), float(abs(hr))))
    inside = (lam >= lo * (1 - 1e-12)) & (lam <= hi * (1 + 1e-12))
    undefined = _intervals(lam[inside], np.any(bad, axis=1)[inside])
    validity = validity_along(film, np.sort(np.concatenate([lam[inside], [t.compressibility for t in out]])))
    return ThresholdSearch(tuple(out), tuple(unresolved), undefined, (lo, hi), (glo, ghi), validity)


def thresholds(film: LoadedFilm, rotor: SupportedRotor, lambda_range, gamma_range=(0.02, 1.5),
               grid: ImpedanceGrid | None = None) -> list[Threshold]:
    """Every threshold of translatory whirl with Λ in ``lambda_range`` (section 3.3, done robustly).

    :func:`search_thresholds`, with anything it could not search or resolve
    raised: no threshold inside the window can be missed silently.

    Returns
    -------
    list of Threshold, sorted by Λ.

    Raises
    ------
    ValueError
        For an empty range.
    ThresholdSearchError
        (a ValueError) when part of the window could not be searched (the film
        cannot represent the state there) or a candidate root did not converge:
        the message says where, and ``.found`` holds the thresholds that were resolved.

    Examples
    --------
    On a stiffer support the onset comes a little earlier:

    >>> from gbcore.theory.stability import thresholds
    >>> from gbcore.theory.film import FilmParameters
    >>> from gbcore.theory.stability import LoadedFilm, SupportedRotor
    >>> film = LoadedFilm(FilmParameters(5.0, 1.0, 1.0, line_feed_factor=1.5), load=0.2)
    >>> rotor = SupportedRotor(524.9, 0.1, 10.0, 10.0)
    >>> t = thresholds(film, rotor, (0.4, 2.5))[0]
    >>> t.kind, t.mode, round(float(t.compressibility), 3), round(float(t.eccentricity), 4)
    ('onset', 'rotor', 0.979, 0.122)
    >>> [round(float(t.compressibility), 3) for t in thresholds(film, SupportedRotor(524.9, 0.1, 20.0, 10.0),
    ...                                                          (0.4, 2.5))]
    [0.947]
    """
    return list(search_thresholds(film, rotor, lambda_range, gamma_range, grid).checked().thresholds)


def is_stable(film: LoadedFilm, rotor: SupportedRotor, compressibility: float, found=None,
              lambda_floor: float = 0.05, **kw) -> bool:
    """Whether the speed line is stable at Λ: stable below the first onset, toggled by each threshold.

    At Λ → 0 a hybrid bearing's film has positive effective damping and is
    stable; this counts onsets minus cessations of every root below Λ.

    Examples
    --------
    The speed line of the design bearing turns unstable at its onset Λ = 0.979:

    >>> from gbcore.theory.stability import is_stable, thresholds
    >>> from gbcore.theory.film import FilmParameters
    >>> from gbcore.theory.stability import LoadedFilm, SupportedRotor
    >>> film = LoadedFilm(FilmParameters(5.0, 1.0, 1.0, line_feed_factor=1.5), load=0.2)
    >>> rotor = SupportedRotor(524.9, 0.1, 10.0, 10.0)
    >>> found = thresholds(film, rotor, (0.05, 2.5))
    >>> is_stable(film, rotor, 0.5, found=found), is_stable(film, rotor, 1.5, found=found)
    (True, False)
    """
    lam = _check("compressibility Λ", compressibility, low_open=True)
    if found is None:
        found = thresholds(film, rotor, (min(lambda_floor, lam / 2), lam), **kw)
    unstable_roots = 0
    for t in found:
        if t.compressibility < lam:
            unstable_roots += 1 if t.kind == "onset" else -1
    return unstable_roots <= 0
