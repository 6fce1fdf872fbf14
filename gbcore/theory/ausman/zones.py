"""Whirl zones of Appendix II: roots tracked along H, onsets and cessations, stability maps over the support.

Examples
--------
>>> from gbcore.theory.ausman.system import WhirlSystem
>>> from gbcore.theory.ausman.zones import whirl_zones
>>> s = WhirlSystem("translatory", load_parameter=0.2, inertia_parameter=0.1)
>>> [round(z.onset, 3) for z in whirl_zones(s, h_range=(0.2, 16.0), n=40,
...                                         energy=False)]
[1.755, 10.094]
"""
from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np

from ..cache import disk_cached
from ..checks import check_integer, check_range
from .film import _h_array
from .roots import roots
from .system import WhirlSystem, polynomial_matrix

#: H range scanned for Fig. 4 and the maps (the locus is formal below it: ε₀ → 1 as H → 0)
DEFAULT_H_RANGE = (0.2, 16.0)

# --------------------------------------------------------------------------- root tracking and zones

def track_roots(system: WhirlSystem, h_grid) -> np.ndarray:
    """Roots along an increasing H grid, reordered so that column j follows one branch.

    Successive root sets are matched by minimum total distance in the complex plane (Hungarian
    assignment, :func:`scipy.optimize.linear_sum_assignment`), so that a zone belongs to a root
    branch and not to max Re σ.  Returns a complex array of shape (``len(h_grid)``, degree).

    Examples
    --------
    Column 4 of the rigidly supported bearing is the branch that turns unstable as H rises:

    >>> import numpy as np
    >>> from gbcore.theory.ausman import WhirlSystem, track_roots
    >>> s = WhirlSystem("translatory", load_parameter=0.2, inertia_parameter=0.1)
    >>> r = track_roots(s, np.geomspace(0.2, 16.0, 40))
    >>> r.shape, bool(r[0, 4].real < 0.0 < r[-1, 4].real)
    ((40, 6), True)
    """
    h = _h_array("h_grid", h_grid)
    if h.ndim != 1 or h.size < 2 or np.any(np.diff(h) <= 0):
        raise ValueError("h_grid must be a strictly increasing 1-D array of at least 2 values of H")
    from scipy.optimize import linear_sum_assignment  # imported where used: the command line starts without scipy

    r = roots(system, h)
    out = np.empty_like(r)
    out[0] = r[0]
    for i in range(1, len(h)):
        cost = np.abs(out[i - 1][:, None] - r[i][None, :])
        _, col = linear_sum_assignment(cost)
        out[i] = r[i][col]
    return out


@dataclass(frozen=True)
class WhirlZone:
    """One unstable zone of one root branch; dimensionless.

    Attributes
    ----------
    onset, cessation : float or None
        H where Re σ of the branch crosses zero upwards / downwards.  ``onset`` is None when the
        branch is already unstable at the start of the range scanned, ``cessation`` None when it
        is still unstable at its end.
    whirl_onset, whirl_cessation : float or None
        Whirl ratio Im σ (orbital speed / rotor speed) at the crossings.
    sleeve_share_onset, sleeve_share_cessation : float or None
        Share of the kinetic energy carried by the bearing sleeve in the critical mode at the
        crossings (small: a rotor mode; near 1: a bearing mode).  None for a rigid support.
    branch : int
        Column of :func:`track_roots` the zone lives on.
    peak_growth : float
        Largest Re σ of the branch inside the zone on the scan grid.

    Examples
    --------
    >>> from gbcore.theory.ausman import WhirlSystem, whirl_zones
    >>> s = WhirlSystem("translatory", 0.2, 0.1, mass_ratio=1.0, stiffness=1.0, damping=0.5)
    >>> z = whirl_zones(s, n=40)[0]
    >>> round(z.onset, 3), round(z.cessation, 3), round(z.whirl_onset, 3), z.branch
    (1.705, 6.245, 0.499, 8)
    >>> round(z.as_dict()["sleeve_share_onset"], 4)
    0.005
    """

    onset: float | None
    cessation: float | None
    whirl_onset: float | None
    whirl_cessation: float | None
    sleeve_share_onset: float | None
    sleeve_share_cessation: float | None
    branch: int
    peak_growth: float

    def as_dict(self) -> dict:
        return {"onset": self.onset, "cessation": self.cessation, "whirl_onset": self.whirl_onset,
                "whirl_cessation": self.whirl_cessation,
                "sleeve_share_onset": self.sleeve_share_onset,
                "sleeve_share_cessation": self.sleeve_share_cessation,
                "branch": self.branch, "peak_growth": self.peak_growth}


def _nearest_root(system, H, target):
    r = roots(system, float(H))
    return r[np.argmin(np.abs(r - target))]


def _bisect_crossing(system, h_a, h_b, r_a, r_b, xtol=1e-10):
    """H in (``h_a``, ``h_b``) where the branch through ``r_a``, ``r_b`` has Re σ = 0; returns (H, σ)."""
    from scipy.optimize import brentq

    la, lb = math.log(h_a), math.log(h_b)

    def branch_root(lh):
        t = (lh - la) / (lb - la)
        return _nearest_root(system, math.exp(lh), (1 - t) * r_a + t * r_b)

    try:
        lh = brentq(lambda x: branch_root(x).real, la, lb, xtol=xtol, rtol=4 * np.finfo(float).eps)
    except ValueError as exc:
        raise ValueError(f"crossing of Re σ = 0 between H = {h_a:.6g} and {h_b:.6g} could not be "
                         f"bracketed on its branch (root tracking lost the branch): {exc}") from exc
    return math.exp(lh), complex(branch_root(lh))


def sleeve_energy_share(system: WhirlSystem, compressibility: float, sigma: complex) -> float:
    """Share of the kinetic energy carried by the bearing sleeve in the mode of root σ.

    The null vector (A₁, B₁, C₁, D₁) of :func:`polynomial_matrix` gives the sleeve motion
    (C₁, D₁) and the rotor's absolute motion (C₁ + :math:`ε_{x1}`, D₁ + :math:`ε_{y1}`) with ε from (23)-(24); with
    masses m' and 1 (translatory) or inertias I' and 1 (conical):
    share = :math:`m' |C, D|^2 / (m' |C, D|^2 + |C + ε_x, D + ε_y|^2)`.  None for a rigid support.  Dimensionless.

    Examples
    --------
    At the onset of the first zone (σ = i × whirl ratio) the rotor moves and the sleeve hardly does:

    >>> from gbcore.theory.ausman import WhirlSystem, sleeve_energy_share, whirl_zones
    >>> s = WhirlSystem("conical", 0.2, 0.0858, mass_ratio=0.1, stiffness=0.0225, damping=0.0027)
    >>> z = whirl_zones(s, n=40, energy=False)[0]
    >>> round(sleeve_energy_share(s, z.onset, 1j * z.whirl_onset), 4)
    0.0071
    """
    if system.rigid:
        return None
    Mx = polynomial_matrix(system, compressibility, sigma)
    _, _, vh = np.linalg.svd(Mx)
    v = vh[-1].conj()
    A1, B1, C1, D1 = v
    H = float(compressibility)
    ex = -(1 + 2 * H * sigma) * A1 - H * B1
    ey = -(1 + 2 * H * sigma) * B1 + H * A1
    sleeve = system.mass_ratio * (abs(C1) ** 2 + abs(D1) ** 2)
    rotor = abs(C1 + ex) ** 2 + abs(D1 + ey) ** 2
    return float(sleeve / (sleeve + rotor))


def whirl_zones(system: WhirlSystem, h_range=DEFAULT_H_RANGE, n: int = 240,
                energy: bool = True) -> list[WhirlZone]:
    """Unstable zones of every root branch over a range of H (onset, cessation, whirl ratios).

    The roots are tracked on ``n`` log-spaced values of H (:func:`track_roots`); each change of
    sign of Re σ on a branch is located by Brent's method on that branch.  Conjugate branches
    (Im σ < 0) are mirror images and are dropped.  Zones are sorted by onset.

    Parameters
    ----------
    system : WhirlSystem
    h_range : (float, float)
        0 < LO < HI.  Do not scan down towards H = 0: ε₀ → 1 there.
    n : int
        Number of grid values of H (≥ 20).  The lower-zone cessation is nearly tangential;
        the crossing itself is bisected, so ``n`` only has to resolve the sign pattern.
    energy : bool
        Compute the sleeve's kinetic-energy share at each crossing.

    Returns
    -------
    list of WhirlZone

    Examples
    --------
    A flexibly supported bearing with a rotor-mode zone that closes again at higher speed:

    >>> from gbcore.theory.ausman import WhirlSystem, whirl_zones
    >>> s = WhirlSystem("translatory", 0.2, 0.1, mass_ratio=1.0, stiffness=1.0, damping=0.5)
    >>> [(round(z.onset, 3), round(z.cessation, 3)) for z in whirl_zones(s, (0.2, 16.0), n=40)]
    [(1.705, 6.245)]
    """
    lo, hi = check_range("h_range", h_range)
    n = check_integer("n", n, low=20)
    h = np.geomspace(lo, hi, n)
    tr = track_roots(system, h)
    zones = []
    for j in range(tr.shape[1]):
        re = tr[:, j].real
        unstable = re > 0
        if not unstable.any():
            continue
        # crossings between grid points i and i+1
        idx = np.nonzero(unstable[1:] != unstable[:-1])[0]
        events = []
        for i in idx:
            Hc, sc = _bisect_crossing(system, h[i], h[i + 1], tr[i, j], tr[i + 1, j])
            events.append(("onset" if unstable[i + 1] else "cessation", Hc, sc, i))
        start = None if not unstable[0] else (None, None, 0)
        cur = start
        for kind, Hc, sc, i in events:
            if kind == "onset":
                cur = (Hc, sc, i + 1)
            else:
                zones.append((j, cur, (Hc, sc, i)))
                cur = None
        if cur is not None:
            zones.append((j, cur, None))
    out = []
    for j, on, off in zones:
        i0 = on[2]
        i1 = off[2] if off is not None else len(h) - 1
        seg = tr[i0:i1 + 1, j]
        mid = seg[np.argmax(seg.real)] if seg.size else (on[1] if on[1] is not None else off[1])
        if mid.imag < -1e-12:
            continue        # the conjugate of a branch already listed
        son, soff = on[1], (off[1] if off else None)
        out.append(WhirlZone(
            onset=on[0], cessation=off[0] if off else None,
            whirl_onset=None if son is None else abs(son.imag),
            whirl_cessation=None if soff is None else abs(soff.imag),
            sleeve_share_onset=(sleeve_energy_share(system, on[0], son)
                                if energy and son is not None else None),
            sleeve_share_cessation=(sleeve_energy_share(system, off[0], soff)
                                    if energy and soff is not None else None),
            branch=int(j), peak_growth=float(seg.real.max()) if seg.size else 0.0))
    out.sort(key=lambda z: -np.inf if z.onset is None else z.onset)
    return out


def rigid_onset(system: WhirlSystem, h_range=DEFAULT_H_RANGE, n: int = 160) -> float | None:
    """Lowest whirl onset H of the rigidly supported bearing (support fields ignored).

    Returns None if the bearing is stable over the whole range.

    Examples
    --------
    The support of ``s`` is ignored: this is the onset of the same bearing held rigidly.

    >>> from gbcore.theory.ausman import WhirlSystem, rigid_onset
    >>> s = WhirlSystem("translatory", 0.2, 0.1, mass_ratio=1.0, stiffness=1.0, damping=0.5)
    >>> round(rigid_onset(s, n=40), 3)
    1.755
    """
    rig = system.with_(stiffness=None)
    zs = [z for z in whirl_zones(rig, h_range, n, energy=False) if z.onset is not None]
    return min((z.onset for z in zs), default=None)


# --------------------------------------------------------------------------- maps (Figs 4, 6, 7, 8, 9, 10)

@dataclass(frozen=True)
class StabilityMap:
    """Whirl zones over a grid of support stiffness and damping ratios; dimensionless.

    Attributes
    ----------
    base : WhirlSystem
        The system whose ``stiffness`` and ``damping`` were replaced.
    stiffness, damping : ndarray
        The grid axes (k', c' for translatory; τ', ν' for conical whirl).
    h_range : (float, float)
    zones : tuple of tuple of list[WhirlZone]
        ``zones[i][j]`` for ``damping[i]``, ``stiffness[j]``.

    Examples
    --------
    Two support stiffnesses at one damping; :meth:`boundaries` gives the onset and cessation of the
    lower (rotor-mode) and upper (bearing-mode) zones over stiffness, NaN where there is none:

    >>> import numpy as np
    >>> from gbcore.theory.ausman import WhirlSystem, stability_map
    >>> base = WhirlSystem("conical", 0.2, 0.0858, mass_ratio=0.1, stiffness=0.0225, damping=0.0027)
    >>> m = stability_map.uncached(base, [0.0225, 1.0], [0.0027], n=40)
    >>> m.stable_everywhere
    array([[False, False]])
    >>> np.round(m.boundaries(0), 3)
    array([[ 0.532,  0.598],
           [ 5.945,    nan],
           [ 3.813,    nan],
           [10.376,    nan]])
    """

    base: WhirlSystem
    stiffness: np.ndarray
    damping: np.ndarray
    h_range: tuple
    zones: tuple = field(repr=False)

    @property
    def stable_everywhere(self) -> np.ndarray:
        """Boolean array (damping × stiffness): no unstable zone anywhere in ``h_range``."""
        return np.array([[len(z) == 0 for z in row] for row in self.zones])

    def boundaries(self, i: int):
        """Onset and cessation H of every zone at ``damping[i]`` as arrays over stiffness.

        Returns ``(lower_onset, lower_cessation, upper_onset, upper_cessation)`` of the rotor-mode
        and bearing-mode zones of :func:`classify_zones`; NaN where a zone does not exist or its
        end lies outside the range.
        """
        out = np.full((4, len(self.stiffness)), np.nan)
        for j, zs in enumerate(self.zones[i]):
            lower, upper = classify_zones(zs)
            for k, z in ((0, lower), (2, upper)):
                if z is not None:
                    out[k, j] = np.nan if z.onset is None else z.onset
                    out[k + 1, j] = np.nan if z.cessation is None else z.cessation
        return tuple(out)


def classify_zones(zones: list[WhirlZone]):
    """Split a list of zones into (lower, upper) as in the paper's Fig. 4, by the critical mode.

    *lower* is the earliest zone whose critical mode is a rotor mode (sleeve energy share at
    onset below one half), *upper* the earliest whose mode is a bearing mode (share of one half
    or more); either may be None.  Without sleeve shares (``energy=False`` or a
    rigid support) the zones are taken in order of onset.

    Examples
    --------
    >>> from gbcore.theory.ausman import WhirlSystem, classify_zones, whirl_zones
    >>> s = WhirlSystem("conical", 0.2, 0.0858, mass_ratio=0.1, stiffness=0.0225, damping=0.0027)
    >>> lower, upper = classify_zones(whirl_zones(s, n=40))
    >>> round(lower.onset, 3), round(lower.sleeve_share_onset, 3)
    (0.532, 0.007)
    >>> round(upper.onset, 3), round(upper.sleeve_share_onset, 3)
    (3.813, 0.992)
    """
    if not zones:
        return None, None
    if all(z.sleeve_share_onset is None for z in zones):
        return zones[0], (zones[1] if len(zones) > 1 else None)
    rotor = [z for z in zones if z.sleeve_share_onset is not None and z.sleeve_share_onset < 0.5]
    bearing = [z for z in zones if z.sleeve_share_onset is not None and z.sleeve_share_onset >= 0.5]
    return (rotor[0] if rotor else None), (bearing[0] if bearing else None)


@disk_cached("ausman-stability-map")
def stability_map(base: WhirlSystem, stiffness_values, damping_values, h_range=DEFAULT_H_RANGE,
                  n: int = 160, energy: bool = True) -> StabilityMap:
    """Whirl zones of ``base`` for every (stiffness, damping) pair (Figs 4, 6, 7-10; cached on disk).

    Parameters
    ----------
    base : WhirlSystem
        Flexible-support system (its stiffness and damping are replaced).
    stiffness_values, damping_values : array_like
        k', c' (translatory) or τ', ν' (conical); each ≥ 0.
    h_range : (float, float)
    n : int
        H grid per system (see :func:`whirl_zones`).
    energy : bool
        Compute sleeve energy shares (needed to tell the upper zone apart).

    Examples
    --------
    ``stability_map.uncached`` computes without reading or writing the disk cache.  The soft
    support gives a rotor-mode and a bearing-mode zone; the stiff one behaves nearly as the rigid
    support, whose onset is at H = 0.6:

    >>> from gbcore.theory.ausman import WhirlSystem, stability_map
    >>> base = WhirlSystem("conical", 0.2, 0.0858, mass_ratio=0.1, stiffness=0.0225, damping=0.0027)
    >>> m = stability_map.uncached(base, [0.0225, 1.0], [0.0027], n=40)
    >>> [round(z.onset, 3) for z in m.zones[0][0]], [round(z.onset, 3) for z in m.zones[0][1]]
    ([0.532, 3.813], [0.598, 8.896])
    """
    k = np.atleast_1d(np.asarray(stiffness_values, dtype=float))
    c = np.atleast_1d(np.asarray(damping_values, dtype=float))
    if k.size == 0 or c.size == 0:
        raise ValueError("stiffness_values and damping_values must not be empty")
    if np.any(k < 0) or np.any(c < 0) or not (np.all(np.isfinite(k)) and np.all(np.isfinite(c))):
        raise ValueError("stiffness and damping values must be finite and >= 0")
    if base.rigid:
        raise ValueError("stability_map needs a flexible-support base system (stiffness not None)")
    rng = check_range("h_range", h_range)
    zones = tuple(tuple(whirl_zones(base.with_(stiffness=float(kj), damping=float(ci)), rng, n,
                                    energy=energy) for kj in k) for ci in c)
    return StabilityMap(base, k, c, rng, zones)
