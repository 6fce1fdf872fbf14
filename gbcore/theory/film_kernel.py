"""One compiled pass over (Λ, γ) points: the gas film's impedance Z̄ and its steady state together.

The numpy implementation in :mod:`gbcore.theory.film` and
:mod:`gbcore.theory.gfunctions` marches the three profiles of the
linearized-ph film (G₀, and G₁, G₂ in two channels, eqs 2.3.37-2.3.41)
as whole arrays, and the load inversion marches them again only to keep
G₀.  This module does the same arithmetic point by point in one
:func:`numba.njit` kernel (compiled once per machine, ``cache=True``):

* one march of G₀ per distinct Λ (consecutive points with the same Λ reuse
  it), giving the steady integrals :math:`A = (π/δ)∫(P_0 − G_0^r) dζ` and
  :math:`B = (π/δ)∫G_0^i dζ` (2.3.27-2.3.28, 2.3.31-2.3.32);
* when a load W̄ is given, ε₀ from the cubic in η = √(1 − ε₀²)
  (B² + W̄²)η³ − (B² − W̄²)η² + A²η − A² = 0 on (0, 1], solved in the
  kernel by Brent's method with the very steps, tolerances and iteration
  limit of :func:`scipy.optimize.brentq` (so it returns the same root);
* G₁ and G₂ in the forward and backward channels (they share one E, so
  one homogeneous solution β and one set of divisions serve both), the
  exact γ = 0 limit of the damping from the γ-derivative profile
  (P₀Y)'' = E₀ (P₀Y) + G₀ (it shares β with G₀), and the 2 × 2
  impedance Z̄ = K̄ + jγC̄ of eqs 2.3.29-2.3.36.

Same numbers as the numpy reference, bit for bit
------------------------------------------------
The kernel reproduces the reference's floating-point operations in the same
order: numpy's complex division (Smith's method with a reciprocal), numpy's
complex multiplication (fused multiply-add where this machine's numpy uses
it, detected once at import by :data:`NUMPY_FUSES_COMPLEX_MULTIPLY`), numpy's
pairwise summation of the trapezoidal rule, C ``pow`` where the reference
squares numpy scalars, and scipy's Brent iteration.  The tests hold the two
to 10⁻¹² over a wide sweep; on the machines this was built on they agree exactly.

The time unit j is Python's ``1j`` in Z̄, as in :func:`gbcore.theory.film.film_impedance`.

Examples
--------
>>> from gbcore.theory.film import FilmParameters
>>> from gbcore.theory.film_kernel import evaluate
>>> p = FilmParameters(supply_pressure=5.0, length_to_diameter=1.0,
...                    feeding_parameter=1.0)
>>> r = evaluate(p, [1.0], gamma=[0.5], eps0=0.1)
>>> r.impedance.shape
(1, 2, 2)
"""
from __future__ import annotations

import math
from dataclasses import dataclass
from functools import lru_cache

import numpy as np
from llvmlite import ir
from numba import njit, types
from numba.core import cgutils
from numba.extending import intrinsic

from .gfunctions import _MAX_GROWTH, ill_conditioned_error, march_start

__all__ = ["NUMPY_FUSES_COMPLEX_MULTIPLY", "FilmConstants", "KernelResult", "film_constants", "evaluate",
           "STATUS_OK", "STATUS_CANNOT_CARRY", "STATUS_NOT_CONVERGED"]

#: kernel status of a point: fine
STATUS_OK = 0
#: the film cannot carry the load there (ε_0 would reach 1)
STATUS_CANNOT_CARRY = 1
#: Brent's method did not converge in 100 iterations (never seen)
STATUS_NOT_CONVERGED = 2

#: smallest η (= √(1 − ε_0²)) of the load solve's bracket, as in eccentricity_for_load
_ETA_MIN = 1e-9
#: scipy.optimize.brentq's defaults kept by eccentricity_for_load
_XTOL = 1e-15
_RTOL = 4 * np.finfo(float).eps
_MAXITER = 100


# --------------------------------------------------------------------------- how numpy rounds here

def _numpy_fuses_complex_multiply() -> bool:
    """Whether numpy's complex multiply loop uses fused multiply-add on this machine.

    (1 + 2⁻²⁷)(1 − 2⁻²⁷) − 1·1 is −2⁻⁵⁴ when fused and 0 when each product is
    rounded first; numpy's SIMD loops fuse on CPUs with FMA.
    """
    a = np.full(16, complex(1.0 + 2.0**-27, 1.0))
    b = np.full(16, complex(1.0 - 2.0**-27, 1.0))
    re = (a * b).real
    return bool(np.all(re != 0.0))


#: True when numpy's complex multiplication rounds like fma(a_r, b_r, −a_i b_i) (FMA CPUs)
NUMPY_FUSES_COMPLEX_MULTIPLY = _numpy_fuses_complex_multiply()


@intrinsic
def _fma(typingctx, x, y, z):
    """x·y + z with one rounding (LLVM's llvm.fma.f64)."""
    sig = types.float64(types.float64, types.float64, types.float64)

    def codegen(context, builder, signature, args):
        fnty = ir.FunctionType(ir.DoubleType(), [ir.DoubleType()] * 3)
        fn = cgutils.get_or_insert_function(builder.module, fnty, "llvm.fma.f64")
        return builder.call(fn, args)

    return sig, codegen


_JIT = dict(cache=True, error_model="numpy")


@njit(inline="always", **_JIT)
def _cmul(ar, ai, br, bi, fused):
    """:math:`(a_r + i a_i)(b_r + i b_i)` as numpy's loop rounds it (fused or not)."""
    if fused:
        return _fma(ar, br, -(ai * bi)), _fma(ar, bi, ai * br)
    return ar * br - ai * bi, ar * bi + ai * br


@njit(inline="always", **_JIT)
def _cdiv(xr, xi, yr, yi):
    """:math:`(x_r + i x_i)/(y_r + i y_i)` as numpy's loop rounds it (Smith's method with a reciprocal)."""
    ar, ai = abs(yr), abs(yi)
    if ar >= ai:
        if ar == 0.0 and ai == 0.0:
            return xr / ar, xi / ar
        rat = yi / yr
        scl = 1.0 / (yr + yi * rat)
        return (xr + xi * rat) * scl, (xi - xr * rat) * scl
    rat = yr / yi
    scl = 1.0 / (yi + yr * rat)
    return (xr * rat + xi) * scl, (xi * rat - xr) * scl


@njit(inline="always", **_JIT)
def _pairwise_block(vr, vi, lo, n):
    """numpy's pairwise sum of (vr + i vi)[lo : lo + n/2] for n ≤ 128 doubles (one unrolled block)."""
    if n < 8:
        rr = -0.0
        ri = -0.0
        for k in range(lo, lo + n // 2):
            rr += vr[k]
            ri += vi[k]
        return rr, ri
    r0, r1, r2, r3 = vr[lo], vi[lo], vr[lo + 1], vi[lo + 1]
    r4, r5, r6, r7 = vr[lo + 2], vi[lo + 2], vr[lo + 3], vi[lo + 3]
    i = 8
    top = n - n % 8
    while i < top:
        k = lo + i // 2
        r0 += vr[k]
        r1 += vi[k]
        r2 += vr[k + 1]
        r3 += vi[k + 1]
        r4 += vr[k + 2]
        r5 += vi[k + 2]
        r6 += vr[k + 3]
        r7 += vi[k + 3]
        i += 8
    rr = (r0 + r2) + (r4 + r6)
    ri = (r1 + r3) + (r5 + r7)
    while i < n:
        k = lo + i // 2
        rr += vr[k]
        ri += vi[k]
        i += 2
    return rr, ri


@njit(**_JIT)
def _pairwise(vr, vi, n):
    """numpy's pairwise sum (CDOUBLE_pairwise_sum) of the first n/2 complex values (n counts doubles).

    Blocks of at most 128 doubles are summed with four complex accumulators;
    longer runs are halved (at a multiple of 8 doubles) and the halves added.
    The halving is walked with an explicit stack (numba cannot cache recursion).
    """
    if n <= 128:
        return _pairwise_block(vr, vi, 0, n)
    los = np.empty(64, dtype=np.int64)
    ns = np.empty(64, dtype=np.int64)
    state = np.zeros(64, dtype=np.int8)
    left_r = np.empty(64)
    left_i = np.empty(64)
    top = 0
    los[0] = 0
    ns[0] = n
    ret_r = 0.0
    ret_i = 0.0
    while top >= 0:
        lo, nn = los[top], ns[top]
        if nn <= 128:
            ret_r, ret_i = _pairwise_block(vr, vi, lo, nn)
            top -= 1
            continue
        n2 = nn // 2
        n2 -= n2 % 8
        if state[top] == 0:
            state[top] = 1
            top += 1
            los[top], ns[top], state[top] = lo, n2, 0
        elif state[top] == 1:
            left_r[top], left_i[top] = ret_r, ret_i
            state[top] = 2
            top += 1
            los[top], ns[top], state[top] = lo + n2 // 2, nn - n2, 0
        else:
            ret_r, ret_i = left_r[top] + ret_r, left_i[top] + ret_i
            top -= 1
    return ret_r, ret_i


@njit(inline="always", **_JIT)
def _integral(vr, vi, step):
    """Trapezoidal ∫_0^δ (·) dζ of the nodal values, as GFunctions.integral computes it."""
    n = vr.shape[0]
    sr, si = _pairwise(vr, vi, 2 * n)
    sr = 0.0 + sr
    si = 0.0 + si
    er = 0.5 * (vr[0] + vr[n - 1])
    ei = 0.5 * (vi[0] + vi[n - 1])
    return step * (sr - er), step * (si - ei)


# --------------------------------------------------------------------------- the march (2.3.40-2.3.41)

@njit(**_JIT)
def _prepare(lam_eff, rp0, b0, db0, h, q, hh, fused, er, ei, dcode, drat, dscl, br, bi):
    """:math:`E_n = 1 + iΛ_{eff}/P_0` at the nodes, the divisions by :math:`1 − Δ^2 E_n/4`, and :math:`β_n`
    (the homogeneous part).

    :math:`u_n = α_n + β_n t` (2.3.40-2.3.41), t = u(0) or u'(0) (β₀ = ``b0``, β₀′ = ``db0``:
    :func:`gbcore.theory.gfunctions.march_start`); β does not depend on the forcing F
    nor on the constant a, so every profile with the same E shares it.
    Returns :math:`|β_m|`, the growth the ill-conditioning check looks at.
    """
    n = rp0.shape[0]
    for k in range(n):
        er[k] = 1.0
        ei[k] = lam_eff * rp0[k]
    for k in range(1, n):
        yr = 1.0 - q * er[k]
        yi = 0.0 - q * ei[k]
        ar, ai = abs(yr), abs(yi)
        if ar >= ai:
            if ar == 0.0 and ai == 0.0:
                dcode[k] = 2.0
                drat[k] = ar
                dscl[k] = 0.0
            else:
                dcode[k] = 0.0
                rat = yi / yr
                drat[k] = rat
                dscl[k] = 1.0 / (yr + yi * rat)
        else:
            dcode[k] = 1.0
            rat = yr / yi
            drat[k] = rat
            dscl[k] = 1.0 / (yi + yr * rat)
    br[0] = b0
    bi[0] = 0.0
    dr, di = db0, 0.0
    hr, hi = _cmul(er[0], ei[0], b0, 0.0, fused)
    for k in range(n - 1):
        xr = (br[k] + h * dr) + q * hr
        xi = (bi[k] + h * di) + q * hi
        c = dcode[k + 1]
        rat = drat[k + 1]
        scl = dscl[k + 1]
        if c == 0.0:
            br[k + 1], bi[k + 1] = (xr + xi * rat) * scl, (xi - xr * rat) * scl
        elif c == 1.0:
            br[k + 1], bi[k + 1] = (xr * rat + xi) * scl, (xi * rat - xr) * scl
        else:
            br[k + 1], bi[k + 1] = xr / rat, xi / rat
        nr, ni = _cmul(er[k + 1], ei[k + 1], br[k + 1], bi[k + 1], fused)
        dr = dr + hh * (hr + nr)
        di = di + hh * (hi + ni)
        hr, hi = nr, ni
    return math.hypot(br[n - 1], bi[n - 1])


@njit(**_JIT)
def _profile(fr, fi, a0, da0, u_end, rp0, h, q, hh, fused, er, ei, dcode, drat, dscl, br, bi, ar_, ai_, gr, gi):
    """G = u/P₀ at the nodes for u'' = E u + F, u'(0) = a + a₁ u(0), :math:`u(δ) = u_{end}` (2.3.37-2.3.41).

    Marches :math:`α_n` (the particular part, from α₀ = ``a0``, α₀′ = ``da0``) with the
    prepared E, divisions and β, fixes the unknown from the end condition and
    back-substitutes; writes G into (gr, gi).
    """
    n = rp0.shape[0]
    ar_[0] = a0
    ai_[0] = 0.0
    dr, di = da0, 0.0
    hr, hi = _cmul(er[0], ei[0], a0, 0.0, fused)
    hr += fr[0]
    hi += fi[0]
    for k in range(n - 1):
        sr = hr + fr[k + 1]
        si = hi + fi[k + 1]
        xr = (ar_[k] + h * dr) + q * sr
        xi = (ai_[k] + h * di) + q * si
        c = dcode[k + 1]
        rat = drat[k + 1]
        scl = dscl[k + 1]
        if c == 0.0:
            ar_[k + 1], ai_[k + 1] = (xr + xi * rat) * scl, (xi - xr * rat) * scl
        elif c == 1.0:
            ar_[k + 1], ai_[k + 1] = (xr * rat + xi) * scl, (xi * rat - xr) * scl
        else:
            ar_[k + 1], ai_[k + 1] = xr / rat, xi / rat
        nr, ni = _cmul(er[k + 1], ei[k + 1], ar_[k + 1], ai_[k + 1], fused)
        nr += fr[k + 1]
        ni += fi[k + 1]
        dr = dr + hh * (hr + nr)
        di = di + hh * (hi + ni)
        hr, hi = nr, ni
    u0r, u0i = _cdiv(u_end - ar_[n - 1], 0.0 - ai_[n - 1], br[n - 1], bi[n - 1])
    for k in range(n):
        pr, pi = _cmul(br[k], bi[k], u0r, u0i, fused)
        gr[k] = (ar_[k] + pr) * rp0[k]
        gi[k] = (ai_[k] + pi) * rp0[k]


@njit(inline="always", **_JIT)
def _cubic(x, aa, bb, ww):
    return ((bb + ww) * x - (bb - ww)) * x * x + aa * x - aa


@njit(**_JIT)
def _brent(aa, bb, ww, xa, xb, xtol, rtol, maxiter):
    """Brent's root of the load cubic on [xa, xb], step for step scipy.optimize.brentq (Zeros/brentq.c)."""
    xpre, xcur = xa, xb
    xblk = 0.0
    fblk = 0.0
    spre = 0.0
    scur = 0.0
    fpre = _cubic(xpre, aa, bb, ww)
    fcur = _cubic(xcur, aa, bb, ww)
    if fpre == 0.0:
        return xpre, True
    if fcur == 0.0:
        return xcur, True
    if math.copysign(1.0, fpre) == math.copysign(1.0, fcur):
        return 0.0, False
    for _ in range(maxiter):
        if fpre != 0.0 and fcur != 0.0 and math.copysign(1.0, fpre) != math.copysign(1.0, fcur):
            xblk = xpre
            fblk = fpre
            spre = xcur - xpre
            scur = spre
        if abs(fblk) < abs(fcur):
            xpre = xcur
            xcur = xblk
            xblk = xpre
            fpre = fcur
            fcur = fblk
            fblk = fpre
        delta = (xtol + rtol * abs(xcur)) / 2
        sbis = (xblk - xcur) / 2
        if fcur == 0.0 or abs(sbis) < delta:
            return xcur, True
        if abs(spre) > delta and abs(fcur) < abs(fpre):
            if xpre == xblk:
                stry = -fcur * (xcur - xpre) / (fcur - fpre)
            else:
                dpre = (fpre - fcur) / (xpre - xcur)
                dblk = (fblk - fcur) / (xblk - xcur)
                stry = -fcur * (fblk * dblk - fpre * dpre) / (dblk * dpre * (fblk - fpre))
            lim = abs(spre)
            other = 3 * abs(sbis) - delta
            if not (lim < other):
                lim = other
            if 2 * abs(stry) < lim:
                spre = scur
                scur = stry
            else:
                spre = sbis
                scur = sbis
        else:
            spre = sbis
            scur = sbis
        xpre = xcur
        fpre = fcur
        if abs(scur) > delta:
            xcur += scur
        else:
            xcur += delta if sbis > 0 else -delta
        fcur = _cubic(xcur, aa, bb, ww)
    return xcur, False


# --------------------------------------------------------------------------- the kernel

@njit(**_JIT)
def _film_points(lam, gam, ecc, npt, load_mode, want_z, pow_square, prof, consts):
    """Steady integrals, ε₀ and (optionally) Z̄ at every point; see :func:`evaluate`.

    ``lam``, ``gam``, ``ecc`` hold ``npt`` values or one (broadcast to every
    point); ``ecc`` is ε₀ (``load_mode`` False) or W̄ (``load_mode`` True).
    ``prof`` = (P₀, −P₀², 1/P₀) at the nodes; ``consts`` = (α₀, α₀′, Δ, ∫P₀ dζ, κ,
    π/δ, concentric, frozen, fused, 2.0, growth limit, β₀, β₀′) (see :class:`FilmConstants`).

    Returns (K̄ and C̄ stacked (2, n, 2, 2), Z̄ (n, 2, 2), (A, B, ε₀) (3, npt),
    status (npt,), largest growth of the G₀ march, of the G₁/G₂ march, a
    bit mask of invalid inputs (1 Λ, 2 ε₀ or W̄, 4 γ), the largest status,
    the largest ε₀, and whether each point's march was ill-conditioned (npt,)).
    """
    a0, da0, h, ip0, kappa, kpd = consts[0], consts[1], consts[2], consts[3], consts[4], consts[5]
    max_growth = consts[10]
    b0, db0 = consts[11], consts[12]
    ill0 = False
    concentric = consts[6] != 0.0
    frozen = 0.0 if consts[7] != 0.0 else 1.0
    fused = consts[8] != 0.0
    two = consts[9]
    q = 0.25 * h * h
    hh = 0.5 * h
    n = prof.shape[1]
    neg_p0sq = prof[1]
    rp0 = prof[2]
    lam_all = lam.shape[0] == npt
    gam_all = gam.shape[0] == npt
    ecc_all = ecc.shape[0] == npt

    nz = npt if want_z else 0
    kc = np.empty((2, nz, 2, 2))
    zz = np.empty((nz, 2, 2), dtype=np.complex128)
    steady = np.empty((3, npt))
    status = np.zeros(npt, dtype=np.int8)
    ill = np.zeros(npt, dtype=np.bool_)

    work = np.zeros((23, n))
    zero_f = work[0]
    # G_0 (and Y): E_0, its divisions and β, and G_0 itself
    e0r, e0i, d0c, d0r, d0s, b0r, b0i, g0r, g0i = (work[1], work[2], work[3], work[4], work[5], work[6],
                                                   work[7], work[8], work[9])
    # one channel of G_1, G_2
    e1r, e1i, d1c, d1r, d1s, b1r, b1i, f2r, f2i = (work[10], work[11], work[12], work[13], work[14],
                                                   work[15], work[16], work[17], work[18])
    wr, wi, gr, gi = work[19], work[20], work[21], work[22]    # α and profile work

    bad = 0
    worst_status = 0
    eps_max = 0.0
    g0max = 0.0
    g1max = 0.0
    g0nan = False
    g1nan = False
    ig0r = ig0i = 0.0
    a_int = b_int = 0.0
    eps_l = 0.0
    st = 0
    lprev = 0.0
    wprev = 0.0
    for p in range(npt):
        lp = lam[p if lam_all else 0]
        ep = ecc[p if ecc_all else 0]
        if not (lp >= 0.0 and lp < math.inf):
            bad |= 1
        if load_mode:
            if not (ep >= 0.0 and ep < math.inf):
                bad |= 2
        elif not (ep >= 0.0 and ep < 1.0):
            bad |= 2
        fresh = p == 0 or lp != lprev
        if fresh:
            g = _prepare(lp, rp0, b0, db0, h, q, hh, fused, e0r, e0i, d0c, d0r, d0s, b0r, b0i)
            ill0 = not (g <= max_growth)
            if math.isnan(g):
                g0nan = True
            elif g > g0max:
                g0max = g
            _profile(neg_p0sq, zero_f, a0, da0, 1.0, rp0, h, q, hh, fused, e0r, e0i, d0c, d0r, d0s, b0r, b0i,
                     wr, wi, g0r, g0i)
            ig0r, ig0i = _integral(g0r, g0i, h)
            a_int = kpd * (ip0 - ig0r)
            b_int = kpd * ig0i
        if ill0:
            ill[p] = True
        steady[0, p] = a_int
        steady[1, p] = b_int
        if load_mode:
            if fresh or ep != wprev:
                st = STATUS_OK
                eta = 1.0
                aa = math.pow(a_int, two)
                bb = math.pow(b_int, two)
                ww = math.pow(ep, two)
                if ww != 0.0:
                    if _cubic(_ETA_MIN, aa, bb, ww) >= 0.0:
                        st = STATUS_CANNOT_CARRY
                        eta = _ETA_MIN
                    else:
                        eta, ok = _brent(aa, bb, ww, _ETA_MIN, 1.0, _XTOL, _RTOL, _MAXITER)
                        if not ok:
                            st = STATUS_NOT_CONVERGED
                t = 1.0 - eta * eta
                if t < 0.0:
                    t = 0.0
                elif t > 1.0:
                    t = 1.0
                eps_l = math.sqrt(t)
            eps_p = eps_l
            status[p] = st
            if st > worst_status:
                worst_status = st
        else:
            eps_p = ep
        lprev = lp
        wprev = ep
        steady[2, p] = eps_p
        if eps_p > eps_max:
            eps_max = eps_p
        if not want_z:
            continue

        # ---- G_1, G_2 in the forward (+, j = −i) and backward (−, j = +i) channels
        gp = gam[p if gam_all else 0]
        if not (gp >= 0.0 and gp < math.inf):
            bad |= 4
        kgl = (kappa * gp) * lp
        s1r = s1i = d1r_ = d1i_ = 0.0
        s2r = s2i = d2r_ = d2i_ = 0.0
        for ch in range(2):
            lam_eff = lp - kgl if ch == 0 else lp + kgl
            g = _prepare(lam_eff, rp0, b0, db0, h, q, hh, fused, e1r, e1i, d1c, d1r, d1s, b1r, b1i)
            if not (g <= max_growth):
                ill[p] = True
            if math.isnan(g):
                g1nan = True
            elif g > g1max:
                g1max = g
            _profile(neg_p0sq, zero_f, a0, da0, 1.0, rp0, h, q, hh, fused, e1r, e1i, d1c, d1r, d1s, b1r, b1i,
                     wr, wi, gr, gi)
            i1r, i1i = _integral(gr, gi, h)
            c = -kgl if ch == 0 else kgl
            for k in range(n):
                f2r[k] = c * g0r[k]
                f2i[k] = c * g0i[k]
            _profile(f2r, f2i, 0.0, 0.0, 0.0, rp0, h, q, hh, fused, e1r, e1i, d1c, d1r, d1s, b1r, b1i,
                     wr, wi, gr, gi)
            i2r, i2i = _integral(gr, gi, h)
            if ch == 0:
                s1r, s1i, d1r_, d1i_ = i1r, i1i, i1r, i1i
                s2r, s2i, d2r_, d2i_ = i2r, i2i, i2r, i2i
            else:
                s1r, s1i = 0.5 * (s1r + i1r), 0.5 * (s1i + i1i)
                d1r_, d1i_ = 0.5 * (d1r_ - i1r), 0.5 * (d1i_ - i1i)
                s2r, s2i = 0.5 * (s2r + i2r), 0.5 * (s2i + i2i)
                d2r_, d2i_ = 0.5 * (d2r_ - i2r), 0.5 * (d2i_ - i2i)
        # bicomplex parts: i-real / i-imaginary, each (real part) + j (j part)
        g1r, g1i = s1r, s1i
        g2r, g2i = s2r, s2i
        if gp == 0.0:
            # exact γ → 0 limit of the j parts / γ: dG_1/dγ = jκΛY, dG_2/dγ = −ijκΛY
            _profile(g0r, g0i, 0.0, 0.0, 0.0, rp0, h, q, hh, fused, e0r, e0i, d0c, d0r, d0s, b0r, b0i,
                     wr, wi, gr, gi)
            yr, yi = _integral(gr, gi, h)
            kl = kappa * lp
            yr = yr * kl
            yi = yi * kl
            g1r_j, g1i_j, g2r_j, g2i_j = yr, yi, yi, -yr
        else:
            g1r_j = (-d1i_) / gp
            g1i_j = d1r_ / gp
            g2r_j = (-d2i_) / gp
            g2i_j = d2r_ / gp

        # ---- eqs 2.3.33-2.3.36
        e = 0.0 if concentric else eps_p
        e2 = e * e
        eta = math.sqrt(1.0 - e2)
        eta2 = math.pow(eta, two) if pow_square else eta * eta
        c_xx = kpd / (eta * (1.0 + eta))
        c_t = kpd / (1.0 + eta)
        cp = frozen * (1.0 + eta - eta2) / eta2
        cg = frozen * e2 * (1.0 + 2.0 * eta) / (eta2 * (1.0 + eta))
        cyx = frozen * e2 / (eta * (1.0 + eta))
        m_ct = -c_t
        k00 = c_xx * (cp * ip0 - g1r - cg * ig0r)
        c00 = c_xx * (-g1r_j)
        k01 = m_ct * (g2r / eta + ig0i)
        c01 = m_ct * (g2r_j / eta)
        k10 = c_t * (g1i + cyx * ig0i)
        c10 = c_t * g1i_j
        k11 = c_t * (g2i + (ip0 - ig0r) / eta)
        c11 = c_t * g2i_j
        kc[0, p, 0, 0], kc[0, p, 0, 1], kc[0, p, 1, 0], kc[0, p, 1, 1] = k00, k01, k10, k11
        kc[1, p, 0, 0], kc[1, p, 0, 1], kc[1, p, 1, 0], kc[1, p, 1, 1] = c00, c01, c10, c11
        zz[p, 0, 0] = complex(k00, gp * c00)
        zz[p, 0, 1] = complex(k01, gp * c01)
        zz[p, 1, 0] = complex(k10, gp * c10)
        zz[p, 1, 1] = complex(k11, gp * c11)
    if g0nan:
        g0max = math.nan
    if g1nan:
        g1max = math.nan
    return kc, zz, steady, status, g0max, g1max, bad, worst_status, eps_max, ill


# --------------------------------------------------------------------------- Python side

@dataclass(frozen=True, eq=False)
class FilmConstants:
    """What the kernel needs of one film (everything that does not depend on Λ, γ, ε₀).

    Attributes
    ----------
    profiles : ndarray (3, m+1)
        P₀ at the nodes :math:`ζ_n = nδ/m` (2.3.23, exactly as
        :func:`gbcore.theory.gfunctions.g_functions` computes it), −P₀² (the
        forcing F of G₀ and G₁, 2.3.37) and 1/P₀ (numpy's complex division
        by a real P₀ multiplies by it).
    packed : ndarray (13,)
        (α₀, α₀′, Δ, ∫P₀ dζ, κ, π/δ, concentric, frozen, fused, 2.0, growth limit, β₀, β₀′): the
        start of the march for the feed-plane condition u'(0) = a + a₁ u(0) (2.3.39; α of the
        profiles forced with the constant a, β of every profile, from
        :func:`gbcore.theory.gfunctions.march_start`), the step, the trapezoidal
        :math:`∫_0^δ P_0 dζ`, the squeeze factor, π/δ, the film model's switches
        (:class:`gbcore.theory.film.FilmModel`; the choked-flow hypothesis only
        changes the feed solution), whether numpy fuses complex products here,
        the exponent 2 of C ``pow`` (read at run time so that the compiler
        cannot turn pow(x, 2) into x·x), and the largest growth of the march
        accepted (``gbcore.theory.gfunctions._MAX_GROWTH``).

    Examples
    --------
    >>> from gbcore.theory.film import FilmParameters
    >>> from gbcore.theory.film_kernel import film_constants
    >>> c = film_constants(FilmParameters(supply_pressure=5.0, length_to_diameter=1.0,
    ...                                   feeding_parameter=1.0))
    >>> c.profiles.shape, c.packed.shape
    ((3, 11), (13,))
    >>> print(c.profiles[0, [0, -1]].round(4))    # P_0 at the feed plane and at the end
    [2.1032 1.    ]
    """

    profiles: np.ndarray
    packed: np.ndarray


@lru_cache(maxsize=256)
def film_constants(params) -> FilmConstants:
    """The :class:`FilmConstants` of a :class:`gbcore.theory.film.FilmParameters` (cached).

    Examples
    --------
    >>> from gbcore.theory.film import FilmParameters
    >>> from gbcore.theory.film_kernel import film_constants
    >>> p = FilmParameters(supply_pressure=5.0, length_to_diameter=1.0, feeding_parameter=1.0)
    >>> c = film_constants(p)
    >>> c.profiles.shape                          # P_0, -P_0**2, 1/P_0 at the m + 1 = 11 nodes
    (3, 11)
    >>> film_constants(p) is c                    # cached per film
    True"""
    feed = params.feed_solution()
    delta = float(params.length_to_diameter)
    m = int(params.increments)
    v = params.film_model
    zeta = np.linspace(0.0, delta, m + 1)
    p0 = feed.concentric_pressure(zeta, delta)
    step = delta / m
    ip0 = step * (p0.sum(axis=-1) - 0.5 * (p0[..., 0] + p0[..., -1]))
    a0, da0, b0, db0 = (float(x) for x in march_start(*feed.boundary_constants()))
    packed = np.array([a0, da0, step, ip0, float(v.squeeze_factor), math.pi / params.length_to_diameter,
                       1.0 if v.concentric_coefficients else 0.0, 1.0 if v.frozen_film else 0.0,
                       1.0 if NUMPY_FUSES_COMPLEX_MULTIPLY else 0.0, 2.0, _MAX_GROWTH, b0, db0])
    profiles = np.stack([p0, -p0**2, 1.0 / p0])
    profiles.setflags(write=False)
    packed.setflags(write=False)
    return FilmConstants(profiles, packed)


@dataclass(frozen=True, eq=False)
class KernelResult:
    """What one kernel pass returns, flat over the points (n = number of points).

    Attributes
    ----------
    stiffness, damping : ndarray (n, 2, 2) or (0, 2, 2)
        K̄ and C̄ (eqs 2.3.29-2.3.36); empty when the impedance was not asked for.
    impedance : complex ndarray (n, 2, 2) or (0, 2, 2)
        Z̄ = K̄ + jγC̄, Python's 1j the time unit j.
    steady_a, steady_b : ndarray (n,)
        :math:`A = (π/δ)∫(P_0 − G_0^r) dζ` and :math:`B = (π/δ)∫G_0^i dζ`, so that
        :math:`f_{r0} = ε_0 A/(η(1+η))` and :math:`f_{t0} = ε_0 B/(1+η)` (2.3.27-2.3.28).
    eccentricity : ndarray (n,)
        ε₀: the one given, or the one that carries the load.
    status : int8 ndarray (n,)
        :data:`STATUS_OK`, :data:`STATUS_CANNOT_CARRY` or :data:`STATUS_NOT_CONVERGED`.

    Examples
    --------
    >>> from gbcore.theory.film import FilmParameters
    >>> from gbcore.theory.film_kernel import evaluate
    >>> p = FilmParameters(supply_pressure=5.0, length_to_diameter=1.0, feeding_parameter=1.0)
    >>> r = evaluate(p, [0.5, 1.0, 2.0], gamma=0.5, eps0=0.1)
    >>> r.impedance.shape, r.eccentricity.shape
    ((3, 2, 2), (3,))
    >>> print(r.stiffness[0].round(4))            # K̄ at Λ = 0.5
    [[ 1.6462  0.0555]
     [-0.0558  1.6217]]
    >>> print(r.steady_a.round(4))
    [3.2106 3.2361 3.3293]
    """

    stiffness: np.ndarray
    damping: np.ndarray
    impedance: np.ndarray
    steady_a: np.ndarray
    steady_b: np.ndarray
    eccentricity: np.ndarray
    status: np.ndarray


def _flat(x: np.ndarray, shape: tuple) -> np.ndarray:
    """x as a flat float array: all its points if it has the full shape, one value if it has one."""
    if x.shape == shape or x.size == 1:
        return np.ascontiguousarray(x, dtype=float).reshape(-1)
    return np.ascontiguousarray(np.broadcast_to(x, shape), dtype=float).reshape(-1)


def _shape(a: tuple, b: tuple, c: tuple) -> tuple:
    """The broadcast shape of three shapes (quick when they are equal or scalar)."""
    if (b == a or b == ()) and (c == a or c == ()):
        return a
    return np.broadcast_shapes(a, b, c)


def _run(c: FilmConstants, lam, gam, ecc, load_mode: bool, impedance: bool, on_invalid, strict: bool = True):
    """The kernel on float arrays (scalars broadcast), with the error checks; (shape, raw tuple of _film_points).

    A single point given as scalars (broadcast shape ()) is what the numpy
    engine computes with numpy scalars, squaring η with C ``pow``: the kernel
    is told so.  With ``strict`` False an ill-conditioned march is not raised:
    its points are flagged in the last output (and their values are not to be used).
    """
    shape = _shape(lam.shape, gam.shape, ecc.shape)
    out = _film_points(_flat(lam, shape), _flat(gam, shape), _flat(ecc, shape), math.prod(shape), load_mode,
                       impedance, shape == (), c.profiles, c.packed)
    if out[6]:
        if on_invalid is not None:
            on_invalid()
        raise ValueError("film kernel: Λ, γ and W̄ must be finite and >= 0, ε_0 in [0, 1)")
    if strict:
        for growth in (out[4], out[5]):
            if not math.isfinite(growth) or growth > _MAX_GROWTH:
                raise ill_conditioned_error(growth)
    return shape, out


def evaluate(params, compressibility, gamma=0.0, eps0=None, load=None, impedance: bool = True,
             on_invalid=None) -> KernelResult:
    """One kernel pass over broadcast (Λ, γ, ε₀ or W̄) points, flattened.

    The engine of :mod:`gbcore.theory.film` (``engine="kernel"``) and of
    :class:`gbcore.theory.stability.LoadedFilm`.

    Parameters
    ----------
    params : gbcore.theory.film.FilmParameters
    compressibility, gamma : float or arrays
        Λ ≥ 0 and γ ≥ 0 (γ is ignored unless ``impedance``).
    eps0 : float or array, optional
        ε₀ in [0, 1).
    load : float or array, optional
        W̄ ≥ 0 instead: ε₀ solves the load cubic at each point.
    impedance : bool
        Compute K̄, C̄ and Z̄ (otherwise only the steady integrals and ε₀).
    on_invalid : callable, optional
        Called with no argument when some input is out of range (negative or
        not finite, ε₀ ≥ 1), before anything else is reported; it should
        raise the caller's own message.  Without it a generic ValueError is raised.

    Returns
    -------
    KernelResult (flat; reshape to the broadcast shape of the inputs)

    Raises
    ------
    ValueError
        For invalid inputs (see ``on_invalid``) and for the shooting scheme's
        ill-conditioning (growth of the homogeneous solution beyond 10¹⁰),
        with the message of :func:`gbcore.theory.gfunctions.march`.  Points
        where the film cannot carry the load are *flagged* in ``status``, not
        raised: the callers word that error.

    Examples
    --------
    >>> from gbcore.theory.film import FilmParameters
    >>> from gbcore.theory.film_kernel import evaluate
    >>> p = FilmParameters(supply_pressure=5.0, length_to_diameter=1.0, feeding_parameter=1.0)
    >>> r = evaluate(p, 1.0, gamma=0.5, eps0=0.1)
    >>> print(r.impedance[0].round(4))            # Z̄ = K̄ + jγC̄ at one point
    [[ 1.6698+0.1042j  0.1036-0.0321j]
     [-0.1042+0.0319j  1.6451+0.1036j]]

    Given a load W̄ instead of ε₀, the kernel finds the eccentricity that carries it:

    >>> r = evaluate(p, 1.0, load=[0.1, 0.5], impedance=False)
    >>> print(r.eccentricity.round(4), r.status)
    [0.0615 0.2889] [0 0]
    """
    lam = np.asarray(compressibility, dtype=float)
    gam = np.asarray(gamma, dtype=float) if impedance else lam
    load_mode = load is not None
    ecc = np.asarray(load if load_mode else (0.0 if eps0 is None else eps0), dtype=float)
    _, (kc, zz, steady, status, *_rest) = _run(film_constants(params), lam, gam, ecc, load_mode, bool(impedance),
                                                on_invalid)
    return KernelResult(kc[0], kc[1], zz, steady[0], steady[1], steady[2], status)
