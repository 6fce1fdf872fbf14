"""Ledger: the test rig (chapter 4, Table I) and theory against experiment (chapters 5 and 6).

Every prediction is judged where the thesis made it: at the thesis' own inputs, the groups
section 6.1 prints (:math:`Λ_s` = 0.82, W̄ = 0.195, λ = 1.46, Q = 1920, m̄ = 0.385) with :math:`C_D` = 0.6
(section 6.2), :data:`gbcore.thesis.cases.RIG_GROUPS`, for every judge.  The groups recomputed
from Table I (air at room temperature: section 4.3, the supply air passes along 50 ft of pipe
and is not cooled) are arithmetic rows.  A :math:`C_D` fitted to the synchronous whirl frequencies
measured at 65 psig (the section 6.1 table), for each judge separately
(:func:`gbcore.thesis.rig.calibrate_discharge_coefficient`), is a calibration row holding the
fitted :math:`C_D`; what the calibrated rig then gives for the Viton thresholds is shown in rows of
kind ``calibrated``, never counted.  Fig. 5.4.1's and Fig. 6.3.1's measured points are not in
the OCR text as numbers: the experiment enters through the statements and the few measured
numbers of sections 5.3, 5.4, 6.1 and 6.3 that survive, and the statements that need the lost
points are not checkable.

Examples
--------
>>> from gbcore.ledger.registry import entry
>>> # Q of the rig: printed 1920, recomputed from Table I
>>> e = entry("rig.Q")
>>> e.thesis, round(e.book), e.status
(1920.0, 1878, 'differs')
"""
from __future__ import annotations

from functools import lru_cache

import numpy as np

from ...model.bearing import Groups
from ...model.supports import ORING_TABLE
from ...theory import film
from ...thesis import maps as ds
from ...thesis import full_film as ff
from ...thesis import program, rig, turbine
from ...thesis.cases import RIG_GROUPS
from ..registry import Judge, declare, row

_PRESSURES = (30.0, 40.0, 50.0, 60.0, 70.0, 80.0)
_film_model = program.film_model_of


@lru_cache(maxsize=1)
def _groups() -> Groups:
    return rig.table_groups()


@lru_cache(maxsize=None)
def calibration(model: str) -> rig.DischargeCalibration:
    """The :math:`C_D` calibration of the rig under a model (Table I, room-temperature air).

    Examples
    --------
    The clean theory needs :math:`C_D` = 0.73 to meet the four synchronous frequencies measured at 65 psig:

    >>> cal = calibration("reference")
    >>> round(cal.discharge_coefficient, 3), cal.gauge_psi, round(cal.rms_log_misfit, 4)
    (0.728, 65.0, 0.0105)
    >>> cal.measured_hz["nitrile 60"], round(cal.computed_hz["nitrile 60"], 1)
    (158.0, 158.4)
    """
    return rig.calibrate_discharge_coefficient(_film_model(model))


def _threshold(model: str, support, psig: float) -> rig.RigThreshold:
    """A judge's threshold at the thesis' own inputs (the printed groups, :math:`C_D` = 0.6)."""
    return rig.threshold_at(support, psig, RIG_GROUPS, _film_model(model))


def _threshold_calibrated(model: str, support, psig: float) -> rig.RigThreshold:
    """A judge's threshold on the rig calibrated for it (Table I groups, :math:`C_D` fitted)."""
    return rig.threshold_at(support, psig, calibration(model).groups, _film_model(model))


def _sync(model: str, support, psig: float) -> dict:
    return rig.synchronous_speeds(support, psig, RIG_GROUPS, _film_model(model))


# --------------------------------------------------------------------------- section 6.1: the groups

_S61 = "section 6.1 ('Estimated from the data in Table I')"


# --------------------------------------------------------------------------- the synchronous whirl and C_D

_MEASURED = [ORING_TABLE[m].frequency_hz for m in ORING_TABLE]
_SYNC_QUOTE = ("the synchronous whirl speeds were estimated for each O-ring material at a representative bearing supply "
               "pressure of 65 lbf/in²: 75° Silicon 128, 60° Nitrile 158, 75° 155, 90° 167")
_SYNC_SRC = "section 6.1 table (synchronous frequencies estimated from Fig. 5.4.1 at 65 psig)"
_SYNC_WHY = "read by the thesis off its measured points of Fig. 5.4.1, taken as ±2.5 %"


def _sync_table(model: str) -> list:
    return [_sync(model, m, rig.SYNCHRONOUS_TABLE_PSIG)["translational_lower"] / 60.0 for m in ORING_TABLE]


def _cal_note(model: str) -> str:
    return {"reference": "C_D fitted to the four measured synchronous frequencies (one parameter, four data; Table I "
                         "groups, room-temperature air): every material within 2 % after the fit, at C_D = 0.73, "
                         "nearer the 0.8 the thesis tried than its 0.6",
            "thesis program": "the same fit with the program's film needs C_D = 0.98: far from 0.6; the program "
                              "matches chapter 6 only with this fitted C_D",
            "printout fit": "the same fit with the printout fit's film: far from 0.6"}[model]


def _cd(model: str) -> float:
    return calibration(model).discharge_coefficient


# --------------------------------------------------------------------------- section 6.3: predictions

_VITON = ("With these support conditions (K̄p = 2.80 and C̄p = 156) the computed threshold speeds at ps = 45 and 55 "
          "lbf/in², are 40,000 and 50,000 r.p.m. respectively, which are in reasonable agreement with the "
          "experimental evidence.")
_RPM_WHY = "printed as round thousands, read as ±2,500 rpm (nearest 5,000)"
_CAL_WHY = _RPM_WHY + "; the rig calibrated for each judge (C_D fitted to the synchronous whirl), shown, not counted"


def _onset_rpm(model: str, support: str, psig: float) -> float:
    """A judge's threshold speed at the thesis' own inputs (the full film's own search for the full film)."""
    if model == "full film":
        return ff.rig_first_onset(support, psig)[0]
    return _threshold(model, support, psig).speed_rpm


def _viton(psig: float, calibrated: bool):
    if calibrated:
        return lambda model: _threshold_calibrated(model, "viton 60", psig).speed_rpm
    return lambda model: _onset_rpm(model, "viton 60", psig)


def _viton_threshold_rows():
    """The Viton's threshold at 45 and 55 psig: at the thesis' inputs, and on the calibrated rig."""
    for _p, _n, _notes in ((45.0, 40000.0, ("36,700", "24,500", "26,000", "33,600")),
                           (55.0, 50000.0, ("42,200", "28,800", "30,400", "39,000"))):
        yield row(f"rig.viton_threshold_{_p:g}psig", _viton(_p, False),
            source="section 6.3 (60° Viton, K̄p = 2.80, C̄p = 156)", quote=_VITON, thesis=_n, unit="rpm",
            tolerance=2500.0, tolerance_kind="absolute",
            why=_RPM_WHY + "; at the thesis' own inputs (C_D = 0.6, the "
                "groups section 6.1 prints)", figures=("6.3.1",), expect="differs",
            note=f"at the thesis' own inputs the clean theory gives {_notes[0]} rpm, below the thesis' {_n:,.0f}",
            models={"thesis program": Judge("differs", f"out of sample: {_notes[1]} rpm at C_D = 0.6; the program "
                                                       "reaches the thesis' value only with a fitted C_D (0.98)"),
                    "printout fit": Judge("differs", f"out of sample: {_notes[2]} rpm"),
                    "full film": Judge("differs", f"{_notes[3]} rpm: the full film (ε₀ ≈ 0.3 there) puts the "
                                                  "threshold lower still")})
        yield row(f"rig.viton_threshold_{_p:g}psig_calibrated", _viton(_p, True), kind="calibrated",
            calibrated_by="rig.cd_calibration", source="section 6.3 (60° Viton, K̄p = 2.80, C̄p = 156)", quote=_VITON,
            thesis=_n, unit="rpm", tolerance=2500.0, tolerance_kind="absolute", why=_CAL_WHY, figures=("6.3.1",),
            note="the clean theory on the calibrated rig (Table I groups, C_D = 0.73)",
            models={"thesis program": Judge("agrees", "the program on its calibrated rig (C_D = 0.98)"),
                    "printout fit": Judge("agrees", "the printout fit on its calibrated rig")})


_SILICON = ("At ps = 45 lbf/in² the predicted threshold frequency ratio of 0.21 for the 75° Silicon O-rings compares "
            "with the observed value of 0.25.")


def _silicon_gamma(model: str) -> float:
    if model == "full film":
        return ff.rig_first_onset("silicon 75", 45.0)[1]
    return _threshold(model, "silicon 75", 45.0).gamma


def _conical(model: str) -> list:
    r = []
    for s in rig.FIG_631_SUPPORTS:
        for p in _PRESSURES:
            sp = _sync(model, s, p)
            r.append(sp["conical_lower"] / sp["translational_lower"])
    return [min(r), max(r)]


def _below_half(model: str) -> tuple[str, bool]:
    g = []
    for sup in rig.FIG_631_SUPPORTS:
        for p in _PRESSURES:
            t = _threshold(model, sup, p)
            if t.gamma is not None:
                g.append(t.gamma)
    g = np.array(g)
    return (f"whirl frequency ratio at threshold {g.min():.2f}-{g.max():.2f} over the six supports of Fig. 6.3.1, "
            f"30-80 psig ({g.size} thresholds)", bool(np.all(g <= 0.4)))


# --------------------------------------------------------------------------- chapters 5 and 6: experiment


def _ratios_by_support(model: str, pressures=(45.0, 60.0, 80.0)) -> dict:
    out = {}
    for s in rig.FIG_631_SUPPORTS:
        out[s] = [(_threshold(model, s, p).speed_rpm or np.nan) for p in pressures]
    return out


def _substantial(model: str) -> tuple[str, bool]:
    t = _ratios_by_support(model)
    rigid = np.array(t["rigid"])
    gains = {s: np.array(v) / rigid for s, v in t.items() if s != "rigid"}
    best = max(gains, key=lambda s: float(np.nanmin(gains[s])))
    ok = bool(np.nanmin(gains[best]) >= 1.25)
    return ("threshold over the rigid bearing's at 45, 60, 80 psig: " + "; ".join(
        f"{s} {np.nanmin(g):.2f}-{np.nanmax(g):.2f}" for s, g in gains.items()), ok)


def _stiffer(model: str) -> tuple[str, bool]:
    g = RIG_GROUPS
    v = _film_model(model)
    rows, ok = [], False
    for p in (45.0, 65.0):
        kf = film.hydrostatic_stiffness(rig.case_groups("rigid", p, g).film_parameters(v))
        rigid = _threshold(model, "rigid", p).speed_rpm
        for s in ("nitrile 60", "nitrile 75", "nitrile 90", "viton 60"):
            sup = rig.support(s)
            gain = _threshold(model, s, p).speed_rpm / rigid
            if sup.support_stiffness >= 1.5 * kf and gain >= 1.25:
                ok = True
            rows.append(f"{s} at {p:g} psig: K̄p/K̄film = {sup.support_stiffness / kf:.2f}, gain {gain:.2f}")
    return "; ".join(rows), ok


def _near_sync(model: str) -> tuple[str, bool]:
    r = []
    for s in ("silicon 75", "nitrile 60", "nitrile 75", "nitrile 90", "viton 60"):
        for p in _PRESSURES:
            t = _threshold(model, s, p)
            if t.speed_rpm is None:
                continue
            r.append(t.whirl_frequency_hz / (t.synchronous_rpm["lower"] / 60.0))
    r = np.array(r)
    return (f"whirl frequency at threshold over the synchronous whirl frequency: {r.min():.2f}-{r.max():.2f} "
            f"({r.size} cases)", bool(np.all((r >= 0.8) & (r <= 1.2))))


def _slope(curve) -> float:
    p = np.array([t.gauge_psi for t in curve])
    n = np.array([t.speed_rpm for t in curve], dtype=float)
    return float(np.polyfit(p, n, 1)[0])


def _steepen(model: str) -> tuple[str, bool]:
    g, v = RIG_GROUPS, _film_model(model)
    rows, ok = [], True
    for m in ("silicon 75", "nitrile 75"):
        fixed = [rig.threshold_at(m, p, g, v) for p in _PRESSURES]
        varied = [rig.threshold_at(rig.frequency_dependent_support(m, p, g, v), p, g, v) for p in _PRESSURES]
        a, b = _slope(fixed), _slope(varied)
        ok = ok and b > a
        rows.append(f"{m}: {a:.0f} rpm/psi with fixed K, C; {b:.0f} with K, C at the synchronous frequency")
    return "; ".join(rows), ok


def _whirl_ratio_pressure(model: str) -> tuple[str, bool]:
    v = _film_model(model)
    rows, ok = [], True
    for kp in (1.0, 3.0, 10.0):
        for cp in (0.0, 1.0):
            r = []
            for ps in (2.0, 5.0, 10.0):
                t = ds.first_onset(ps, kp, cp, mode="rotor", film_model=v)
                sc = ds.synchronous_curves(ps, film_model=v)
                fin = np.isfinite(sc.lower)
                sync = float(np.interp(np.log(kp), np.log(sc.support_stiffness[fin]), sc.lower[fin]))
                r.append(np.nan if t is None else t.compressibility / sync)
            good = bool(np.all(np.isfinite(r)) and r[0] < r[1] < r[2] and r[2] >= 1.05 * r[0])
            ok = ok and good
            rows.append(f"K̄p = {kp:g}, C̄p = {cp:g}: " + " → ".join(f"{x:.2f}" for x in r))
    return "; ".join(rows), ok


def _linear(model: str) -> tuple[str, bool]:
    eps = np.array([0.01, 0.1, 0.2, 0.3, 0.4, 0.5])
    g, v = RIG_GROUPS, _film_model(model)
    out, worst = [], 0.0
    for p in (30.0, 80.0):
        params = rig.case_groups("rigid", p, g).film_parameters(v)
        w = np.asarray(film.steady_state(params, 0.0, eps).load, dtype=float)
        k = w / eps
        worst = max(worst, float(k[-1] / k[0] - 1.0))
        out.append(f"{p:g} psig: W̄/ε rises {100 * (k[-1] / k[0] - 1):.0f} % from ε → 0 to ε = 0.5")
    return "; ".join(out), worst <= 0.10


# --------------------------------------------------------------------------- chapter 4: the clearance and the probes


#: the probes' stated accuracy, in (section 4.4.1; the OCR prints 'loop in')
_PROBE_ACCURACY_IN = 100e-6


# --------------------------------------------------------------------------- section 4.2.2: the turbine


def _turbine(model) -> tuple[str, bool]:
    t = turbine.DRIVE_TURBINE
    n = turbine.turbine_balance_speed(t)
    frac = n / t.runaway_speed_rpm()
    loss = turbine.bearing_friction_power(100000.0) / t.power(t.runaway_speed_rpm() / 2.0)
    return (f"balance at {n:,.0f} rpm, {100 * frac:.0f} % of runaway; at 100,000 rpm the two bearings absorb "
            f"{100 * loss:.1f} % of the turbine's peak power", n > 100000.0 and frac > 0.9 and loss < 0.1)


def _efficiency(model) -> tuple[str, bool]:
    eta = turbine.efficiency_for_speed(turbine.RIG_MAXIMUM_SPEED_RPM)
    return (f"implied turbine efficiency {100 * eta:.1f} % against the design's {100 * turbine.DRIVE_TURBINE.efficiency:.0f} %",
            eta < 0.5 * turbine.DRIVE_TURBINE.efficiency)

#: the other judges of a statement both reconstructions bear out, out of sample
_OUT_OF_SAMPLE = {"thesis program": Judge("agrees", "out of sample"), "printout fit": Judge("agrees", "out of sample")}
#: the reconstructed program on a comparison with measured thresholds that did not survive
_THRESHOLDS_LOST = {"thesis program": Judge("not checkable", "the measured thresholds are lost")}

declare((
    row("rig.feeding_parameter", lambda model: _groups().feeding_parameter, kind="arithmetic",
        source="section 6.1 (Λs = 6μNd√(ℜT)/(paC²))",
        quote="The feeding parameter becomes Λs = 6μNd√(ℜT)/(paC²) = 0.82 based on the average radial clearance of "
              "0.0013 in.", thesis=0.82, tolerance=0.005, tolerance_kind="absolute", why="printed to 2 decimals",
        expect="differs",
        note="Table I (8 holes of 0.0135 in, C = 0.0013 in) with room-temperature air (20 °C, μ = 2.62 × 10⁻⁹ reyn; "
             "section 4.3: the air was not cooled after 50 ft of pipe) gives 0.780, 4.8 % low; 0.82 needs μ√T 5.1 % "
             "larger than room-temperature air has, or C = 0.00127 in"),
    row("rig.load", lambda model: _groups().load, ocr="reconstructed",
        ocr_note="the OCR prints '= 0.195 PaLD': the symbol W̄ and 'W/' are lost; read from the order of the list before it (feeding parameter, dimensionless load, line feed factor)",
        source="section 6.1 (W̄ = W/(paLD))", kind="input", quote="W̄ = 0.195", thesis=0.195, tolerance=0.009,
        why="Table I gives the rotor mass to 2 figures (5.7 lb, ±0.9 %)",
        note="an input: W̄ = 2.85 lbf/(14.7 psi × 1 in²) = 0.194 with half the 5.7 lb rotor per bearing"),
    row("rig.line_feed_factor", lambda model: _groups().line_feed_factor, ocr="reconstructed",
        ocr_note="the OCR prints '= 1.46' with no symbol: read as λ, the third of the list 'feeding parameter, dimensionless load and line feed correction factor'",
        kind="arithmetic", source="section 6.1", quote="λ = 1.46", thesis=1.46, tolerance=0.005,
        tolerance_kind="absolute", why="printed to 2 decimals", expect="differs",
        note="the source/sink formula 2.3.25a with N = 8, a = d/2 = 0.00675 in, L/D = 1 gives 1.556; 1.46 needs "
             "d = 0.0198 in; the restrictors are choked from 35 to 80 psig, where λ has no effect"),
    row("rig.Q", lambda model: _groups().rotor_mass, ocr="reconstructed",
        ocr_note="the OCR prints 'Q = = 1920' with the fraction garbled; the formula Q = 2 m_r p_a C⁵/(μ² R⁴ L D) is the book's reading of the nomenclature, not printed here",
        kind="arithmetic", source="section 6.1", quote="Q = 1920", thesis=1920.0, tolerance=0.01,
        why="Table I's 5.7 lb carries ±0.9 % and μ = 2.62 × 10⁻⁹ reyn ±0.2 %", expect="differs",
        note="Q from Table I is 1878, 2.2 % low; 1920 needs a 5.83 lb rotor, or μ = 2.59 × 10⁻⁹ reyn (1.1 % lower, "
             "the opposite of what Λs asks)"),
    row("rig.mass_ratio", lambda model: _groups().mass_ratio, ocr="reconstructed",
        ocr_note="the OCR prints 'mb = •= 0.385': the symbol m̄ and '/mr' are lost; read from the sentence ('bearing/rotor mass')",
        source="section 6.1", kind="input", quote="m̄ = mb/mr = 0.385", thesis=0.385, tolerance=0.005,
        why="printed to 3 figures; Table I's 5.7 lb (±0.9 %) leaves the last digit open",
        note="an input: m̄ = 1.1 lb / 2.85 lb = 0.386"),
    row("rig.synchronous_65psig", _sync_table, measured=True, source=_SYNC_SRC, quote=_SYNC_QUOTE, thesis=_MEASURED,
        unit="Hz", tolerance=0.025, why=_SYNC_WHY, expect="differs",
        note="at the thesis' own inputs (C_D = 0.6) the clean theory's film is too soft: every material's synchronous "
             "whirl is predicted 5-9 % below the measured frequency",
        models={"thesis program": Judge("differs", "out of sample: 20-27 % below the measured frequencies (choked flow "
                                                   "without √k passes less air)"),
                "printout fit": Judge("differs", "out of sample: as the program")},
        replaces=tuple(f"rig.synchronous_65psig.{m.replace(' ', '_')}" for m in ORING_TABLE)),
    row("rig.cd_calibration", _cd, kind="calibration", source="section 6.2, Fig. 6.2.1; " + _SYNC_SRC,
        quote="The theoretical curve for CD = 0.6 agrees sufficiently well with the experimental curves to justify the "
              "use of this value of discharge coefficient in the subsequent estimates of threshold speed.",
        thesis=0.6, tolerance=0.1, tolerance_kind="absolute",
        why="the measured stiffness of Fig. 6.2.1 is not in the OCR; the synchronous frequencies measured on the same "
            "rig are set by the same film, so the C_D they imply is set beside the thesis' 0.6; ±0.1, half the spacing "
            "of the values the thesis tried (1.0, 0.8, 0.6)", expect="differs", note=_cal_note("reference"),
        models={"thesis program": Judge("differs", _cal_note("thesis program"), "in"),
                "printout fit": Judge("differs", _cal_note("printout fit"), "in")},
        fitted=lambda model: {"C_D": calibration(model).discharge_coefficient,
                              "rms misfit": calibration(model).rms_log_misfit,
                              "synchronous Hz after the fit": [calibration(model).computed_hz[m] for m in ORING_TABLE]},
        replaces=("rig.cd_0p6_matches_film_stiffness",)),
    *_viton_threshold_rows(),
    row("rig.viton_stable_42500_45psig",
        lambda model: ((lambda n: (f"threshold at 45 psig {n:,.0f} rpm against 42,500 rpm run stable", n >= 42500.0))(
            _onset_rpm(model, "viton 60", 45.0))), measured=True, source="sections 5.4 and 7 (experiment)",
        quote="For one material in particular, called Viton, the bearing is stable up to the maximum speed of the test "
              "rig (42,500 r.p.m.) at the lowest supply pressure (45 lbf/in²)",
        thesis="on 60° Viton at 45 psig the bearing ran stable to the rig's top speed, 42,500 rpm",
        why="a measured lower bound: the predicted threshold at the thesis' own inputs must lie at or above 42,500 rpm",
        figures=("6.3.1",), expect="differs",
        note="the clean theory at the thesis' inputs puts the threshold at 36,700 rpm, below the speed the rig reached "
             "stable (the thesis' own 40,000 also lies below it)",
        models={"thesis program": Judge("differs", "out of sample: 24,500 rpm"),
                "printout fit": Judge("differs", "out of sample: 26,000 rpm"),
                "full film": Judge("differs", "33,600 rpm")}),
    row("rig.silicon_gamma_45psig", _silicon_gamma, source="sections 5.4 and 6.3 (75° silicon, 45 psig)",
        quote=_SILICON, thesis=0.21, tolerance=0.005, tolerance_kind="absolute", figures=("6.3.1",),
        why="the thesis' prediction, printed to 2 decimals; at the thesis' own inputs", expect="differs",
        note="the clean theory at the thesis' inputs gives γ = 0.224 at the threshold, above the thesis' 0.21",
        models={"thesis program": Judge("differs", "out of sample: γ = 0.316"),
                "printout fit": Judge("differs", "out of sample: γ = 0.298"),
                "full film": Judge("differs", "γ = 0.247, above the thesis' 0.21")},
        replaces=("rig.silicon_gamma_45psig_predicted",)),
    row("rig.silicon_gamma_45psig_observed", _silicon_gamma, measured=True,
        source="sections 5.4 and 6.3 (75° silicon, 45 psig; experiment)", quote=_SILICON, thesis=0.25,
        tolerance=0.005, tolerance_kind="absolute", figures=("6.3.1",),
        why="the observed ratio, printed to 2 decimals (read off the oscilloscope; no uncertainty is given)",
        expect="differs",
        note="the clean theory at the thesis' inputs gives γ = 0.224, below the observed 0.25 (the thesis' own "
             "prediction, 0.21, is further below)",
        models={"thesis program": Judge("differs", "out of sample: γ = 0.316, above the observation"),
                "printout fit": Judge("differs", "out of sample: γ = 0.298, above the observation"),
                "full film": Judge("agrees", "γ = 0.247: the full film meets the observed 0.25 where the linearized "
                                             "theories do not")}),
    row("rig.viton_whirl_ratio_45psig",
        lambda model: turbine.RIG_MAXIMUM_SPEED_RPM / _sync(model, "viton 60", 45.0)["translational_lower"],
        measured=True, source="sections 5.4 and 7 (experiment, Fig. 5.4.1)",
        quote="For one material in particular, called Viton, the bearing is stable up to the maximum speed of the test "
              "rig (42,500 r.p.m.) at the lowest supply pressure (45 lbf/in²), which is 5.2 times the corresponding "
              "synchronous whirl speed.", thesis=5.2, tolerance=0.05, tolerance_kind="absolute",
        why="printed to 2 figures", expect="differs",
        note="42,500 rpm over the synchronous whirl speed predicted at the thesis' inputs on Viton at 45 psig: the "
             "5.2 implies a measured synchronous speed of 8,170 rpm; the book's is higher (5.02)",
        models={"thesis program": Judge("differs", "out of sample: 5.67 (a softer film, a lower synchronous speed)"),
                "printout fit": Judge("differs", "out of sample: 5.66")}),
    row("rig.conical_to_translational", _conical, measured=True, source="section 5.4 (experiment, Fig. 5.4.1)",
        quote="The speeds of the latter are always found to be in the range 1.75 - 1.80 times the former, for a given "
              "pressure.", thesis=[1.75, 1.80], tolerance=0.005, tolerance_kind="absolute", within=True,
        why="every ratio inside the range, its ends printed to 2 decimals (±0.005); the scatter of the measured speeds "
            "of maximum amplitude behind them is not given",
        expect="differs",
        note="range over the six supports and 30-80 psig: nitrile and Viton near 1.8, silicon only about 1.65; the "
             "O-ring properties are held at the translational frequency although rubber stiffens with frequency, and "
             "gyroscopic stiffening is neglected (Table I gives no polar moment)",
        models={"thesis program": Judge("differs", "out of sample"),
                "printout fit": Judge("differs", "out of sample")}),
    row("rig.whirl_well_below_half_speed", _below_half, measured=True, source="section 5.4 (experiment)",
        quote="In general no attempt was made to measure the frequency of the instability on the oscilloscope, due to "
              "the risk of a rub. The frequency was well below half-speed",
        thesis="the whirl frequency at the onset of instability was well below half the rotor speed",
        why="'well below half-speed' read as a whirl frequency ratio γ ≤ 0.4 at every threshold of the rig (the six "
            "supports of Fig. 6.3.1, 30-80 psig), predicted at the thesis' own inputs", expect="differs",
        note="on the five O-ring supports the predicted thresholds whirl at 0.15-0.37 of the rotor speed, well below "
             "half; on the rigid support at 0.40-0.46, not 'well below'",
        models={"thesis program": Judge("differs", "out of sample: 0.21-0.47 on the O-rings, exactly half on the rigid "
                                                   "support"),
                "printout fit": Judge("differs", "out of sample: up to 0.46")}),
    row("rig.orings_raise_threshold", _substantial, source="section 5.4, Fig. 5.4.1; chapter 7",
        quote="The effect of the O-rings is clearly seen to bring about some substantial increases in threshold speed.",
        thesis="with certain O-ring materials the threshold speed is substantially higher than on the rigid bearing",
        why="'substantial' read as at least 25 % above the rigid bearing's threshold for at least one material at every "
            "pressure (45, 60, 80 psig); the theory at the thesis' own inputs (the measured points are not in the OCR)",
        note="every O-ring raises the threshold; silicon, Viton and the 75° nitrile by half or more",
        models=_OUT_OF_SAMPLE),
    row("rig.stable_with_support_stiffer_than_film", _stiffer, source="section 6.4",
        quote="This can be achieved with values of support stiffness which are substantially higher than the gas film "
              "stiffness, thus overcoming a possible design objection",
        thesis="a support substantially stiffer than the gas film still raises the threshold",
        why="'substantially higher' read as at least 1.5 times the hydrostatic film stiffness at that pressure, and the "
            "raise as at least 25 % over the rigid bearing, for some O-ring at 45 or 65 psig (the thesis' own inputs)",
        note="the nitrile and Viton O-rings are 4-8 times stiffer than the rig's hydrostatic film at 45 psig and still "
             "raise the threshold by 15-90 %",
        models=_OUT_OF_SAMPLE),
    row("rig.unstable_frequency_near_synchronous", _near_sync, source="section 6.1",
        quote="As an approximation therefore the frequency of the unstable motions of the system near threshold can be "
              "taken as similar to the synchronous whirl speed and to be independent of the actual threshold speed.",
        thesis="near threshold the whirl frequency is about the synchronous whirl frequency, whatever the threshold speed",
        why="'similar' read as within ±20 % of the translational synchronous whirl frequency, on every O-ring at every "
            "pressure from 30 to 80 psig (the thesis' own inputs), while the threshold speed itself varies about twofold",
        note="the approximation the thesis used to pick each O-ring's k and c holds",
        models=_OUT_OF_SAMPLE),
    row("rig.frequency_dependent_support_steepens", _steepen, source="section 6.3, Fig. 6.3.1",
        quote="The theoretical curves for the 75° Silicon and 75° Nitrile rubbers are less steep than their "
              "experimental counterparts, which may be due to the use of fixed 'mean' values for K̄p and C̄p ... "
              "Allowance for the variations in the values of K̄p and C̄p ... would tend to increase the slope of the "
              "theoretical curves",
        thesis="K̄p, C̄p varying with frequency would make the silicon and 75° nitrile threshold curves steeper",
        why="the experimental slopes are not in the OCR (that half is not checkable); the second half is: k and c of "
            "each O-ring taken at the synchronous whirl frequency at each pressure (the 60° nitrile's frequency "
            "exponents, Fig. 5.1.3), against the fixed 65-psig values, slope of a straight line over 30-80 psig",
        expect="differs",
        note="the opposite: at low pressure the whirl is slower, the rubber softer and more damping, which raises the "
             "low-pressure thresholds and flattens both curves",
        models={"thesis program": Judge("agrees", "out of sample: at the thesis' inputs k and c at the synchronous "
                                                  "frequency steepen both curves a little (silicon 380 → 396 rpm/psi, "
                                                  "75° nitrile 336 → 340)"),
                "printout fit": Judge("agrees", "out of sample: a little steeper, as the program")}),
    row("rig.pressure_raises_whirl_ratio", _whirl_ratio_pressure, source="section 5.4 (Figs 3.4.7-3.4.9)",
        quote="The effect of increasing supply pressure is to increase the whirl ratio, which is compatible with the "
              "theoretical predictions of Figs. 3.4.7 to 3.4.9.",
        thesis="the whirl ratio (threshold over synchronous speed) rises with the supply pressure",
        why="checked where the thesis points, on the maps of Figs 3.4.7-3.4.9: the rotor-mode onset over the lower "
            "synchronous whirl speed at P̄s = 2, 5, 10, for K̄p = 1, 3, 10 and C̄p = 0, 1; 'increase' read as a rise "
            "at each step and of at least 5 % from P̄s = 2 to 10 (0.1 on 2, the least the printed two-figure whirl "
            "ratios could show)", expect="differs",
        note="at C̄p = 0 the whirl ratio stays near 2 at every pressure (it is the twice-synchronous rule); it rises "
             "with pressure only on the damped supports",
        models={"thesis program": Judge("differs", "out of sample: at C̄p = 0 the ratio is pinned at 2 (γ = 1/2); it "
                                                   "rises only on the damped supports"),
                "printout fit": Judge("differs", "out of sample: flat at C̄p = 0 (2.17-2.19), rising only on the "
                                                 "damped supports")}),
    row("rig.load_linear_to_half_clearance", _linear, source="section 5.3, Fig. 5.3.1",
        quote="The load versus displacement plots for the gas film at the various values of supply pressure are quite "
              "linear up to ε = 0.5.",
        thesis="the hydrostatic load is quite linear in the displacement up to ε = 0.5",
        why="the measured plots are not in the OCR; the theory's hydrostatic load (Λ = 0) is checked: 'quite linear' "
            "read as a secant stiffness W̄/ε at ε = 0.5 within 10 % of its value as ε → 0, at 30 and 80 psig",
        expect="differs",
        note="in the linearized ph film the hydrostatic load is A ε/(η(1+η)) with A fixed, 24 % stiffer at ε = 0.5 than "
             "linear at every pressure: the first-order film's 1/H integration, not a property of the rig",
        models={"thesis program": Judge("differs", "the same shape (the hypotheses do not change ε/(η(1+η)))"),
                "printout fit": Judge("differs", "the same shape")}),
    row("rig.within_10_percent", lambda model: ("the measured thresholds are not in the OCR", None),
        source="sections 6.3 and 7, Fig. 6.3.1",
        quote="The experimental results are seen to confirm the theoretical predictions of threshold speed, generally "
              "to within 10 percent which is regarded as satisfactory for design purposes.",
        thesis="experiment confirms the predicted threshold speeds generally to within 10 per cent", ocr="lost",
        ocr_note="Fig. 6.3.1's and Fig. 5.4.1's measured thresholds are not in the OCR text", expect="not checkable",
        note="the one measured threshold number that survives is a lower bound (Viton stable to 42,500 rpm at 45 "
             "psig), already scored as the Viton threshold at 45 psig",
        models=_THRESHOLDS_LOST),
    row("rig.theory_overestimates_except_rigid", lambda model: ("the measured thresholds are not in the OCR", None),
        source="section 6.3, Fig. 6.3.1",
        quote="With the exception of the curves for the 'rigid' bearing, the theory tends to overestimate the threshold "
              "speed.", thesis="the theory overestimates the threshold speeds, except for the rigid bearing",
        ocr="lost", ocr_note="the measured curves of Fig. 6.3.1 are not in the OCR text", expect="not checkable",
        note="needs the measured thresholds, which are lost; the one survivor (Viton at 45 psig, stable to 42,500 "
             "rpm) lies above the thesis' own 40,000, the other way",
        models=_THRESHOLDS_LOST),
    row("rig.first_clearance_near_nominal",
        lambda model: ((lambda r: (f"{100 * r:.1f} % below the nominal clearance", r <= 0.10))((0.0006 - 0.00056) / 0.0006)),
        kind="arithmetic", source="section 4.2.4",
        quote="The mean radial clearance of each bearing, given by half the difference between the rotor and bush sizes, "
              "was found to be 0.00056 in, which was close to the nominal design value of 0.0006 in.",
        thesis="the measured mean radial clearance, 0.00056 in, was close to the nominal 0.0006 in",
        why="'close' read as within 10 % of the nominal value (the clearance before the bearings were re-ground to "
            "the 0.0013 in of the tests, section 5.2)", note="0.00056 in is 6.7 % below the nominal 0.0006 in"),
    row("rig.probe_accuracy_fraction", lambda model: _PROBE_ACCURACY_IN / rig.TABLE_I.mean_clearance_in,
        kind="arithmetic", source="section 4.4.1",
        quote="The probes which were used have a peak to peak amplitude range of 0.005 in and a stated accuracy of "
              "100 μin (about 8 per cent of the bearing radial clearance).", thesis=0.08, tolerance=0.005,
        tolerance_kind="absolute", ocr="reconstructed",
        ocr_note="the OCR prints the accuracy as 'loop in': read as 100 μin (1, 0, 0 read as l, o, o and μ as p); "
                 "that is 7.7 % of the tests' 0.0013 in, 18 % of the first clearance, 0.00056 in",
        why="'about 8 per cent', one figure: ±0.5 %; against the mean clearance of the tests (Table I, 0.0013 in)",
        note="100 μin over the mean clearance of Table I's two bearings (0.00128 and 0.00132 in)"),
    row("rig.turbine_estimate", _turbine, kind="arithmetic", source="section 4.2.2",
        quote="Estimates for the test rig showed that the bearing power loss was very small and that the turbine speed "
              "was close to the 'runaway' speed i.e. u → Vj, indicating a probable maximum speed in excess of "
              "100,000 r.p.m.",
        thesis="the bearing power loss is very small and the turbine runs close to its runaway speed "
               "(u → Vj), with a probable maximum speed in excess of 100,000 rpm",
        note="Petroff's friction of two bearings against 2ηṁu(Vj − u) with η = 1, 6.8 cu ft/min of free air "
             "expanded from a pressure ratio of 6.1 at 20 °C, buckets on the 2 in diameter"),
    row("rig.max_speed_low_efficiency", _efficiency, kind="arithmetic", source="section 5.4",
        quote="The maximum speed obtained on the test rig was 42,500 r.p.m. ... The Petroff Equation has previously "
              "been found to give reliable estimates of bearing power loss, which implies a much lower turbine "
              "efficiency than that assumed in the design.",
        thesis="with Petroff's loss, the maximum speed of 42,500 rpm implies a much lower turbine efficiency than the "
               "design assumed", why="'much lower' read as below half the design's efficiency (which was 1)",
        note="the efficiency that balances Petroff's loss of two bearings at 42,500 rpm is a few per cent of the "
             "design's: the inference holds (the thesis adds that the drive air was limited and fluctuated)"),
), chapter="rig", kind="prediction")
