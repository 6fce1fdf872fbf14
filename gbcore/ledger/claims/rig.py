"""Ledger: the test rig (chapter 4, Table I) and theory against experiment (chapters 5 and 6).

The rig is *calibrated where it should be*: its groups come from Table I with air at room
temperature (section 4.3: the supply air passes along 50 ft of pipe and is not cooled), and
the one parameter of the film the thesis itself calibrated, the restrictors' C_D, is fitted
to the synchronous whirl frequencies measured at 65 psig (the section 6.1 table), for each
model separately (:func:`gbcore.thesis.rig.calibrate_discharge_coefficient`).  That fit is a
calibration row; the thresholds, frequency ratios and the other predictions are then judged
out of sample under it.  Fig. 5.4.1's and Fig. 6.3.1's measured points are not in the OCR
text as numbers: the experiment enters only through the statements of sections 5.3, 5.4,
6.1 and 6.3 that survive, and the statements that need the lost points are not checkable.
"""
from __future__ import annotations

from functools import lru_cache

import numpy as np

from ...model.bearing import Groups
from ...model.supports import ORING_TABLE
from ...theory import film
from ...thesis import maps as ds
from ...thesis import program, rig, turbine
from ..registry import Judge, claim

_PRESSURES = (30.0, 40.0, 50.0, 60.0, 70.0, 80.0)
_V = program.variant


@lru_cache(maxsize=1)
def _groups() -> Groups:
    return rig.table_groups()


@lru_cache(maxsize=None)
def calibration(model: str) -> rig.DischargeCalibration:
    """The C_D calibration of the rig under a model (Table I, room-temperature air)."""
    return rig.calibrate_discharge_coefficient(_V(model))


def _threshold(model: str, support, psig: float) -> rig.RigThreshold:
    return rig.threshold_at(support, psig, calibration(model).groups, _V(model))


def _sync(model: str, support, psig: float) -> dict:
    return rig.synchronous_speeds(support, psig, calibration(model).groups, _V(model))


# --------------------------------------------------------------------------- section 6.1: the groups

_S61 = "section 6.1 ('Estimated from the data in Table I')"

claim("rig.feeding_parameter", chapter="rig", kind="prediction", source="section 6.1 (Λs = 6μNd√(ℜT)/(paC²))",
      quote="The feeding parameter becomes Λs = 6μNd√(ℜT)/(paC²) = 0.82 based on the average radial clearance of "
            "0.0013 in.",
      thesis=0.82, tolerance=0.005, tolerance_kind="absolute", why="printed to 2 decimals", expect="differs",
      note="Table I (8 holes of 0.0135 in, C = 0.0013 in) with room-temperature air (20 °C, μ = 2.62e-9 reyn; "
           "section 4.3: the air was not cooled after 50 ft of pipe) gives 0.780, 4.8 % low; 0.82 needs μ√T 5.1 % "
           "larger than room-temperature air has, or C = 0.00127 in")(lambda model: _groups().feeding_parameter)

claim("rig.load", chapter="rig", source="section 6.1 (W̄ = W/(paLD))", kind="input", quote="W̄ = 0.195",
      thesis=0.195, tolerance=0.009, why="Table I gives the rotor mass to 2 figures (5.7 lb, ±0.9 %)",
      note="an input: W̄ = 2.85 lbf/(14.7 psi × 1 in²) = 0.194 with half the 5.7 lb rotor per bearing")(
    lambda model: _groups().load)

claim("rig.line_feed_factor", chapter="rig", kind="prediction", source="section 6.1", quote="λ = 1.46", thesis=1.46,
      tolerance=0.005, tolerance_kind="absolute", why="printed to 2 decimals", expect="differs",
      note="the source/sink formula 2.3.25a with N = 8, a = d/2 = 0.00675 in, L/D = 1 gives 1.556; 1.46 needs "
           "d = 0.0198 in; the restrictors are choked from 35 to 80 psig, where λ has no effect")(
    lambda model: _groups().line_feed_factor)

claim("rig.Q", chapter="rig", kind="prediction", source="section 6.1", quote="Q = 2mr paC⁵/(μ²R⁴LD) = 1920", thesis=1920.0,
      tolerance=0.01, why="Table I's 5.7 lb carries ±0.9 % and μ = 2.62e-9 reyn ±0.2 %", expect="differs",
      note="Q from Table I is 1878, 2.2 % low; 1920 needs a 5.83 lb rotor, or μ = 2.59e-9 reyn (1.1 % lower, "
           "the opposite of what Λs asks)")(lambda model: _groups().rotor_mass)

claim("rig.mass_ratio", chapter="rig", source="section 6.1", kind="input", quote="m̄ = mb/mr = 0.385",
      thesis=0.385, tolerance=0.005, why="printed to 3 figures; Table I's 5.7 lb (±0.9 %) leaves the last digit open",
      note="an input: m̄ = 1.1 lb / 2.85 lb = 0.386")(lambda model: _groups().mass_ratio)

# --------------------------------------------------------------------------- the calibration of C_D

_MEASURED = [ORING_TABLE[m].frequency_hz for m in ORING_TABLE]


def _cal_note(model: str) -> str:
    return {"reference": "C_D fitted to the four measured synchronous frequencies (one parameter, four data; Table I "
                         "groups, room-temperature air): every material within 2 % after the fit",
            "thesis program": "the same fit with the program's film: a larger C_D, because choked flow without √k "
                              "passes less air; the same quality of fit",
            "printout fit": "the same fit with the printout fit's film"}[model]


claim("rig.cd_calibration", chapter="rig", kind="calibration",
      source="section 6.1 table (synchronous frequencies estimated from Fig. 5.4.1 at 65 psig)",
      quote="the synchronous whirl speeds were estimated for each O-ring material at a representative bearing supply "
            "pressure of 65 lbf/in²: 75° Silicon 128, 60° Nitrile 158, 75° 155, 90° 167",
      thesis=_MEASURED, unit="Hz", tolerance=0.025,
      why="read by the thesis off its measured points of Fig. 5.4.1, taken as ±2.5 %",
      note=_cal_note("reference"),
      models={"thesis program": Judge("agrees", _cal_note("thesis program"), "in"),
              "printout fit": Judge("agrees", _cal_note("printout fit"), "in")},
      fitted=lambda model: {"C_D": calibration(model).discharge_coefficient,
                            "rms misfit": calibration(model).rms_log_misfit},
      replaces=tuple(f"rig.synchronous_65psig.{m.replace(' ', '_')}" for m in ORING_TABLE))(
    lambda model: [calibration(model).computed_hz[m] for m in ORING_TABLE])


def _cd(model: str) -> float:
    return calibration(model).discharge_coefficient


claim("rig.cd_0p6_matches_film_stiffness", chapter="rig", kind="prediction", source="section 6.2, Fig. 6.2.1",
      quote="The theoretical curve for CD = 0.6 agrees sufficiently well with the experimental curves to justify the "
            "use of this value of discharge coefficient in the subsequent estimates of threshold speed.",
      thesis=0.6, tolerance=0.1, tolerance_kind="absolute",
      why="the measured stiffness of Fig. 6.2.1 is not in the OCR; the synchronous frequencies measured on the same "
          "rig are set by the same film, so the C_D they imply is compared with 0.6; ±0.1, half the spacing of the "
          "values the thesis tried (1.0, 0.8, 0.6)",
      expect="differs",
      note="the synchronous whirl implies C_D = 0.73 with the clean theory: nearer the 0.8 the thesis tried than 0.6",
      models={"thesis program": Judge("differs", "out of sample: with the program's film the synchronous whirl "
                                                 "implies C_D = 0.98, far from 0.6"),
              "printout fit": Judge("differs", "out of sample: far from 0.6")})(_cd)

# --------------------------------------------------------------------------- section 6.3: predictions

_VITON = ("With these support conditions (K̄p = 2.80 and C̄p = 156) the computed threshold speeds at ps = 45 and 55 "
          "lbf/in², are 40,000 and 50,000 r.p.m. respectively, which are in reasonable agreement with the "
          "experimental evidence.")
_RPM_WHY = "printed as round thousands, read as ±2,500 rpm (nearest 5,000); the calibrated rig, out of sample"

claim("rig.viton_threshold_45psig", chapter="rig", kind="prediction", source="section 6.3 (60° Viton, K̄p = 2.80, C̄p = 156)",
      quote=_VITON, thesis=40000.0, unit="rpm", tolerance=2500.0, tolerance_kind="absolute", why=_RPM_WHY,
      figures=("6.3.1",),
      note="the calibrated clean theory gives 41,900 rpm (with the printed groups and C_D = 0.6 it would give "
           "36,700); the experiment ran stable to the rig's top speed, 42,500 rpm (sections 5.4, 7), a lower bound "
           "that both this and the thesis' 40,000 fall just short of",
      models={"thesis program": Judge("agrees", "out of sample: 40,700 rpm"),
              "printout fit": Judge("agrees", "out of sample: 42,400 rpm")},
      replaces=("rig.viton_stable_42500_45psig",))(
    lambda model: _threshold(model, "viton 60", 45.0).speed_rpm)

claim("rig.viton_threshold_55psig", chapter="rig", kind="prediction", source="section 6.3 (60° Viton, K̄p = 2.80, C̄p = 156)",
      quote=_VITON, thesis=50000.0, unit="rpm", tolerance=2500.0, tolerance_kind="absolute", why=_RPM_WHY,
      figures=("6.3.1",),
      note="the calibrated clean theory gives 49,300 rpm",
      models={"thesis program": Judge("agrees", "out of sample: 50,000 rpm"),
              "printout fit": Judge("agrees", "out of sample: 51,800 rpm")})(
    lambda model: _threshold(model, "viton 60", 55.0).speed_rpm)

claim("rig.silicon_gamma_45psig", chapter="rig", kind="prediction", source="sections 5.4 and 6.3 (75° silicon, 45 psig)",
      quote="At ps = 45 lbf/in² the predicted threshold frequency ratio of 0.21 for the 75° Silicon O-rings compares "
            "with the observed value of 0.25.",
      thesis=0.21, tolerance=0.005, tolerance_kind="absolute", figures=("6.3.1",),
      why="the thesis' prediction, printed to 2 decimals (its observation, 0.25, was read off an oscilloscope and "
          "is the same datum seen from the experiment: not scored twice)",
      expect="differs",
      note="the calibrated clean theory gives γ = 0.202 at the threshold, below both the thesis' 0.21 and the "
           "observed 0.25",
      models={"thesis program": Judge("agrees", "out of sample: γ = 0.210"),
              "printout fit": Judge("differs", "out of sample: 0.202, as the clean theory")},
      replaces=("rig.silicon_gamma_45psig_predicted", "rig.silicon_gamma_45psig_observed"))(
    lambda model: _threshold(model, "silicon 75", 45.0).gamma)

claim("rig.viton_whirl_ratio_45psig", chapter="rig", kind="prediction",
      source="sections 5.4 and 7 (experiment, Fig. 5.4.1)",
      quote="For one material in particular, called Viton, the bearing is stable up to the maximum speed of the test "
            "rig (42,500 r.p.m.) at the lowest supply pressure (45 lbf/in²), which is 5.2 times the corresponding "
            "synchronous whirl speed.",
      thesis=5.2, tolerance=0.05, tolerance_kind="absolute", why="printed to 2 figures", expect="differs",
      note="42,500 rpm over the calibrated rig's synchronous whirl speed on Viton at 45 psig: the 5.2 implies a "
           "measured synchronous speed of 8,170 rpm; the book's is higher",
      models={"thesis program": Judge("differs", "out of sample"),
              "printout fit": Judge("differs", "out of sample")})(
    lambda model: turbine.RIG_MAXIMUM_SPEED_RPM / _sync(model, "viton 60", 45.0)["translational_lower"])


def _conical(model: str) -> list:
    r = []
    for s in rig.FIG_631_SUPPORTS:
        for p in _PRESSURES:
            sp = _sync(model, s, p)
            r.append(sp["conical_lower"] / sp["translational_lower"])
    return [min(r), max(r)]


claim("rig.conical_to_translational", chapter="rig", kind="prediction", source="section 5.4 (experiment, Fig. 5.4.1)",
      quote="The speeds of the latter are always found to be in the range 1.75 - 1.80 times the former, for a given "
            "pressure.",
      thesis=[1.75, 1.80], tolerance=0.02, tolerance_kind="absolute", within=True,
      why="every ratio inside the range; the ratios are printed to 2 decimals from measured speeds of maximum amplitude", expect="differs",
      note="range over the six supports and 30-80 psig: nitrile and Viton near 1.8, silicon only about 1.65; the "
           "O-ring properties are held at the translational frequency although rubber stiffens with frequency, and "
           "gyroscopic stiffening is neglected (Table I gives no polar moment)",
      models={"thesis program": Judge("differs", "out of sample"),
              "printout fit": Judge("differs", "out of sample")})(_conical)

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


claim("rig.orings_raise_threshold", chapter="rig", kind="prediction", source="section 5.4, Fig. 5.4.1; chapter 7",
      quote="The effect of the O-rings is clearly seen to bring about some substantial increases in threshold speed.",
      thesis="with certain O-ring materials the threshold speed is substantially higher than on the rigid bearing",
      why="'substantial' read as at least 25 % above the rigid bearing's threshold for at least one material at every "
          "pressure (45, 60, 80 psig); the theory, calibrated rig (the measured points are not in the OCR)",
      note="every O-ring raises the threshold; silicon, Viton and the 75° nitrile by half or more",
      models={"thesis program": Judge("agrees", "out of sample"),
              "printout fit": Judge("agrees", "out of sample")})(_substantial)


def _stiffer(model: str) -> tuple[str, bool]:
    g = calibration(model).groups
    v = _V(model)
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


claim("rig.stable_with_support_stiffer_than_film", chapter="rig", kind="prediction", source="section 6.4",
      quote="This can be achieved with values of support stiffness which are substantially higher than the gas film "
            "stiffness, thus overcoming a possible design objection",
      thesis="a support substantially stiffer than the gas film still raises the threshold",
      why="'substantially higher' read as at least 1.5 times the hydrostatic film stiffness at that pressure, and the "
          "raise as at least 25 % over the rigid bearing, for some O-ring at 45 or 65 psig (calibrated rig)",
      note="the nitrile and Viton O-rings are 4-8 times stiffer than the rig's hydrostatic film at 45 psig and still "
           "raise the threshold by 15-90 %",
      models={"thesis program": Judge("agrees", "out of sample"),
              "printout fit": Judge("agrees", "out of sample")})(_stiffer)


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


claim("rig.unstable_frequency_near_synchronous", chapter="rig", kind="prediction", source="section 6.1",
      quote="As an approximation therefore the frequency of the unstable motions of the system near threshold can be "
            "taken as similar to the synchronous whirl speed and to be independent of the actual threshold speed.",
      thesis="near threshold the whirl frequency is about the synchronous whirl frequency, whatever the threshold speed",
      why="'similar' read as within ±20 % of the translational synchronous whirl frequency, on every O-ring at every "
          "pressure from 30 to 80 psig (calibrated rig), while the threshold speed itself varies about twofold",
      note="the approximation the thesis used to pick each O-ring's k and c holds",
      models={"thesis program": Judge("agrees", "out of sample"),
              "printout fit": Judge("agrees", "out of sample")})(_near_sync)


def _slope(curve) -> float:
    p = np.array([t.gauge_psi for t in curve])
    n = np.array([t.speed_rpm for t in curve], dtype=float)
    return float(np.polyfit(p, n, 1)[0])


def _steepen(model: str) -> tuple[str, bool]:
    g, v = calibration(model).groups, _V(model)
    rows, ok = [], True
    for m in ("silicon 75", "nitrile 75"):
        fixed = [rig.threshold_at(m, p, g, v) for p in _PRESSURES]
        varied = [rig.threshold_at(rig.frequency_dependent_support(m, p, g, v), p, g, v) for p in _PRESSURES]
        a, b = _slope(fixed), _slope(varied)
        ok = ok and b > a
        rows.append(f"{m}: {a:.0f} rpm/psi with fixed K, C; {b:.0f} with K, C at the synchronous frequency")
    return "; ".join(rows), ok


claim("rig.frequency_dependent_support_steepens", chapter="rig", kind="prediction", source="section 6.3, Fig. 6.3.1",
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
      models={"thesis program": Judge("differs", "out of sample: flatter too"),
              "printout fit": Judge("differs", "out of sample: flatter too")})(_steepen)


def _whirl_ratio_pressure(model: str) -> tuple[str, bool]:
    v = _V(model)
    rows, ok = [], True
    for kp in (1.0, 3.0, 10.0):
        for cp in (0.0, 1.0):
            r = []
            for ps in (2.0, 5.0, 10.0):
                t = ds.first_onset(ps, kp, cp, mode="rotor", variant=v)
                sc = ds.synchronous_curves(ps, variant=v)
                fin = np.isfinite(sc.lower)
                sync = float(np.interp(np.log(kp), np.log(sc.support_stiffness[fin]), sc.lower[fin]))
                r.append(np.nan if t is None else t.compressibility / sync)
            good = bool(np.all(np.isfinite(r)) and r[0] < r[1] < r[2] and r[2] >= 1.05 * r[0])
            ok = ok and good
            rows.append(f"K̄p = {kp:g}, C̄p = {cp:g}: " + " → ".join(f"{x:.2f}" for x in r))
    return "; ".join(rows), ok


claim("rig.pressure_raises_whirl_ratio", chapter="rig", kind="prediction", source="section 5.4 (Figs 3.4.7-3.4.9)",
      quote="The effect of increasing supply pressure is to increase the whirl ratio, which is compatible with the "
            "theoretical predictions of Figs. 3.4.7 to 3.4.9.",
      thesis="the whirl ratio (threshold over synchronous speed) rises with the supply pressure",
      why="checked where the thesis points, on the maps of Figs 3.4.7-3.4.9: the rotor-mode onset over the lower "
          "synchronous whirl speed at P̄s = 2, 5, 10, for K̄p = 1, 3, 10 and C̄p = 0, 1; 'increase' read as a rise "
          "at each step and of at least 5 % from P̄s = 2 to 10 (0.1 on 2, the least the printed two-figure whirl "
          "ratios could show)",
      expect="differs",
      note="at C̄p = 0 the whirl ratio stays near 2 at every pressure (it is the twice-synchronous rule); it rises "
           "with pressure only on the damped supports",
      models={"thesis program": Judge("differs", "out of sample: at C̄p = 0 the ratio is pinned at 2 (γ = 1/2); it "
                                                 "rises only on the damped supports"),
              "printout fit": Judge("differs", "out of sample: flat at C̄p = 0 (2.17-2.19), rising only on the "
                                               "damped supports")})(_whirl_ratio_pressure)


def _linear(model: str) -> tuple[str, bool]:
    eps = np.array([0.01, 0.1, 0.2, 0.3, 0.4, 0.5])
    g, v = calibration(model).groups, _V(model)
    out, worst = [], 0.0
    for p in (30.0, 80.0):
        params = rig.case_groups("rigid", p, g).film_parameters(v)
        w = np.asarray(film.steady_state(params, 0.0, eps).load, dtype=float)
        k = w / eps
        worst = max(worst, float(k[-1] / k[0] - 1.0))
        out.append(f"{p:g} psig: W̄/ε rises {100 * (k[-1] / k[0] - 1):.0f} % from ε → 0 to ε = 0.5")
    return "; ".join(out), worst <= 0.10


claim("rig.load_linear_to_half_clearance", chapter="rig", kind="prediction", source="section 5.3, Fig. 5.3.1",
      quote="The load versus displacement plots for the gas film at the various values of supply pressure are quite "
            "linear up to ε = 0.5.",
      thesis="the hydrostatic load is quite linear in the displacement up to ε = 0.5",
      why="the measured plots are not in the OCR; the theory's hydrostatic load (Λ = 0) is checked: 'quite linear' "
          "read as a secant stiffness W̄/ε at ε = 0.5 within 10 % of its value as ε → 0, at 30 and 80 psig",
      expect="differs",
      note="in the linearized ph film the hydrostatic load is A ε/(η(1+η)) with A fixed, 24 % stiffer at ε = 0.5 than "
           "linear at every pressure: the first-order film's 1/H integration, not a property of the rig",
      models={"thesis program": Judge("differs", "the same shape (the hypotheses do not change ε/(η(1+η)))"),
              "printout fit": Judge("differs", "the same shape")})(_linear)


claim("rig.within_10_percent", chapter="rig", kind="prediction", source="sections 6.3 and 7, Fig. 6.3.1",
      quote="The experimental results are seen to confirm the theoretical predictions of threshold speed, generally "
            "to within 10 percent which is regarded as satisfactory for design purposes.",
      thesis="experiment confirms the predicted threshold speeds generally to within 10 per cent", ocr="lost",
      ocr_note="Fig. 6.3.1's and Fig. 5.4.1's measured thresholds are not in the OCR text",
      expect="not checkable",
      note="the one measured threshold number that survives is a lower bound (Viton stable to 42,500 rpm at 45 "
           "psig), already scored with rig.viton_threshold_45psig",
      models={"thesis program": Judge("not checkable", "the measured thresholds are lost")})(
    lambda model: ("the measured thresholds are not in the OCR", None))

claim("rig.theory_overestimates_except_rigid", chapter="rig", kind="prediction", source="section 6.3, Fig. 6.3.1",
      quote="With the exception of the curves for the 'rigid' bearing, the theory tends to overestimate the threshold "
            "speed.",
      thesis="the theory overestimates the threshold speeds, except for the rigid bearing", ocr="lost",
      ocr_note="the measured curves of Fig. 6.3.1 are not in the OCR text", expect="not checkable",
      note="needs the measured thresholds, which are lost; the one survivor (Viton at 45 psig, stable to 42,500 "
           "rpm) lies above the thesis' own 40,000, the other way",
      models={"thesis program": Judge("not checkable", "the measured thresholds are lost")})(
    lambda model: ("the measured thresholds are not in the OCR", None))

# --------------------------------------------------------------------------- section 4.2.2: the turbine


@claim("rig.turbine_estimate", chapter="rig", kind="prediction", source="section 4.2.2",
       quote="Estimates for the test rig showed that the bearing power loss was very small and that the turbine speed "
             "was close to the 'runaway' speed i.e. u → Vj, indicating a probable maximum speed in excess of "
             "100,000 r.p.m.",
       thesis="bearing power loss very small, turbine close to its runaway speed (u → Vj), "
              "probable maximum speed in excess of 100,000 rpm",
       note="Petroff's friction of two bearings against 2ηṁu(Vj − u) with η = 1, 6.8 cu ft/min of free air "
            "expanded from a pressure ratio of 6.1 at 20 °C, buckets on the 2 in diameter")
def _turbine(model) -> tuple[str, bool]:
    t = turbine.DRIVE_TURBINE
    n = turbine.turbine_balance_speed(t)
    frac = n / t.runaway_speed_rpm()
    loss = turbine.bearing_friction_power(100000.0) / t.power(t.runaway_speed_rpm() / 2.0)
    return (f"balance at {n:,.0f} rpm, {100 * frac:.0f} % of runaway; at 100,000 rpm the two bearings absorb "
            f"{100 * loss:.1f} % of the turbine's peak power", n > 100000.0 and frac > 0.9 and loss < 0.1)


@claim("rig.max_speed_low_efficiency", chapter="rig", kind="prediction", source="section 5.4",
       quote="The maximum speed obtained on the test rig was 42,500 r.p.m. ... The Petroff Equation has previously "
             "been found to give reliable estimates of bearing power loss, which implies a much lower turbine "
             "efficiency than that assumed in the design.",
       thesis="with Petroff's loss, the maximum speed of 42,500 rpm implies a much lower turbine efficiency than the "
              "design assumed",
       why="'much lower' read as below half the design's efficiency (which was 1)",
       note="the efficiency that balances Petroff's loss of two bearings at 42,500 rpm is a few per cent of the "
            "design's: the inference holds (the thesis adds that the drive air was limited and fluctuated)")
def _efficiency(model) -> tuple[str, bool]:
    eta = turbine.efficiency_for_speed(turbine.RIG_MAXIMUM_SPEED_RPM)
    return (f"implied turbine efficiency {100 * eta:.1f} % against the design's {100 * turbine.DRIVE_TURBINE.efficiency:.0f} %",
            eta < 0.5 * turbine.DRIVE_TURBINE.efficiency)

