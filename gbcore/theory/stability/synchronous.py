"""Synchronous whirl speeds (Fig. 3.4.15) and the critical mass on a rigid support (Lund, Fig. 3.3.3).

Examples
--------
>>> from gbcore.theory.film import FilmParameters
>>> from gbcore.theory.stability import LoadedFilm, SupportedRotor
>>> from gbcore.theory.stability import synchronous_whirl_speeds
>>> film = LoadedFilm(FilmParameters(5.0, 1.0, 1.0, line_feed_factor=1.5),
...                   load=0.2)
>>> rotor = SupportedRotor(524.9, 0.1, 10.0, 10.0)
>>> speeds = synchronous_whirl_speeds(film, rotor, n=40)
>>> # Λ of the two synchronous whirl speeds
>>> {k: round(v, 3) for k, v in speeds.items()}
{'lower': 0.441, 'upper': 4.065}
"""
from __future__ import annotations

import math

import numpy as np

from ..checks import check_range as _check_range
from ..film import check_lambda_range
from .loaded_film import LoadedFilm
from .system import SupportedRotor, mode_impedances

# --------------------------------------------------------------------------- synchronous whirl

def synchronous_whirl_speeds(film: LoadedFilm, rotor: SupportedRotor, lambda_range=(0.01, 20.0),
                             n: int = 200) -> dict[str, float | None]:
    """Rigid-body synchronous whirl speeds Λ of the two translatory modes (Fig. 3.4.15).

    γ = 1, damping dropped, isotropic film stiffness :math:`K_f` = Re(Z̄xx + Z̄yy)/2 at
    γ = 1; the in-phase ("lower") and anti-phase ("upper") modes satisfy
    m̄𝓜² − 𝓜[:math:`K_f` (1 + m̄) + K̄p] + :math:`K_f` K̄p = 0 with 𝓜 = Λ²Q/72, solved for Λ
    (:math:`K_f` depends on Λ) by :func:`scipy.optimize.brentq` after a scan.  A rigid
    support has only the lower mode, 𝓜 = :math:`K_f`.  ``None`` when a mode has no
    synchronous speed in the range.

    Examples
    --------
    On a rigid support there is only the lower synchronous speed:

    >>> import math
    >>> from gbcore.theory.film import FilmParameters
    >>> from gbcore.theory.stability import LoadedFilm, SupportedRotor, synchronous_whirl_speeds
    >>> film = LoadedFilm(FilmParameters(5.0, 1.0, 1.0, line_feed_factor=1.5), load=0.2)
    >>> rigid = SupportedRotor(524.9, 0.1, support_stiffness=math.inf, support_damping=0.0)
    >>> speeds = synchronous_whirl_speeds(film, rigid, n=40)
    >>> round(speeds["lower"], 3), speeds["upper"]
    (0.477, None)
    """
    from scipy.optimize import brentq

    lo, hi = check_lambda_range(lambda_range)

    def kf(lam):
        Z = film.impedance(lam, 1.0)
        return np.real(Z[..., 0, 0] + Z[..., 1, 1]) / 2.0

    def modes(k):
        k = np.asarray(k, float)
        if rotor.rigid:
            return k, np.full(k.shape, math.inf)
        mb, kp = rotor.mass_ratio, rotor.support_stiffness
        if mb == 0.0:
            return k * kp / (k + kp), np.full(k.shape, math.inf)
        b = k * (1 + mb) + kp
        disc = np.sqrt(np.maximum(b * b - 4 * mb * k * kp, 0.0))
        return (b - disc) / (2 * mb), (b + disc) / (2 * mb)

    out = {}
    lams = np.geomspace(lo, hi, n)
    k_scan = kf(lams)                       # one vectorised film evaluation for the scan
    for name, idx in (("lower", 0), ("upper", 1)):
        def f(lam, idx=idx):
            return lam**2 * rotor.rotor_mass / 72.0 - float(modes(kf(lam))[idx])
        vals = lams**2 * rotor.rotor_mass / 72.0 - modes(k_scan)[idx]
        root = None
        for a, b, fa, fb in zip(lams[:-1], lams[1:], vals[:-1], vals[1:]):
            # a sign change, read from the signs (the product of two huge values overflows: a sleeve of 1e-300 lb)
            if np.isfinite(fa) and np.isfinite(fb) and fa != 0 and fb != 0 and (fa < 0) != (fb < 0):
                root = brentq(f, a, b, xtol=1e-14, rtol=4 * np.finfo(float).eps)
                break
        out[name] = root
    return out


# --------------------------------------------------------------------------- rigid-support check (Lund)

def rigid_critical_mass(film: LoadedFilm, compressibility, gamma_range=(0.02, 1.5), n_gamma: int = 300):
    """Critical rotor inertia on a rigid support at each Λ: (γ, :math:`𝓜_c`) with :math:`𝓜_c = Λ^2 Q_c/72` (Fig. 3.3.3).

    On a rigid support the threshold is :math:`z_f(γ) = 𝓜` for the forward
    eigen-impedance: Im :math:`z_f(γ)` = 0 fixes γ (zero effective damping) and
    :math:`𝓜_c` = Re :math:`z_f` there; a heavier rotor is unstable.  Lund's threshold
    parameter :math:`M C ω^2/((p_s − p_a) LD)` equals :math:`𝓜_c`/(γ²(P̄s − 1)), since
    m C ω²/(:math:`p_a` LD) = Q Λ²/72.  The lowest such γ with Re :math:`z_f` > 0 is taken;
    NaN where there is none (the film is then unstable for any mass, or stable
    for every mass), which a plot must show as a gap.

    Examples
    --------
    Returns the frequency ratio γ and the critical inertia 𝓜_c at each Λ:

    >>> import numpy as np
    >>> from gbcore.theory.film import FilmParameters
    >>> from gbcore.theory.stability import LoadedFilm, rigid_critical_mass
    >>> film = LoadedFilm(FilmParameters(5.0, 1.0, 1.0, line_feed_factor=1.5), load=0.2)
    >>> gamma, inertia = rigid_critical_mass(film, [1.0, 2.0], n_gamma=40)
    >>> np.round(gamma, 4), np.round(inertia, 4)
    (array([0.4934, 0.4985]), array([1.6371, 1.6354]))
    """
    from scipy.optimize import brentq

    lam = np.atleast_1d(np.asarray(compressibility, float))
    glo, ghi = _check_range("gamma_range", gamma_range)
    gam = np.linspace(glo, ghi, n_gamma)
    out_g = np.full(lam.shape, np.nan)
    out_m = np.full(lam.shape, np.nan)
    zf = mode_impedances(film.impedance(lam[:, None], gam[None, :]))[..., 0]
    for i, L in enumerate(lam):
        im = zf[i].imag
        idx = np.nonzero((np.sign(im[:-1]) != np.sign(im[1:])) & (zf[i, :-1].real > 0))[0]
        if len(idx) == 0:
            continue
        j = idx[0]
        g = brentq(lambda x: mode_impedances(film.impedance(L, x))[0].imag, gam[j], gam[j + 1], xtol=1e-13)
        out_g[i] = g
        out_m[i] = mode_impedances(film.impedance(L, g))[0].real
    return out_g, out_m
