"""The threshold from the eigenvalues of the time-domain system: an independent check, not the method.

:func:`gbcore.theory.stability.thresholds` finds thresholds as zeros of the
frequency-domain mode functions; here the same system (eqs 3.2.1-3.2.4) is
written in first-order form (:func:`gbcore.theory.stability.state_matrix`) and
its eigenvalues are followed in Λ until one crosses the imaginary axis.

Examples
--------
>>> from gbcore.theory.film import FilmParameters
>>> from gbcore.theory.stability import LoadedFilm, SupportedRotor
>>> from gbcore.verify.eigenvalues import modal_threshold
>>> film = LoadedFilm(FilmParameters(5.0, 1.0, 1.0, line_feed_factor=1.5),
...                   load=0.2)
>>> lam, gam = modal_threshold(film, SupportedRotor(524.9, 0.1, 10.0, 10.0),
...                            (0.9, 1.1), 0.45)
>>> # the determinant's threshold: 0.979, 0.448
>>> round(float(lam), 3), round(float(gam), 3)
(0.979, 0.448)
"""
from __future__ import annotations

import numpy as np

from ..theory import film as _film
from ..theory.stability import LoadedFilm, SupportedRotor, mode_shape, state_matrix

def modal_threshold(film: LoadedFilm, rotor: SupportedRotor, lambda_bracket, gamma_guess: float,
                    whirl: str = "forward", tol: float = 1e-11) -> tuple[float, float]:
    """The threshold from the eigenvalues of the linear system (an independent check, not the method).

    At each Λ the film coefficients are evaluated at the mode's own whirl
    frequency: γ ← Im s of the tracked eigenvalue until it stops changing;
    the threshold is where that eigenvalue's real part crosses zero
    (:func:`scipy.optimize.brentq` on Λ).  The mode is tracked by nearness to
    ``gamma_guess`` among the eigenvalues of the requested whirl sense.

    Examples
    --------
    >>> from gbcore.theory.film import FilmParameters
    >>> from gbcore.theory.stability import LoadedFilm, SupportedRotor, thresholds
    >>> film = LoadedFilm(FilmParameters(5.0, 1.0, 1.0, line_feed_factor=1.5), load=0.2)
    >>> rotor = SupportedRotor(524.9, 0.1, 10.0, 10.0)
    >>> lam, gam = modal_threshold(film, rotor, (0.9, 1.1), 0.45)
    >>> t, = thresholds(film, rotor, (0.9, 1.1))            # the determinant's threshold
    >>> round(float(lam), 6), round(float(t.compressibility), 6)     # the same Λ by both methods
    (0.979457, 0.979457)
    >>> round(float(gam), 6), round(float(t.gamma), 6)
    (0.448124, 0.448124)
    >>> modal_threshold(film, SupportedRotor(524.9, 0.1, float("inf"), 0.0), (0.9, 1.1), 0.45)
    Traceback (most recent call last):
    ...
    ValueError: modal_threshold needs a finite support_stiffness K̄p
    """
    from scipy.optimize import brentq

    if rotor.rigid:
        raise ValueError("modal_threshold needs a finite support_stiffness K̄p")
    state = {"gamma": float(gamma_guess)}

    def growth(lam):
        g = state["gamma"]
        for _ in range(200):
            K, C = _film.dynamic_coefficients(film.params, lam, film.eccentricity(lam), g)
            w, v = np.linalg.eig(state_matrix(K, C, lam, rotor))
            cands = []
            for k in range(len(w)):
                if w[k].imag <= 0:
                    continue
                shape = mode_shape(v[:4, k], rotor.mass_ratio)
                if shape.whirl == whirl:
                    cands.append(w[k])
            if not cands:
                raise ValueError(f"modal_threshold: no {whirl} mode at Λ = {lam:g}")
            s = min(cands, key=lambda z: abs(z.imag - g))
            if abs(s.imag - g) < 1e-13:
                break
            g = s.imag
        else:
            raise ValueError(f"modal_threshold: whirl frequency did not settle at Λ = {lam:g}")
        state["gamma"] = g
        return s.real

    lo, hi = lambda_bracket
    root = brentq(growth, lo, hi, xtol=tol, rtol=1e-14)
    growth(root)
    return root, state["gamma"]
