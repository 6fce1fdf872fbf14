"""Ledger: Appendix II, Boffey's 1969 Gas Bearing Symposium paper (Figs 3-11 and their narrative).

Several parameters of the paper are illegible in the OCR.  They are calibrated openly in
:mod:`gbcore.theory.ausman` (Y/H² from the rigid onset H = 0.6; τ', ν' fitted to the four Fig. 4
numbers); entries that served as calibration data say so in their note, and only the others
are predictions.
"""
from __future__ import annotations

import functools

import numpy as np

from ...theory import ausman as a
from ..registry import claim
from ...thesis import appendix2 as a2

_SRC = "Appendix II (1969 paper)"
_FIT = "fitted: one of the 4 Fig. 4 numbers that fix τ', ν' (2 parameters), so not a prediction"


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
    """Rigid-support onset and Fig. 4 lower-zone onset for I_P/I_R = 0, 0.2, 0.4."""
    rows = []
    for g in (0.0, 0.2, 0.4):
        s = a2.fig4_system(gyroscopic_ratio=g, gyroscopic_sign=sign)
        lower, _ = a.classify_zones(a.whirl_zones(s))
        rows.append((g, a.rigid_onset(s), lower.onset if lower else None))
    return tuple(rows)


# --------------------------------------------------------------------------- base parameters as read

for _id, _field, _val, _ocr in (
        ("F0", "load_parameter", 0.2, "'• = O2' read as F0 = 0.2 (ε0 = 0.2 and F0 = 0.02 were tried "
                                      "and fail the Fig. 4 narrative, notes §12.5)"),
        ("mass_ratio", None, 0.1, "'Wi1 = 0.1': m' = m_B/m_R"),
        ("inertia_ratio", "mass_ratio", 0.1, "'7:' = 0.1': I' = I_B/I_R (the conical system's ratio)")):
    claim(f"ausman.base.{_id}", chapter="ausman", source=f"{_SRC}, Results", thesis=_val,
          tolerance=1e-12, tolerance_kind="absolute", why="as printed (exact)",
          note=f"the value gbcore's Fig. 4 system uses; OCR {_ocr}")(
        (lambda f=_field: getattr(a2.fig4_system(), f)) if _field else (lambda: a2.PAPER_MASS_RATIO))


@claim("ausman.base.S_over_H2", chapter="ausman", source=f"{_SRC}, Results", thesis=0.454,
       tolerance=1e-12, tolerance_kind="absolute", why="as printed (exact)",
       note="Ω/H² = m_R p_a C⁵/(36 π μ² R⁴ D L) read directly (OCR 'Si/H2 = 0.454'); used for "
            "translatory whirl (Figs 9-10)")
def _s_over_h2() -> float:
    return a2.PAPER_CYLINDRICAL_PARAMETER


@claim("ausman.base.Y_over_H2", chapter="ausman", source=f"{_SRC}, Results ('YIN2 = ', blank)",
       thesis="illegible in the OCR; calibrated so that the rigid-support conical onset is H = 0.6",
       why="qualitative",
       note="calibration, not a prediction: Y/H² ≈ 0.086 ⇒ I_R/(m_R L²) = Y/Ω ≈ 0.19, a rotor "
            "about 1.5 bearing lengths long")
def _y() -> tuple:
    c = a2.calibrate_rigid_conical_parameter()
    y = c.parameters["Y_over_H2"]
    return (f"Y/H² = {y:.4f} (Y/Ω = {y / a2.PAPER_CYLINDRICAL_PARAMETER:.3f}); rigid onset "
            f"{c.fitted['rigid_onset']:.4f}", abs(c.fitted["rigid_onset"] - 0.6) < 1e-6)


# --------------------------------------------------------------------------- Fig. 4 narrative

@claim("ausman.fig4.rigid_onset", chapter="ausman", source=f"{_SRC}, Fig. 4 discussion",
       thesis=0.6, tolerance=0.005, tolerance_kind="absolute",
       why="'approximately H = 0.6'", note="calibration target of Y/H² (not a prediction)")
def _rigid_onset() -> float:
    return a.rigid_onset(a2.fig4_system())


@claim("ausman.fig4.rigid_always_unstable", chapter="ausman", source=f"{_SRC}, Fig. 4 discussion",
       thesis="rigid support: a single onset, beyond which the bearing is always unstable",
       why="qualitative",
       note="the half-speed zone of the rigid bearing has no cessation up to H = 16 (a prediction)")
def _rigid_always() -> tuple:
    zs = a.whirl_zones(a2.fig4_system().with_(stiffness=None), energy=False)
    first = zs[0]
    return (f"onset H = {first.onset:.3f}, cessation {first.cessation}", first.cessation is None)


for _key, _i, _end, _val, _tol, _why in (
        ("lower_onset", 0, "onset", 0.53, 0.05, "printed 0.53; a curve reading at a lost τ', ±5 %"),
        ("lower_cessation", 0, "cessation", 6.0, 0.05, "printed 6.0; the paper calls it 'not very "
                                                        "clearly defined'; ±5 %"),
        ("upper_onset", 1, "onset", 3.7, 0.05, "printed 3.7; a curve reading at a lost τ', ±5 %")):
    claim(f"ausman.fig4.{_key}", chapter="ausman", source=f"{_SRC}, Fig. 4", thesis=_val,
          tolerance=_tol, why=_why, note=_FIT)(
        lambda i=_i, e=_end: getattr(_fig4()[i], e))


@claim("ausman.fig4.upper_cessation", chapter="ausman", source=f"{_SRC}, Fig. 4",
       thesis=[10.0, 10.5], tolerance=0.0, tolerance_kind="absolute",
       why="'just above H = 10.0', taken as 10.0-10.5", note=_FIT)
def _upper_cess() -> float:
    return _fig4()[1].cessation


@claim("ausman.fig4.zones_overlap", chapter="ausman", source=f"{_SRC}, Fig. 4",
       thesis="two distinct zones that partly overlap; the upper zone starts inside the lower one",
       why="qualitative", note="found by tracking the roots per branch (a max Re σ scan cannot see it)")
def _overlap() -> tuple:
    lo, up = _fig4()
    ok = up is not None and lo.onset < up.onset < lo.cessation < up.cessation and lo.branch != up.branch
    return (f"lower {lo.onset:.3f}-{lo.cessation:.3f} (branch {lo.branch}), upper "
            f"{up.onset:.3f}-{up.cessation:.3f} (branch {up.branch})", ok)


@claim("ausman.fig4.upper_has_cessation", chapter="ausman", source=f"{_SRC}, Fig. 4 and Conclusions",
       thesis="unlike Marsh's treatment, the theory predicts a cessation of the upper zone",
       why="qualitative", note="the upper (bearing-mode) zone ends inside the scanned range")
def _upper_has_cess() -> tuple:
    up = _fig4()[1]
    return (f"upper cessation H = {up.cessation:.3f}", up.cessation is not None)


for _key, _i in (("whirl_lower_onset", 0), ("whirl_upper_onset", 1)):
    claim(f"ausman.fig5.{_key}", chapter="ausman", source=f"{_SRC}, Fig. 5",
          thesis=[0.45, 0.5], tolerance=0.0, tolerance_kind="absolute",
          why="'just less than half the rotor speed', taken as 0.45-0.50",
          note="whirl ratio Im σ at the onset of the zone (a prediction)")(
        lambda i=_i: _fig4()[i].whirl_onset)


@claim("ausman.fig5.whirl_lower_cessation", chapter="ausman", source=f"{_SRC}, Fig. 5 discussion",
       thesis=0.1, tolerance=0.25, why="'about one tenth of the rotor speed', taken as ±25 %",
       expect="differs",
       note="book ≈ 0.07: a low-frequency rotor whirl as the paper says, but 30 % below 'about one "
            "tenth'; the whirl ratio at this tangential crossing moves with τ' (Fig. 4 calibration)")
def _whirl_cess() -> float:
    return _fig4()[0].whirl_cessation


@claim("ausman.fig7.lower_rotor_upper_bearing", chapter="ausman", source=f"{_SRC}, Fig. 7 and Conclusions",
       thesis="the lower zone is an instability mainly of the rotor, the upper zone of the bearing",
       why="qualitative",
       note="shown by the sleeve's share of the critical mode's kinetic energy at onset")
def _modes() -> tuple:
    lo, up = _fig4()
    return (f"sleeve energy share at onset: lower {lo.sleeve_share_onset:.3f}, upper "
            f"{up.sleeve_share_onset:.3f}", lo.sleeve_share_onset < 0.1 and up.sleeve_share_onset > 0.9)


@claim("ausman.fig7.upper_onset_rises_as_inertia_falls", chapter="ausman", source=f"{_SRC}, Fig. 7",
       thesis="the upper-zone onset increases markedly as the inertia ratio decreases; the lower "
              "boundary is not significantly affected", why="qualitative",
       note="I' = 0.2, 0.1, 0.05 at the Fig. 4 support; 'not significantly' taken as the lower onset "
            "moving < 2 % and the lower cessation < 1/3 as much (in log) as the upper onset")
def _inertia() -> tuple:
    sc = _inertia_scan()
    up = [sc[i][1].onset for i in (0.2, 0.1, 0.05)]
    lo_on = [sc[i][0].onset for i in (0.2, 0.1, 0.05)]
    lo_ce = [sc[i][0].cessation for i in (0.2, 0.1, 0.05)]
    span = lambda v: float(np.log(max(v) / min(v)))  # noqa: E731
    ok = (up[0] < up[1] < up[2] and span(lo_on) < np.log(1.02) and span(lo_ce) < span(up) / 3)
    return (f"upper onset {up[0]:.2f} → {up[1]:.2f} → {up[2]:.2f}; lower onset "
            f"{min(lo_on):.3f}-{max(lo_on):.3f}, lower cessation {min(lo_ce):.2f}-{max(lo_ce):.2f}", ok)


@claim("ausman.fig8.gyroscopic_destabilises", chapter="ausman", source=f"{_SRC}, Fig. 8",
       thesis="the gyroscopic forces are destabilising (lower whirl boundary)", why="qualitative",
       expect="differs",
       note="with spin in the film's sense of rotation (physical sign) gyroscopics stabilise: the onset "
            "rises and the half-speed zone vanishes; only the reversed I_P ω sign in (5)-(6) gives the "
            "paper's result (ausman.fig8.reversed_sign_reproduces)")
def _gyro() -> tuple:
    rows = _gyro_scan("physical")
    txt = "; ".join(f"I_P/I_R = {g:g}: rigid onset {'none' if r is None else f'{r:.3f}'}, "
                    f"lower onset {'none' if lo is None else f'{lo:.3f}'}" for g, r, lo in rows)
    r0 = rows[0][1]
    destab = all(r is not None and r < r0 for _, r, _ in rows[1:])
    return (txt, destab)


@claim("ausman.fig8.reversed_sign_reproduces", chapter="ausman", source=f"{_SRC}, Fig. 8",
       thesis="the gyroscopic forces are destabilising (lower whirl boundary)", why="qualitative",
       note="with gyroscopic_sign='reversed' (not the physical sign) the onsets fall as I_P/I_R grows, "
            "as the paper states")
def _gyro_rev() -> tuple:
    rows = _gyro_scan("reversed")
    txt = "; ".join(f"I_P/I_R = {g:g}: rigid onset {r:.3f}, lower onset {lo:.3f}" for g, r, lo in rows)
    ok = rows[0][1] > rows[1][1] > rows[2][1] and rows[0][2] > rows[1][2] > rows[2][2]
    return (txt, ok)


@claim("ausman.fig6.stable_at_all_speeds", chapter="ausman", source=f"{_SRC}, Fig. 6 and Conclusions",
       thesis="with suitable stiffness and damping ratios the system is stable at all speeds",
       why="qualitative",
       note="a (τ', ν') region with no unstable root for 0.2 ≤ H ≤ 16 (a prediction)")
def _stable_all() -> tuple:
    m = a.stability_map(a2.fig4_system(), np.geomspace(0.003, 0.03, 6), [0.01, 0.03, 0.1], energy=False)
    st = m.stable_everywhere
    pts = [(float(m.stiffness[j]), float(m.damping[i])) for i, j in zip(*np.nonzero(st))]
    txt = (f"{len(pts)} of {st.size} grid points stable throughout, e.g. τ' = {pts[0][0]:.4f}, "
           f"ν' = {pts[0][1]:.3f}" if pts else "no stable point on the grid")
    return (txt, bool(pts))


@claim("ausman.fig9.translatory_similar", chapter="ausman", source=f"{_SRC}, Figs 9-10",
       thesis="the cylindrical (translatory) mode behaves like the conical mode", why="qualitative",
       note="Ω/H² = 0.454, m' = 0.1, k' = 0.5, c' = 0.03: two overlapping zones, rotor mode below, "
            "bearing mode above (support values chosen by the book; the paper's are not legible)")
def _trans() -> tuple:
    s = a.WhirlSystem("translatory", 0.2, 0.454, 0.1, stiffness=0.5, damping=0.03)
    lo, up = a.classify_zones(a.whirl_zones(s))
    ok = (up is not None and lo.onset < up.onset < lo.cessation and 0.45 < lo.whirl_onset < 0.5
          and lo.sleeve_share_onset < 0.1 < 0.9 < up.sleeve_share_onset)
    return (f"lower {lo.onset:.3f}-{lo.cessation:.3f}, upper {up.onset:.3f}-{up.cessation:.3f}", ok)


@claim("ausman.fig11.marsh_experiments", chapter="ausman", source=f"{_SRC}, Fig. 11",
       thesis="onset speeds of Marsh's experiments predicted within close limits; lower cessation "
              "less well", why="qualitative", expect="differs",
       note="cannot be rebuilt: the OCR contains neither Marsh's data nor his rig's parameters")
def _marsh() -> tuple:
    return ("not rebuilt (no data)", False)
