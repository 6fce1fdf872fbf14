"""Ledger: the stability analysis of chapter 3 (Fig. 3.3.1, section 3.4.3, section 4.1, chapters 6.1 and 7)."""
from __future__ import annotations

import math

import numpy as np

from ...thesis import maps as ds
from ...theory import film
from ...thesis import printout as po
from ...theory import stability as st
from ...thesis.cases import DESIGN_ROTOR_MASS
from ..registry import claim

# ----------------------------------------------------------------------------------------- Fig. 3.3.1


@claim("stability.printout.kp10.threshold", chapter="stability", source="Fig. 3.3.1 (K̄p = 10, C̄p = 10)",
       thesis=[0.95, 1.00], tolerance=0.0, tolerance_kind="absolute",
       why="the printout brackets the threshold between two of the Λ it was fed",
       note="reference theory, ε0 from W̄ = 0.2 at each Λ (not the printed ε0): onset of the rotor mode")
def _t10():
    return po.own_threshold(film.REFERENCE, 0).compressibility


@claim("stability.printout.kp4.threshold", chapter="stability", source="Fig. 3.3.1 (K̄p = 4, C̄p = 10)",
       thesis=[1.10, 1.20], tolerance=0.0, tolerance_kind="absolute",
       why="the printout brackets the threshold between two of the Λ it was fed", expect="differs",
       note="the clean film is stiffer (hydrostatic K̄ 1.60 against the thesis' 1.43) and puts the onset "
            "beyond the bracket; the printout fit (H1+H2 with fitted κ) gives 1.16, inside it")
def _t4():
    return po.own_threshold(film.REFERENCE, 1).compressibility


for _i, _tag in ((0, "kp10"), (1, "kp4")):
    claim(f"stability.printout.fit.{_tag}.threshold", chapter="stability",
          source=f"Fig. 3.3.1 (K̄p = {po.PRINTOUT[_i].support_stiffness:g}, C̄p = 10)",
          thesis=list(po.PRINTOUT[_i].threshold_between), tolerance=0.0, tolerance_kind="absolute",
          why="the printout's bracket",
          note="printout fit: hypotheses H1 + H2 and a squeeze factor κ fitted to the 14 printed ERROR values "
               "(one parameter); a fit, not a reproduction")(
        lambda i=_i: po.own_threshold(po.fitted_variant(), i).compressibility)

_GAMMA_WHY = "γ printed to 3 decimals (±0.0005); the printed ε0 fed in moves it by < 0.0001"
_ERROR_WHY = "ε0 is fed in to 3 decimals: ±0.0005 in ε0 moves ERROR by about ±0.0008"

for _i, _block in enumerate(po.PRINTOUT):
    for _j, (_lam, _g, _e) in enumerate(zip(_block.compressibility, _block.gamma, _block.error)):
        _id = f"stability.printout.kp{_block.support_stiffness:g}.L{_lam:.2f}"
        claim(f"{_id}.gamma", chapter="stability", source=f"Fig. 3.3.1 (K̄p = {_block.support_stiffness:g})",
              thesis=_g, tolerance=0.0006, tolerance_kind="absolute", why=_GAMMA_WHY, expect="differs",
              note="reference theory with the printed ε0 fed in: γ systematically high (by 0.015-0.042); "
                   "H1 + H2 bring every row within about 0.001")(
            lambda i=_i, j=_j: float(po.compare(film.REFERENCE, i).gamma[j]))
        claim(f"{_id}.error", chapter="stability", source=f"Fig. 3.3.1 (K̄p = {_block.support_stiffness:g})",
              thesis=_e, tolerance=0.001, tolerance_kind="absolute", why=_ERROR_WHY, expect="differs",
              note="reference theory, ERROR = Re Δ at the first sign change of Im Δ above γ = 0.2; the "
                   "printout fit comes within 0.02 of every row")(
            lambda i=_i, j=_j: float(po.compare(film.REFERENCE, i).error[j]))


@claim("stability.printout.fit.gamma_max_gap", chapter="stability", source="Fig. 3.3.1 (all 14 rows)",
       thesis=0.0, tolerance=0.0005, tolerance_kind="absolute", why="γ printed to 3 decimals",
       expect="differs",
       note="largest |γ − printed γ| of the printout fit: every row within about 0.001, systematically low")
def _fit_gap():
    v = po.fitted_variant()
    return float(max(np.max(np.abs(po.compare(v, i).gamma_gap)) for i in range(2)))


# ------------------------------------------------------------------------------------ section 3.4.3

@claim("stability.s343.upper_boundary_lambda", chapter="stability", source="section 3.4.3 (Fig. 3.4.8, C̄p = 1)",
       thesis=4.0, tolerance=0.5, tolerance_kind="absolute", why="'Λ ≈ 4', read off a map",
       note="P̄s = 5, C̄p = 1: Λ of the upper (bearing-mode) boundary at K̄p = 0.1")
def _upper():
    for c in ds.boundaries(5.0, 1.0):
        if c.label == "upper":
            return float(np.interp(math.log(0.1), np.log(c.support_stiffness[::-1] if
                                   c.support_stiffness[0] > c.support_stiffness[-1] else c.support_stiffness),
                                   c.compressibility[::-1] if c.support_stiffness[0] > c.support_stiffness[-1]
                                   else c.compressibility))
    raise ValueError("no upper boundary at C̄p = 1")


@claim("stability.s343.crossover_kp", chapter="stability", source="section 3.4.3 (Fig. 3.4.8, C̄p = 1)",
       thesis=0.35, tolerance=0.05, tolerance_kind="absolute", why="'about 0.35', read off a log-scale map",
       expect="differs",
       note="K̄p below which the upper boundary limits the speed = where the lower boundary folds back: "
            "0.47 in the clean theory, 0.41 with H1 (choked flow without √k), 0.40 with the printout fit")
def _crossover():
    return ds.fold_stiffness(5.0, 1.0, "lower")


def _rigid_threshold(variant=film.REFERENCE):
    lf = ds.loaded_film(5.0, variant)
    found = [t for t in st.thresholds(lf, st.SupportedRotor(DESIGN_ROTOR_MASS, 0.1, math.inf, 0.0),
                                      (0.2, 5.0)) if t.whirl == "forward" and t.kind == "onset"]
    return found[0].compressibility


@claim("stability.s343.rigid_limit", chapter="stability", source="section 3.4.3 (Fig. 3.4.8)",
       thesis=1.0, tolerance=0.1, tolerance_kind="absolute", why="'asymptotic at about Λ = 1.0'",
       note="P̄s = 5: the lower boundary's limit as K̄p → ∞ is the rigid-support threshold")
def _rigid():
    return _rigid_threshold()


@claim("stability.s343.gain", chapter="stability", source="section 3.4.3", thesis=4.0, tolerance=0.5,
       tolerance_kind="absolute", why="'a factor of about 4'",
       note="upper-boundary Λ at K̄p = 0.1, C̄p = 1 over the rigid-support threshold")
def _gain():
    return _upper() / _rigid_threshold()


@claim("stability.s343.stable_all_speeds_kp", chapter="stability", source="section 3.4.3 (P̄s = 5, C̄p = 10)",
       thesis=1.4, tolerance=0.1, tolerance_kind="absolute", why="'below K̄p = 1.4', read off a map",
       expect="differs",
       note="K̄p below which the folded lower boundary leaves the system stable at all speeds: 1.83 in the "
            "clean theory, 1.59 with H1, 1.55 with the printout fit (the stiffer film moves the fold up)")
def _fold10():
    return ds.fold_stiffness(5.0, 10.0, "lower")


# ------------------------------------------------------------------------------------ section 4.1

for _ps, _ratio in ((2.0, 25.0), (5.0, 7.0), (10.0, 4.0)):
    claim(f"stability.s41.cp_over_kp_ps{_ps:g}", chapter="stability", source="section 4.1", thesis=_ratio,
          tolerance=0.1, why="ratios quoted to 1-2 figures from the log-scale maps: 10 %", expect="differs",
          note=f"C̄p/K̄p at the fold of the lower boundary for C̄p = 10, P̄s = {_ps:g}: every clean-theory "
               "ratio is 25-30 % below the thesis'; the printout fit narrows but does not close the gap")(
        lambda ps=_ps: 10.0 / ds.fold_stiffness(ps, 10.0, "lower"))


# ------------------------------------------------------------------------------ chapters 6.1 and 7

def _boundary_ratios(ps=5.0):
    """Threshold Λ over the same mode's synchronous whirl speed along the C̄p = 0 boundaries."""
    sc = ds.synchronous_curves(ps)
    out = {}
    for c in ds.boundaries(ps, 0.0):
        syn = sc.lower if c.label == "lower" else sc.upper
        ok = np.isfinite(syn)
        ratio = c.compressibility / np.interp(np.log(c.support_stiffness), np.log(sc.support_stiffness[ok]),
                                              syn[ok])
        out[c.label] = ratio
    return out


@claim("stability.s61.whirl_ratio_low_damping", chapter="stability", source="section 6.1", thesis=[2.0, 2.5],
       tolerance=0.05, tolerance_kind="absolute", why="a range quoted to 2 figures",
       note="'whirl ratio' read as threshold speed over the synchronous whirl speed: range along the lower "
            "(rotor) boundary, C̄p = 0, P̄s = 5, K̄p 0.1-100")
def _whirl_ratio():
    r = _boundary_ratios()["lower"]
    return [float(np.min(r)), float(np.max(r))]


@claim("stability.s61.threshold_gamma_low_damping", chapter="stability", source="section 6.1",
       thesis=[0.45, 0.50], tolerance=0.02, tolerance_kind="absolute", why="'usually in the range'",
       expect="differs",
       note="range of γ along both C̄p = 0 boundaries at P̄s = 5, K̄p 0.1-100: the upper boundary and the "
            "lower one above K̄p ≈ 0.5 lie in 0.45-0.50, but the lower one falls to 0.40 on softer supports")
def _gamma_low():
    g = np.concatenate([c.gamma for c in ds.boundaries(5.0, 0.0)])
    return [float(g.min()), float(g.max())]


@claim("stability.ch7.two_thresholds", chapter="stability", source="chapter 7 (i)",
       thesis="two threshold speeds in translational whirl", note="P̄s = 5, K̄p = 1, C̄p = 0: onsets of the "
       "rotor mode and of the bearing mode on one speed line")
def _two():
    ts = [t for t in ds.speed_line(5.0, 1.0, 0.0) if t.kind == "onset"]
    modes = sorted({t.mode for t in ts})
    return (f"onsets at Λ = {', '.join(f'{t.compressibility:.3f} ({t.mode})' for t in ts)}",
            modes == ["bearing", "rotor"])


@claim("stability.ch7.twice_synchronous", chapter="stability", source="chapter 7 (i); section 3.4.3",
       thesis="at zero support damping the thresholds occur at about twice the synchronous whirl speeds",
       note="ratio of threshold to synchronous Λ along both C̄p = 0 boundaries, P̄s = 5: 'about twice' read "
            "as 1.7-2.6")
def _twice():
    r = _boundary_ratios()
    lo = min(float(np.min(v)) for v in r.values())
    hi = max(float(np.max(v)) for v in r.values())
    return (f"ratios {lo:.2f}-{hi:.2f}", 1.7 <= lo and hi <= 2.6)


@claim("stability.s343.boundaries_above_twice_synchronous", chapter="stability", source="section 3.4.3",
       thesis="the lower and upper boundaries all lie above twice the synchronous whirl speeds",
       expect="differs",
       note="true of the lower (rotor) boundary; the upper (bearing) boundary lies 2-14 % below twice its "
            "synchronous whirl speed at C̄p = 0 (most at P̄s = 2), i.e. it branches out from just below it")
def _above():
    mins = {ps: {k: float(np.min(v)) for k, v in _boundary_ratios(ps).items()} for ps in (2.0, 5.0, 10.0)}
    worst = min(min(d.values()) for d in mins.values())
    return (f"smallest ratio {worst:.3f}", worst >= 2.0)


@claim("stability.ch7.rise_with_damping", chapter="stability", source="chapter 7 (i)",
       thesis="both threshold speeds increase with support damping",
       note="P̄s = 5, K̄p = 1: rotor and bearing onsets at C̄p = 0 against C̄p = 1")
def _damping():
    a = {t.mode: t.compressibility for t in ds.speed_line(5.0, 1.0, 0.0) if t.kind == "onset"}
    b = {t.mode: t.compressibility for t in ds.speed_line(5.0, 1.0, 1.0) if t.kind == "onset"}
    ok = all(m in a and m in b and b[m] > a[m] for m in ("rotor", "bearing"))
    return (f"rotor {a.get('rotor', float('nan')):.3f} → {b.get('rotor', float('nan')):.3f}, bearing "
            f"{a.get('bearing', float('nan')):.3f} → {b.get('bearing', float('nan')):.3f}", ok)


@claim("stability.ch7.rise_with_pressure", chapter="stability", source="chapter 7",
       thesis="an increase in supply pressure increases both threshold speeds",
       note="K̄p = 1, C̄p = 0: rotor and bearing onsets at P̄s = 2, 5, 10")
def _pressure():
    vals = {ps: {t.mode: t.compressibility for t in ds.speed_line(ps, 1.0, 0.0) if t.kind == "onset"}
            for ps in (2.0, 5.0, 10.0)}
    ok = all(vals[2.0][m] < vals[5.0][m] < vals[10.0][m] for m in ("rotor", "bearing"))
    return ("; ".join(f"{m}: " + " < ".join(f"{vals[p][m]:.3f}" for p in (2.0, 5.0, 10.0))
                      for m in ("rotor", "bearing")), ok)


@claim("stability.ch7.bearing_mass", chapter="stability", source="chapter 7; Fig. 3.4.10",
       thesis="the upper (bearing whirl) threshold increases if the bearing mass is reduced",
       note="P̄s = 5, K̄p = 1, C̄p = 0: bearing-mode onset for m̄ = 0.2, 0.1, 0.05")
def _mass():
    v = [next(t.compressibility for t in ds.speed_line(5.0, 1.0, 0.0, mb) if t.mode == "bearing")
         for mb in (0.2, 0.1, 0.05)]
    return (" < ".join(f"{x:.3f}" for x in v), v[0] < v[1] < v[2])
