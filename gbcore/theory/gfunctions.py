"""The G functions of Lund's linearized-ph hybrid bearing theory (thesis eqs 2.3.12-2.3.14, 2.3.37-2.3.41).

Dimensionless throughout (thesis groups; ζ = z/R from the feed plane, δ = L/D).

The first-order film ψ = PH = P₀(ζ) + ε ψ₁ is harmonic in θ,
:math:`g_n = Re_i(G_n(ζ) e^{iθ})`, and with u = P₀ G the three profiles obey::

    u'' = E u + F                                                       (2.3.37)

    G₀:  E = 1 + iΛ/P₀,                 F = −P₀²
    G₁:  E = 1 + (iΛ + κ jγΛ)/P₀,       F = −P₀²
    G₂:  E = 1 + (iΛ + κ jγΛ)/P₀,       F = −κ i j γΛ G₀

with Λ the compressibility number, γ = ν/ω the frequency ratio and κ the
squeeze factor (κ = 2 in the Reynolds equation: σ = 2γΛ is the squeeze
number).  Boundary conditions: u(δ) = 1 (G₀, G₁) or 0 (G₂) (2.3.38) and
u'(0) = a + a₁ u(0) at the feed plane (2.3.39), with a = :math:`S_o` − q' P₀c for
G₀, G₁, a = 0 for G₂ and a₁ = q'/P₀c (see :mod:`gbcore.theory.feeding`).

Two imaginary units
-------------------
The thesis uses two commuting imaginary units: i (a 90° rotation in space,
:math:`e^{iθ}`) and j (a 90° phase lag in time, :math:`e^{jγτ}`); i² = j² = −1 but ij ≠ −1.
Such "bicomplex" numbers w = x₀ + i x₁ + j x₂ + ij x₃ are computed here in
their two *idempotent channels*: in channel "+" j acts as −i, in channel "−" j
acts as +i, so each channel is an ordinary complex number (in i):

    :math:`w_+` = (x₀ + x₃) + i (x₁ − x₂),   :math:`w_−` = (x₀ − x₃) + i (x₁ + x₂).

Channel "+" is the forward-whirl channel (E = 1 + iΛ(1 − κγ)/P₀ loses its
shear term at γ = 1/κ = 1/2), channel "−" the backward one.  Arrays of G₁
and G₂ carry the channel as their *leading* axis of length 2, in the order
(+, −); :data:`CHANNEL_J` holds the value j takes in each.

Examples
--------
>>> from gbcore.theory.feeding import feed_plane_solution
>>> from gbcore.theory.gfunctions import g_functions
>>> feed = feed_plane_solution(supply_pressure=5.0, length_to_diameter=1.0,
...                            feeding_parameter=1.0)
>>> g = g_functions(feed, length_to_diameter=1.0, compressibility=1.0, gamma=0.5)
>>> g.zeta.shape, round(float(g.p0[0]), 4)
((11,), 2.1032)
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from .checks import check_array, check_integer, check_positive
from .feeding import FeedPlaneSolution

#: largest growth of the homogeneous solution over 0..δ that the shooting scheme accepts
#: (about that many parts in 10¹⁶ of precision are lost)
_MAX_GROWTH = 1e10

#: the size of a₁ (feed-plane stiffness, u'(0) = a + a₁ u(0)) beyond which the march carries u'(0), not u(0), as its
#: unknown: carrying u(0) loses about log₁₀ a₁ digits (both parts of u grow like a₁ ζ and cancel), and a₁ grows
#: without bound as the supply pressure approaches ambient (the restrictor stiffness goes as 1/(P̄s − 1))
SLOPE_UNKNOWN_ABOVE = 1e3

#: value of the time unit j in the forward (+) and backward (−) channels, in that order
CHANNEL_J = np.array([-1j, 1j])


def ill_conditioned_error(growth: float) -> ValueError:
    """The ValueError of a shooting march whose homogeneous solution grows by ``growth`` (> 10¹⁰ or not finite).

    Shared by :func:`march` and the compiled kernel (:mod:`gbcore.theory.film_kernel`), so both say the same.

    Examples
    --------
    >>> print(ill_conditioned_error(3.2e11))
    the step-by-step (shooting) scheme is ill-conditioned here: the homogeneous solution grows by 3.2e+11 over the bearing half-length (limit 1e+10); this happens for very long bearings (large L/D) or very large Λ
    """
    return ValueError(
        f"the step-by-step (shooting) scheme is ill-conditioned here: the homogeneous solution grows "
        f"by {growth:.3g} over the bearing half-length (limit {_MAX_GROWTH:.0e}); this happens for very "
        "long bearings (large L/D) or very large Λ")


def _channel_j(*arrays) -> np.ndarray:
    """CHANNEL_J shaped (2, 1, ..., 1) to broadcast in front of ``arrays``."""
    nd = max((np.ndim(a) for a in arrays if a is not None), default=0)
    return CHANNEL_J.reshape((2,) + (1,) * nd)


def ode_coefficients(n, p0, compressibility, gamma, g0=None, *, i_unit=1j, j_unit=None,
                     squeeze_factor=2):
    """Coefficients (E, F) of u'' = E u + F with u = P₀ :math:`G_n` (thesis eq. 2.3.37).

    Pure arithmetic, so that it works on numbers, numpy arrays and sympy
    symbols alike; the numerical solver :func:`g_functions` uses exactly this
    function, and the chapter-2 derivation notebook checks it symbolically
    against the Reynolds equation.

    Parameters
    ----------
    n : {0, 1, 2}
        Which G function.
    p0 : number, array or symbol
        Concentric pressure P₀(ζ) (ratio to ambient).
    compressibility : number, array or symbol
        Λ = 6μω/:math:`p_a` (R/C)².
    gamma : number, array or symbol
        Frequency ratio γ = ν/ω (unused for n = 0).
    g0 : number, array or symbol, optional
        G₀ at the same points; required for n = 2 (its forcing).
    i_unit : default ``1j``
        The spatial imaginary unit i.
    j_unit : optional
        The temporal imaginary unit j.  ``None`` (numerical use) means the
        channel representation: j takes the values :data:`CHANNEL_J` along a
        new leading axis of length 2 (channel +, then −), in front of the
        broadcast shape of the other inputs.  For n = 0 (no j) there is no
        channel axis.
    squeeze_factor : default 2
        κ in κ jγΛ (2 in the clean theory; a different value is the fitted squeeze
        factor of the printout fit, see the book's page on the thesis program).

    Returns
    -------
    (E, F)
        E = 1 + iΛ/P₀ for n = 0, E = 1 + (iΛ + κ jγΛ)/P₀ for n = 1, 2;
        F = −P₀² for n = 0, 1 and F = −κ i j γΛ G₀ for n = 2.

    Examples
    --------
    At P₀ = 2, Λ = 4: G₀ has no channel axis; G₁ has one, and at γ = 1/2 its forward (+) channel loses
    its shear term:

    >>> ode_coefficients(0, 2.0, 4.0, 0.5)
    ((1+2j), -4.0)
    >>> e, f = ode_coefficients(1, 2.0, 4.0, 0.5)
    >>> e
    array([1.+0.j, 1.+4.j])
    """
    if n not in (0, 1, 2):
        raise ValueError(f"n must be 0, 1 or 2 (G_0, G_1, G_2); got {n!r}")
    i = i_unit
    lam = compressibility
    if n == 0:
        return 1 + i * lam / p0, -p0**2
    j = _channel_j(p0, compressibility, gamma, g0) if j_unit is None else j_unit
    kappa = squeeze_factor
    e = 1 + (i * lam + kappa * j * gamma * lam) / p0
    if n == 1:
        return e, -p0**2
    if g0 is None:
        raise ValueError("g0 (G_0 at the same points) is required for n = 2: it forces G_2")
    return e, -kappa * i * j * gamma * lam * g0


def march_start(a, a1):
    """Where the shooting march starts: (α₀, α'₀, β₀, β'₀) with :math:`u_n = α_n + β_n t`, t its one unknown.

    For u'(0) = a + a₁ u(0) the unknown is t = u(0) (α₀ = 0, α'₀ = a, β₀ = 1, β'₀ = a₁) while
    a₁ is at most :data:`SLOPE_UNKNOWN_ABOVE` in size, else t = u'(0), u(0) = (t − a)/a₁ (α₀ = −a/a₁, α'₀ = 0,
    β₀ = 1/a₁, β'₀ = 1): the same solution, without the cancellation of a large a₁.  Scalars or
    broadcastable arrays.

    Examples
    --------
    >>> [float(x) for x in march_start(0.5, 2.0)]           # unknown u(0)
    [0.0, 0.5, 1.0, 2.0]
    >>> [float(x) for x in march_start(0.5, 1e4)]           # a stiff feed plane: unknown u'(0)
    [-5e-05, 0.0, 0.0001, 1.0]
    """
    a, a1 = np.broadcast_arrays(np.asarray(a, dtype=float), np.asarray(a1, dtype=float))
    big = np.abs(a1) > SLOPE_UNKNOWN_ABOVE
    safe = np.where(big, a1, 1.0)
    return (np.where(big, -a / safe, 0.0), np.where(big, 0.0, a),
            np.where(big, 1.0 / safe, 1.0), np.where(big, 1.0, a1))


def march(e, f, a, a1, step: float, u_end):
    """Solve u'' = E u + F on m equal steps by the thesis' trapezoidal scheme (2.3.40-2.3.41).

    :math:`u'(ζ) = a + a_1 u(0) + ∫_0^ζ (E u + F) dζ` is integrated with the trapezoidal
    rule twice::

        u'_{n+1} = u'_n + Δ/2 (H_n + H_{n+1}),
        u_{n+1}  = [u_n + Δ u'_n + Δ²/4 (H_n + F_{n+1})] / (1 − Δ²/4 E_{n+1}),   H = E u + F,

    carrying :math:`u_n = α_n + β_n u(0)` with u(0) unknown (or u'(0), for a large a₁: see
    :func:`march_start`); the end condition :math:`u_m` = ``u_end`` fixes it and the profile
    follows by back-substitution.
    Like any shooting method it loses precision as :math:`β_m` grows (about
    :math:`e^{δ Re√E}`); it raises ValueError beyond a growth of 10¹⁰, which only very
    long bearings (L/D of order 20) or very large Λ reach.

    Parameters
    ----------
    e, f : complex arrays, shape (..., m+1)
        E and F at the nodes :math:`ζ_n = nΔ` (broadcastable against each other).
    a, a1 : float or arrays broadcastable to (...)
        Feed-plane constants of u'(0) = a + a₁ u(0).
    step : float
        Δ = δ/m.
    u_end : float
        u(δ).

    Returns
    -------
    ndarray, complex, shape (..., m+1)
        u at the nodes.

    Examples
    --------
    u'' = u with u'(0) = 0 and u(1) = 1 on ten steps, against the exact cosh ζ / cosh 1:

    >>> import numpy as np
    >>> zeta = np.linspace(0.0, 1.0, 11)
    >>> u = march(np.ones(11), np.zeros(11), a=0.0, a1=0.0, step=0.1, u_end=1.0)
    >>> np.round(u.real[[0, 5, 10]], 4), np.round(np.cosh(zeta[[0, 5, 10]]) / np.cosh(1.0), 4)
    (array([0.6476, 0.7304, 1.    ]), array([0.6481, 0.7308, 1.    ]))
    """
    e, f = np.broadcast_arrays(np.asarray(e, dtype=complex), np.asarray(f, dtype=complex))
    m = e.shape[-1] - 1
    if m < 1:
        raise ValueError(f"need at least one axial increment; got m = {m}")
    h = float(step)
    q = 0.25 * h * h
    shape = e.shape[:-1]
    al0, dal0, be0, dbe0 = march_start(a, a1)
    al = np.zeros(e.shape, dtype=complex)     # α_n
    be = np.zeros(e.shape, dtype=complex)     # β_n
    al[..., 0] = al0
    be[..., 0] = be0
    dal = np.broadcast_to(dal0.astype(complex), shape).copy()   # α'_n
    dbe = np.broadcast_to(dbe0.astype(complex), shape).copy()   # β'_n
    ha = e[..., 0] * al[..., 0] + f[..., 0]   # H_n, α part
    hb = e[..., 0] * be[..., 0]               # H_n, β part
    for k in range(m):
        ek, fk = e[..., k + 1], f[..., k + 1]
        den = 1.0 - q * ek
        al[..., k + 1] = (al[..., k] + h * dal + q * (ha + fk)) / den
        be[..., k + 1] = (be[..., k] + h * dbe + q * hb) / den
        ha_new = ek * al[..., k + 1] + fk
        hb_new = ek * be[..., k + 1]
        dal = dal + 0.5 * h * (ha + ha_new)
        dbe = dbe + 0.5 * h * (hb + hb_new)
        ha, hb = ha_new, hb_new
    growth = np.max(np.abs(be[..., m]), initial=0.0)
    if not np.isfinite(growth) or growth > _MAX_GROWTH:
        raise ill_conditioned_error(growth)
    u0 = (u_end - al[..., m]) / be[..., m]
    return al + be * u0[..., None]


def bicomplex_parts(channels):
    """Real components (x₀, x₁, x₂, x₃) of w = x₀ + i x₁ + j x₂ + ij x₃ from its channels.

    ``channels`` has the channel axis first (:math:`w_+`, :math:`w_−`), as returned by
    :func:`g_functions`.  Inverse of :func:`from_bicomplex_parts`.

    Examples
    --------
    >>> w = from_bicomplex_parts(1.0, 2.0, 3.0, 4.0)       # 1 + 2i + 3j + 4ij
    >>> tuple(float(x) for x in bicomplex_parts(w))
    (1.0, 2.0, 3.0, 4.0)
    """
    wp, wm = channels[0], channels[1]
    s, d = 0.5 * (wp + wm), 0.5 * (wp - wm)
    return s.real, s.imag, -d.imag, d.real


def from_bicomplex_parts(x0, x1, x2, x3):
    """Channels (:math:`w_+`, :math:`w_−`) (stacked on a leading axis) of w = x₀ + i x₁ + j x₂ + ij x₃.

    Examples
    --------
    The time unit j itself is −i in the forward channel and +i in the backward one (:data:`CHANNEL_J`):

    >>> from_bicomplex_parts(0.0, 0.0, 1.0, 0.0)
    array([0.-1.j, 0.+1.j])
    >>> from_bicomplex_parts(1.0, 2.0, 3.0, 4.0)
    array([ 5.-1.j, -3.+5.j])
    """
    x0, x1, x2, x3 = np.broadcast_arrays(*(np.asarray(x, dtype=float) for x in (x0, x1, x2, x3)))
    return np.stack([(x0 + x3) + 1j * (x1 - x2), (x0 - x3) + 1j * (x1 + x2)])


@dataclass(frozen=True)
class GFunctions:
    """G₀, G₁, G₂ at the axial nodes, for a batch of (Λ, γ) (eqs 2.3.12-2.3.14).

    Attributes
    ----------
    zeta : ndarray (m+1,)
        Nodes :math:`ζ_n = nδ/m`, feed plane (ζ = 0) to bearing end (ζ = δ).
    p0 : ndarray (m+1,)
        Concentric pressure P₀ at the nodes (2.3.23).
    g0 : complex ndarray (..., m+1)
        G₀ (complex in i only; ... is the broadcast shape of Λ and γ).
    g1, g2 : complex ndarrays (2, ..., m+1)
        G₁, G₂ in the channel representation (leading axis: +, −); see the
        module's introduction and :func:`bicomplex_parts`.
    step : float
        Δ = δ/m.

    Examples
    --------
    >>> import numpy as np
    >>> from gbcore.theory.feeding import feed_plane_solution
    >>> feed = feed_plane_solution(supply_pressure=5.0, length_to_diameter=1.0, feeding_parameter=1.0)
    >>> g = g_functions(feed, length_to_diameter=1.0, compressibility=1.0, gamma=0.5, increments=4)
    >>> g.zeta, g.g0.shape, g.g1.shape
    (array([0.  , 0.25, 0.5 , 0.75, 1.  ]), (5,), (2, 5))
    >>> round(float(g.integral(g.p0)), 4)
    1.6124
    """

    zeta: np.ndarray
    p0: np.ndarray
    g0: np.ndarray
    g1: np.ndarray
    g2: np.ndarray
    step: float

    def integral(self, values):
        """Trapezoidal :math:`∫_0^δ (·) dζ` over the last axis, the rule of the thesis' programme."""
        v = np.asarray(values)
        return self.step * (v.sum(axis=-1) - 0.5 * (v[..., 0] + v[..., -1]))


def g_functions(feed: FeedPlaneSolution, length_to_diameter: float, compressibility, gamma,
                increments: int = 10, squeeze_factor: float = 2.0) -> GFunctions:
    """G₀, G₁, G₂ by the thesis' step-by-step trapezoidal scheme (2.3.37-2.3.41), vectorised.

    Parameters
    ----------
    feed : FeedPlaneSolution
        Concentric feed-plane state from :func:`gbcore.theory.feeding.feed_plane_solution`.
    length_to_diameter : float
        δ = L/D (the dimensionless half-length).
    compressibility, gamma : float or arrays
        Λ (≥ 0) and γ (≥ 0), broadcast against each other.
    increments : int
        m, the number of axial steps (the thesis: 10).
    squeeze_factor : float
        κ (2 in the clean theory).

    Returns
    -------
    GFunctions

    Examples
    --------
    Three compressibility numbers at once; G₀ is 1 at the bearing end (ζ = δ):

    >>> import numpy as np
    >>> from gbcore.theory.feeding import feed_plane_solution
    >>> feed = feed_plane_solution(supply_pressure=5.0, length_to_diameter=1.0, feeding_parameter=1.0)
    >>> g = g_functions(feed, length_to_diameter=1.0, compressibility=[0.5, 1.0, 2.0], gamma=0.5)
    >>> g.g0.shape, g.g1.shape
    ((3, 11), (2, 3, 11))
    >>> np.round(g.g0[:, -1], 4)
    array([1.+0.j, 1.+0.j, 1.+0.j])
    """
    delta = check_positive("length_to_diameter L/D", length_to_diameter)
    m = check_integer("increments m", increments)
    lam, gam = np.broadcast_arrays(check_array("compressibility Λ", compressibility),
                                   check_array("gamma γ", gamma))
    zeta = np.linspace(0.0, delta, m + 1)
    p0 = feed.concentric_pressure(zeta, delta)
    step = delta / m
    a, a1 = feed.boundary_constants()
    lam_n, gam_n = lam[..., None], gam[..., None]      # broadcast against the ζ axis

    e0, f0 = ode_coefficients(0, p0, lam_n, gam_n)
    u0 = march(e0, f0, a, a1, step, 1.0)
    g0 = u0 / p0
    e1, f1 = ode_coefficients(1, p0, lam_n, gam_n, squeeze_factor=squeeze_factor)
    u1 = march(e1, f1, a, a1, step, 1.0)
    e2, f2 = ode_coefficients(2, p0, lam_n, gam_n, g0, squeeze_factor=squeeze_factor)
    u2 = march(e2, f2, 0.0, a1, step, 0.0)
    return GFunctions(zeta, p0, g0, u1 / p0, u2 / p0, step)
