"""Ledger: the O-ring dynamic tests and supports (sections 4.1, 5.1, 6.1, 6.3).

None of these numbers involves the gas film, so the reconstructed thesis program
shares every value of the clean theory.

Examples
--------
>>> from gbcore.ledger.registry import entry
>>> entry("orings.c_over_k_within_required").status
'agrees'
"""
from __future__ import annotations

import math
from functools import lru_cache

import numpy as np

from ...thesis.cases import DESIGN_BEARING, RIG_BEARING
from ..registry import declare, row
from ..text import format_number
from ...model.supports import ORING_TABLE, VITON_60, ViscousSupport, loss_factor
from ...thesis.oring_tests import (THESIS_APPARATUS, WORKED_EXAMPLE, fig513_points, forced_response, frequency_laws,
                                   reduction_error_study, resonance_frequency, support_at)

_WHY = ("k and c were read off the curves of Fig. 5.1.3 to 2-3 significant figures; "
        "1 % covers that reading and the thesis' rounding of K̄p and C̄p")

_TABLE = list(ORING_TABLE.values())


# --------------------------------------------------------------------------- the Viton tests of section 5.1.3

_VITON_TEST = ("The response of the Viton rings do not conform to the behaviour of the other materials. The response "
               "continues to increase down to 15 c/s, with no peak, and the force and displacement are found to have "
               "a phase difference of 90° at 250 c/s for the 60° shore.")
#: the Viton tests: one test per ring "with a weight of 10 lbf and a constant force of 0.457 lbf" (section 5.1.3)
_VITON_RIG = THESIS_APPARATUS.with_weight(10.0, 0.457)
_VITON_WHY = ("the 60° Viton as section 6.3 models it (k = 15,800 lbf/in, c = 11.6 lbf s/in per ring), one degree of freedom on the apparatus of section 5.1.2 with the 10 lbf weight")


def _viton_response(f):
    return forced_response(f, VITON_60.stiffness_lbf_in, VITON_60.damping_lbf_s_in, _VITON_RIG.equivalent_mass(),
                           _VITON_RIG.equivalent_force())


def _viton_no_peak(model) -> tuple[str, bool]:
    f = np.geomspace(15.0, 2000.0, 4001)
    a = _viton_response(f).amplitude_in
    i = int(np.argmax(a))
    rising = i == 0
    return ((f"the response falls from 15 c/s, with no peak" if rising else
             f"a resonance peak at {f[i]:.0f} c/s, {a[i] / a[0]:.1f} times the response at 15 c/s"), rising)


def _viton_phase(model) -> float:
    return resonance_frequency(ViscousSupport(VITON_60.stiffness_lbf_in, VITON_60.damping_lbf_s_in),
                               _VITON_RIG.equivalent_mass())


def _viton_cp(model) -> float:
    return VITON_60.support_damping(RIG_BEARING) * 11.5 / VITON_60.damping_lbf_s_in


# --------------------------------------------------------------------------- worked example, 5.1.3

_WE = "section 5.1.3 (60° nitrile worked example)"


def _c_bandwidth(model) -> float:
    return WORKED_EXAMPLE.damping_bandwidth()


def _c_energy(model) -> float:
    return WORKED_EXAMPLE.damping_energy()


def _k(model) -> float:
    return WORKED_EXAMPLE.stiffness()


def _peak_gap(zeta: float = 0.2) -> tuple[float, float]:
    """(frequency, amplitude) of the peak relative to the natural frequency and the response there, at ``zeta``."""
    m, k = 1.0, (2.0 * math.pi * 80.0) ** 2
    c = 2.0 * zeta * math.sqrt(k * m)
    fn = math.sqrt(k / m) / (2.0 * math.pi)
    f = fn * np.linspace(0.5, 1.2, 140001)
    r = forced_response(f, k, c, m, 1.0)
    i = int(np.argmax(r.amplitude_in))
    rn = forced_response(np.array([fn]), k, c, m, 1.0).amplitude_in[0]
    return float(1.0 - f[i] / fn), float(r.amplitude_in[i] / rn - 1.0)


def _peak(model) -> tuple[str, bool]:
    df, da = _peak_gap(0.2)
    return (f"at 0.2 of critical the peak lies {100 * df:.1f} % below the natural frequency and is {100 * da:.1f} % "
            "higher than the response there", df < 0.05 and da < 0.05)


# --------------------------------------------------------------------------- section 4.1: Kerr

def _own_damping_fractions() -> list[float]:
    """ζ = cω/(2k) (half the loss factor) of the thesis' own O-rings at the frequencies measured."""
    return [loss_factor(p.stiffness_lbf_in, p.damping_lbf_s_in, p.frequency_hz) / 2.0
            for p in fig513_points() if p.stiffness_lbf_in is not None]


def _kerr(model) -> tuple[str, None]:
    z = _own_damping_fractions()
    return (f"the thesis' own O-rings: {100 * min(z):.0f}-{100 * max(z):.0f} % of critical", None)


def _c_over_k(model) -> tuple[str, bool]:
    lo, hi = (DESIGN_BEARING.damping_to_stiffness_time(r) for r in (4.0, 25.0))
    own = [p.damping_lbf_s_in / p.stiffness_lbf_in for p in fig513_points() if p.stiffness_lbf_in]
    kerr = [1.07e-4, 1.7e-4]
    holds = all(lo <= x <= hi for x in kerr + own)
    def span(a, b):
        return f"{format_number(a, 2)} to {format_number(b, 2)}"

    return (f"required {span(lo, hi)} s; Kerr {span(*kerr)} s; thesis' O-rings "
            f"{span(min(own), max(own))} s: {'all within' if holds else 'not all within'}", holds)


def _sub_bearings(model) -> tuple[str, None]:
    r = [p.thesis_cp / p.thesis_kp for p in _TABLE] + [VITON_60.thesis_cp / VITON_60.thesis_kp]
    return (f"the O-rings' C̄p/K̄p: {min(r):.0f}-{max(r):.0f}", None)


# --------------------------------------------------------------------------- Fig. 5.1.3 trend

def _trend(model) -> tuple[str, bool]:
    klaw, claw, _ = frequency_laws("nitrile 60")
    return (f"60° nitrile: k ∝ f^{klaw.exponent:.3f}, c ∝ f^{claw.exponent:.3f}",
            klaw.exponent > 0 and claw.exponent < 0)


# --------------------------------------------------------------------------- energy vs bandwidth

#: reading errors of the study: 3 % per amplitude reading (meter), 0.2 c/s per frequency reading
READING_ERRORS = {"amplitude_error": 0.03, "frequency_error_hz": 0.2}
#: the per-test calibration error of force and displacement the thesis blames (section 5.1.3): the probe's stated
#: accuracy, 10⁻⁴ in, on the worked example's 8.1 × 10⁻⁴ in peak-to-peak reading, uniform (σ = 12.3 %/√3 = 7.1 %),
#: and the force held constant on an oscilloscope trace, read to 3 %: σ = √(7.1² + 3²) = 7.7 % per test
DISPLACEMENT_CALIBRATION = 1e-4 / 8.1e-4 / math.sqrt(3.0)
FORCE_CALIBRATION = 0.03
CALIBRATION_ERROR = math.hypot(DISPLACEMENT_CALIBRATION, FORCE_CALIBRATION)


@lru_cache(maxsize=None)
def energy_vs_bandwidth() -> dict:
    """Summaries of the Monte-Carlo reduction study with reading errors only (cached): viscous O-ring with the
    worked example's k and c, and the frequency-dependent 60° nitrile of :func:`~gbcore.thesis.oring_tests.support_at`.

    Examples
    --------
    With reading errors alone the energy method reads the rubber's damping below the bandwidth method on
    every one of the 400 synthetic curves, about 26 % below on average:

    >>> r = energy_vs_bandwidth()["rubber"]
    >>> r["n_reduced"], r["fraction_energy_below"], round(r["ratio_mean"], 2)
    (400, 1.0, 0.74)
    """
    w = WORKED_EXAMPLE
    viscous = ViscousSupport(w.stiffness(), w.damping_bandwidth())
    rubber = support_at("nitrile 60")
    return {"viscous": reduction_error_study(viscous, w.apparatus, **READING_ERRORS).summary(),
            "rubber": reduction_error_study(rubber, w.apparatus, **READING_ERRORS).summary()}


@lru_cache(maxsize=None)
def energy_vs_bandwidth_calibrated(calibration_error: float = CALIBRATION_ERROR) -> dict:
    """The same study with the per-test force and displacement calibration error (``CALIBRATION_ERROR``).

    Both errors scale the amplitudes of one resonance curve by one factor, which the bandwidth
    method (a ratio) does not see and the energy method (absolute force over absolute
    amplitude) does; they enter as :func:`~gbcore.thesis.oring_tests.reduction_error_study`'s per-curve ``force_error``.

    Examples
    --------
    With the calibration error the energy estimate of the rubber scatters more than the bandwidth one
    (coefficients of variation):

    >>> r = energy_vs_bandwidth_calibrated()["rubber"]
    >>> round(r["energy_cv"], 3), round(r["bandwidth_cv"], 3)
    (0.084, 0.072)
    """
    w = WORKED_EXAMPLE
    viscous = ViscousSupport(w.stiffness(), w.damping_bandwidth())
    rubber = support_at("nitrile 60")
    kw = dict(READING_ERRORS, force_error=float(calibration_error))
    return {"viscous": reduction_error_study(viscous, w.apparatus, **kw).summary(),
            "rubber": reduction_error_study(rubber, w.apparatus, **kw).summary()}


_STUDY = ("a Monte-Carlo reduction of 400 synthetic resonance curves of the frequency-dependent 60° nitrile: reading "
          "errors 3 % per amplitude and 0.2 c/s per frequency, and per test a calibration error of force and "
          f"displacement of {100 * CALIBRATION_ERROR:.1f} % (the probe's stated 10⁻⁴ in on an 8.1 × 10⁻⁴ in reading, "
          "uniform, with 3 % on the force)")
_QUOTE = ("The estimate of the damping rate by the latter method is found to give results which are less consistent "
          "and always below those of the former. Since the bandwidth method is an averaging process and does not "
          "rely upon the absolute accuracy of the force and displacement measurements, it is regarded as the more "
          "reliable.")


def _always_below(model) -> tuple[str, bool]:
    s = energy_vs_bandwidth_calibrated()
    v, r = s["viscous"], s["rubber"]
    return (f"energy < bandwidth in {100 * r['fraction_energy_below']:.1f} % of curves for the frequency-dependent "
            f"nitrile (mean ratio {r['ratio_mean']:.2f}), {100 * v['fraction_energy_below']:.0f} % for a viscous "
            "O-ring", r["fraction_energy_below"] >= 0.95)


def _less_consistent(model) -> tuple[str, bool]:
    r = energy_vs_bandwidth_calibrated()["rubber"]
    r0 = energy_vs_bandwidth()["rubber"]
    return (f"scatter (coefficient of variation): energy {r['energy_cv']:.3f}, bandwidth {r['bandwidth_cv']:.3f} "
            f"(reading errors alone: energy {r0['energy_cv']:.3f})", r["energy_cv"] > r["bandwidth_cv"])


declare((
    row("orings.table.kp", lambda model: [p.support_stiffness(RIG_BEARING) for p in _TABLE], kind="arithmetic",
        source="section 6.1 table",
        quote="Stiffness lbf/in ... K̄p: 75° Silicon 5,400 0.95; 60° Nitrile 17,300 3.06; 75° 15,800 2.80; "
              "90° 29,000 5.13", thesis=[p.thesis_kp for p in _TABLE], tolerance=0.01, why=_WHY,
        note="K̄p = 2 k C/(pa L D) for the four O-rings of the table, two per bearing, C = 0.0013 in: one "
             "normalisation, tested on four printed numbers",
        replaces=tuple(f"orings.{p.material.replace(' ', '_')}.kp" for p in _TABLE)),
    row("orings.table.cp",
        lambda model: [p.support_damping(RIG_BEARING) for p in _TABLE] + [VITON_60.support_damping(RIG_BEARING)],
        kind="arithmetic", source="section 6.1 table; section 6.3 (Viton)",
        quote="Damping lbf s/in ... C̄p: 0.83 11.1; 5.40 72.4; 6.20 83.3; 6.40 86.0 (6.1); the damping rate was "
              "estimated to be 11.6 lbf s/in at 250 c/s ... C̄p = 156 (6.3)",
        thesis=[p.thesis_cp for p in _TABLE] + [VITON_60.thesis_cp], tolerance=0.01, why=_WHY,
        note="C̄p = 2 × 2c C³/(μ R² L D) for the four O-rings of the table and the 60° Viton, C = 0.0013 in: one "
             "normalisation, tested on five printed numbers",
        replaces=tuple(f"orings.{p.material.replace(' ', '_')}.cp" for p in _TABLE) + ("orings.viton_60.cp",)),
    row("orings.viton_60.kp", lambda model: VITON_60.support_stiffness(RIG_BEARING), source=VITON_60.source,
        kind="input", thesis=VITON_60.thesis_kp,
        quote="The dynamic stiffness of the 60° Viton O-rings at frequencies in the range 150-200 c/s is clearly "
              "comparable with that of the 75° Nitrile O-rings ... (K̄p = 2.80 and C̄p = 156)", tolerance=0.01,
        why=_WHY,
        note="an input: the thesis took the 75° nitrile's stiffness for the Viton (its own Viton tests found no "
             "resonance), so this is the 75° nitrile's K̄p again"),
    row("orings.viton_no_peak", _viton_no_peak, kind="prediction", measured=True, source="section 5.1.3 (60° Viton)",
        quote=_VITON_TEST, thesis="the Viton's response keeps rising as the frequency falls to 15 c/s, with no peak",
        why="'no peak': the largest response of 15-2000 c/s at 15 c/s; " + _VITON_WHY, expect="differs",
        note="the constant k and c the thesis gives the Viton in section 6.3 put a clear resonance on the apparatus: "
             "they cannot describe the Viton it measured, whose stiffness must fall steeply at low frequency"),
    row("orings.viton_phase_90_at_250", _viton_phase, kind="prediction", measured=True,
        source="section 5.1.3 (60° Viton)", quote=_VITON_TEST, thesis=250.0, unit="c/s", tolerance=0.1,
        why="printed as a round 250 c/s: ±10 %; the frequency of 90° phase lag of " + _VITON_WHY, expect="differs",
        note="90° of phase falls at the natural frequency, 89 c/s with the section 6.3 stiffness: the measured 250 c/s "
             "needs a ring about eight times stiffer at that frequency"),
    row("orings.viton_static_stiffness",
        lambda model: ("no model of the static stiffness; the readings are lost", None), kind="prediction",
        measured=True, source="section 5.1.3 (Viton, static test)",
        quote="A static stiffness test was also carried out and the material was found to be quite anelastic. ... The "
              "stiffness of the 60° and 75° O-rings on this basis are estimated to be about 3 and 6 × 10³ lbf/in "
              "respectively.", thesis="the static stiffness is about 3 × 10³ lbf/in (60° Viton) and 6 × 10³ lbf/in (75°)",
        ocr="reconstructed",
        ocr_note="the OCR prints 'about 3 and 6 x 10 lbf/in': the exponent is lost; read as 10³, below the dynamic "
                 "stiffnesses of the section 6.1 table (5,400-29,000 lbf/in), as a rubber's static stiffness is",
        expect="not checkable",
        note="neither the thesis nor the book has a model of the anelastic rubber's static stiffness, and the test "
             "readings are not in the OCR"),
    row("orings.viton_damping_energy", _viton_cp, kind="arithmetic", source="sections 5.1.3 and 6.3 (60° Viton)",
        quote="Using equation 5.1.2 the damping rate works out at about 11.5 lbf s/in for the 60° shore.",
        thesis=156.0, tolerance=0.01,
        why=_WHY + "; the section 6.3 C̄p = 156 of the Viton, which 6.3 bases on "
            "'11.6 lbf s/in at 250 c/s'", expect="differs",
        note="C̄p of 11.5 lbf s/in (section 5.1.3's figure) in the rig's groups is 154.3, 1.1 % below the 156 that "
             "section 6.3 gives for its 11.6: the thesis' two figures for one damping differ by a little more than "
             "their rounding"),
    row("orings.worked_example.c_bandwidth", _c_bandwidth, ocr="reconstructed",
        ocr_note="the OCR prints the lever ratio as '(H)' and 7.8 appears nowhere; read as (a + b)/a = 7.8/6.0 from a = 6.0 in, b = 1.8 in, which also gives eq. 5.1.3's 12,800",
        kind="arithmetic", source=f"{_WE}, eq. 5.1.1",
        quote="From equation 5.1.1 c = 11.55 × (7.8/6.0)² × 2π × 21.5/386 = 6.8 lbf s/in", thesis=6.8,
        unit="lbf s/in", tolerance=0.05, tolerance_kind="absolute", why="printed to 2 significant figures",
        note="c = M(l_m/a)²Δω = 11.55 lb/g × (7.8/6.0)² × 2π × 21.5 c/s"),
    row("orings.worked_example.c_energy", _c_energy, ocr="reconstructed",
        ocr_note="the OCR prints '2 x 0.915 x 10' and '8.1 x 10 in': both exponents are lost; read as 10⁴ and 8.1 × 10⁻⁴ in, with which the expression gives 4.49, not the printed 4.25 (a factor lost in the OCR, or a slip of the thesis)",
        kind="arithmetic", source=f"{_WE}, eq. 5.1.2",
        quote="From equation 5.1.2 c = 2 × 0.915 × 10⁴/(8.1 × 2π × 80) = 4.25 lbf s/in", thesis=4.25, unit="lbf s/in",
        tolerance=0.005, tolerance_kind="absolute", why="printed to 3 significant figures", expect="differs",
        note="the printed arithmetic 2 × 0.915 × 10⁴/(8.1 × 2π × 80) (P₀ over ω₀ times half the 8.1 × 10⁻⁴ in "
             "peak-to-peak reading) is 4.49, not 4.25; no lever ratio of a, b, c gives 4.25"),
    row("orings.worked_example.k", _k, ocr="reconstructed",
        ocr_note="the OCR prints 'It = (2n 180)2 x 11.55 x(H)2/386 = 12,800': read as k = (2π × 80)² × 11.55 × (7.8/6.0)²/386, the lever ratio reconstructed as for eq. 5.1.1",
        kind="arithmetic", source=f"{_WE}, eq. 5.1.3",
        quote="From equation 5.1.3 k = (2π × 80)² × 11.55 × (7.8/6.0)²/386 = 12,800 lbf/in", thesis=12800.0,
        unit="lbf/in", tolerance=50.0, tolerance_kind="absolute", why="printed to 3 significant figures (12,800)",
        note="k = M(l_m/a)²ω₀² = 11.55 lb/g × (7.8/6.0)² × (2π × 80 c/s)²"),
    row("orings.natural_and_peak_frequency", _peak, kind="method", source="section 5.1.1",
        quote="x0 may be taken as the peak amplitude, since the natural frequency and frequency of maximum amplitude "
              "are very close for damping rates up to 0.2 of critical",
        thesis="the natural frequency and the frequency of maximum amplitude are very close up to 0.2 of critical damping",
        why="'very close' read as within 5 % in frequency, and the peak amplitude within 5 % of the response at the "
            "natural frequency, at 0.2 of critical",
        note="the single-degree-of-freedom response of the apparatus"),
    row("orings.kerr_fraction_of_critical", _kerr, kind="prediction", source="section 4.1 (Kerr [22])",
        quote="The results indicated rates between 3.6 per cent (30° shore hardness) and 12.8 per cent (70°) of "
              "critical.", thesis="Kerr's decay tests gave 3.6-12.8 per cent of critical damping", expect="not checkable",
        note="Kerr's rings and measurements are not in the thesis; the thesis' own O-rings at their resonance "
             "(ζ = cω/2k) are of the same order, 6-19 %",
        models={"thesis program": ("not checkable", "Kerr's measurements are not in the thesis")}),
    row("orings.c_over_k_within_required", _c_over_k, ocr="reconstructed",
        ocr_note="the OCR prints '1.07 - 1.7 x 10 see': the exponent is lost; read as × 10⁻⁴ s, the only exponent that puts Kerr's ratios inside the required 0.9-5.6 × 10⁻⁴ s",
        kind="arithmetic", source="section 4.1",
        quote="The actual damping/stiffness ratios varied between 1.07 - 1.7 × 10⁻⁴ sec, which were within the range "
              "required.",
        thesis="the O-rings' damping/stiffness ratios (Kerr's, 1.07-1.7 × 10⁻⁴ s) lie within the range "
               "required, 0.9-5.6 × 10⁻⁴ s",
        note="required range from C̄p/K̄p = 4 and 25 on the design bearing; checked for Kerr's "
             "printed ratios and for the thesis' own O-rings (worked example, 6.1 table)"),
    row("orings.sub_bearings_comparable", _sub_bearings, kind="prediction", source="section 4.1 (reference [33])",
        quote="Estimates of dimensionless damping/stiffness from these curves gave values of approximately 10 and 4 "
              "for supply pressure P̄s of 2 and 3 respectively, which were comparable with the values for the rubber "
              "O-rings.",
        thesis="pressurized sub-bearings have a damping/stiffness ratio of about 10 (P̄s = 2) and 4 (P̄s = 3), comparable with the "
               "rubber O-rings'", expect="not checkable",
        note="the curves of reference [33] are not in the thesis, nor the normalisation of its damping/stiffness; "
             "the rig's O-rings have C̄p/K̄p of 12-56 in the thesis' own groups (book value)",
        models={"thesis program": ("not checkable", "the curves of reference [33] are not in the thesis")}),
    row("orings.fig513_trend", _trend, kind="arithmetic", source="section 5.1.3, Fig. 5.1.3",
        quote="These results show the characteristic increase in stiffness and decrease in damping as the frequency "
              "of loading is increased.",
        thesis="stiffness increases and damping decreases as the frequency of loading increases",
        note="power laws through the two 60° nitrile points the text gives (80 and 158 c/s; 2 parameters, 2 points): "
             "only the signs of the exponents are tested"),
    row("orings.energy_always_below", _always_below, kind="simulation", source="section 5.1.3", quote=_QUOTE,
        thesis="the energy method (5.1.2) gives damping always below the bandwidth method (5.1.1)",
        why="'always' read as in at least 95 % of the curves; " + _STUDY, expect="not checkable",
        note="not checkable: the thesis' own estimates (Fig. 5.1.2) are not in the OCR, and the book's synthetic "
             "curves, whose noise it chose, show only that the statement is consistent: the rubber's stiffness rises "
             "with frequency and widens the resonance, so 5.1.1 reads high; for a viscous O-ring the two would "
             "straddle each other"),
    row("orings.energy_less_consistent", _less_consistent, kind="simulation", source="section 5.1.3", quote=_QUOTE,
        thesis="the energy method gives results which are less consistent than the bandwidth method",
        why="'less consistent' read as a larger coefficient of variation of the estimates; " + _STUDY,
        expect="not checkable",
        note="not checkable: the thesis' own estimates (Fig. 5.1.2) are not in the OCR; in the book's synthetic "
             "curves the energy estimate scatters more only with the calibration error the thesis blames (with "
             "reading errors alone it would scatter about half as much as the bandwidth one)"),
), chapter="orings")
