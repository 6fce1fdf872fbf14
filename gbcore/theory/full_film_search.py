"""Every threshold of the full film in a window, found on the full film itself (not only from the linearized roots).

The linearized film (Lund's ph theory) is exact only as ε₀ → 0, so its thresholds may
start a Newton search of the full film but cannot say where the full film's thresholds
are: a window may hold a full-film threshold and no linearized one.  Here the full film's
characteristic function — the mode functions :math:`h_k(Λ, γ)` of the 4 × 4 system (3.2.4) with
the full film's impedance Z̄(Λ, γ) (:class:`gbcore.theory.reynolds_dynamic.FullFilm`) — is
searched in its own right, with the machinery of
:func:`gbcore.theory.stability.search_thresholds`: h on a geometric (Λ, γ) grid, marching
squares for the cells where the zero line of Im h is crossed by Re h = 0 (on a grid 5 % apart in
Λ and 6 % in γ, :data:`SCAN_RATIOS`), cells where both
zero lines pass (or pass close to a corner) refined 6 × 6 down to three levels so that a
narrow fold is not missed, a 2-D Newton polish in every marked cell, and the winding
number of h round any cell no solver can resolve (the argument principle).

The scan is made on the grid of twice the spacing of the requested one (the film there
costs a quarter as much, and the scheme is second order, so its roots lie within a few
per cent of the fine grid's); its window is widened by :data:`SCAN_MARGIN` each way, so
that a root whose fine-grid value lies inside the window is scanned whatever its grid
error.  Each scanned root is then polished onto the requested grid by Newton
(:func:`gbcore.theory.reynolds_dynamic.polish_threshold`) and, by default,
Richardson-extrapolated from the two grids (:func:`gbcore.theory.reynolds_dynamic.extrapolate`).
The linearized thresholds are polished too (seeds); one the scan did not find is added and
named in ``FullFilmSearch.seeded_only``.  Anything the scan could not search or
resolve is reported, never dropped: :func:`gbcore.theory.reynolds_dynamic.full_film_thresholds`
raises on it.

The film's impedance depends on the bearing, its load and (Λ, γ), not on the support:
:class:`FullFilmScan` holds the films and the scanned impedance grid of one bearing and
window, and every support searched with it shares them (:func:`full_film_map`).

Everything is dimensionless in the thesis' groups.

Examples
--------
>>> from gbcore.theory.film import FilmParameters
>>> from gbcore.theory.full_film_search import search_full_film
>>> from gbcore.theory.reynolds import ReynoldsGrid
>>> from gbcore.theory.stability import SupportedRotor
>>> p = FilmParameters(5.0, 1.0, 1.0, line_feed_factor=1.5)
>>> rotor = SupportedRotor(524.9, 0.1, 10.0, 10.0)
>>> r = search_full_film(p, rotor, (0.95, 1.0), (0.4, 0.5), load=0.2,
...                      grid=ReynoldsGrid(24, 6), extrapolate=False)
>>> [(round(t.compressibility, 2), t.kind) for t in r.thresholds]
[(0.96, 'onset')]
"""
from __future__ import annotations

import dataclasses
import math
from dataclasses import dataclass, field

import numpy as np

from . import reynolds_dynamic as rd
from .checks import check_number, check_range
from .film import check_lambda_range
from .reynolds import ReynoldsGrid

__all__ = ["SCAN_MARGIN", "SCAN_RATIOS", "scan_grid", "FullFilmScan", "FullFilmSearch", "search_full_film", "FullFilmMap", "full_film_map"]

#: factor by which the scanned window is widened each way in Λ and γ (covers the scan grid's error)
SCAN_MARGIN = 1.12
#: relative distance in Λ and γ under which two polished roots of one whirl sense are the same root
SAME_ROOT = 1e-6


#: ratios of neighbouring scan lines in Λ and γ, and the fewest lines: coarser than the linearized film's grid
#: (4 % and 2.5 %), for every line of the full film costs a load balance and each node a sparse solve; the
#: full film's mode functions are smooth on this scale, and cells where a zero line passes close to a corner
#: are refined as on the linearized grid
SCAN_RATIOS = (1.05, 1.06)
SCAN_LINES = (21, 31)


def scan_grid(film: rd.FullFilm, lambda_range, gamma_range):
    """The full film's impedance on the geometric scan grid (:data:`SCAN_RATIOS`), as an ImpedanceGrid.

    Examples
    --------
    >>> from gbcore.theory.film import FilmParameters
    >>> from gbcore.theory.full_film_search import scan_grid
    >>> from gbcore.theory.reynolds import ReynoldsGrid
    >>> from gbcore.theory.reynolds_dynamic import FullFilm
    >>> film = FullFilm(FilmParameters(5.0, 1.0, 1.0, line_feed_factor=1.5), eps0=0.12,
    ...                 grid=ReynoldsGrid(24, 6))
    >>> g = scan_grid(film, (0.95, 1.0), (0.4, 0.5))
    >>> g.compressibility.shape, g.gamma.shape, g.impedance.shape     # the fewest lines
    ((21,), (31,), (21, 31, 2, 2))
    >>> round(float(g.compressibility[-1]), 4), bool(g.undefined.any())
    (1.0, False)
    """
    from .stability import ImpedanceGrid, grid_lines

    lam = grid_lines(*lambda_range, SCAN_RATIOS[0], SCAN_LINES[0])
    gam = grid_lines(*gamma_range, SCAN_RATIOS[1], SCAN_LINES[1])
    Z, bad = film.impedance_where_defined(lam[:, None], gam[None, :])
    return ImpedanceGrid(film, lam, gam, Z, bad)


def _no_reference():
    """The linearized reference of a full-film threshold with no linearized counterpart: NaN."""
    from types import SimpleNamespace

    return SimpleNamespace(compressibility=math.nan, gamma=math.nan, eccentricity=math.nan)


@dataclass(frozen=True, eq=False)
class FullFilmScan:
    """One bearing at one load (or ε₀) in one window: the films and impedance grids every support shares.

    Build it with :meth:`build`.  ``fine`` is the full film on the requested grid, ``coarse``
    the one scanned (the grid of twice the spacing, or the requested grid when it has none);
    ``grid`` is ``coarse``'s impedance on the widened window
    (:class:`gbcore.theory.stability.ImpedanceGrid`), ``linearized`` the linearized film's on the
    same window (its thresholds seed the polish and give each root its linearized counterpart).

    Examples
    --------
    One scan serves every support of the same bearing, load and window:

    >>> from gbcore.theory.film import FilmParameters
    >>> from gbcore.theory.reynolds import ReynoldsGrid
    >>> from gbcore.theory.stability import SupportedRotor
    >>> p = FilmParameters(5.0, 1.0, 1.0, line_feed_factor=1.5)      # the design bearing
    >>> rotor = SupportedRotor(524.9, 0.1, 10.0, 10.0)
    >>> from gbcore.theory.full_film_search import FullFilmScan, search_full_film
    >>> scan = FullFilmScan.build(p, (0.95, 1.0), (0.4, 0.5), eps0=0.12, grid=ReynoldsGrid(24, 6),
    ...                           extrapolate=False)
    >>> (lo, hi), _ = scan.scan_window                 # the window widened by SCAN_MARGIN
    >>> round(lo, 4), round(hi, 4)
    (0.8482, 1.12)
    >>> for kp in (10.0, 40.0):
    ...     r = search_full_film(p, SupportedRotor(524.9, 0.1, kp, 10.0), scan=scan)
    ...     print(kp, [round(t.compressibility, 4) for t in r.thresholds])
    10.0 [0.9549]
    40.0 []
    """

    params: object
    load: float | None
    eps0: float | None
    fine: rd.FullFilm
    coarse: rd.FullFilm
    grid: object
    linearized_film: object
    linearized: object
    lambda_range: tuple
    gamma_range: tuple
    extrapolate: bool
    _cache: dict = field(default_factory=dict, repr=False)

    @classmethod
    def build(cls, params, lambda_range, gamma_range=(0.02, 1.5), *, load: float | None = None,
              eps0: float | None = None, grid: ReynoldsGrid = rd.BOOK_GRID, increments: int = 100,
              extrapolate: bool = True) -> "FullFilmScan":
        """The shared films and grids (the scan's impedance grid is computed here: the expensive part)."""
        from .stability import ImpedanceGrid, LoadedFilm

        rd.bearing_of(params)
        lo, hi = check_lambda_range(lambda_range)
        glo, ghi = check_range("gamma_range", gamma_range)
        p = dataclasses.replace(params, increments=int(increments))
        fine = rd.FullFilm(p, load=load, eps0=eps0, grid=grid)
        try:
            coarse_grid = rd.half_grid(grid)
        except ValueError:
            coarse_grid = grid
        coarse = fine if coarse_grid == grid else rd.FullFilm(p, load=load, eps0=eps0, grid=coarse_grid)
        if extrapolate and coarse is fine:
            raise ValueError(f"grid {grid.n_theta} × {grid.n_zeta} has no grid of twice the spacing to extrapolate "
                             "from (valid: even n_theta >= 48 and even n_zeta >= 12, or extrapolate=False)")
        wide = (lo / SCAN_MARGIN, hi * SCAN_MARGIN)
        gwide = (glo / SCAN_MARGIN, ghi * SCAN_MARGIN)
        lf = LoadedFilm(p, load=load, eps0=eps0)
        return cls(p, load, eps0, fine, coarse, scan_grid(coarse, wide, gwide), lf,
                   ImpedanceGrid.build(lf, wide, gwide), (lo, hi), (glo, ghi), bool(extrapolate))

    @property
    def scan_window(self) -> tuple:
        """The widened (Λ, γ) window that is scanned."""
        return ((float(self.grid.compressibility[0]), float(self.grid.compressibility[-1])),
                (float(self.grid.gamma[0]), float(self.grid.gamma[-1])))


@dataclass(frozen=True)
class FullFilmSearch:
    """Everything :func:`search_full_film` finds in a window.

    Attributes
    ----------
    thresholds : tuple of FullFilmThreshold
        Every threshold of the full film with Λ and γ in the window, by Λ (Richardson-extrapolated
        unless the search was asked not to be).  ``linearized_*`` and ``gap_percent`` are those of
        the nearest linearized threshold of the same whirl sense and kind (NaN when there is none
        within a factor 1.5 in Λ).
    unresolved : tuple of str
        Parts of the scanned window that could not be resolved, each in words (a cell no solver
        converged in and round which h winds, or a scanned root whose polish onto the fine grid failed).
    undefined : tuple of (:math:`Λ_{lo}`, :math:`Λ_{hi}`)
        Λ intervals inside the window where the full film has no load-carrying steady state: not searched.
    seeded_only : tuple of float
        Λ of thresholds found only by polishing a linearized threshold (the scan missed them).
    lambda_range, gamma_range : tuple
        The window.
    scan_grid, grid : tuple
        :math:`(n_θ, n_ζ)` of the scanned film and of the film the thresholds are polished on.

    Examples
    --------
    Returned by :func:`search_full_film`:

    >>> from gbcore.theory.film import FilmParameters
    >>> from gbcore.theory.reynolds import ReynoldsGrid
    >>> from gbcore.theory.stability import SupportedRotor
    >>> p = FilmParameters(5.0, 1.0, 1.0, line_feed_factor=1.5)      # the design bearing
    >>> rotor = SupportedRotor(524.9, 0.1, 10.0, 10.0)
    >>> from gbcore.theory.full_film_search import search_full_film
    >>> r = search_full_film(p, rotor, (0.95, 1.0), (0.4, 0.5), eps0=0.12, grid=ReynoldsGrid(24, 6),
    ...                      extrapolate=False)
    >>> r.complete, r.problems(), r.seeded_only, r.grid
    (True, [], (), (24, 6))
    >>> t = r.thresholds[0]
    >>> round(t.compressibility, 4), round(t.linearized_compressibility, 4), round(float(t.gap_percent), 2)
    (0.9549, 0.9784, 2.46)
    """

    thresholds: tuple
    unresolved: tuple
    undefined: tuple
    seeded_only: tuple
    lambda_range: tuple
    gamma_range: tuple
    scan_grid: tuple
    grid: tuple

    @property
    def complete(self) -> bool:
        """True when the whole window was searched and every candidate resolved."""
        return not self.unresolved and not self.undefined

    def problems(self) -> list[str]:
        """One sentence per part of the window that was not searched or not resolved."""
        out = [f"the full film has no load-carrying steady state for Λ in [{a:.4g}, {b:.4g}]: not searched there"
               for a, b in self.undefined]
        return out + list(self.unresolved)


def _linearized_thresholds(scan: FullFilmScan, rotor) -> tuple:
    """The linearized thresholds of the scanned window for ``rotor`` (cached on the scan)."""
    from .stability import search_thresholds

    key = ("linearized", rotor)
    if key not in scan._cache:
        (lo, hi), (glo, ghi) = scan.scan_window
        try:
            found = search_thresholds(scan.linearized_film, rotor, (lo, hi), (glo, ghi),
                                      grid=scan.linearized).thresholds
        except ValueError:                        # the linearized film cannot be searched there: no seeds
            found = ()
        scan._cache[key] = tuple(found)
    return scan._cache[key]


def _linearized_reference(scan: FullFilmScan, rotor, root):
    """The linearized threshold nearest ``root`` of its whirl sense and kind (within a factor 1.5 in Λ), or NaN."""
    near = [t for t in _linearized_thresholds(scan, rotor) if t.whirl == root.whirl and t.kind == root.kind
            and abs(math.log(t.compressibility / root.compressibility)) < math.log(1.5)]
    if not near:
        return _no_reference()
    return min(near, key=lambda t: abs(math.log(t.compressibility / root.compressibility)))


def _same(a, b) -> bool:
    return (a.whirl == b.whirl and abs(a.compressibility - b.compressibility) <= SAME_ROOT * b.compressibility
            and abs(a.gamma - b.gamma) <= SAME_ROOT * b.gamma)


def _onto_fine(scan: FullFilmScan, rotor, coarse_root, reference):
    """A root of the scanned film polished onto the fine grid (and extrapolated): a FullFilmThreshold."""
    coarse = rd.polish_threshold(scan.coarse, rotor, coarse_root, linearized=reference)
    if scan.coarse is scan.fine:
        return coarse
    fine = rd.polish_threshold(scan.fine, rotor, coarse, linearized=reference)
    return rd.extrapolate(fine, coarse) if scan.extrapolate else fine


def search_full_film(params, rotor, lambda_range=None, gamma_range=(0.02, 1.5), *, load: float | None = None,
                     eps0: float | None = None, grid: ReynoldsGrid = rd.BOOK_GRID, increments: int = 100,
                     extrapolate: bool = True, seed: bool = True, scan: FullFilmScan | None = None
                     ) -> FullFilmSearch:
    """Every threshold of the full film in a (Λ, γ) window, by a search of the full film's own characteristic function.

    Parameters
    ----------
    params : gbcore.theory.film.FilmParameters
        The clean film model (:func:`gbcore.theory.reynolds_dynamic.bearing_of`).
    rotor : gbcore.theory.stability.SupportedRotor
    lambda_range, gamma_range : (float, float)
        The window (as :func:`gbcore.theory.stability.thresholds`).
    load, eps0 : float
        Exactly one: the load W̄ (ε₀ from the full load balance at each Λ) or a fixed ε₀.
    grid : ReynoldsGrid
        The grid the thresholds are polished on; the scan runs on the grid of twice its spacing.
    increments : int
        m of the linearized film whose thresholds seed the polish.
    extrapolate : bool
        Richardson-extrapolate each threshold from ``grid`` and the scan grid (default).
    seed : bool
        Also polish the linearized thresholds of the scanned window (a cross-check of the scan).
    scan : FullFilmScan, optional
        Shared films and grids (:meth:`FullFilmScan.build`); then ``params`` to ``extrapolate`` and the
        window are taken from it.

    Returns
    -------
    FullFilmSearch

    Examples
    --------
    >>> from gbcore.verify.full_film import design_case
    >>> c = design_case()
    >>> r = search_full_film(c.params, c.rotor, (0.9, 1.05), (0.1, 0.8), load=c.load)
    >>> [(round(t.compressibility, 3), t.kind) for t in r.thresholds], r.complete
    ([(0.975, 'onset')], True)
    """
    from .stability import search_thresholds

    if scan is None:
        if lambda_range is None:
            raise ValueError("lambda_range is required without a scan (valid: 0 < LO < HI <= 10000)")
        scan = FullFilmScan.build(params, lambda_range, gamma_range, load=load, eps0=eps0, grid=grid,
                                  increments=increments, extrapolate=extrapolate)
    (lo, hi), (glo, ghi) = scan.lambda_range, scan.gamma_range
    (wlo, whi), (wglo, wghi) = scan.scan_window
    found = search_thresholds(scan.coarse, rotor, (wlo, whi), (wglo, wghi), grid=scan.grid)
    roots, unresolved = [], []
    for lc, gc in found.unresolved:
        if lc[1] >= lo / SCAN_MARGIN and lc[0] <= hi * SCAN_MARGIN:
            unresolved.append(f"a threshold of the full film in Λ [{lc[0]:.6g}, {lc[1]:.6g}], γ [{gc[0]:.6g}, "
                              f"{gc[1]:.6g}] (or a cell that could not be decided) did not converge even on a "
                              "refined grid")
    for t in found.thresholds:
        try:
            r = _onto_fine(scan, rotor, t, _linearized_reference(scan, rotor, t))
        except ValueError as exc:
            if lo <= t.compressibility <= hi:
                unresolved.append(f"the full film's threshold near Λ = {t.compressibility:.6g} on the "
                                  f"{scan.coarse.grid.n_theta} × {scan.coarse.grid.n_zeta} grid could not be "
                                  f"followed onto the {scan.fine.grid.n_theta} × {scan.fine.grid.n_zeta} grid: {exc}")
            continue
        if any(_same(r, q) for q in roots):
            unresolved.append(f"two thresholds of the scanned film near Λ = {t.compressibility:.6g} polish onto "
                              f"one of the {scan.fine.grid.n_theta} × {scan.fine.grid.n_zeta} grid: the grids "
                              "disagree on the roots there")
            continue
        roots.append(r)
    seeded = []
    if seed:
        for t in _linearized_thresholds(scan, rotor):
            if not (lo <= t.compressibility <= hi):
                continue
            try:
                r = _onto_fine(scan, rotor, t, t)
            except ValueError:
                continue                          # no full-film counterpart near it: the scan decides
            if lo <= r.compressibility <= hi and glo <= r.gamma <= ghi and not any(_same(r, q) for q in roots):
                roots.append(r)
                seeded.append(float(r.compressibility))
    inside = tuple(sorted((r for r in roots if lo <= r.compressibility <= hi and glo <= r.gamma <= ghi),
                          key=lambda r: r.compressibility))
    undefined = tuple((max(a, lo), min(b, hi)) for a, b in found.undefined if b >= lo and a <= hi)
    g = scan.fine.grid
    return FullFilmSearch(inside, tuple(unresolved), undefined, tuple(seeded), (lo, hi), (glo, ghi),
                          (scan.coarse.grid.n_theta, scan.coarse.grid.n_zeta), (g.n_theta, g.n_zeta))


# --------------------------------------------------------------------------- maps

@dataclass(frozen=True)
class FullFilmMap:
    """Thresholds of the full film over the support stiffness at one C̄p (a full-film Fig. 3.4.6-3.4.9).

    Attributes
    ----------
    support_damping : float
        C̄p.
    support_stiffness : ndarray
        The K̄p of the speed lines searched.
    searches : tuple of FullFilmSearch
        The search of each speed line (same order).
    curves : tuple of dict
        The thresholds joined into curves: each a dict of equal-length lists ``kp``, ``lambda``,
        ``gamma``, ``kind``, ``mode`` and ``eps0``, with its ``whirl``.  A threshold at one K̄p
        joins the curve whose last point (previous K̄p) is of the same whirl sense and nearest in
        log Λ (within a factor 2); a fold in K̄p shows as two thresholds of one K̄p on two curves.

    Examples
    --------
    Returned by :func:`full_film_map`; here two supports on one curve:

    >>> from gbcore.theory.film import FilmParameters
    >>> from gbcore.theory.full_film_search import full_film_map
    >>> from gbcore.theory.reynolds import ReynoldsGrid
    >>> p = FilmParameters(5.0, 1.0, 1.0, line_feed_factor=1.5)
    >>> m = full_film_map(p, 524.9, 0.1, 10.0, [10.0, 40.0], (0.9, 1.0), (0.4, 0.55), eps0=0.12,
    ...                   grid=ReynoldsGrid(24, 6), extrapolate=False)
    >>> m.complete, len(m.curves)
    (True, 1)
    >>> c = m.curves[0]
    >>> c["whirl"], c["kp"], [round(v, 4) for v in c["lambda"]]
    ('forward', [10.0, 40.0], [0.9549, 0.9244])
    """

    support_damping: float
    support_stiffness: np.ndarray
    searches: tuple
    curves: tuple

    @property
    def complete(self) -> bool:
        return all(s.complete for s in self.searches)

    def problems(self) -> list[str]:
        return [f"K̄p = {k:.4g}: {p}" for k, s in zip(self.support_stiffness, self.searches) for p in s.problems()]


def _join(kps, searches) -> tuple:
    curves, open_ = [], []
    for kp, s in zip(kps, searches):
        nxt = []
        for t in s.thresholds:
            best = None
            for c in open_:
                if c["whirl"] != t.whirl or any(c is n for n in nxt):
                    continue
                d = abs(math.log(t.compressibility / c["lambda"][-1]))
                if d < math.log(2.0) and (best is None or d < best[0]):
                    best = (d, c)
            if best is None:
                c = {"whirl": t.whirl, "kp": [], "lambda": [], "gamma": [], "kind": [], "mode": [], "eps0": []}
                curves.append(c)
            else:
                c = best[1]
            for name, v in (("kp", float(kp)), ("lambda", t.compressibility), ("gamma", t.gamma), ("kind", t.kind),
                            ("mode", f"{t.mode}/{t.branch}"), ("eps0", t.eccentricity)):
                c[name].append(v)
            nxt.append(c)
        open_ = nxt
    return tuple(curves)


def full_film_map(params, rotor_mass: float, mass_ratio: float, support_damping: float, support_stiffness,
                  lambda_range, gamma_range=(0.02, 1.5), *, load: float | None = None, eps0: float | None = None,
                  grid: ReynoldsGrid = rd.BOOK_GRID, extrapolate: bool = True,
                  scan: FullFilmScan | None = None) -> FullFilmMap:
    """The full film's thresholds on the speed line of each K̄p at one C̄p, sharing the film across the supports.

    One :class:`FullFilmScan` (the scanned impedance grid and the fine and coarse films with
    their load balances and linearizations, cached by Λ) serves every K̄p: only the polish of
    each root is support-specific.  Each speed line's thresholds are those of
    :func:`search_full_film` — the same numbers as a separate call at that K̄p.

    Examples
    --------
    >>> from gbcore.verify.full_film import design_case
    >>> c = design_case()
    >>> m = full_film_map(c.params, 524.9, 0.1, 10.0, [10.0, 40.0], (0.8, 1.3), (0.1, 0.8), load=0.2)
    >>> [round(v, 3) for v in m.curves[0]["lambda"]]
    [0.975, 0.945]
    """
    from .stability import SupportedRotor

    cp = check_number("support_damping C̄p", support_damping)
    kps = np.atleast_1d(np.asarray(support_stiffness, float))
    if not kps.size:
        raise ValueError("support_stiffness needs at least one K̄p (valid: K̄p >= 0)")
    rotors = [SupportedRotor(rotor_mass, mass_ratio, float(k), cp) for k in kps]
    if scan is None:
        scan = FullFilmScan.build(params, lambda_range, gamma_range, load=load, eps0=eps0, grid=grid,
                                  extrapolate=extrapolate)
    searches = tuple(search_full_film(params, r, scan=scan) for r in rotors)
    return FullFilmMap(float(cp), kps, searches, _join(kps, searches))
