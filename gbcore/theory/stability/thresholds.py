"""Every threshold of translatory whirl on a speed line (section 3.3, done robustly).

Stability from analyticity: Z̄(jγ) is the boundary value of the film's
Laplace-domain impedance Z̄(s), analytic in s = α + jγ, so at a root
dΔ/ds = −j ∂Δ/∂γ and the root's growth rate changes with Λ as
Re(ds/dΛ) = −det J / |∂Δ/∂γ|², J the Jacobian of (Re Δ, Im Δ) in (Λ, γ).
A threshold is an *onset* (unstable above) when det J < 0, a *cessation*
when det J > 0.  No sign convention for Δ has to be guessed.

Every root: thresholds for a given support are zeros of the mode functions
h_k in the (Λ, γ) plane.  The zero set of Im h_k is found by marching squares
on a grid (the film impedance on that grid is computed once, vectorised, and
reused for every support), every cell where Re h_k changes sign along it is
polished by a 2-D Newton solve, and duplicates are merged.  Folds and several
branches of Im Δ = 0 are therefore never confused, unlike the thesis' "step γ
upward until Im Δ changes sign" (kept as
:func:`gbcore.thesis.gbcore.thesis.printout.thesis_procedure`).

The mode of each threshold is read off the null vector of the 4×4 matrix:
``whirl`` forward or backward (sense of the journal orbit), ``mode`` rotor or
bearing (whether the sleeve carries more or less than half of the kinetic
energy), ``branch`` lower or upper (journal and sleeve in phase or in
anti-phase).
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ..checks import check_number as _check
from ..checks import check_range as _check_range
from .loaded_film import LoadedFilm
from .system import WHIRL_SENSES, SupportedRotor, mode_functions, mode_shape, null_vector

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
        |Δ| at the polished root relative to the scale of its terms.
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


def _polish(film: LoadedFilm, rotor: SupportedRotor, k: int, lam0: float, gam0: float,
            lam_range, gam_range, tol: float = 1e-12, max_iter: int = 40):
    """2-D Newton on (Re h_k, Im h_k) = 0 from (Λ₀, γ₀); returns (Λ, γ, J) or None if it does not converge."""
    lam, gam = float(lam0), float(gam0)
    span = np.array([lam_range[1] - lam_range[0], gam_range[1] - gam_range[0]])
    for _ in range(max_iter):
        hl = 1e-6 * max(1.0, abs(lam))
        hg = 1e-6 * max(1.0, abs(gam))
        L = np.array([lam, lam + hl, lam - hl, lam, lam])
        G = np.array([gam, gam, gam, gam + hg, gam - hg])
        h = mode_functions(film.impedance(L, G), L, G, rotor)[:, k]
        f = np.array([h[0].real, h[0].imag])
        dl = (h[1] - h[2]) / (2 * hl)
        dg = (h[3] - h[4]) / (2 * hg)
        J = np.array([[dl.real, dg.real], [dl.imag, dg.imag]])
        try:
            step = np.linalg.solve(J, -f)
        except np.linalg.LinAlgError:
            return None
        shrink = max(1.0, float(np.max(np.abs(step) / (0.05 * span))))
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
        return [h.real, h.imag]

    sol = root(f, [lam0, gam0], method="hybr", options={"xtol": tol, "maxfev": 200})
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


@dataclass(frozen=True, eq=False)
class ImpedanceGrid:
    """Z̄ of a :class:`LoadedFilm` on a (Λ, γ) grid, computed once and reused for every support."""

    film: LoadedFilm
    compressibility: np.ndarray
    gamma: np.ndarray
    impedance: np.ndarray

    @classmethod
    def build(cls, film: LoadedFilm, lambda_range, gamma_range=(0.02, 1.5), n_lambda: int = 61,
              n_gamma: int = 151) -> "ImpedanceGrid":
        lo, hi = _check_range("lambda_range", lambda_range)
        glo, ghi = _check_range("gamma_range", gamma_range)
        lam = np.linspace(lo, hi, int(n_lambda))
        gam = np.linspace(glo, ghi, int(n_gamma))
        Z = film.impedance(lam[:, None], gam[None, :])
        return cls(film, lam, gam, Z)


def _root_cells(h, lam, gam):
    """Cells of the grid where the zero line of Im h crosses with Re h changing sign along it.

    Marching squares: the crossings of Im h = 0 with the cell edges, with the
    linearly interpolated Re h there; a cell holds a root when two of its
    crossings have opposite Re signs.  Returns (cell, guess) pairs.
    """
    im, re = h.imag, h.real
    cells: dict = {}
    for axis in (0, 1):
        for i, j in np.argwhere(_zero_crossings(im, axis)):
            i2, j2 = (i + 1, j) if axis == 0 else (i, j + 1)
            t = im[i, j] / (im[i, j] - im[i2, j2])
            r = re[i, j] + t * (re[i2, j2] - re[i, j])
            li = lam[i] + (t * (lam[i + 1] - lam[i]) if axis == 0 else 0.0)
            gj = gam[j] + (t * (gam[j + 1] - gam[j]) if axis == 1 else 0.0)
            neighbours = ((i, j), (i - 1, j)) if axis == 1 else ((i, j), (i, j - 1))
            for ci, cj in neighbours:
                if 0 <= ci < len(lam) - 1 and 0 <= cj < len(gam) - 1:
                    cells.setdefault((ci, cj), []).append((li, gj, r))
    out = []
    for cell, pts in sorted(cells.items()):
        rs = [p[2] for p in pts]
        if not (min(rs) < 0.0 < max(rs)):
            continue
        pa, pb = min(pts, key=lambda p: p[2]), max(pts, key=lambda p: p[2])
        w = pa[2] / (pa[2] - pb[2])
        out.append((cell, (pa[0] + w * (pb[0] - pa[0]), pa[1] + w * (pb[1] - pa[1]))))
    return out


class ThresholdSearchError(ValueError):
    """Newton could not converge from a located root: says where, and carries the roots found elsewhere."""

    def __init__(self, message, compressibility, gamma, found=()):
        super().__init__(message)
        self.compressibility = compressibility
        self.gamma = gamma
        self.found = list(found)


def _resolve_cell(film, rotor, k, lam_cell, gam_cell, guess, lam_range, gam_range, depth: int = 2):
    """Polish the root marked in one grid cell; if Newton fails, look again on a finer grid of the cell.

    A cell can be marked without holding a root when the zero lines of Re h
    and Im h run nearly parallel through it (a mode with almost no damping
    either way, e.g. an undamped soft support): on the finer grid the mark
    then disappears and the cell is dropped.  A mark that survives two
    refinements and still defeats Newton is reported as a failure.
    """
    res = _polish(film, rotor, k, guess[0], guess[1], lam_range, gam_range)
    if res is None and depth == 0:
        res = _polish_hybrid(film, rotor, k, guess[0], guess[1])
    if res is not None:
        return [res]
    if depth == 0:
        raise ThresholdSearchError(
            f"threshold solver: Newton did not converge from the {WHIRL_SENSES[k]}-whirl root located in the "
            f"cell Λ in [{lam_cell[0]:.6g}, {lam_cell[1]:.6g}], γ in [{gam_cell[0]:.6g}, {gam_cell[1]:.6g}] "
            f"even on a refined grid", 0.5 * (lam_cell[0] + lam_cell[1]), 0.5 * (gam_cell[0] + gam_cell[1]))
    lam = np.linspace(*lam_cell, 7)
    gam = np.linspace(*gam_cell, 7)
    L, G = np.meshgrid(lam, gam, indexing="ij")
    h = mode_functions(film.impedance(L, G), L, G, rotor)[..., k]
    out = []
    for (ci, cj), g in _root_cells(h, lam, gam):
        out += _resolve_cell(film, rotor, k, (lam[ci], lam[ci + 1]), (gam[cj], gam[cj + 1]), g,
                             lam_range, gam_range, depth - 1)
    return out


def thresholds(film: LoadedFilm, rotor: SupportedRotor, lambda_range, gamma_range=(0.02, 1.5),
               n_lambda: int = 61, n_gamma: int = 151, grid: ImpedanceGrid | None = None) -> list[Threshold]:
    """Every threshold of translatory whirl with Λ in ``lambda_range`` (section 3.3, done robustly).

    For each whirl sense k, marching squares (:func:`_root_cells`) locate the
    cells of the (Λ, γ) grid where the zero line of Im h_k is crossed by
    Re h_k = 0 (:func:`mode_functions`); each is polished by 2-D Newton,
    classified (onset or cessation from det J, see the module docstring; mode
    from the null vector) and de-duplicated.  Pass ``grid`` to reuse the film
    impedance of an :class:`ImpedanceGrid` (it must cover the ranges).

    Returns
    -------
    list of Threshold, sorted by Λ.

    Raises
    ------
    ValueError
        For an empty range.
    ThresholdSearchError
        (a ValueError) when Newton does not converge from a located root even
        on a refined grid: the message names the cell, and ``.found`` holds
        the thresholds that were resolved.
    """
    lo, hi = _check_range("lambda_range", lambda_range)
    glo, ghi = _check_range("gamma_range", gamma_range)
    if grid is None or grid.film is not film:
        grid = ImpedanceGrid.build(film, (lo, hi), (glo, ghi), n_lambda, n_gamma)
    lam, gam = grid.compressibility, grid.gamma
    sel_l = (lam >= lo - 1e-12) & (lam <= hi + 1e-12)
    sel_g = (gam >= glo - 1e-12) & (gam <= ghi + 1e-12)
    lam, gam = lam[sel_l], gam[sel_g]
    Z = grid.impedance[np.ix_(sel_l, sel_g)]
    L, G = np.meshgrid(lam, gam, indexing="ij")
    h = mode_functions(Z, L, G, rotor)
    found = []
    failure = None
    for k in range(2):
        for (ci, cj), guess in _root_cells(h[..., k], lam, gam):
            try:
                resolved = _resolve_cell(film, rotor, k, (lam[ci], lam[ci + 1]), (gam[cj], gam[cj + 1]), guess,
                                         (lo, hi), (glo, ghi))
            except ThresholdSearchError as exc:
                failure = failure or exc
                continue
            for res in resolved:
                lr, gr, J = res
                if not (lo - 1e-9 <= lr <= hi + 1e-9 and glo - 1e-9 <= gr <= ghi + 1e-9):
                    continue
                if any(abs(lr - f[0]) < 1e-7 * max(1, lr) and abs(gr - f[1]) < 1e-7 and k == f[3]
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
    if failure is not None:
        failure.found = out
        raise failure
    return out


def is_stable(film: LoadedFilm, rotor: SupportedRotor, compressibility: float, found=None,
              lambda_floor: float = 0.05, **kw) -> bool:
    """Whether the speed line is stable at Λ: stable below the first onset, toggled by each threshold.

    At Λ → 0 a hybrid bearing's film has positive effective damping and is
    stable; this counts onsets minus cessations of every root below Λ.
    """
    lam = _check("compressibility Λ", compressibility, low_open=True)
    if found is None:
        found = thresholds(film, rotor, (min(lambda_floor, lam / 2), lam), **kw)
    unstable_roots = 0
    for t in found:
        if t.compressibility < lam:
            unstable_roots += 1 if t.kind == "onset" else -1
    return unstable_roots <= 0
