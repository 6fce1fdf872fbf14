"""The gas film along a speed line: ε₀ follows the load at each Λ (or is held fixed)."""
from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from .. import film as _film
from ..checks import check_number as _check

@dataclass(frozen=True, eq=False)
class LoadedFilm:
    """The gas film along a speed line: ε₀ follows from the load at each Λ, or is held fixed.

    Parameters
    ----------
    params : gbcore.theory.film.FilmParameters
    load : float, optional
        W̄ = W/(p_aLD): ε₀(Λ) from :func:`gbcore.theory.film.eccentricity_for_load`.
    eps0 : float, optional
        A fixed ε₀ instead (the printout of Fig. 3.3.1 feeds ε₀ in).
    """

    params: _film.FilmParameters
    load: float | None = None
    eps0: float | None = None
    _cache: dict = field(default_factory=dict, repr=False, compare=False)

    def __post_init__(self):
        if (self.load is None) == (self.eps0 is None):
            raise ValueError("LoadedFilm needs exactly one of load (W̄ > 0) or eps0 (ε₀ in [0, 1))")
        if self.load is not None:
            _check("load W̄", self.load, low_open=True)
        else:
            e = _check("eps0 ε₀", self.eps0)
            if e >= 1.0:
                raise ValueError(f"eps0 ε₀ must be in [0, 1); got {self.eps0!r}")

    def eccentricity(self, compressibility) -> np.ndarray:
        """ε₀ at each Λ (array in, array out)."""
        lam = np.asarray(compressibility, dtype=float)
        if self.eps0 is not None:
            return np.full(lam.shape, float(self.eps0))
        flat = lam.ravel()
        out = np.empty(flat.shape)
        missing = [i for i, x in enumerate(flat) if float(x) not in self._cache]
        if missing:
            xs = np.unique(flat[missing])
            eps = _film.eccentricity_for_load(self.params, xs, self.load).eccentricity
            for x, e in zip(xs, np.atleast_1d(eps)):
                self._cache[float(x)] = float(e)
        for i, x in enumerate(flat):
            out[i] = self._cache[float(x)]
        return out.reshape(lam.shape)

    def impedance(self, compressibility, gamma) -> np.ndarray:
        """Z̄ = K̄ + jγC̄ (..., 2, 2) at broadcast (Λ, γ); Python's 1j is the time unit j."""
        lam, gam = np.broadcast_arrays(np.asarray(compressibility, float), np.asarray(gamma, float))
        eps = self.eccentricity(lam)
        return _film.film_impedance(self.params, lam, eps, gam)
