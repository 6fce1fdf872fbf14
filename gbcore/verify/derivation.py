"""Chapter 2.1 and 2.3.1-2.3.2 of the thesis, derived step by step with sympy.

The OCR of the thesis lost every equation of chapter 2.  This module rebuilds the chain
from the Navier-Stokes equations to the ODEs of the G functions, each step computed by
sympy (never typed in), so that the chapter-2 notebook can display it and a test can run
it:

1. :func:`thin_film_momentum` — the Navier-Stokes momentum equations in thin-film
   scaling; the limit of small clearance ratio C/R and reduced Reynolds number gives the
   reduced momentum equations (2.1.2).
2. :func:`velocity_profiles` — integrating (2.1.2) twice across the film with the
   no-slip conditions gives the Couette-Poiseuille profiles (2.1.3).
3. :func:`integrated_continuity` — continuity (2.1.5) with the isothermal gas law
   (2.1.4), integrated across the film with Leibniz' rule and the kinematic condition
   at the moving wall, gives the time-dependent, isothermal, compressible Reynolds
   equation (2.1.6).
4. :func:`dimensionless_reynolds` — p = :math:`p_a` P, h = C H, x = RΘ, z = Rζ, t = τ/ω and the
   journal's surface speed U = Rω make (2.1.6) dimensionless with the compressibility
   number Λ = :math:`6μω/p_a (R/C)^2` and the squeeze coefficient 2Λ.
5. :func:`rotating_frame_reynolds` — axes rotating with the line of centres,
   θ = Θ − φ(τ) (2.1.9), and H = 1 + ε(τ) cos θ (2.1.7) give (2.1.11).
6. :func:`ph_form` — with ψ = PH, (2.1.11) becomes (2.3.1).
7. :func:`perturbation` — ψ = P₀(ζ) + εψ₁, harmonic whirl ε = ε₀ + ε₁ :math:`e^{sτ}`,
   φ = φ₀ + φ₁ :math:`e^{sτ}`, s = jγ, and :math:`g_n = Re_i(G_n e^{iθ})` give (2.3.4), (2.3.5) and the
   three ODEs (2.3.12-2.3.14), written as u'' = E u + F with u = P₀G (2.3.37).
8. :func:`feed_plane_conditions` — the line-source mass balance (2.3.16), expanded to
   first order, gives the feed-plane conditions (2.3.19-2.3.22), u'(0) = a + a₁u(0)
   (2.3.39), and the concentric solution (2.3.23-2.3.24).

:func:`compare_with_gbcore` checks symbolically that the ODE coefficients and the
feed-plane constants that gbcore's numerical code uses
(:func:`gbcore.theory.gfunctions.ode_coefficients`,
:meth:`gbcore.theory.feeding.FeedPlaneSolution.boundary_constants`) are the ones derived here.

The two imaginary units of the thesis are the sympy symbols :data:`I_SPACE` (i, a 90°
rotation in space, :math:`e^{iθ}`) and :data:`J_TIME` (j, a 90° phase lag in time, :math:`e^{jγτ}`);
they commute, i² = j² = −1, and ij is *not* −1.  :func:`reduce_units` applies the
reduction rules.

Everything is dimensionless in the thesis' groups after step 4.  sympy is imported only
by this module; nothing else in gbcore imports it.

Examples
--------
>>> from gbcore.verify.derivation import velocity_profiles
>>> # eqs 2.1.5-2.1.6: Couette plus Poiseuille
>>> v = velocity_profiles()
>>> str(v["u"])
'U_0 - U_0*y/h + U_h*y/h - h*p_x*y/(2*mu) + p_x*y**2/(2*mu)'
"""
from __future__ import annotations

from dataclasses import dataclass
from functools import lru_cache

import sympy as sp

from ..theory.cache import disk_cached

__all__ = [
    "I_SPACE", "J_TIME", "Step", "reduce_units", "thin_film_momentum", "velocity_profiles",
    "integrated_continuity", "dimensionless_reynolds", "rotating_frame_reynolds", "ph_form",
    "perturbation", "feed_plane_conditions", "concentric_solution", "steady_reynolds_operator",
    "compare_with_gbcore", "derivation_steps",
]

#: the spatial imaginary unit i of the thesis (:math:`e^{iθ}`); i² = −1
I_SPACE = sp.Symbol("i")
#: the temporal imaginary unit j of the thesis (:math:`e^{jγτ}`); j² = −1, ij ≠ −1
J_TIME = sp.Symbol("j")

# dimensional symbols
x, y, z, t = sp.symbols("x y z t", real=True)
mu, R, C, pa, omega, RT = sp.symbols("mu R C p_a omega RT", positive=True)
U0, Uh = sp.symbols("U_0 U_h", real=True)
# dimensionless symbols
Theta, theta, zeta, tau = sp.symbols("Theta theta zeta tau", real=True)
Lam = sp.Symbol("Lambda", nonnegative=True)          # compressibility number
gam = sp.Symbol("gamma", nonnegative=True)           # frequency ratio ν/ω
delta = sp.Symbol("delta", positive=True)            # L/D


@dataclass(frozen=True)
class Step:
    """One displayed step of the derivation: a label, the thesis equation number, a sympy object.

    Examples
    --------
    >>> import sympy as sp
    >>> c = concentric_solution()
    >>> s = Step("concentric solution", "2.3.23", sp.Eq(sp.Symbol("P_0")**2, c["P0_squared"]))
    >>> s.equation, str(s.expr.rhs)
    ('2.3.23', 'P_0c**2 - P_0c**2*zeta/delta + zeta/delta')
    """

    title: str
    equation: str
    expr: object
    comment: str = ""


def reduce_units(expr, units=(I_SPACE, J_TIME)):
    """Expand ``expr`` and reduce every power of the imaginary units with u² = −1.

    The units commute with each other and with everything else; no rule relates them to
    each other (ij stays ij).

    Examples
    --------
    >>> i, j = I_SPACE, J_TIME
    >>> reduce_units(i**2), reduce_units(j**3), reduce_units((1 + i)**2)
    (-1, -j, 2*i)
    >>> reduce_units((i * j)**2), reduce_units(i * j)          # ij is not −1
    (1, i*j)
    """
    expr = sp.expand(expr)

    def _red(e):
        if e.is_Pow and e.base in units and e.exp.is_Integer:
            n = int(e.exp)
            return (-1) ** (n // 2) * e.base ** (n % 2)
        return e

    return sp.expand(expr.replace(lambda e: e.is_Pow and e.base in units, _red))


# --------------------------------------------------------------------------- 1. momentum

@lru_cache(maxsize=None)
def thin_film_momentum() -> dict:
    """Navier-Stokes x- and y-momentum in thin-film scaling and their limit (2.1.1 → 2.1.2).

    The compressible Navier-Stokes equations with constant viscosity and Stokes'
    hypothesis are written in the scaled variables x = RX, z = RZ, y = CY,
    t = (R/U)T, u = Uū, w = Uw̄, v = (C/R)Uv̄, p = (μUR/C²)p̄, ρ = :math:`ρ_r` ρ̄; the x equation
    is divided by μU/C² and the y equation by μUR/C³ (the scale of its pressure gradient).
    Two small groups appear: the clearance ratio c = C/R and the reduced Reynolds number
    Re* = :math:`ρ_r U C^2/(μR)`.

    Returns
    -------
    dict
        The scaled equations and their limits, keyed ``"x_scaled"``, ``"y_scaled"`` (the scaled
        equations, as expressions equal to zero), ``"x_reduced"``, ``"y_reduced"`` (their limits
        c → 0, Re* → 0) and ``"small"`` (the tuple (c, Re*)).

    Examples
    --------
    >>> m = thin_film_momentum()
    >>> m["small"]
    (c, Re^*)
    >>> m["x_reduced"]        # ∂p/∂x = ∂²u/∂y² (scaled)
    Derivative(pbar(X, Y, Z, T), X) - Derivative(ubar(X, Y, Z, T), (Y, 2))
    >>> m["y_reduced"]        # no pressure gradient across the film
    Derivative(pbar(X, Y, Z, T), Y)
    """
    X, Y, Z, T = sp.symbols("X Y Z T", real=True)
    c, Re = sp.symbols("c Re^*", positive=True)
    ub, vb, wb, pb, rb = (sp.Function(n)(X, Y, Z, T) for n in ("ubar", "vbar", "wbar", "pbar", "rhobar"))
    # dimensional derivative operators by the chain rule of the scaling (lengths in R, C)
    L, H_, Us, mu_, rho_r = sp.symbols("L_R C_s U mu rho_r", positive=True)
    Dx = lambda f: sp.diff(f, X) / L
    Dy = lambda f: sp.diff(f, Y) / H_
    Dz = lambda f: sp.diff(f, Z) / L
    Dt = lambda f: sp.diff(f, T) * Us / L
    u, v, w = Us * ub, (H_ / L) * Us * vb, Us * wb
    p, rho = mu_ * Us * L / H_**2 * pb, rho_r * rb
    div = Dx(u) + Dy(v) + Dz(w)
    lap = lambda f: Dx(Dx(f)) + Dy(Dy(f)) + Dz(Dz(f))
    mom_x = rho * (Dt(u) + u * Dx(u) + v * Dy(u) + w * Dz(u)) + Dx(p) - mu_ * lap(u) - mu_ / 3 * Dx(div)
    mom_y = rho * (Dt(v) + u * Dx(v) + v * Dy(v) + w * Dz(v)) + Dy(p) - mu_ * lap(v) - mu_ / 3 * Dy(div)
    sub = {H_: c * L, rho_r: Re * mu_ / (Us * L * c**2)}
    x_scaled = sp.expand(sp.simplify((mom_x / (mu_ * Us / H_**2)).subs(sub)))
    # the y-equation is scaled by the pressure-gradient scale of the x-equation times R/C
    y_scaled = sp.expand(sp.simplify((mom_y / (mu_ * Us * L / H_**3)).subs(sub)))
    x_reduced = sp.expand(x_scaled.subs({c: 0, Re: 0}))
    y_reduced = sp.expand(y_scaled.subs({c: 0, Re: 0}))
    return {"x_scaled": x_scaled, "y_scaled": y_scaled, "x_reduced": x_reduced,
            "y_reduced": y_reduced, "small": (c, Re),
            "variables": (X, Y, Z, T), "functions": (ub, vb, wb, pb, rb)}


# --------------------------------------------------------------------------- 2. profiles

@lru_cache(maxsize=None)
def velocity_profiles() -> dict:
    """Velocity profiles across the film (2.1.3) from the reduced momentum equations (2.1.2).

    Solves μ ∂²u/∂y² = ∂p/∂x, μ ∂²w/∂y² = ∂p/∂z (p independent of y) with no slip,
    u = U₀, w = 0 at y = 0 and u = :math:`U_h`, w = 0 at y = h, by :func:`sympy.dsolve`.

    Returns
    -------
    dict
        The profiles, keyed ``"u"``, ``"w"`` (expressions in y), ``"px"``, ``"pz"`` (symbols for
        the pressure gradients) and ``"h"``.

    Examples
    --------
    >>> v = velocity_profiles()
    >>> v["w"]                # Poiseuille flow alone in the axial direction
    -h*p_z*y/(2*mu) + p_z*y**2/(2*mu)
    >>> from gbcore.verify.derivation import y
    >>> v["w"].subs(y, v["h"])                  # no slip at the wall y = h
    0
    """
    h, px, pz = sp.symbols("h p_x p_z", real=True)
    uf, wf = sp.Function("u"), sp.Function("w")
    su = sp.dsolve(sp.Eq(mu * uf(y).diff(y, 2), px), uf(y), ics={uf(0): U0, uf(h): Uh}).rhs
    sw = sp.dsolve(sp.Eq(mu * wf(y).diff(y, 2), pz), wf(y), ics={wf(0): 0, wf(h): 0}).rhs
    return {"u": sp.expand(su), "w": sp.expand(sw), "px": px, "pz": pz, "h": h}


# --------------------------------------------------------------------------- 3. continuity

@lru_cache(maxsize=None)
def integrated_continuity() -> dict:
    """Continuity integrated across the film, with ρ = p/ℜT, gives the Reynolds equation (2.1.6).

    Continuity (2.1.5), ∂ρ/∂t + ∂(ρu)/∂x + ∂(ρv)/∂y + ∂(ρw)/∂z = 0, is integrated from
    y = 0 to y = h(x, t).  Leibniz' rule moves ∂/∂x outside the integral at the cost of
    −ρ u(h) ∂h/∂x; the kinematic condition at the wall y = h, v(h) = ∂h/∂t + :math:`U_h` ∂h/∂x,
    and v(0) = 0 (the wall y = 0 moves only tangentially) cancel that term.  The
    result, with the profiles (2.1.3) and the isothermal gas law ρ = p/(ℜT) (2.1.4), is

        ∂/∂x(p h³ ∂p/∂x) + ∂/∂z(p h³ ∂p/∂z) = 6μ(U₀ + :math:`U_h`) ∂(ph)/∂x + 12μ ∂(ph)/∂t.

    Returns
    -------
    dict
        The steps, keyed ``"leibniz_check"`` (0 when Leibniz' rule with the boundary term holds
        for the profile (2.1.3)), ``"integrated"`` (the film-integrated continuity equation, an
        expression equal to zero, in p(x, z, t), h(x, t)), ``"reynolds"`` (2.1.6 as LHS − RHS)
        and ``"difference"`` (−12μℜT × integrated − reynolds, which simplifies to 0).

    Examples
    --------
    >>> d = integrated_continuity()
    >>> d["leibniz_check"], d["difference"]      # both identities close
    (0, 0)
    """
    prof = velocity_profiles()
    p = sp.Function("p")(x, z, t)
    h = sp.Function("h")(x, t)
    s = {prof["px"]: sp.diff(p, x), prof["pz"]: sp.diff(p, z), prof["h"]: h}
    u = prof["u"].subs(s)
    w = prof["w"].subs(s)
    rho = p / RT
    # Leibniz: ∫_0^h ∂(ρu)/∂x dy = ∂/∂x ∫_0^h ρu dy − ρ u(h) ∂h/∂x
    lhs = sp.integrate(sp.diff(rho * u, x), (y, 0, h))
    rhs = sp.diff(sp.integrate(rho * u, (y, 0, h)), x) - (rho * u).subs(y, h) * sp.diff(h, x)
    leibniz_check = sp.simplify(lhs - rhs)
    qx = sp.integrate(rho * u, (y, 0, h))           # mass flux per unit width, x
    qz = sp.integrate(rho * w, (y, 0, h))           # and z
    v_h = sp.diff(h, t) + Uh * sp.diff(h, x)        # kinematic condition at y = h
    v_0 = 0
    integrated = (sp.integrate(sp.diff(rho, t), (y, 0, h))
                  + sp.diff(qx, x) - (rho * u).subs(y, h) * sp.diff(h, x)
                  + rho * (v_h - v_0)
                  + sp.diff(qz, z))
    reynolds = (sp.diff(p * h**3 * sp.diff(p, x), x) + sp.diff(p * h**3 * sp.diff(p, z), z)
                - 6 * mu * (U0 + Uh) * sp.diff(p * h, x) - 12 * mu * sp.diff(p * h, t))
    difference = sp.simplify(sp.expand(-12 * mu * RT * integrated - reynolds))
    return {"leibniz_check": leibniz_check, "integrated": integrated, "reynolds": reynolds,
            "difference": difference, "p": p, "h": h, "mass_flux": (qx, qz)}


# --------------------------------------------------------------------------- 4. dimensionless

@lru_cache(maxsize=None)
def dimensionless_reynolds() -> dict:
    """Dimensionless Reynolds equation in fixed axes, from (2.1.6) by the chain rule (2.1.8, 2.1.10).

    Substitutes p = :math:`p_a` P(x/R, z/R, ωt), h = C H(x/R, ωt), U₀ = 0, :math:`U_h` = Rω (the journal
    surface speed; the thesis sets the other surface velocities to zero) into the
    dimensional equation of :func:`integrated_continuity`, lets sympy apply the chain rule,
    and divides by :math:`p_a^2 C^3/R^2`.  With Λ = :math:`6μω/p_a (R/C)^2` the result is

        :math:`∂_Θ(P H^3 ∂_Θ P) + ∂_ζ(P H^3 ∂_ζ P) − Λ ∂_Θ(PH) − 2Λ ∂_τ(PH) = 0`.

    Returns
    -------
    dict
        Keyed ``"equation"`` (the left side above, derived), ``"expected"`` (the same written
        out) and ``"difference"`` (0).

    Examples
    --------
    >>> r = dimensionless_reynolds()
    >>> r["difference"]
    0
    >>> r["compressibility_number"]
    Eq(Lambda, 6*R**2*mu*omega/(C**2*p_a))
    """
    Pf, Hf = sp.Function("P"), sp.Function("H")
    X, Zs, Ts = sp.symbols("X_d Z_d T_d", real=True)  # dummies for the substitution
    d = integrated_continuity()
    p, h = d["p"], d["h"]
    expr = d["reynolds"].subs({U0: 0, Uh: R * omega})
    expr = expr.subs({p: pa * Pf(x / R, z / R, omega * t), h: C * Hf(x / R, omega * t)})
    expr = expr.doit().subs({x: R * Theta, z: R * zeta, t: tau / omega}).doit()
    expr = sp.expand(expr / (pa**2 * C**3 / R**2))
    expr = sp.expand(expr.subs(mu, Lam * pa * C**2 / (6 * omega * R**2)))
    P = Pf(Theta, zeta, tau)
    H = Hf(Theta, tau)
    expected = (sp.diff(P * H**3 * sp.diff(P, Theta), Theta) + sp.diff(P * H**3 * sp.diff(P, zeta), zeta)
                - Lam * sp.diff(P * H, Theta) - 2 * Lam * sp.diff(P * H, tau))
    return {"equation": expr, "expected": expected,
            "difference": sp.simplify(expr - sp.expand(expected)),
            "compressibility_number": sp.Eq(Lam, 6 * mu * omega / pa * (R / C) ** 2)}


@lru_cache(maxsize=None)
def rotating_frame_reynolds() -> dict:
    """Reynolds equation in axes rotating with the line of centres (2.1.7, 2.1.9, 2.1.11).

    Writes the fixed-frame pressure as P(Θ, ζ, τ) = :math:`P_r(Θ − φ(τ), ζ, τ)` and the film as
    H = 1 + ε(τ) cos(Θ − φ(τ)), substitutes into :func:`dimensionless_reynolds`, lets sympy
    apply the chain rule and then sets Θ = θ + φ(τ).  The result is

        :math:`∂_θ(P H^3 ∂_θ P) + ∂_ζ(P H^3 ∂_ζ P)` − Λ(1 − 2φ̇) :math:`∂_θ(PH)` − 2Λ :math:`∂_τ(PH)` = 0,

    with :math:`∂_τ` now at fixed θ and H = 1 + ε(τ) cos θ.

    Returns
    -------
    dict
        Keyed ``"equation"``, ``"expected"``, ``"difference"`` (0) and the functions used.

    Examples
    --------
    >>> r = rotating_frame_reynolds()
    >>> r["difference"], r["H"]
    (0, varepsilon(tau)*cos(theta) + 1)
    """
    Pf, Hf = sp.Function("P"), sp.Function("H")
    Pr = sp.Function("P")  # same name: the rotating-frame pressure, displayed as P(θ, ζ, τ)
    eps = sp.Function("varepsilon")(tau)
    phi = sp.Function("phi")(tau)
    expr = dimensionless_reynolds()["equation"]
    expr = expr.subs({Pf(Theta, zeta, tau): Pr(Theta - phi, zeta, tau),
                      Hf(Theta, tau): 1 + eps * sp.cos(Theta - phi)})
    expr = expr.doit().subs(Theta, theta + phi).doit()
    expr = sp.expand(expr)
    P = Pr(theta, zeta, tau)
    H = 1 + eps * sp.cos(theta)
    phidot = sp.diff(phi, tau)
    expected = (sp.diff(P * H**3 * sp.diff(P, theta), theta) + sp.diff(P * H**3 * sp.diff(P, zeta), zeta)
                - Lam * (1 - 2 * phidot) * sp.diff(P * H, theta) - 2 * Lam * sp.diff(P * H, tau))
    return {"equation": expr, "expected": expected,
            "difference": sp.simplify(expr - sp.expand(expected)),
            "P": P, "H": H, "eps": eps, "phi": phi}


@lru_cache(maxsize=None)
def ph_form() -> dict:
    """The Reynolds equation in ψ = PH (2.3.1), derived from (2.1.11) by P = ψ/H.

    Uses the exact identities :math:`P H^3 ∂_θ P = Hψψ_θ − ψ^2 H_θ` and :math:`P H^3 ∂_ζ P = Hψψ_ζ`.

    Returns
    -------
    dict
        Keyed ``"equation"`` (2.1.11 with P = ψ/H, multiplied out), ``"expected"`` (2.3.1),
        ``"difference"`` (0), ``"flux_identity"`` (0) and the symbols used.

    Examples
    --------
    >>> d = ph_form()
    >>> d["difference"], d["flux_identity"]
    (0, 0)
    """
    d = rotating_frame_reynolds()
    psi = sp.Function("psi")(theta, zeta, tau)
    H, eps, phi = d["H"], d["eps"], d["phi"]
    expr = d["expected"].subs(d["P"], psi / H).doit()
    expected = (sp.diff(H * psi * sp.diff(psi, theta) - psi**2 * sp.diff(H, theta), theta)
                + sp.diff(H * psi * sp.diff(psi, zeta), zeta)
                - Lam * (1 - 2 * sp.diff(phi, tau)) * sp.diff(psi, theta) - 2 * Lam * sp.diff(psi, tau))
    P = psi / H
    flux_identity = sp.simplify(P * H**3 * sp.diff(P, theta) - (H * psi * sp.diff(psi, theta)
                                                                 - psi**2 * sp.diff(H, theta)))
    return {"equation": expr, "expected": expected,
            "difference": sp.simplify(sp.expand(expr - expected)),
            "flux_identity": flux_identity, "psi": psi, "H": H, "eps": eps, "phi": phi}


# --------------------------------------------------------------------------- 7. perturbation

@lru_cache(maxsize=None)
def perturbation() -> dict:
    """First-order perturbation of (2.3.1): equations 2.3.4, 2.3.5, 2.3.12-2.3.14 and 2.3.37.

    Two bookkeeping parameters order the expansion: κ counts powers of the eccentricity
    (the steady ε₀ and the whirl amplitude ε₁ are both O(κ)) and η counts powers of the
    whirl amplitude (ε₁ and φ₁ are O(η)):

        ε = κ(ε₀ + η ε₁ :math:`e^{sτ}`),   φ = φ₀ + η φ₁ :math:`e^{sτ}`,
        ψ = P₀(ζ) + κ[ε₀ g₀ + η :math:`e^{sτ}` (ε₁ g₁ + ε₀ φ₁ g₂)]                (2.3.3, 2.3.6-2.3.8)

    Order κ⁰ gives (2.3.4); order κ¹ gives (2.3.5), split into its η⁰ part (g₀) and its
    η¹ part, whose ε₁ and ε₀φ₁ coefficients give g₁ and g₂.  Then s = jγ (2.3.9),
    :math:`g_n = G_n(ζ) e^{iθ}` (2.3.10-2.3.11; εcos θ = :math:`Re_i(εe^{iθ})`) and :math:`G_n` = u/P₀ turn each
    into u'' = E u + F (2.3.37).  The coefficient of u' vanishes identically because
    (P₀²)'' = 0 — the derivation checks it.

    Returns
    -------
    dict
        Keyed ``"zeroth"`` (2.3.4), ``"first"`` (the order-κ equation), ``"g_equations"``
        (``{0: ..., 1: ..., 2: ...}``, each an expression in :math:`G_n(ζ)` equal to 0),
        ``"coefficients"`` (``{n: (E, F)}``, in terms of the symbols P₀, Λ, γ, G₀ and the units
        i, j), and the symbols used (``"symbols"``).

    Examples
    --------
    >>> p = perturbation()
    >>> p["zeroth"]                   # (P₀²)'' = 0, divided by 2
    P_0(zeta)*Derivative(P_0(zeta), (zeta, 2)) + Derivative(P_0(zeta), zeta)**2
    >>> p["coefficients"][1]          # (E, F) of u'' = E u + F for G₁
    ((2*Lambda*gamma*j + Lambda*i + P_0)/P_0, -P_0**2)
    """
    ph = ph_form()
    psi, eps, phi = ph["psi"], ph["eps"], ph["phi"]
    kap, eta, s = sp.symbols("kappa eta s")
    e0, e1, f0, f1 = sp.symbols("varepsilon_0 varepsilon_1 phi_0 phi_1", real=True)
    P0 = sp.Function("P_0")(zeta)
    g = [sp.Function(f"g_{n}")(theta, zeta) for n in range(3)]
    E = sp.exp(s * tau)
    psi_exp = P0 + kap * (e0 * g[0] + eta * E * (e1 * g[1] + e0 * f1 * g[2]))
    eqn = ph["expected"].subs({eps: kap * (e0 + eta * e1 * E), phi: f0 + eta * f1 * E})
    eqn = eqn.subs(psi, psi_exp).doit()
    eqn = sp.expand(eqn)
    zeroth = sp.simplify(eqn.subs(kap, 0))
    first = sp.expand(sp.diff(eqn, kap).subs(kap, 0))
    first_steady = sp.expand(first.subs(eta, 0))
    first_dyn = sp.expand(sp.diff(first, eta).subs(eta, 0) / E)
    # the order-κ⁰ equation (P₀²)'' = 0 is used in the first-order ones (the thesis: "has vanished")
    p0pp = sp.solve(sp.Eq(zeroth, 0), sp.diff(P0, zeta, 2))[0]
    first_steady = sp.expand(first_steady.subs(sp.diff(P0, zeta, 2), p0pp))
    first_dyn = sp.expand(first_dyn.subs(sp.diff(P0, zeta, 2), p0pp))
    raw = {0: first_steady.coeff(e0), 1: first_dyn.coeff(e1), 2: sp.expand(first_dyn.coeff(e0) / f1)}
    # harmonic in θ: g_n = G_n e^{iθ}, cos θ → e^{iθ} (real part in i); s = jγ
    Gs = [sp.Function(f"G_{n}")(zeta) for n in range(3)]
    iu, ju = I_SPACE, J_TIME
    eith = sp.exp(iu * theta)
    g_eq, coeffs = {}, {}
    P0s, G0s = sp.symbols("P_0 G_0")
    u = sp.Function("u")(zeta)
    for n in range(3):
        ex = raw[n].subs({sp.cos(theta): eith, sp.sin(theta): -iu * eith})  # only cos θ occurs
        ex = ex.subs({gg: (Gs[k] if k == n else Gs[k]) * eith for k, gg in enumerate(g)}).doit()
        ex = ex.subs(s, ju * gam)
        ex = reduce_units(sp.expand(ex / eith))
        ex = sp.expand(sp.simplify(ex))
        g_eq[n] = ex
        # u = P₀ G_n: write G_n = u/P₀ and read off u'' = E u + F
        exu = sp.expand(ex.subs(Gs[n], u / P0).doit())
        exu = sp.expand(exu.subs(sp.diff(P0, zeta, 2), p0pp))
        c2 = sp.simplify(exu.coeff(sp.diff(u, zeta, 2)))
        rest = sp.expand(exu - c2 * sp.diff(u, zeta, 2))
        c1 = sp.simplify(rest.coeff(sp.diff(u, zeta)))
        rest = sp.expand(rest - c1 * sp.diff(u, zeta))
        c0 = sp.simplify(rest.coeff(u))
        c_ = sp.simplify(sp.expand(rest - c0 * u))
        if c1 != 0:
            raise AssertionError(f"G_{n}: the u' coefficient should vanish, got {c1}")
        Ecoef = sp.simplify(-c0 / c2)
        Fcoef = sp.simplify(-c_ / c2)
        sub = {P0: P0s, Gs[0]: G0s}
        coeffs[n] = (sp.simplify(Ecoef.subs(sub)), sp.simplify(Fcoef.subs(sub)))
    return {"zeroth": zeroth, "first": first, "first_steady": first_steady,
            "first_dynamic": first_dyn, "raw": raw, "g_equations": g_eq,
            "coefficients": coeffs,
            "symbols": {"P0": P0s, "G0": G0s, "Lambda": Lam, "gamma": gam, "i": iu, "j": ju,
                        "P0_function": P0, "G_functions": Gs}}


# --------------------------------------------------------------------------- 8. feed plane

@lru_cache(maxsize=None)
def feed_plane_conditions() -> dict:
    """First-order feed-plane conditions (2.3.16-2.3.22, 2.3.39) from the line-source balance.

    The mass balance of the line source (2.3.16),

        :math:`−[H^3 ∂(P^2)/∂ζ]_{ζ=0}` = :math:`Λ_s` P̄s M(:math:`P_d`/P̄s) × A,   A = 1 (orifice) or H (inherent),

    with P = ψ/H, ψ = P₀ + εΨ, H = 1 + εcos θ, the Taylor series M = M₀ + M₀'(:math:`P_d − P_{d0}`)/P̄s
    (2.3.17) and the line-feed relation :math:`P_d^2` − 1 = λ(:math:`P_c^2` − 1) (2.3.25a), is expanded in ε.
    Order ε⁰ is (2.3.19); the order-ε part, with Ψ = G :math:`e^{iθ}`, u = P₀G and
    S = ½ :math:`Λ_s` P̄s M₀ = −P₀P₀'(0), q = −½ :math:`Λ_s` M₀', q' = λ(P₀c/:math:`P_{d0}`) q, is

        u'(0) = a + a₁ u(0),   a = :math:`S_o` − q'P₀c,   a₁ = q'/P₀c               (2.3.20-2.3.22, 2.3.39)

    with :math:`S_o` = S for the orifice and 0 for inherent compensation; a = 0 for G₂ (no εcos θ
    forcing in the ε₀φ₁ terms).

    Returns
    -------
    dict
        Keyed ``"zeroth"`` (2.3.19 as LHS − RHS),
        ``"constants"`` (``{"orifice": (a, a₁), "inherent": (a, a₁)}`` for G₀, G₁) and the symbols used.

    Examples
    --------
    >>> f = feed_plane_conditions()
    >>> f["checks"]                   # a and a₁ against S_o − q'P₀c and q'/P₀c
    {'orifice': (0, 0), 'inherent': (0, 0)}
    >>> f["constants"]["inherent"][1]
    -Lambda_s*M_0'*lambda/(2*sqrt(P_0c**2*lambda - lambda + 1))
    """
    eps, Psi0, dPsi0 = sp.symbols("varepsilon Psi_0 Psi_0'")      # Ψ(0), Ψ'(0) (cos-part amplitudes)
    P0c, dP0, Lams, Ps, lam = sp.symbols("P_0c P_0c' Lambda_s Pbar_s lambda", real=True)
    Mf = sp.Function("M")
    Pd0 = sp.sqrt(1 + lam * (P0c**2 - 1))
    ct = sp.Symbol("c_theta")  # cos θ
    H = 1 + eps * ct
    psi0, dpsi0 = P0c + eps * Psi0, dP0 + eps * dPsi0
    lhs = -H * 2 * psi0 * dpsi0                  # −H³ ∂ζ(ψ²/H²) = −H ∂ζ(ψ²) = −2Hψψ_ζ
    Pc = psi0 / H
    Pd = sp.sqrt(1 + lam * (Pc**2 - 1))
    out = {}
    r = sp.Symbol("r")
    for kind, area in (("orifice", 1), ("inherent", H)):
        rhs = Lams * Ps * Mf(Pd / Ps) * area
        res = sp.expand(sp.series(lhs - rhs, eps, 0, 2).removeO())
        zeroth = sp.simplify(res.coeff(eps, 0))
        first = sp.simplify(res.coeff(eps, 1))
        M0 = Mf(Pd0 / Ps)
        M0p = sp.Symbol("M_0'")
        first = first.subs(sp.Subs(sp.Derivative(Mf(r), r), r, Pd0 / Ps), M0p).doit()
        first = first.replace(lambda e: isinstance(e, sp.Subs), lambda e: M0p)
        # the zeroth-order balance fixes P₀'(0): −2P₀c P₀'(0) = Λ_s P̄_s M₀
        dP0_val = sp.solve(sp.Eq(zeroth, 0), dP0)[0]
        first = sp.expand(first.subs(dP0, dP0_val))
        # solve the first-order balance for (P₀Ψ)'(0) = P₀'(0)Ψ(0) + P₀c Ψ'(0); Ψ = u/P₀ amplitude
        u0, du0 = sp.symbols("u_0 u_0'")
        first_u = first.subs({Psi0: u0 / P0c, dPsi0: (du0 - dP0_val * u0 / P0c) / P0c})
        # the cos θ forcing: Ψ carries the harmonic e^{iθ}; εcos θ → ε e^{iθ}, i.e. c_theta → 1
        du0_sol = sp.solve(sp.Eq(sp.expand(first_u.subs(ct, 1)), 0), du0)[0]
        S = Lams * Ps * M0 / 2
        qp = lam * P0c / Pd0 * (-Lams * M0p / 2)
        a1 = sp.simplify(sp.diff(du0_sol, u0))
        a = sp.simplify(du0_sol - a1 * u0)
        out[kind] = (a, a1)
        out[f"{kind}_zeroth"] = zeroth
        out[f"{kind}_check"] = (sp.simplify(a - ((S if kind == "orifice" else 0) - qp * P0c)),
                                sp.simplify(a1 - qp / P0c))
    return {"zeroth": out["orifice_zeroth"], "constants": {"orifice": out["orifice"],
                                                           "inherent": out["inherent"]},
            "checks": {"orifice": out["orifice_check"], "inherent": out["inherent_check"]},
            "symbols": {"P0c": P0c, "Lambda_s": Lams, "Pbar_s": Ps, "lambda": lam, "M": Mf,
                        "M0p": sp.Symbol("M_0'"), "S": Lams * Ps * Mf(Pd0 / Ps) / 2,
                        "q_prime": lam * P0c / Pd0 * (-Lams * sp.Symbol("M_0'") / 2),
                        "Pd0": Pd0}}


@lru_cache(maxsize=None)
def concentric_solution() -> dict:
    """Concentric pressure (2.3.23) and feed-plane balance (2.3.24) from (2.3.4) and (2.3.19).

    Solves (P₀²)'' = 0 with P₀(δ) = 1 and P₀(0) = P₀c by :func:`sympy.dsolve`; the
    zeroth-order feed balance −(P₀²)'(0) = :math:`Λ_s` P̄s M₀ then reads (P₀c² − 1)/δ = :math:`Λ_s` P̄s M₀.

    Returns
    -------
    dict
        Keyed ``"P0_squared"`` (the solution for P₀²), ``"balance"`` (2.3.24 as LHS − RHS) and
        the symbols.

    Examples
    --------
    >>> c = concentric_solution()
    >>> c["P0_squared"]               # linear in ζ from P₀c² at the feed plane to 1 at the end
    P_0c**2 - P_0c**2*zeta/delta + zeta/delta
    >>> c["balance"]
    (-Lambda_s*M_0*Pbar_s*delta + P_0c**2 - 1)/delta
    """
    P0c, Lams, Ps, M0 = sp.symbols("P_0c Lambda_s Pbar_s M_0", positive=True)
    Q = sp.Function("Q")  # Q = P₀²
    sol = sp.dsolve(sp.Eq(Q(zeta).diff(zeta, 2), 0), Q(zeta),
                    ics={Q(0): P0c**2, Q(delta): 1}).rhs
    balance = sp.simplify(-sp.diff(sol, zeta).subs(zeta, 0) - Lams * Ps * M0)
    return {"P0_squared": sp.expand(sol), "balance": balance,
            "symbols": {"P0c": P0c, "Lambda_s": Lams, "Pbar_s": Ps, "M0": M0}}


def steady_reynolds_operator(pressure_expr, eccentricity, compressibility=Lam):
    """:math:`L[P] = ∂_θ(PH^3 P_θ) + ∂_ζ(PH^3 P_ζ) − Λ∂_θ(PH)`, H = 1 + εcos θ: the steady (2.1.11).

    ``pressure_expr`` is a sympy expression in ``theta`` and ``zeta`` (module
    symbols ``theta``, ``zeta``); the result is the operator that :mod:`gbcore.theory.reynolds`
    discretises (its residual is −L[P] per unit area), used by the manufactured-solution
    test of the solver.

    Examples
    --------
    >>> import sympy as sp
    >>> eps = sp.Symbol("epsilon")
    >>> steady_reynolds_operator(sp.Integer(1), eps)      # uniform ambient pressure, eccentric film
    Lambda*epsilon*sin(theta)
    >>> steady_reynolds_operator(sp.Integer(1), eps, compressibility=0)
    0
    """
    H = 1 + eccentricity * sp.cos(theta)
    P = pressure_expr
    return (sp.diff(P * H**3 * sp.diff(P, theta), theta) + sp.diff(P * H**3 * sp.diff(P, zeta), zeta)
            - compressibility * sp.diff(P * H, theta))


# --------------------------------------------------------------------------- comparisons

@disk_cached("derivation-against-gbcore")
def compare_with_gbcore() -> dict:
    """Symbolic comparison of the derived coefficients with the ones gbcore integrates (cached on disk).

    * (E, F) of each G function from :func:`perturbation` against
      :func:`gbcore.theory.gfunctions.ode_coefficients` called with sympy symbols
      (``i_unit = i``, ``j_unit = j``), after the reduction i² = j² = −1;
    * the feed-plane constants (a, a₁) of :func:`feed_plane_conditions` against
      :meth:`gbcore.theory.feeding.FeedPlaneSolution.boundary_constants` built from the same
      symbols, for orifice and inherent compensation.

    Returns
    -------
    dict
        The simplified difference (derived − gbcore) for each label; all are 0 when gbcore
        integrates the equations derived here.

    Examples
    --------
    >>> diffs = compare_with_gbcore()
    >>> len(diffs), set(diffs.values())
    (10, {0})
    >>> list(diffs)[:2]
    ['E (G_0)', 'F (G_0)']
    """
    from ..theory import feeding, gfunctions

    pert = perturbation()
    sy = pert["symbols"]
    out = {}
    for n in range(3):
        E_d, F_d = pert["coefficients"][n]
        E_g, F_g = gfunctions.ode_coefficients(n, sy["P0"], sy["Lambda"], sy["gamma"],
                                               g0=sy["G0"] if n == 2 else None,
                                               i_unit=sy["i"], j_unit=sy["j"])
        out[f"E (G_{n})"] = sp.simplify(reduce_units(sp.together(E_d - E_g) * sy["P0"]) / sy["P0"])
        out[f"F (G_{n})"] = sp.simplify(reduce_units(F_d - F_g))
    fp = feed_plane_conditions()
    fs = fp["symbols"]
    for kind in ("orifice", "inherent"):
        sol = feeding.FeedPlaneSolution(
            feed_plane_pressure=fs["P0c"], hole_pressure=fs["Pd0"], pressure_ratio=None,
            choked=None, flow=None, flow_slope=fs["M0p"], source_strength=fs["S"],
            restrictor_stiffness=-fs["Lambda_s"] * fs["M0p"] / 2,
            corrected_restrictor_stiffness=fs["q_prime"], feed=kind)
        a_g, a1_g = sol.boundary_constants()
        a_d, a1_d = fp["constants"][kind]
        out[f"a ({kind})"] = sp.simplify(a_d - a_g)
        out[f"a_1 ({kind})"] = sp.simplify(a1_d - a1_g)
    return out


@disk_cached("derivation-steps")
def derivation_steps() -> list[Step]:
    """The derivation in display order, each step computed here (for the chapter-2 notebook; cached on disk, once
    per version of gbcore and of sympy).

    Examples
    --------
    >>> steps = derivation_steps()
    >>> len(steps), steps[3].title, steps[3].equation
    (31, 'velocity profile u(y)', '2.1.3')
    >>> [s.expr for s in steps if s.title.endswith("(must be 0)")]
    [0, 0, 0, 0, 0]
    """
    mom = thin_film_momentum()
    prof = velocity_profiles()
    cont = integrated_continuity()
    dim = dimensionless_reynolds()
    rot = rotating_frame_reynolds()
    ph = ph_form()
    pert = perturbation()
    feed = feed_plane_conditions()
    conc = concentric_solution()
    steps = [
        Step("x-momentum, thin-film scaling", "2.1.1", sp.Eq(mom["x_scaled"], 0),
             "c = C/R, Re* = ρUC²/(μR)"),
        Step("x-momentum as c, Re* → 0", "2.1.2", sp.Eq(mom["x_reduced"], 0)),
        Step("y-momentum as c, Re* → 0", "2.1.2", sp.Eq(mom["y_reduced"], 0)),
        Step("velocity profile u(y)", "2.1.3", sp.Eq(sp.Symbol("u"), prof["u"])),
        Step("velocity profile w(y)", "2.1.3", sp.Eq(sp.Symbol("w"), prof["w"])),
        Step("Leibniz check (must be 0)", "2.1.5", cont["leibniz_check"]),
        Step("time-dependent isothermal compressible Reynolds equation", "2.1.6",
             sp.Eq(cont["reynolds"], 0)),
        Step("−12μℜT × (integrated continuity) − (2.1.6) (must be 0)", "2.1.6", cont["difference"]),
        Step("dimensionless, fixed axes", "2.1.8-2.1.10", sp.Eq(dim["expected"], 0)),
        Step("derived − written (must be 0)", "", dim["difference"]),
        Step("compressibility number", "", dim["compressibility_number"]),
        Step("axes rotating with the line of centres", "2.1.11", sp.Eq(rot["expected"], 0)),
        Step("derived − written (must be 0)", "", rot["difference"]),
        Step("in ψ = PH", "2.3.1", sp.Eq(ph["expected"], 0)),
        Step("derived − written (must be 0)", "", ph["difference"]),
        Step("order ε⁰", "2.3.4", sp.Eq(pert["zeroth"], 0)),
        Step("order ε¹, steady (g₀)", "2.3.5", sp.Eq(pert["first_steady"], 0)),
    ]
    for n, lab in ((0, "2.3.12"), (1, "2.3.13"), (2, "2.3.14")):
        steps.append(Step(f"G_{n} equation", lab, sp.Eq(pert["g_equations"][n], 0)))
    for n in range(3):
        E_, F_ = pert["coefficients"][n]
        steps.append(Step(f"u = P₀G_{n}: u'' = E u + F, E", "2.3.37", sp.Eq(sp.Symbol("E"), E_)))
        steps.append(Step(f"u = P₀G_{n}: u'' = E u + F, F", "2.3.37", sp.Eq(sp.Symbol("F"), F_)))
    steps += [
        Step("concentric solution", "2.3.23", sp.Eq(sp.Symbol("P_0")**2, conc["P0_squared"])),
        Step("concentric feed balance", "2.3.24", sp.Eq(conc["balance"], 0)),
        Step("feed plane, order ε⁰", "2.3.19", sp.Eq(feed["zeroth"], 0)),
        Step("feed plane, orifice: (a, a₁)", "2.3.20-2.3.22", feed["constants"]["orifice"]),
        Step("feed plane, inherent: (a, a₁)", "2.3.20-2.3.22", feed["constants"]["inherent"]),
    ]
    return steps
