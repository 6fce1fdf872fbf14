"""Ledger: the stability analysis of chapter 3 (Figs 3.3.1, 3.3.3, section 3.4, the analytical statements of 4.1, 6.1, 7).

Every claim is judged by the clean theory and by the reconstructed thesis program
(:mod:`gbcore.thesis.program`, choked flow without √k and coefficients at ε₀ → 0); the
printout fit (the program with κ fitted to Fig. 3.3.1's ERROR column) judges every claim
it was not fitted to.  The printout's γ column is the evidence for the coefficients at
ε₀ → 0, and its ERROR column is what κ was fitted to; the printout's thresholds are where
that column changes sign.  Everything else here is out of sample for all three models.

Examples
--------
>>> from gbcore.ledger.registry import declared
>>> ids = [c.id for c in declared("stability")]
>>> len(ids) > 10, ids[0]
(True, 'stability.printout.gamma')
"""
from __future__ import annotations

import math
from functools import lru_cache
from types import SimpleNamespace

import numpy as np

from ...theory import stability as st
from ...thesis import maps as ds
from ...thesis import full_film as ff
from ...thesis import printout as po
from ...thesis import program
from ...thesis.cases import DESIGN_ROTOR_MASS
from ..registry import Judge, declare, row

_film_model = program.film_model_of

# ----------------------------------------------------------------------------------------- Fig. 3.3.1

_GAMMA_WHY = "γ printed to 3 decimals (±0.0005); the printed ε0 fed in moves it by < 0.0001"
_ROWS = [(i, j) for i, b in enumerate(po.PRINTOUT) for j in range(len(b.compressibility))]


def _gamma_column(model: str) -> list:
    v = _film_model(model)
    return [float(po.compare(v, i).gamma[j]) for i, j in _ROWS]


def _error_column(model: str) -> list:
    v = _film_model(model)
    return [float(po.compare(v, i).error[j]) for i, j in _ROWS]


_KAPPA = po.fit_squeeze_factor


def _kappa_fit(model: str) -> list:
    return _error_column(model)


def _printout_thresholds():
    """The two thresholds of Fig. 3.3.1, one per support stiffness of the printout."""
    for _i, _tag, _tol in ((0, "kp10", 0.001), (1, "kp4", 0.0035)):
        _b = po.PRINTOUT[_i]
        yield row(f"stability.printout.{_tag}.threshold",
            lambda model, i=_i: (ff.design_first_onset(po.PRINTOUT[i].support_stiffness, 10.0)[0] if model == "full film"
                                 else po.own_threshold(_film_model(model), i).compressibility),
            source=f"Fig. 3.3.1 (K̄p = {_b.support_stiffness:g}, C̄p = 10)",
            quote=f"THRESHOLD (between Λ = {_b.threshold_between[0]:.2f} and {_b.threshold_between[1]:.2f})",
            thesis=po.printed_threshold(_i), tolerance=_tol, tolerance_kind="absolute",
            why="the printed ERROR column interpolated linearly to its sign change (the quadratic through three rows "
                "moves it by < 0.0003); ε0 fed in to 3 decimals moves it by "
                + ("about 0.0004: together < 0.001" if _i == 0 else "about 0.003 (ERROR rises slowly here): together < 0.0035"),
            ocr="reconstructed",
            ocr_note="the printout prints no threshold number, only the word THRESHOLD between two rows; the value is "
                     "the printed ERROR column interpolated to zero" + ("" if _i == 0 else ", through the last ERROR, "
                     "whose exponent the OCR lost ('7.1954aJ'), read as +7.1954e-03 (+7.1954e-02 would put it at 1.121)"),
            expect="differs",
            note="the clean theory's own threshold (ε0 from W̄ = 0.2) lies 0.012 above the printout's: inside the "
                 "printed bracket 0.95-1.00, outside the interpolated value" if _i == 0 else
                 "the clean film is stiffer (K̄ 1.60 against the thesis' 1.43) and puts the onset beyond the printed "
                 "bracket 1.10-1.20",
            models={"thesis program": Judge("differs", "the program (κ = 2) puts the onset too early, "
                                                       + ("below the bracket 0.95-1.00" if _i == 0 else
                                                          "inside the bracket 1.10-1.20 but below its interpolation")),
                    "full film": Judge("differs", "the full film's onset: " + (
                        "0.975, inside the printed bracket 0.95-1.00 but 0.008 above the interpolated value" if _i == 0
                        else "1.317, beyond the printed bracket 1.10-1.20, as the clean theory's"))},
            replaces=(f"stability.printout.fit.{_tag}.threshold",))

# ----------------------------------------------------------------------------------------- section 3.3


def _low_speed(model: str) -> tuple[str, bool]:
    v = _film_model(model)
    bad, n = [], 0
    for ps in (2.0, 5.0, 10.0):
        for kp in (0.3, 1.0, 3.0, 10.0):
            for cp in (0.0, 1.0, 10.0):
                ts = ds.speed_line(ps, kp, cp, film_model=v)
                n += 1
                if ts and ts[0].kind != "onset":
                    bad.append(f"P̄s = {ps:g}, K̄p = {kp:g}, C̄p = {cp:g}")
    lo = ds.LAMBDA_RANGE[0]
    return ((f"stable at Λ = {lo:g} on all {n} supports (the first threshold of every speed line is an onset)"
             if not bad else f"unstable at Λ = {lo:g} on {len(bad)} of {n}: {'; '.join(bad[:3])}"), not bad)


def _lund_gaps(model: str) -> dict:
    """Relative gap of Lund's threshold parameter (Fig. 3.3.3) between the model and the clean theory."""
    out = {}
    for ps, eps in ((2.0, 0.1), (5.0, 0.1), (2.0, 0.5)):
        lam, _, ref = ds.lund_check(ps, eps)
        _, _, mod = ds.lund_check(ps, eps, film_model=_film_model(model))
        ok = np.isfinite(ref) & np.isfinite(mod)
        out[(ps, eps)] = (lam[ok], np.abs(mod[ok] / ref[ok] - 1.0))
    return out


def _lund(model: str) -> tuple[str, bool]:
    g = _lund_gaps(model)
    med = {k: float(np.median(v[1])) for k, v in g.items()}
    lam5, gap5 = g[(2.0, 0.5)]
    low = gap5[lam5 <= 2.0]
    considerable = low.size > 0 and float(low.max()) >= 0.25 and float(low.max()) > float(gap5[-1])
    holds = med[(2.0, 0.1)] <= 0.10 and med[(5.0, 0.1)] <= 0.10 and considerable
    return (f"median gap to Lund's stand-in: P̄s = 2, ε0 = 0.1: {100 * med[(2.0, 0.1)]:.1f} %; P̄s = 5, ε0 = 0.1: "
            f"{100 * med[(5.0, 0.1)]:.1f} %; P̄s = 2, ε0 = 0.5: largest {100 * (low.max() if low.size else 0):.0f} % "
            f"at Λ ≤ 2, {100 * gap5[-1]:.0f} % at Λ = {lam5[-1]:g}", holds)


# ------------------------------------------------------------------------------------ section 3.4.3


def _upper_at(kp: float, film_model, ps: float = 5.0, cp: float = 1.0) -> float:
    for c in ds.boundaries(ps, cp, film_model=film_model):
        if c.label == "upper":
            o = np.argsort(c.support_stiffness)
            return float(np.interp(math.log(kp), np.log(c.support_stiffness[o]), c.compressibility[o]))
    raise ValueError(f"no upper boundary at C̄p = {cp:g}")


def _crossover(model: str) -> float:
    if model == "full film":
        return ff.fold_stiffness(5.0, 1.0, "lower")
    return ds.fold_stiffness(5.0, 1.0, "lower", film_model=_film_model(model))


def _upper(model: str) -> float:
    return _upper_at(_crossover(model), _film_model(model))


def _upper_below_035(model: str) -> list:
    """[min, max] of the upper boundary's Λ over K̄p from the map's 0.1 to the thesis' 0.35 (P̄s = 5, C̄p = 1).

    The full film's is the first onset on four speed lines (below the crossover the upper boundary is the first
    threshold of each)."""
    if model == "full film":
        lam = [ff.design_first_onset(float(k), 1.0)[0] for k in np.geomspace(ds.KP_RANGE[0], 0.35, 4)]
    else:
        lam = [_upper_at(k, _film_model(model)) for k in np.geomspace(ds.KP_RANGE[0], 0.35, 12)]
    return [min(lam), max(lam)]


def _rigid_threshold(model: str) -> float:
    if model == "full film":
        return ff.design_first_onset(math.inf, 0.0)[0]
    lf = ds.loaded_film(5.0, _film_model(model))
    found = [t for t in st.thresholds(lf, st.SupportedRotor(DESIGN_ROTOR_MASS, 0.1, math.inf, 0.0), (0.2, 5.0))
             if t.whirl == "forward" and t.kind == "onset"]
    return found[0].compressibility


_S343 = ("for values of K̄p below about 0.35 the speed of the rotor is limited by the upper threshold boundary i.e. "
         "Λ ≈ 4. Above K̄p = 0.35 the speed is limited by the lower threshold boundary and as K̄p → ∞ (fixed bearing) "
         "the value becomes asymptotic at about Λ = 1.0. The threshold is thus increased by a factor of about 4.")


# ------------------------------------------------------------------------------------ section 4.1

_FULL_S41 = {2.0: Judge("agrees", "23.9: at P̄s = 2 the bearing runs eccentric (ε0 = 0.33 at the fold), and the "
                                   "full film's lower boundary folds back at K̄p = 0.418 and Λ = 1.31, the clean "
                                   "theory's at 0.544 and Λ = 2.09"),
             10.0: Judge("differs", "2.90, as the clean theory's 2.91: at P̄s = 10 the bearing runs near-concentric")}
def _cp_over_kp_rows():
    """C̄p/K̄p at the fold of section 4.1's maps, at P̄s = 2 and 10."""
    for _ps, _ratio, _notes in ((2.0, 25.0, ("18.4", "20.4", "20.4")), (10.0, 4.0, ("2.91", "3.45", "3.45"))):
        yield row(f"stability.s41.cp_over_kp_ps{_ps:g}",
            lambda model, ps=_ps: 10.0 / (ff.fold_stiffness(ps, 10.0, "lower", kp_count=0) if model == "full film"
                                          else ds.fold_stiffness(ps, 10.0, "lower", film_model=_film_model(model))),
            source="section 4.1 (Figs 3.4.6-3.4.9)",
            quote="taking C̄p = 10, C̄p/K̄p = 25, 7 and 4 at P̄s = 2, 5 and 10 respectively", thesis=_ratio,
            tolerance=0.1, why="ratios quoted to 1-2 figures from the log-scale maps: 10 %", expect="differs",
            note=f"C̄p/K̄p at the fold of the lower boundary for C̄p = 10, P̄s = {_ps:g}: {_notes[0]}, well below",
            models={"thesis program": Judge("differs", f"out of sample: {_notes[1]}, closer but outside 10 %"),
                    "printout fit": Judge("differs", f"out of sample: {_notes[2]}"), "full film": _FULL_S41[_ps]})

# ------------------------------------------------------------------------------ chapters 6.1 and 7


@lru_cache(maxsize=None)
def boundary_ratios(ps: float, model: str) -> dict:
    """Threshold Λ over the same mode's synchronous whirl speed along the C̄p = 0 boundaries.

    The full film's at its traced curves' thresholds on 12 K̄p (its own synchronous whirl at each).

    Examples
    --------
    At P̄s = 5 the clean theory's thresholds lie at about twice the synchronous whirl speed on both
    boundaries:

    >>> r = boundary_ratios(5.0, "reference")
    >>> {label: (round(float(x.min()), 2), round(float(x.max()), 2)) for label, x in r.items()}
    {'lower': (2.02, 2.5), 'upper': (1.91, 1.97)}
    """
    if model == "full film":
        return {c["label"]: np.array([lam / ff.synchronous_speeds(ps, k)[c["label"]]
                                      for k, lam in zip(c["kp"], c["lambda"])]) for c in ff.design_curves(ps, 0.0)}
    v = _film_model(model)
    sc = ds.synchronous_curves(ps, film_model=v)
    out = {}
    for c in ds.boundaries(ps, 0.0, film_model=v):
        syn = sc.lower if c.label == "lower" else sc.upper
        ok = np.isfinite(syn)
        out[c.label] = c.compressibility / np.interp(np.log(c.support_stiffness), np.log(sc.support_stiffness[ok]),
                                                     syn[ok])
    return out


def _twice(model: str) -> list:
    """[min, max] of the ratio at P̄s = 2, then at 5, then at 10 (both boundaries)."""
    out = []
    for ps in (2.0, 5.0, 10.0):
        r = list(boundary_ratios(ps, model).values())
        out += [float(min(np.min(x) for x in r)), float(max(np.max(x) for x in r))]
    return out


def _gamma_low(model: str) -> list:
    """[min, max] of the threshold γ at P̄s = 2, then at 5, then at 10 (both C̄p = 0 boundaries)."""
    out = []
    for ps in (2.0, 5.0, 10.0):
        g = (np.concatenate([c["gamma"] for c in ff.design_curves(ps, 0.0)]) if model == "full film" else
             np.concatenate([c.gamma for c in ds.boundaries(ps, 0.0, film_model=_film_model(model))]))
        out += [float(g.min()), float(g.max())]
    return out


def _onsets(ps, kp, cp, model, mb=0.1) -> dict:
    """Each mode's first onset on a speed line of the design bearing (the full film's by its own search)."""
    if model == "full film":
        return {m: SimpleNamespace(compressibility=lam, gamma=gam, mode=m)
                for m, (lam, gam) in ff.design_onsets(ps, kp, cp, mb).items()}
    return {t.mode: t for t in ds.speed_line(ps, kp, cp, mb, film_model=_film_model(model)) if t.kind == "onset"}


def _damping_lowers_gamma(model: str) -> tuple[str, bool]:
    ok, worst = True, []
    for kp in (0.3, 1.0, 3.0, 10.0):
        seq = [_onsets(5.0, kp, cp, model) for cp in (0.0, 0.1, 1.0, 10.0)]
        for mode in ("rotor", "bearing"):
            g = [s[mode].gamma for s in seq if mode in s]
            if len(g) >= 2 and not all(b < a for a, b in zip(g, g[1:])):
                ok = False
                worst.append(f"K̄p = {kp:g} {mode}")
    s1 = _onsets(5.0, 1.0, 0.0, model), _onsets(5.0, 1.0, 1.0, model)
    return ((f"K̄p = 1: rotor γ {s1[0]['rotor'].gamma:.3f} → {s1[1]['rotor'].gamma:.3f} as C̄p goes 0 → 1; "
             + ("γ falls with C̄p on every speed line (K̄p = 0.3, 1, 3, 10; C̄p = 0, 0.1, 1, 10)" if ok else
                "γ does not fall on " + ", ".join(worst))), ok)


def _two(model: str) -> tuple[str, bool]:
    ts = (sorted(_onsets(5.0, 1.0, 0.0, model).values(), key=lambda t: t.compressibility) if model == "full film"
          else [t for t in ds.speed_line(5.0, 1.0, 0.0, film_model=_film_model(model)) if t.kind == "onset"])
    modes = sorted({t.mode for t in ts})
    return (f"onsets at Λ = {', '.join(f'{t.compressibility:.3f} ({t.mode})' for t in ts)}",
            modes == ["bearing", "rotor"])


def _damping(model: str) -> tuple[str, bool]:
    a, b = _onsets(5.0, 1.0, 0.0, model), _onsets(5.0, 1.0, 1.0, model)
    ok = all(m in a and m in b and b[m].compressibility > a[m].compressibility for m in ("rotor", "bearing"))
    f = lambda d, m: f"{d[m].compressibility:.3f}" if m in d else "none"  # noqa: E731
    return (f"rotor {f(a, 'rotor')} → {f(b, 'rotor')}, bearing {f(a, 'bearing')} → {f(b, 'bearing')}", ok)


def _pressure(model: str) -> tuple[str, bool]:
    vals = {ps: _onsets(ps, 1.0, 0.0, model) for ps in (2.0, 5.0, 10.0)}
    ok = all(m in vals[p] for p in vals for m in ("rotor", "bearing")) and all(
        vals[2.0][m].compressibility < vals[5.0][m].compressibility < vals[10.0][m].compressibility
        for m in ("rotor", "bearing"))
    return ("; ".join(f"{m}: " + " < ".join(f"{vals[p][m].compressibility:.3f}" if m in vals[p] else "none"
                                            for p in (2.0, 5.0, 10.0)) for m in ("rotor", "bearing")), ok)


def _mass(model: str) -> tuple[str, bool]:
    out, ok = [], True
    for cp in (0.0, 1.0):
        v = [_onsets(5.0, 1.0, cp, model, mb).get("bearing") for mb in (0.2, 0.1, 0.05)]
        if any(x is None for x in v):
            ok = False
            out.append(f"C̄p = {cp:g}: a bearing onset is missing")
            continue
        ok = ok and v[0].compressibility < v[1].compressibility < v[2].compressibility
        out.append(f"C̄p = {cp:g}: " + " < ".join(f"{x.compressibility:.3f}" for x in v))
    return "; ".join(out), ok

#: the other judges of a trend every model shows out of sample
_SAME_ELSEWHERE = {"thesis program": Judge("agrees", "out of sample: the same"),
                   "printout fit": Judge("agrees", "out of sample: the same"),
                   "full film": Judge("agrees", "the same on the full film")}

declare((
    row("stability.printout.gamma", _gamma_column, source="Fig. 3.3.1 (GAMMA, K̄p = 10 and 4, C̄p = 10)",
        quote="GAMMA 0.692 0.638 0.593 ... 0.414 (K̄p = 10); 0.422 ... 0.317 (K̄p = 4)",
        thesis=[float(g) for b in po.PRINTOUT for g in b.gamma], tolerance=0.0006, tolerance_kind="absolute",
        why=_GAMMA_WHY + "; every one of the 14 rows, the printed ε0 fed in as the thesis did", expect="differs",
        note="the clean theory's γ are systematically high, by 0.015-0.042: one cause, the film the whirl meets",
        models={"thesis program": Judge(
               "differs", "the evidence for coefficients at ε0 → 0 (P2): with it every row comes within 0.0014 (30 times "
                       "closer than the clean theory), still systematically low, so just outside the printed precision; "
                       "not a test", "in")},
        replaces=tuple(f"stability.printout.kp{b.support_stiffness:g}.L{lam:.2f}.gamma" for b in po.PRINTOUT
                       for lam in b.compressibility) + ("stability.printout.fit.gamma_max_gap",)),
    row("stability.printout.kappa_fit", _kappa_fit, kind="calibration",
        source="Fig. 3.3.1 (ERROR, K̄p = 10 and 4, C̄p = 10)",
        quote="ERROR -6.5947 -1 ... 7.5264 -2 (K̄p = 10); -6.8901 -2 ... 7.1954aJ (K̄p = 4)",
        thesis=[float(e) for b in po.PRINTOUT for e in b.error], tolerance=0.001, tolerance_kind="absolute",
        why="ε0 is fed in to 3 decimals: ±0.0005 in ε0 moves ERROR by about ±0.0008", sample="out",
        ocr="reconstructed",
        ocr_note="the last entry, '7.1954aJ', has lost its exponent; it is read as +7.1954e-03, "
                 "the only reading that continues the steady rise of the column", expect="differs",
        note="the ERROR column (Re Δ with the printed ε0 fed in) that the squeeze factor κ is fitted to; the clean "
             "theory misses it by up to 0.09",
        models={"thesis program": Judge("differs", "with the Reynolds squeeze factor κ = 2 the program misses the "
                                                   "column by up to 0.19"),
                "printout fit": Judge("differs", "κ fitted here (one parameter, least squares relative to each block's "
                                                 "largest |ERROR|): the fit's residual is still 0.02 of the largest "
                                                 "|ERROR|, above the reading precision", "in")},
        fitted=lambda model: ({"κ": po.fit_squeeze_factor()[0], "rms misfit": po.fit_squeeze_factor()[1]}
                              if model == "printout fit" else None),
        replaces=tuple(f"stability.printout.kp{b.support_stiffness:g}.L{lam:.2f}.error" for b in po.PRINTOUT
                       for lam in b.compressibility)),
    *_printout_thresholds(),
    row("stability.always_stable_low_speed", _low_speed, source="section 3.3",
        quote="if the journal speed (Λ in this case) is sufficiently low, then the system will always be stable",
        thesis="the bearing is stable at sufficiently low speed, whatever the support",
        why="read on the maps of Figs 3.4.7-3.4.9 (P̄s = 2, 5, 10) for K̄p = 0.3, 1, 3, 10 and C̄p = 0, 1, 10: the "
            "lowest threshold on every speed line from Λ = 0.1 is an onset", note="every speed line starts stable",
        models={"thesis program": Judge("agrees", "every speed line starts stable"),
                "printout fit": Judge("agrees", "every speed line starts stable")}),
    row("stability.lund_check_fig333", _lund, source="section 3.3, Fig. 3.3.3",
        quote="The curves for P̄s = 2 and 5 at ε0 = 0.1 are generally in satisfactory agreement, whereas the curves "
              "for P̄s = 2 at ε0 = 0.5 differ considerably at lower compressibility numbers.",
        thesis="on a rigid support its threshold parameter MCω²/((pₛ − pₐ)LD) agrees with Lund's at ε0 = 0.1 "
               "(P̄s = 2 and 5) and differs considerably at P̄s = 2, ε0 = 0.5, at the lower Λ",
        why="Lund's curves are not in the thesis; the clean theory stands in for them. 'Satisfactory' read as a median "
            "gap over Λ = 0.25-10 within 10 % (the thesis' own yardstick for 'satisfactory for design'); 'differ "
            "considerably at lower Λ' as a gap of 25 % or more at Λ ≤ 2, larger than at the top of the range",
        expect="differs",
        note="the clean theory is the stand-in for Lund, so it differs from him nowhere, and cannot show the "
             "difference at ε0 = 0.5",
        models={"thesis program": Judge(
                    "differs", "out of sample: the coefficients at ε0 → 0 produce exactly the pattern the thesis saw "
                               "at P̄s = 2 (2 % at ε0 = 0.1, 43-64 % at ε0 = 0.5, most at low Λ), but choked flow "
                               "without √k moves P̄s = 5 by 12 %, just beyond 'satisfactory'"),
                "printout fit": Judge("differs", "as the program: the P̄s = 2 pattern, but P̄s = 5 off by more than "
                                                 "10 %")}),
    row("stability.s343.upper_boundary_lambda", _upper_below_035, source="section 3.4.3 (Fig. 3.4.8, C̄p = 1)",
        quote=_S343, thesis=4.0, tolerance=0.5, tolerance_kind="absolute", within=True,
        why="'Λ ≈ 4', read off a map: ±0.5; evaluated where the thesis puts it, 'for values of K̄p below about 0.35': "
            "the whole upper boundary from the map's K̄p = 0.1 to 0.35 within 4 ± 0.5 (book: [min, max] there)",
        expect="differs",
        note="the clean theory's upper boundary runs at Λ = 4.24-4.53 over K̄p = 0.1-0.35, its top at K̄p = 0.35 just "
             "above 4 ± 0.5 (its own crossover, where the boundary starts to limit the speed, is K̄p = 0.475: the next row)",
        models={"thesis program": Judge("agrees", "out of sample: Λ = 3.87-4.16 over K̄p = 0.1-0.35"),
                "printout fit": Judge("agrees", "out of sample: Λ = 4.17-4.48 over K̄p = 0.1-0.35"),
                "full film": Judge("differs", "Λ = 4.24-4.52 over K̄p = 0.1-0.35, as the clean theory: its top just "
                                              "above 4 ± 0.5")}),
    row("stability.s343.crossover_kp", _crossover, source="section 3.4.3 (Fig. 3.4.8, C̄p = 1)", quote=_S343,
        thesis=0.35, tolerance=0.05, tolerance_kind="absolute", why="'about 0.35', read off a log-scale map: ±0.05",
        expect="differs",
        note="K̄p below which the upper boundary limits the speed = where the lower boundary folds back: 0.475",
        models={"thesis program": Judge("differs", "out of sample: 0.401, just outside 'about 0.35' (±0.05)"),
                "printout fit": Judge("differs", "out of sample: 0.401, just outside 'about 0.35' (±0.05)"),
                "full film": Judge("differs", "0.474, the fold of its traced lower boundary (at Λ = 4.9): the clean "
                                              "theory's, 0.475")}),
    row("stability.s343.rigid_limit", _rigid_threshold, source="section 3.4.3 (Fig. 3.4.8)", quote=_S343, thesis=1.0,
        tolerance=0.1, tolerance_kind="absolute", why="'asymptotic at about Λ = 1.0': ±0.1",
        note="P̄s = 5: the lower boundary's limit as K̄p → ∞ is the rigid-support threshold",
        models={"thesis program": Judge("differs", "out of sample: the softer film (choked flow without √k) lowers the "
                                                   "rigid-support threshold to 0.885"),
                "printout fit": Judge("agrees", "out of sample: 0.971"),
                "full film": Judge("agrees", "0.958: the full film's rigid-support onset, as the clean theory's")}),
    row("stability.s343.gain", lambda model: _upper(model) / _rigid_threshold(model), kind="derived",
        source="section 3.4.3 (Fig. 3.4.8, C̄p = 1)", quote=_S343, thesis=4.0, tolerance=0.5,
        tolerance_kind="absolute",
        why="'a factor of about 4': ±0.5; the best threshold (the upper boundary at the crossover) over the rigid one: "
            "the ratio of two rows scored above (the upper boundary and the rigid limit), shown, not scored again",
        expect="differs",
        note="the clean theory's gain is 4.85 at its crossover: both its upper boundary (4.66) and its rigid limit "
             "(0.96) are on the side that raises it",
        models={"thesis program": Judge("differs", "out of sample: 4.77 (4.22 over 0.885)"),
                "printout fit": Judge("differs", "out of sample: 4.67")}),
    row("stability.s343.stable_all_speeds_kp",
        lambda model: (ff.fold_stiffness(5.0, 10.0, "lower") if model == "full film"
                       else ds.fold_stiffness(5.0, 10.0, "lower", film_model=_film_model(model))),
        source="section 3.4.3 (P̄s = 5, C̄p = 10); section 4.1 (C̄p/K̄p = 7 at P̄s = 5)",
        quote="This can be overcome by increasing C̄p to 10 say, which has the effect of folding back the threshold "
              "boundaries to give a stable system at all speeds below K̄p = 1.4.", thesis=1.4, tolerance=0.1,
        tolerance_kind="absolute",
        why="'below K̄p = 1.4', read off a map: ±0.1 (the stricter of the two statements of this fold: section 4.1's "
            "C̄p/K̄p = 7 is 10/1.4 to one figure)", expect="differs",
        note="K̄p below which the folded lower boundary leaves the system stable at all speeds: 1.83 (C̄p/K̄p = 5.5)",
        models={"thesis program": Judge("differs", "out of sample: 1.55 (C̄p/K̄p = 6.5, inside section 4.1's '7' but "
                                                   "outside 1.4 ± 0.1)"),
                "printout fit": Judge("differs", "out of sample: 1.55"),
                "full film": Judge("differs", "1.83, the fold of its traced lower boundary (at Λ = 5.0): the clean "
                                              "theory's")}, replaces=("stability.s41.cp_over_kp_ps5",)),
    *_cp_over_kp_rows(),
    row("stability.twice_synchronous", _twice, source="chapter 7 (i); section 3.4.3; section 6.1",
        quote="with zero support damping, the threshold speeds occur at approximately twice the synchronous whirl "
              "speeds (ch. 7); Generally the lower and upper stability boundaries all branch out from, and lie above, "
              "the respective synchronous whirls scaled up by a factor of two (3.4.3); the whirl ratio in the range "
              "2.0-2.5 (6.1)", thesis=[2.0, 2.5], tolerance=0.05, tolerance_kind="absolute", within=True,
        why="one datum stated three times, read in its strictest form: along both C̄p = 0 boundaries of the maps of "
            "Figs 3.4.7-3.4.9 (P̄s = 2, 5, 10), the threshold over its own mode's synchronous whirl speed lies above "
            "2 and within section 6.1's 2.0-2.5, to half a printed digit (book: [min, max] at P̄s = 2, 5, 10)",
        expect="differs",
        note="the upper (bearing) boundary lies 2-14 % below twice its synchronous whirl (most at P̄s = 2), and the "
             "lower one reaches 3.2 at P̄s = 2 on soft supports",
        models={"thesis program": Judge("differs", "out of sample: with coefficients at ε0 → 0 the undamped "
                                                   "threshold sits exactly at γ = 1/2, i.e. just below twice "
                                                   "synchronous (1.76-2.00)"),
                "printout fit": Judge("differs", "out of sample: at P̄s = 5 and 10 every ratio is 2.06-2.19, above "
                                                 "twice as the thesis says; only the upper boundary at P̄s = 2 falls to "
                                                 "1.90"),
                "full film": Judge("differs", "its traced C̄p = 0 boundaries on 12 K̄p each, over its own synchronous "
                                              "whirl: 1.80-3.35 at P̄s = 2, 1.91-2.31 at 5, 1.96-2.84 at 10; as the "
                                              "clean theory, the upper boundary lies below twice synchronous")},
        replaces=("stability.s61.whirl_ratio_low_damping", "stability.ch7.twice_synchronous",
                  "stability.s343.boundaries_above_twice_synchronous", "rig.low_damping_whirl_ratio")),
    row("stability.s61.threshold_gamma_low_damping", _gamma_low, source="section 6.1",
        quote="For low damping the threshold frequency ratio is usually in the range 0.45-0.50", thesis=[0.45, 0.50],
        tolerance=0.005, tolerance_kind="absolute", within=True,
        why="every γ inside the range to half a printed digit, along both C̄p = 0 boundaries of the maps of "
            "Figs 3.4.7-3.4.9 (P̄s = 2, 5, 10; K̄p 0.1-100; book: [min, max] at each P̄s)", expect="differs",
        note="the upper boundary and the lower one on stiff supports lie in 0.45-0.50, but the lower one falls to "
             "0.31-0.40 on soft supports",
        models={"thesis program": Judge("agrees", "out of sample: coefficients at ε0 → 0 put every undamped "
                                                  "threshold at γ = 0.50"),
                "printout fit": Judge("agrees", "out of sample: every undamped threshold at γ = 0.456"),
                "full film": Judge("differs", "its traced C̄p = 0 boundaries, on 12 K̄p each: 0.30-0.50 at P̄s = 2, "
                                              "0.43-0.50 at 5, 0.35-0.50 at 10; as the clean theory, the lower one "
                                              "falls below 0.45 on soft supports")},
        replaces=("rig.low_damping_gamma",)),
    row("stability.s61.damping_lowers_gamma", _damping_lowers_gamma, source="section 6.1 (Figs 3.4.8, 3.4.13)",
        quote="the effect of increasing support damping is to increase threshold speed and at the same time reduce "
              "the frequency ratio (γ) at threshold",
        thesis="more support damping lowers the frequency ratio γ at the threshold",
        why="P̄s = 5 (Figs 3.4.8, 3.4.13), K̄p = 0.3, 1, 3, 10: γ of each mode's onset falls at every step "
            "C̄p = 0 → 0.1 → 1 → 10 where the onset exists (the rise in speed is stability.ch7.rise_with_damping)",
        note="damping lowers γ of both modes on every support",
        models=_SAME_ELSEWHERE),
    row("stability.ch7.two_thresholds", _two, source="chapter 7 (i)",
        quote="There are two threshold speeds in translational whirl, which are related to the corresponding rigid "
              "body synchronous whirl speeds of the system.", thesis="there are two threshold speeds in translational whirl",
        note="P̄s = 5, K̄p = 1, C̄p = 0: onsets of the rotor mode and of the bearing mode on one speed line",
        models={"thesis program": Judge("agrees", "out of sample: the same two onsets"),
                "printout fit": Judge("agrees", "out of sample: the same two onsets"),
                "full film": Judge("agrees", "the same on the full film")}),
    row("stability.ch7.rise_with_damping", _damping, source="chapter 7 (i); section 6.1",
        quote="Both threshold speeds then increase with increase in support damping.",
        thesis="both threshold speeds increase with support damping",
        note="P̄s = 5, K̄p = 1: rotor and bearing onsets at C̄p = 0 against C̄p = 1",
        models=_SAME_ELSEWHERE),
    row("stability.ch7.rise_with_pressure", _pressure, source="chapter 7",
        quote="The effect of an increase in bearing supply pressure is to increase both threshold speeds.",
        thesis="an increase in supply pressure increases both threshold speeds",
        note="K̄p = 1, C̄p = 0: rotor and bearing onsets at P̄s = 2, 5, 10",
        models=_SAME_ELSEWHERE),
    row("stability.ch7.bearing_mass", _mass, source="chapter 7; Fig. 3.4.10",
        quote="The threshold speed associated with bearing whirl (in this case the upper one) is increased if the mass "
              "of the bearing is reduced.",
        thesis="the upper (bearing whirl) threshold increases if the bearing mass is reduced",
        why="P̄s = 5, K̄p = 1, at C̄p = 0 and 1: the bearing-mode onset for m̄ = 0.2, 0.1, 0.05",
        note="the bearing-mode onset rises as the sleeve gets lighter",
        models=_SAME_ELSEWHERE),
), chapter="stability", kind="prediction")
