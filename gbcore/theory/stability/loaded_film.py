"""The gas film along a speed line: ε₀ follows the load at each Λ (or is held fixed).

Examples
--------
>>> from gbcore.theory.film import FilmParameters
>>> from gbcore.theory.stability import LoadedFilm
>>> film = LoadedFilm(FilmParameters(5.0, 1.0, 1.0, line_feed_factor=1.5),
...                   load=0.2)
>>> # ε0 follows the load W̄ = 0.2
>>> [round(float(e), 4) for e in film.eccentricity([0.5, 1.0, 2.0])]
[0.1231, 0.1219, 0.118]
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from .. import film as _film
from ..checks import check_array
from ..checks import check_number as _check


@dataclass(frozen=True, eq=False)
class LoadedFilm:
    """The gas film along a speed line: ε₀ follows from the load at each Λ, or is held fixed.

    With a load, ε₀(Λ) solves W̄ = ε₀/(1+η) √((A/η)² + B²) (η = √(1 − ε₀²),
    A, B the steady integrals of eqs 2.3.27-2.3.28) at every Λ asked for, and
    :meth:`impedance` takes ε₀ and Z̄ (eqs 2.3.29-2.3.36) from one pass of the
    compiled kernel (:mod:`gbcore.theory.film_kernel`): one G₀ march per Λ
    serves both, so nothing is cached between calls.

    Parameters
    ----------
    params : gbcore.theory.film.FilmParameters
    load : float, optional
        W̄ = W/(:math:`p_a` LD): ε₀(Λ) as :func:`gbcore.theory.film.eccentricity_for_load` gives it.
    eps0 : float, optional
        A fixed ε₀ instead (the printout of Fig. 3.3.1 feeds ε₀ in).

    Notes
    -----
    ``engine="numpy"`` on :meth:`eccentricity` and :meth:`impedance` runs the
    numpy reference (:func:`gbcore.theory.film.eccentricity_for_load` and
    :func:`gbcore.theory.film.film_impedance` with ``engine="numpy"``); the
    numbers are the same.

    Examples
    --------
    A hybrid bearing carrying W̄ = 0.2, and the same film held at ε₀ = 0.3:

    >>> import numpy as np
    >>> from gbcore.theory.film import FilmParameters
    >>> from gbcore.theory.stability import LoadedFilm
    >>> film = LoadedFilm(FilmParameters(5.0, 1.0, 1.0, line_feed_factor=1.5), load=0.2)
    >>> round(float(film.eccentricity(1.0)), 4)
    0.1219
    >>> np.round(film.impedance(1.0, 0.5), 4)
    array([[ 1.6882+0.1045j,  0.1037-0.0322j],
           [-0.1046+0.032j ,  1.6511+0.1038j]])
    >>> fixed = LoadedFilm(film.params, eps0=0.3)
    >>> fixed.eccentricity([0.5, 1.0]), round(float(fixed.impedance(1.0, 0.5)[0, 0].real), 4)
    (array([0.3, 0.3]), 2.0075)
    """

    params: _film.FilmParameters
    load: float | None = None
    eps0: float | None = None

    def __post_init__(self):
        if (self.load is None) == (self.eps0 is None):
            raise ValueError("LoadedFilm needs exactly one of load (W̄ > 0) or eps0 (ε₀ in [0, 1))")
        if self.load is not None:
            _check("load W̄", self.load, low_open=True)
        else:
            e = _check("eps0 ε₀", self.eps0)
            if e >= 1.0:
                raise ValueError(f"eps0 ε₀ must be in [0, 1); got {self.eps0!r}")

    def _solve(self, lam: np.ndarray, gam, impedance: bool, strict: bool = True):
        """One kernel pass at the broadcast points: (shape, ε₀ for the load, Z̄ or an empty array, flags).

        ``flags`` marks the points the film cannot represent (the load cannot
        be carried, or the march is ill-conditioned); with ``strict`` they raise
        instead.
        """

        def invalid():
            check_array("compressibility Λ", lam, high=_film.MAX_COMPRESSIBILITY)
            if impedance:
                check_array("gamma γ (frequency ratio)", gam, high=_film.MAX_GAMMA)

        _film.check_film_window(lam, gam if impedance else None)
        k = _film._kernel()
        w = np.asarray(float(self.load))
        shape, (_, z, steady, status, _g0, _g1, _bad, worst, eps_max, ill) = k._run(
            k.film_constants(self.params), lam, gam if impedance else w, w, True, impedance, invalid, strict)
        if strict and worst:
            flat = np.broadcast_to(lam, shape).reshape(-1)
            raise _film._load_failure(self.params, flat, np.full(flat.size, float(self.load)), status,
                                      first=False)
        if strict and impedance and eps_max >= 1.0:
            check_array("eps0 ε_0 (eccentricity ratio)", steady[2].reshape(shape), low=0.0, high=1.0, high_open=True)
        flags = ill | (status != 0) | ~(steady[2] < 1.0)
        return shape, steady[2], z, flags

    def eccentricity(self, compressibility, *, engine: str = "kernel") -> np.ndarray:
        """ε₀ at each Λ (array in, array out)."""
        lam = np.asarray(compressibility, dtype=float)
        if self.eps0 is not None:
            return np.full(lam.shape, float(self.eps0))
        if not _film._use_kernel(engine):
            xs, inverse = np.unique(lam.ravel(), return_inverse=True)
            eps = np.atleast_1d(_film.eccentricity_for_load(self.params, xs, self.load,
                                                            engine="numpy").eccentricity)
            return eps[inverse].reshape(lam.shape)
        shape, eps, _, _ = self._solve(lam, None, impedance=False)
        return eps.reshape(shape)

    def impedance(self, compressibility, gamma, *, engine: str = "kernel") -> np.ndarray:
        """Z̄ = K̄ + jγC̄ (..., 2, 2) at broadcast (Λ, γ); Python's 1j is the time unit j."""
        if self.eps0 is not None or not _film._use_kernel(engine):
            lam, gam = np.broadcast_arrays(np.asarray(compressibility, float), np.asarray(gamma, float))
            eps = self.eccentricity(lam, engine=engine)
            return _film.film_impedance(self.params, lam, eps, gam, engine=engine)
        shape, _, z, _ = self._solve(np.asarray(compressibility, float), np.asarray(gamma, float), impedance=True)
        return z.reshape(shape + (2, 2))

    def impedance_at(self, compressibility, gamma) -> np.ndarray:
        """Z̄ at one (Λ, γ), shape (2, 2), or at a few points (1-D arrays, shape (n, 2, 2)): :meth:`impedance`
        without the array handling around the compiled kernel.

        The boundary tracer's corrector and the threshold polish call it thousands of times (one point, or
        the five of a finite-difference Jacobian).  The numbers are :meth:`impedance`'s, bit for bit.  Any
        point the kernel flags (bad input, a load it cannot carry, an ill-conditioned march) is handed to
        :meth:`impedance`, which raises its usual error.
        """
        if isinstance(compressibility, np.ndarray) and compressibility.ndim:
            lam = np.ascontiguousarray(compressibility, dtype=float)
            gam = np.ascontiguousarray(gamma, dtype=float)
            if lam.ndim != 1 or lam.shape != gam.shape or not lam.size:
                return self.impedance(compressibility, gamma)
            one, lo_l, hi_l, lo_g, hi_g = False, lam.min(), lam.max(), gam.min(), gam.max()
        else:
            one, lo_l, lo_g = True, float(compressibility), float(gamma)
            hi_l, hi_g = lo_l, lo_g
            lam, gam = np.array([lo_l]), np.array([lo_g])
        if self.eps0 is not None or not (0.0 <= lo_l and hi_l <= _film.MAX_COMPRESSIBILITY
                                         and 0.0 <= lo_g and hi_g <= _film.MAX_GAMMA):
            return self.impedance(compressibility, gamma)
        k = _film._kernel()
        c = k.film_constants(self.params)
        out = k._film_points(lam, gam, np.array([float(self.load)]), lam.size, True, True, one, c.profiles, c.packed)
        if out[6] or out[7] or out[9].any() or not out[8] < 1.0:
            return self.impedance(compressibility, gamma)
        return out[1][0] if one else out[1]

    def impedance_where_defined(self, compressibility, gamma):
        """Z̄ at broadcast (Λ, γ), NaN where the film cannot represent the state, and the mask of those points.

        A point is undefined when the film cannot carry the load there (ε₀ would
        reach 1, as for a self-acting bearing at low speed) or when the thesis'
        shooting scheme is ill-conditioned (very large Λ or γΛ).  The threshold
        search uses this on its grids, so that it can say where it could not look.
        """
        lam, gam = np.broadcast_arrays(np.asarray(compressibility, float), np.asarray(gamma, float))
        if self.eps0 is not None:
            _film.check_film_window(lam, gam)
            k = _film._kernel()
            shape, (_, z, _steady, _status, _g0, _g1, _bad, _worst, _eps, flags) = k._run(
                k.film_constants(self.params), lam, gam, np.asarray(float(self.eps0)), False, True,
                lambda: (check_array("compressibility Λ", lam, high=_film.MAX_COMPRESSIBILITY), check_array("gamma γ (frequency ratio)", gam, high=_film.MAX_GAMMA)),
                False)
        else:
            shape, _, z, flags = self._solve(lam, gam, impedance=True, strict=False)
        z = z.reshape(shape + (2, 2)).copy()
        bad = flags.reshape(shape)
        z[bad] = np.nan
        return z, bad


def impedance_at(film, compressibility, gamma) -> np.ndarray:
    """``film.impedance_at`` where the film has that quick path (:meth:`LoadedFilm.impedance_at`), else
    ``film.impedance``: Z̄ at one (Λ, γ) or at a few points, for the solvers that call it point by point.

    Examples
    --------
    >>> import numpy as np
    >>> from gbcore.theory.film import FilmParameters
    >>> from gbcore.theory.stability import LoadedFilm
    >>> from gbcore.theory.stability.loaded_film import impedance_at
    >>> film = LoadedFilm(FilmParameters(5.0, 1.0, 1.0, line_feed_factor=1.5), load=0.2)
    >>> complex(np.round(impedance_at(film, 1.0, 0.5)[0, 0], 4))
    (1.6882+0.1045j)
    >>> impedance_at(film, np.array([1.0, 2.0]), np.array([0.5, 0.5])).shape
    (2, 2, 2)
    >>> bool(np.array_equal(impedance_at(film, 1.0, 0.5), film.impedance(1.0, 0.5)))
    True
    """
    at = getattr(film, "impedance_at", None)
    return at(compressibility, gamma) if at is not None else film.impedance(compressibility, gamma)
