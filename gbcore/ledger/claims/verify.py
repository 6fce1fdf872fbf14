"""Ledger, verification: identities and independent computations that check the book's code, not the thesis.

Each entry is an ``identity``: two computations that must agree, or an identity the
theory satisfies exactly, with the gap shown against a tolerance set by the precision
the computation can reach (round-off, a finite difference, a grid).  None of them is
agreement with the thesis, and none counts in a headline.  The ROSS cross-checks are in
:mod:`gbcore.ledger.claims.ross`.

Examples
--------
>>> from gbcore.ledger.registry import entry
>>> e = entry("verify.full_film.attitude_identity")
>>> e.status, e.book < 1e-3
('agrees', True)
"""
from __future__ import annotations

import numpy as np

from ...theory import film
from ...theory import stability as st
from ...theory.gfunctions import g_functions
from ...thesis.cases import design_groups
from ...verify import eigenvalues, full_film
from ..registry import claim

_LAMS = (0.5, 1.0, 5.0)
_GAMMAS = (0.3, 1.0)


def _design(ps: float = 5.0) -> film.FilmParameters:
    return design_groups(ps).film_parameters()


@claim("verify.g2_identity", chapter="verify", kind="identity", source="the linearized ph equations 2.3.12-2.3.14",
       thesis=None, tolerance=1e-12, tolerance_kind="absolute",
       why="an exact consequence of 2.3.12-2.3.14 and their boundary conditions: round-off only",
       note="max |G₂ − i(G₀ − G₁)| / max |G₂| over the design bearing at P̄s = 2 and 5, Λ = 0.5, 1, 5, γ = 0.3, 1")
def _g2(model) -> float:
    worst = 0.0
    for ps in (2.0, 5.0):
        p = _design(ps)
        for lam in _LAMS:
            for gam in _GAMMAS:
                g = g_functions(p.feed_solution(), p.length_to_diameter, lam, gam, p.increments)
                err = np.max(np.abs(g.g2 - 1j * (g.g0[None, ...] - g.g1)))
                worst = max(worst, float(err / np.max(np.abs(g.g2))))
    return worst


@claim("verify.isotropy_eps0", chapter="verify", kind="identity", source="the film coefficients 2.3.33-2.3.36",
       thesis=None, tolerance=1e-12, tolerance_kind="absolute",
       why="exact at ε0 = 0 (a concentric film has no preferred direction): round-off only",
       note="max of |Z̄xx − Z̄yy| and |Z̄xy + Z̄yx| over max |Z̄| at ε0 = 0, design bearing P̄s = 2 and 5, "
            "Λ = 0.5, 1, 5, γ = 0, 0.3, 1")
def _isotropy(model) -> float:
    worst = 0.0
    for ps in (2.0, 5.0):
        z = film.film_impedance(_design(ps), np.array(_LAMS)[:, None], 0.0, np.array((0.0,) + _GAMMAS)[None, :])
        err = np.maximum(np.abs(z[..., 0, 0] - z[..., 1, 1]), np.abs(z[..., 0, 1] + z[..., 1, 0]))
        worst = max(worst, float(np.max(err / np.max(np.abs(z), axis=(-1, -2)))))
    return worst


@claim("verify.static_limit_lund", chapter="verify", kind="identity",
       source="the film coefficients at γ = 0 against the steady force 2.3.31-2.3.32",
       thesis=None, tolerance=1e-6, tolerance_kind="absolute",
       why="central differences with step 1e-5 in ε0: an error of order 1e-9 relative, bounded at 1e-6",
       note="at γ = 0, K̄xx = ∂f_r0/∂ε0, K̄yx = ∂f_t0/∂ε0, K̄xy = −f_t0/ε0, K̄yy = f_r0/ε0 (largest relative gap), "
            "design bearing P̄s = 5, Λ = 0.5, 1, 5, ε0 = 0.2, 0.4")
def _static(model) -> float:
    p, h, worst = _design(5.0), 1e-5, 0.0
    for lam in _LAMS:
        for e in (0.2, 0.4):
            K, _ = film.dynamic_coefficients(p, lam, e, 0.0)
            s, sp, sm = (film.steady_state(p, lam, x) for x in (e, e + h, e - h))
            ref = np.array([[(float(sp.radial_force) - float(sm.radial_force)) / (2 * h), -float(s.tangential_force) / e],
                            [(float(sp.tangential_force) - float(sm.tangential_force)) / (2 * h),
                             float(s.radial_force) / e]])
            worst = max(worst, float(np.max(np.abs(K - ref)) / np.max(np.abs(ref))))
    return worst


@claim("verify.kernel_against_numpy", chapter="verify", kind="identity",
       source="the compiled film kernel against the numpy implementation it was written from",
       thesis=None, tolerance=1e-12, tolerance_kind="absolute",
       why="two implementations of the same formulas: round-off only",
       note="largest relative gap of Z̄ between engine='kernel' and engine='numpy', design bearing P̄s = 2 and 5, "
            "Λ = 0.5, 1, 5, ε0 = 0.1 and 0.4, γ = 0.3, 1")
def _kernel(model) -> float:
    worst = 0.0
    for ps in (2.0, 5.0):
        p = _design(ps)
        for e in (0.1, 0.4):
            a = film.film_impedance(p, np.array(_LAMS)[:, None], e, np.array(_GAMMAS)[None, :], engine="kernel")
            b = film.film_impedance(p, np.array(_LAMS)[:, None], e, np.array(_GAMMAS)[None, :], engine="numpy")
            worst = max(worst, float(np.max(np.abs(a - b)) / np.max(np.abs(b))))
    return worst


@claim("verify.eigenvalue_threshold", chapter="verify", kind="identity",
       source="the threshold of the design bearing on K̄p = C̄p = 10 (the printout's support): determinant "
              "against the eigenvalues of the time-domain system",
       thesis=None, tolerance=1e-8, tolerance_kind="absolute",
       why="both root finders converge to about 1e-11 in Λ: 1e-8 leaves room and would show any model mismatch",
       note="max(|ΔΛ|/Λ, |Δγ|/γ) between gbcore.theory.stability.thresholds (zeros of the determinant 3.2.4) and "
            "gbcore.verify.eigenvalues.modal_threshold (an eigenvalue of the state matrix crossing the imaginary "
            "axis, film at the mode's own frequency)")
def _eigen(model) -> float:
    g = design_groups(support_stiffness=10.0, support_damping=10.0)
    lf, rotor = g.loaded_film(), g.rotor()
    t = next(x for x in st.thresholds(lf, rotor, (0.4, 2.5)) if x.kind == "onset")
    lam, gam = eigenvalues.modal_threshold(lf, rotor, (t.compressibility * 0.95, t.compressibility * 1.05), t.gamma)
    return max(abs(lam - t.compressibility) / t.compressibility, abs(gam - t.gamma) / t.gamma)


_FF = "the full film of 'Beyond the thesis' (gbcore.verify.full_film)"

claim("verify.full_film.lund_limit", chapter="verify", kind="identity", source=_FF, thesis=None,
      tolerance=1e-3, tolerance_kind="absolute",
      why="second order in the grid spacing of the full film: about 4e-4 on the 96 × 24 grid",
      note="at ε0 = 0 the full film's Z̄ is Lund's first-order film: largest gap relative to max |Z̄| "
           "(design bearing, Λ = 1, γ = 0, 0.45, 1)")(lambda model: full_film.lund_limit_gap())
claim("verify.full_film.static_limit", chapter="verify", kind="identity", source=_FF, thesis=None,
      tolerance=1e-8, tolerance_kind="absolute",
      why="finite differences of the same discrete equations, step 1e-5: the differencing error alone (~1e-10)",
      note="at γ = 0 the full film's K̄ is the derivative of its own steady force (design bearing, ε0 = 0.3, Λ = 1)")(
    lambda model: full_film.static_limit_gap())
claim("verify.full_film.attitude_identity", chapter="verify", kind="identity", source=_FF, thesis=None,
      tolerance=1e-4, tolerance_kind="absolute",
      why="exact in the continuum; on the grid the choked feed's kink along θ leaves an algebraic error (~3e-5)",
      note="K̄xy(0) = −f_t/ε0 and K̄yy(0) = f_r/ε0 of the full film (a rotation of its steady force)")(
    lambda model: full_film.attitude_identity_gap())
claim("verify.full_film.growth_rate", chapter="verify", kind="identity", source=_FF, thesis=None,
      tolerance=1e-3, tolerance_kind="absolute",
      why="BDF at rtol = 1e-5 and the nonlinearity of a 0.01-0.05 clearance whirl: a few parts in 1e4",
      note="|g_orbit/g_linear − 1|: growth per period of an orbit integrated in time against the eigenvalue of the "
           "linear system on the same full film (design bearing, Λ = 1.14)")(
    lambda model: full_film.growth_rate_gap())
