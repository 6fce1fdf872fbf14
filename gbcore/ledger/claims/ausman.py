"""Ledger: Appendix II, Boffey's 1969 Gas Bearing Symposium paper (Figs 3-11 and their narrative).

Several parameters of the paper are illegible in the OCR.  They are calibrated openly in
:mod:`gbcore.thesis.appendix2` (Y/H² from the rigid onset H = 0.6; τ', ν' fitted to the four
Fig. 4 numbers): those five numbers, and the two statements they imply (the overlap of the
zones and the upper zone's cessation), are calibration rows, the parameters read from the OCR
are inputs, and only the rest are predictions.  Every model shares these computations (the
paper's long-bearing film is Ausman's), except in Fig. 8: the reconstructed program carries
the gyroscopic sign the paper's result needs (:data:`gbcore.thesis.program.PAPER_GYROSCOPIC_SIGN`).

Examples
--------
>>> from gbcore.ledger.registry import declared
>>> [c.id for c in declared("ausman")][:3]
['ausman.base.F0', 'ausman.base.mass_ratio', 'ausman.base.inertia_ratio']
"""
from __future__ import annotations

import functools

import numpy as np

from ...theory import ausman as a
from ..registry import Judge, declare, row
from ...thesis import appendix2 as a2
from ...thesis import program

_SRC = "Appendix II (1969 paper)"
def _fig4_fit(model) -> dict:
    p = a2.calibrate_conical_fig4().parameters
    return {"τ'": p["tau"], "ν'": p["nu"]}


_FIT = "calibration: one of the 4 Fig. 4 numbers that τ', ν' (2 parameters) are fitted to, so not a prediction"
_FIG4 = ("The first onset of whirl occurs at H = 0.53 and cessation from the lower zone would occur at H = 6.0. A "
         "second whirl onset is shown to occur at H = 3.7, thus the system is actually unstable until whirl "
         "cessation takes place from the upper whirl zone at just above H = 10.0.")


@functools.lru_cache(maxsize=1)
def _fig4():
    return a.classify_zones(a.whirl_zones(a2.fig4_system()))


@functools.lru_cache(maxsize=1)
def _inertia_scan():
    out = {}
    for i in (0.05, 0.1, 0.2):
        out[i] = a.classify_zones(a.whirl_zones(a2.fig4_system(mass_ratio=i)))
    return out


@functools.lru_cache(maxsize=2)
def _gyro_scan(sign: str):
    """Rigid-support onset and Fig. 4 lower-zone onset for :math:`I_P/I_R` = 0, 0.2, 0.4."""
    rows = []
    for g in (0.0, 0.2, 0.4):
        s = a2.fig4_system(gyroscopic_ratio=g, gyroscopic_sign=sign)
        lower, _ = a.classify_zones(a.whirl_zones(s))
        rows.append((g, a.rigid_onset(s), lower.onset if lower else None))
    return tuple(rows)


# --------------------------------------------------------------------------- base parameters as read


def _s_over_h2(model) -> float:
    return a2.PAPER_CYLINDRICAL_PARAMETER


# --------------------------------------------------------------------------- Fig. 4 narrative

def _rigid_onset(model) -> float:
    return a.rigid_onset(a2.fig4_system())


def _rigid_always(model) -> tuple:
    zs = a.whirl_zones(a2.fig4_system().with_(stiffness=None), energy=False)
    first = zs[0]
    cessation = "no cessation" if first.cessation is None else f"cessation H = {first.cessation:.3f}"
    return (f"onset H = {first.onset:.3f}, {cessation}", first.cessation is None)


def _upper_cess(model) -> float:
    return _fig4()[1].cessation


def _overlap(model) -> tuple:
    lo, up = _fig4()
    ok = up is not None and lo.onset < up.onset < lo.cessation < up.cessation and lo.branch != up.branch
    return (f"lower {lo.onset:.3f}-{lo.cessation:.3f} (branch {lo.branch}), upper "
            f"{up.onset:.3f}-{up.cessation:.3f} (branch {up.branch})", ok)


def _upper_has_cess(model) -> tuple:
    up = _fig4()[1]
    return (f"upper cessation H = {up.cessation:.3f}", up.cessation is not None)


_CESS = ("Cessation from the lower zone is not very clearly defined, as indicated by the slope of the curve as it "
         "crosses over the imaginary axis. Here the orbital speed reduces to about one tenth of the rotor speed")


def _whirl_cess(model) -> float:
    return _fig4()[0].whirl_cessation


def _crossing_angles() -> dict:
    """Angle (degrees) between the critical root's locus and the imaginary axis at each crossing of Fig. 4."""
    import math

    s = a2.fig4_system()
    out = {}
    for name, z in zip(("lower", "upper"), _fig4()):
        for end in ("onset", "cessation"):
            h, w = getattr(z, end), getattr(z, "whirl_" + end)
            step = 1e-4
            r1 = a.zones._nearest_root(s, h * (1 - step), complex(0.0, w))
            r2 = a.zones._nearest_root(s, h * (1 + step), complex(0.0, w))
            d = r2 - r1
            out[f"{name} {end}"] = math.degrees(math.atan2(abs(d.real), abs(d.imag)))
    return out


def _ill_defined(model) -> tuple:
    ang = _crossing_angles()
    shallow = min(ang, key=ang.get)
    return ("crossing angles: " + ", ".join(f"{k} {v:.1f}°" for k, v in ang.items()), shallow == "lower cessation")


def _modes(model) -> tuple:
    lo, up = _fig4()
    return (f"sleeve energy share at onset: lower {lo.sleeve_share_onset:.3f}, upper "
            f"{up.sleeve_share_onset:.3f}", lo.sleeve_share_onset < 0.1 and up.sleeve_share_onset > 0.9)


def _inertia(model) -> tuple:
    sc = _inertia_scan()
    up = [sc[i][1].onset for i in (0.2, 0.1, 0.05)]
    lo_on = [sc[i][0].onset for i in (0.2, 0.1, 0.05)]
    lo_ce = [sc[i][0].cessation for i in (0.2, 0.1, 0.05)]
    span = lambda v: float(np.log(max(v) / min(v)))  # noqa: E731
    ok = (up[0] < up[1] < up[2] and span(lo_on) < np.log(1.02) and span(lo_ce) < span(up) / 3)
    return (f"upper onset {up[0]:.2f} → {up[1]:.2f} → {up[2]:.2f}; lower onset "
            f"{min(lo_on):.3f}-{max(lo_on):.3f}, lower cessation {min(lo_ce):.2f}-{max(lo_ce):.2f}", ok)


def _gyro_text(sign: str) -> tuple:
    rows = _gyro_scan(sign)
    txt = "; ".join(f"Iₚ/Iᵣ = {g:g}: rigid onset {'none' if r is None else f'{r:.3f}'}, "
                    f"lower onset {'none' if lo is None else f'{lo:.3f}'}" for g, r, lo in rows)
    r0, lo0 = rows[0][1], rows[0][2]
    destab = all(r is not None and r < r0 and lo is not None and lo < lo0 for _, r, lo in rows[1:]) and \
        rows[1][1] > rows[2][1] and rows[1][2] > rows[2][2]
    return (txt, destab)


def _gyro(model) -> tuple:
    return _gyro_text("physical" if model == "reference" else program.PAPER_GYROSCOPIC_SIGN)


def _stable_all(model) -> tuple:
    m = a.stability_map(a2.fig4_system(), np.geomspace(0.003, 0.03, 6), [0.01, 0.03, 0.1], energy=False)
    st = m.stable_everywhere
    pts = [(float(m.stiffness[j]), float(m.damping[i])) for i, j in zip(*np.nonzero(st))]
    txt = (f"{len(pts)} of {st.size} grid points stable throughout, e.g. τ' = {pts[0][0]:.4f}, "
           f"ν' = {pts[0][1]:.3f}" if pts else "no stable point on the grid")
    return (txt, bool(pts))


def _small_nu(model) -> tuple:
    s = a2.fig4_system()
    taus = np.geomspace(0.003, 0.03, 6)
    gaps = []
    for tau in taus:
        z0 = a.classify_zones(a.whirl_zones(s.with_(stiffness=float(tau), damping=0.0), energy=False))[0]
        z1 = a.classify_zones(a.whirl_zones(s.with_(stiffness=float(tau), damping=0.001), energy=False))[0]
        if z0 is not None and z1 is not None and z0.onset and z1.onset:
            gaps.append(abs(z1.onset / z0.onset - 1.0))
    return (f"lower-zone onset, ν' = 0.001 against ν' = 0 over τ' = 0.003-0.03: within {100 * max(gaps):.0f} %", None)


def _trans(model) -> tuple:
    s = a.WhirlSystem("translatory", 0.2, 0.454, 0.1, stiffness=0.5, damping=0.03)
    lo, up = a.classify_zones(a.whirl_zones(s))
    ok = (up is not None and lo.onset < up.onset < lo.cessation and 0.45 < lo.whirl_onset < 0.5
          and lo.sleeve_share_onset < 0.1 < 0.9 < up.sleeve_share_onset)
    return (f"lower {lo.onset:.3f}-{lo.cessation:.3f}, upper {up.onset:.3f}-{up.cessation:.3f}", ok)


def _marsh(model) -> tuple:
    return ("not rebuilt (no data)", None)


#: the paper's base parameters as read from the OCR: (name, field of the Fig. 4 system or None for the paper's mass
#: ratio, value, how the OCR prints it)
_BASE = (("F0", "load_parameter", 0.2, "'• = O2' read as F0 = 0.2 (ε0 = 0.2 and F0 = 0.02 were tried "
                                       "and fail the Fig. 4 narrative)"),
         ("mass_ratio", None, 0.1, "'Wi1 = 0.1': m' = m_B/m_R"),
         ("inertia_ratio", "mass_ratio", 0.1, "'7:' = 0.1': I' = I_B/I_R (the conical system's ratio)"))
#: Fig. 4's three single numbers: (name, zone, end, printed value, relative tolerance, why)
_FIG4_NUMBERS = (("lower_onset", 0, "onset", 0.53, 0.05, "printed 0.53; a curve reading at a lost τ', ±5 %"),
                 ("lower_cessation", 0, "cessation", 6.0, 0.05, "printed 6.0; the paper calls it 'not very "
                                                                 "clearly defined'; ±5 %"),
                 ("upper_onset", 1, "onset", 3.7, 0.05, "printed 3.7; a curve reading at a lost τ', ±5 %"))
#: what a calibration row shares: the reconstructed program carries the same calibration (the evidence it was fitted on)
_CALIBRATION = {"kind": "calibration", "models": {"thesis program": Judge("agrees", "the same calibration", "in")}}

declare((
    *(row(f"ausman.base.{_id}",
        (lambda model, f=_field: getattr(a2.fig4_system(), f)) if _field else (lambda model: a2.PAPER_MASS_RATIO),
        source=f"{_SRC}, Results", kind="input", thesis=_val, quote=_ocr.split("'")[1] if "'" in _ocr else "",
        tolerance=1e-12, tolerance_kind="absolute", why="as read (exact)", ocr="reconstructed",
        ocr_note=f"the OCR prints {_ocr}: the symbol is read from its place in the list of the paper's parameters",
        note="an input: the value gbcore's Fig. 4 system uses, read from the OCR")
      for _id, _field, _val, _ocr in _BASE),
    row("ausman.base.S_over_H2", _s_over_h2, ocr="reconstructed", source=f"{_SRC}, Results", kind="input",
        thesis=0.454, quote="Si/H2 = 0.454", tolerance=1e-12, tolerance_kind="absolute", why="as read (exact)",
        ocr_note="the OCR prints 'Si/H2 = 0.454': the symbol is read as the paper's Ω/H² = m_R p_a C⁵/(36 π μ² R⁴ D L) "
                 "from its nomenclature", note="an input: used for translatory whirl (Figs 9-10)"),
    row("ausman.fig4.rigid_onset", _rigid_onset, source=f"{_SRC}, Fig. 4 discussion",
        quote="This compares with a single onset speed at approximately H = 0.6, beyond which the bearing is always "
              "unstable, when the support is rigid.", thesis=0.6, tolerance=0.005, tolerance_kind="absolute",
        why="'approximately H = 0.6'", ocr="lost",
        ocr_note="Y/H² is blank in the OCR ('YIN2 = '): it is calibrated on this number",
        note="calibration: Y/H² is fitted so that the rigid-support conical onset is H = 0.6 (one number, one "
             "parameter); Y/H² ≈ 0.086, i.e. I_R/(m_R L²) ≈ 0.19, a rotor about 1.5 bearing lengths long",
        **_CALIBRATION,
        fitted=lambda model: {"Y/H²": a2.calibrate_rigid_conical_parameter().parameters["Y_over_H2"]},
        replaces=("ausman.base.Y_over_H2",)),
    row("ausman.fig4.rigid_always_unstable", _rigid_always, kind="prediction", source=f"{_SRC}, Fig. 4 discussion",
        quote="a single onset speed at approximately H = 0.6, beyond which the bearing is always unstable, when the "
              "support is rigid", thesis="on a rigid support there is a single onset, beyond which the bearing is always unstable",
        note="the half-speed zone of the rigid bearing has no cessation up to H = 16"),
    *(row(f"ausman.fig4.{_key}", lambda model, i=_i, e=_end: getattr(_fig4()[i], e), source=f"{_SRC}, Fig. 4",
        thesis=_val, quote=_FIG4, tolerance=_tol, why=_why, note=_FIT,
        **_CALIBRATION, fitted=_fig4_fit)
      for _key, _i, _end, _val, _tol, _why in _FIG4_NUMBERS),
    row("ausman.fig4.upper_cessation", _upper_cess, source=f"{_SRC}, Fig. 4", quote=_FIG4,
        thesis=[10.0, 10.5], tolerance=0.0, tolerance_kind="absolute",
        why="'just above H = 10.0', taken as 10.0-10.5", note=_FIT,
        **_CALIBRATION),
    row("ausman.fig4.zones_overlap", _overlap, source=f"{_SRC}, Fig. 4",
        quote="This shows the existence of two quite distinct whirl zones which partly overlap in this example.",
        thesis="there are two distinct zones that partly overlap, the upper zone starting inside the lower one",
        note="implied by the four calibrated numbers (0.53 < 3.7 < 6.0 < 10.0) and by the rotor/bearing split the "
             "fit uses, so a consequence of the calibration, not a prediction; found by tracking the roots per branch",
        **_CALIBRATION),
    row("ausman.fig4.upper_has_cessation", _upper_has_cess, source=f"{_SRC}, Fig. 4 and Conclusions",
        quote="An important difference exists here with Marsh's theoretical treatment, which does not appear to "
              "predict a cessation to the upper whirl zone.",
        thesis="unlike Marsh's treatment, the theory predicts a cessation of the upper zone",
        note="the upper zone's cessation at 10.0 is one of the four numbers τ', ν' are fitted to: its existence is "
             "the calibration's, not a prediction",
        **_CALIBRATION),
    *(row(f"ausman.fig5.{_key}", lambda model, i=_i: _fig4()[i].whirl_onset, kind="prediction",
        source=f"{_SRC}, Fig. 5", thesis=[0.45, 0.5], tolerance=0.0, tolerance_kind="absolute",
        quote="At onset to both lower and upper zones, the whirl or orbital speed is generally found to be just less "
              "than half the rotor speed", why="'just less than half the rotor speed', taken as 0.45-0.50",
        note="whirl ratio Im σ at the onset of the zone")
      for _key, _i in (("whirl_lower_onset", 0), ("whirl_upper_onset", 1))),
    row("ausman.fig5.whirl_lower_cessation", _whirl_cess, kind="prediction", source=f"{_SRC}, Fig. 5 discussion",
        quote=_CESS, thesis=0.1, tolerance=0.25, why="'about one tenth of the rotor speed', taken as ±25 %",
        expect="differs",
        note="book ≈ 0.07: a low-frequency rotor whirl as the paper says, but 30 % below 'about one "
             "tenth'; the whirl ratio at this tangential crossing moves with τ' (Fig. 4 calibration)"),
    row("ausman.fig5.lower_cessation_ill_defined", _ill_defined, kind="prediction",
        source=f"{_SRC}, Figs 4-5 discussion", quote=_CESS,
        thesis="the lower zone's cessation is ill-defined, as the root crosses the imaginary axis at a "
               "shallow angle",
        why="'not very clearly defined, as indicated by the slope of the curve' read as the shallowest crossing of "
            "the four of Fig. 4 (angle between the root locus and the imaginary axis)",
        note="the critical root grazes the imaginary axis at the lower cessation (the calibration fixed where the "
             "crossings are, not how steep)"),
    row("ausman.fig7.lower_rotor_upper_bearing", _modes, kind="prediction", source=f"{_SRC}, Fig. 7 and Conclusions",
        quote="The conclusion is, therefore, drawn that the lower zone is mainly associated with an instability of the "
              "rotor and the upper zone with the bearing.",
        thesis="the lower zone is an instability mainly of the rotor, the upper zone of the bearing",
        why="'mainly' read as a sleeve share of the critical mode's kinetic energy at onset below 0.1 (rotor) and "
            "above 0.9 (bearing); the calibration only splits the zones at one half",
        note="shown by the sleeve's share of the critical mode's kinetic energy at onset"),
    row("ausman.fig7.upper_onset_rises_as_inertia_falls", _inertia, kind="prediction", source=f"{_SRC}, Fig. 7",
        quote="The boundary of the lower whirl zone is not significantly affected, whereas the whirl onset speed of "
              "the upper zone shows a marked increase with decrease in inertia ratio.",
        thesis="the upper-zone onset increases markedly as the inertia ratio decreases, while the lower "
               "boundary is not significantly affected",
        why="I' = 0.2, 0.1, 0.05 at the Fig. 4 support; 'not significantly' taken as the lower onset "
            "moving < 2 % and the lower cessation < 1/3 as much (in log) as the upper onset",
        note="the upper onset climbs, the lower zone hardly moves"),
    row("ausman.fig8.gyroscopic_destabilises", _gyro, kind="prediction", source=f"{_SRC}, Fig. 8",
        quote="The effect of the gyroscopic forces is a destabilising one as shown by the changes in the lower whirl "
              "boundary in Figure 8.", thesis="the gyroscopic forces are destabilising (lower whirl boundary)",
        why="'destabilising' read as the rigid and the lower-zone onsets falling as I_P/I_R rises 0 → 0.2 → 0.4",
        expect="differs",
        note="with spin in the film's sense of rotation (the physical sign) gyroscopics stabilise: the onset "
             "rises and the half-speed zone vanishes",
        models={"thesis program": Judge("agrees", "the evidence the reversed gyroscopic sign (A1) was built on: "
                                                  "with it the onsets fall as the paper says; not a test", "in")},
        replaces=("ausman.fig8.reversed_sign_reproduces",)),
    row("ausman.fig6.stable_at_all_speeds", _stable_all, kind="prediction", source=f"{_SRC}, Fig. 6 and Conclusions",
        quote="they show it is theoretically possible, given the necessary values of stiffness and damping ratio, to "
              "have a bearing system which is stable at all speeds",
        thesis="with suitable stiffness and damping ratios the system is stable at all speeds",
        note="a (τ', ν') region with no unstable root for 0.2 ≤ H ≤ 16"),
    row("ausman.fig6.small_nu_close_to_zero", _small_nu, kind="prediction", source=f"{_SRC}, Fig. 6",
        quote="The lower portions of the dashed lines for small value of ν' are very close to the dashed ν' = 0.",
        thesis="on Fig. 6 the curves for small ν' lie close to the ν' = 0 curve", ocr="lost",
        ocr_note="Fig. 6 is not in the OCR text: which curves are dashed and which ν' are 'small' cannot be recovered",
        expect="not checkable",
        note="without the figure the statement has no definite content to test; the lower-zone onset for "
             "ν' = 0.001 lies within about 10 % of the ν' = 0 one over τ' = 0.003-0.03 (book value)",
        models={"thesis program": Judge("not checkable", "the figure is lost")}),
    row("ausman.fig9.translatory_similar", _trans, kind="prediction", source=f"{_SRC}, Figs 9-10",
        quote="The general pattern of behaviour of the system in the cylindrical mode of whirl, given in Figures 9 and "
              "10, is similar to that of the conical mode.",
        thesis="the cylindrical (translatory) mode behaves like the conical mode",
        why="'similar' read as the Fig. 4 pattern: two zones, the upper starting inside the lower, onset whirl just "
            "below half speed, rotor mode below and bearing mode above", ocr="lost",
        ocr_note="the support values of Figs 9-10 are not legible; the book chooses k' = 0.5, c' = 0.03",
        note="Ω/H² = 0.454, m' = 0.1, k' = 0.5, c' = 0.03: two overlapping zones, rotor mode below, bearing mode "
             "above"),
    row("ausman.fig11.marsh_experiments", _marsh, kind="prediction", source=f"{_SRC}, Fig. 11",
        quote="The whirl onset speeds are shown to be theoretically predictable to within quite close limits but there "
              "is some discrepancy between the cessation speeds of the lower whirl zone.",
        thesis="the onset speeds of Marsh's experiments are predicted within close limits, the lower "
               "cessation less well", ocr="lost", ocr_note="neither Marsh's data nor his rig's parameters are in the OCR text",
        expect="not checkable", note="cannot be rebuilt without Marsh's data",
        models={"thesis program": Judge("not checkable", "Marsh's data are not in the thesis")}),
), chapter="ausman")
