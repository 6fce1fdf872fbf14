"""Where a search along a speed line rests on a film the theory trusts, and a load the film cannot carry.

Two questions about the film along a speed line, asked of everything a
search looks at rather than only of the thresholds it finds:

* :func:`validity_along` — is ε₀ within :data:`gbcore.theory.film.VALID_ECCENTRICITY`
  (where the linearized film is known to hold) at every Λ searched, and if
  not, for which Λ (a search that finds no threshold in a window where the
  linearization does not hold has not shown that the bearing is stable);
* :func:`check_load_carried` — can the film carry the load at all: a load that
  puts ε₀ beyond :data:`MAX_CARRIED_ECCENTRICITY` everywhere asked about is
  refused, naming the load and the film's capacity, never answered "stable".

Examples
--------
>>> from gbcore.theory.film import FilmParameters
>>> from gbcore.theory.stability import LoadedFilm
>>> from gbcore.theory.stability.validity import validity_along
>>> film = LoadedFilm(FilmParameters(5.0, 1.0, 1.0, line_feed_factor=1.5),
...                   load=0.2)
>>> v = validity_along(film, [0.2, 1.0, 8.0])
>>> v.valid, round(v.max_eccentricity, 3)
(True, 0.123)
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from .. import film as _film

#: the largest ε₀ at which a load counts as carried: beyond it the journal runs within 1 % of the clearance
#: of the bush, and the linearized film's load grows without bound as ε₀ → 1 (a load of 68,000 :math:`p_a LD` has an
#: "equilibrium" at ε₀ = 1 − 10⁻⁹), which is no bearing
MAX_CARRIED_ECCENTRICITY = 0.99


@dataclass(frozen=True)
class SearchValidity:
    """How far a search along a speed line rests on a film the linearized theory trusts.

    Attributes
    ----------
    valid : bool
        True when ε₀ ≤ :data:`~gbcore.theory.film.VALID_ECCENTRICITY` at every Λ looked at.
    max_eccentricity : float or None
        The largest ε₀ met (None: no Λ where the film is defined).
    beyond : tuple of (:math:`Λ_{lo}`, :math:`Λ_{hi}`)
        The runs of Λ lines where ε₀ exceeds :data:`~gbcore.theory.film.VALID_ECCENTRICITY`.
    warnings : tuple of str
        One sentence per run, naming its Λ interval and its ε₀.

    Examples
    --------
    A heavy load puts ε₀ beyond the linearized film's trusted range on the whole speed line:

    >>> from gbcore.theory.film import FilmParameters
    >>> from gbcore.theory.stability import LoadedFilm
    >>> from gbcore.theory.stability.validity import validity_along
    >>> heavy = LoadedFilm(FilmParameters(5.0, 1.0, 1.0, line_feed_factor=1.5), load=30.0)
    >>> v = validity_along(heavy, [0.5, 1.0, 8.0])
    >>> v.valid, v.beyond, round(v.max_eccentricity, 3), len(v.warnings)
    (False, ((0.5, 8.0),), 0.995, 1)
    >>> v.as_dict()["beyond_validity_lambda"]
    [[0.5, 8.0]]
    """

    valid: bool
    max_eccentricity: float | None
    beyond: tuple
    warnings: tuple

    def as_dict(self) -> dict:
        return {"valid": self.valid, "max_eps0": self.max_eccentricity,
                "beyond_validity_lambda": [list(b) for b in self.beyond]}


def runs(mask) -> list[tuple[int, int]]:
    """(first, last) indices of the contiguous runs of ``mask``.

    Examples
    --------
    >>> from gbcore.theory.stability.validity import runs
    >>> runs([False, True, True, False, True])
    [(1, 2), (4, 4)]
    >>> runs([False, False])
    []
    """
    out, start = [], None
    for i, m in enumerate(mask):
        if m and start is None:
            start = i
        if not m and start is not None:
            out.append((start, i - 1))
            start = None
    if start is not None:
        out.append((start, len(mask) - 1))
    return out


def eccentricity_where_defined(film, compressibility) -> np.ndarray:
    """ε₀ of a :class:`~gbcore.theory.stability.LoadedFilm` at each Λ, NaN where the film cannot carry the load (or is undefined).

    Examples
    --------
    A self-acting bearing lifts off only above some speed:

    >>> import numpy as np
    >>> from gbcore.theory.film import FilmParameters
    >>> from gbcore.theory.stability import LoadedFilm
    >>> from gbcore.theory.stability.validity import eccentricity_where_defined
    >>> self_acting = LoadedFilm(FilmParameters(1.0, 1.0, 0.0), load=0.2)
    >>> np.round(eccentricity_where_defined(self_acting, [1e-6, 1.0, 8.0]), 4)
    array([   nan, 0.5108, 0.163 ])
    """
    lam = np.atleast_1d(np.asarray(compressibility, float))
    _, bad = film.impedance_where_defined(lam, np.ones_like(lam))
    eps = np.full(lam.shape, np.nan)
    if np.any(~bad):
        eps[~bad] = film.eccentricity(lam[~bad])
    return eps


def validity_along(film, compressibility) -> SearchValidity:
    """Whether ε₀ stays where the linearized film holds at every Λ of ``compressibility`` (sorted), and where not.

    Λ where the film is undefined are skipped here (a search reports them itself as not searched).

    Examples
    --------
    >>> from gbcore.thesis.cases import design_groups
    >>> lf = design_groups().loaded_film()
    >>> validity_along(lf, [0.2, 1.0, 8.0]).valid
    True
    >>> from gbcore.theory.stability import LoadedFilm
    >>> v = validity_along(LoadedFilm(lf.params, load=2.0), [0.2, 1.0, 8.0])
    >>> v.valid, v.beyond, round(v.max_eccentricity, 2)
    (False, ((0.2, 8.0),), 0.73)
    """
    lam = np.atleast_1d(np.asarray(compressibility, float))
    eps = eccentricity_where_defined(film, lam)
    finite = np.isfinite(eps)
    if not np.any(finite):
        return SearchValidity(True, None, (), ())
    over = finite & (eps > _film.VALID_ECCENTRICITY)
    beyond, warnings = [], []
    for a, b in runs(over):
        beyond.append((float(lam[a]), float(lam[b])))
        run = eps[a:b + 1][np.isfinite(eps[a:b + 1])]
        _, said = _film.validity(run)
        where = "the whole window searched" if a == 0 and b == lam.size - 1 else "part of the window searched"
        warnings.append(f"for Λ in [{lam[a]:.4g}, {lam[b]:.4g}] ({where}, ε0 from {run.min():.3f} to "
                        f"{run.max():.3f}): {said[0]}")
    return SearchValidity(not beyond, float(np.max(eps[finite])), tuple(beyond), tuple(warnings))


def load_capacity(params: _film.FilmParameters, compressibility: float) -> float:
    """W̄ that puts ε₀ at :data:`MAX_CARRIED_ECCENTRICITY` at Λ: the most load the film carries there.

    Examples
    --------
    >>> from gbcore.theory.film import FilmParameters
    >>> from gbcore.theory.stability.validity import load_capacity
    >>> round(load_capacity(FilmParameters(5.0, 1.0, 1.0, line_feed_factor=1.5), 1.0), 2)
    19.9
    """
    return float(_film.steady_state(params, compressibility, MAX_CARRIED_ECCENTRICITY).load)


def check_load_carried(film, compressibility, *, name: str = "load W̄", where: str = "",
                       unit: tuple[float, str] | None = None) -> None:
    """Refuse a load the film cannot carry at any Λ of ``compressibility``: ValueError naming it and the capacity.

    The load is carried at a Λ when an equilibrium exists there with ε₀ ≤ :data:`MAX_CARRIED_ECCENTRICITY`.
    Nothing is refused when it is carried at one Λ at least (a self-acting bearing lifts off only above some
    speed: the search says where it could not look), or when the film is given by ε₀ instead of a load.
    ``where`` describes the Λ asked about (default: "Λ in [lo, hi]"); ``unit`` = (what one W̄ is in it, its
    name) states the load and the capacity in physical units too.

    Examples
    --------
    >>> from gbcore.thesis.cases import design_groups
    >>> from gbcore.theory.stability import LoadedFilm
    >>> lf = design_groups().loaded_film()
    >>> check_load_carried(LoadedFilm(lf.params, load=68000.0), [0.2, 8.0])
    Traceback (most recent call last):
    ...
    ValueError: load W̄ = 68000 cannot be carried by the film at Λ in [0.2, 8] (ε0 would exceed 0.99); valid: 0 < W̄ <= the film's capacity, W̄ = 25 at Λ = 8
    """
    if film.load is None:
        return
    lam = np.atleast_1d(np.asarray(compressibility, float))
    eps = eccentricity_where_defined(film, lam)
    if np.any(np.isfinite(eps) & (eps <= MAX_CARRIED_ECCENTRICITY)):
        return
    top = float(lam.max())
    span = f"Λ = {top:g}" if lam.size == 1 else f"Λ in [{lam.min():g}, {top:g}]"
    cap = load_capacity(film.params, top)
    given = f"{film.load:g}" if unit is None else f"{film.load:g} ({film.load * unit[0]:.4g} {unit[1]})"
    most = f"{cap:.3g}" if unit is None else f"{cap:.3g} ({cap * unit[0]:.3g} {unit[1]})"
    raise ValueError(f"{name} = {given} cannot be carried by the film at {where or span} (ε0 would exceed "
                     f"{MAX_CARRIED_ECCENTRICITY:g}); valid: 0 < W̄ <= the film's capacity, W̄ = {most} at "
                     f"Λ = {top:g}")
