"""Ledger: the O-ring dynamic tests and supports (sections 4.1, 5.1, 6.1, 6.3)."""
from __future__ import annotations

from functools import lru_cache

from ...thesis.cases import DESIGN_BEARING, RIG_BEARING
from ..registry import claim
from ...model.supports import ORING_TABLE, VITON_60, ViscousSupport, loss_factor
from ...thesis.oring_tests import WORKED_EXAMPLE, fig513_points, frequency_laws, reduction_error_study, support_at

_WHY = ("k and c were read off the curves of Fig. 5.1.3 to 2-3 significant figures; "
        "1 % covers that reading and the thesis' rounding of K̄p and C̄p")

for _p in (*ORING_TABLE.values(), VITON_60):
    _slug = _p.material.replace(" ", "_")
    claim(f"orings.{_slug}.kp", chapter="orings", source=_p.source, thesis=_p.thesis_kp,
          tolerance=0.01, why=_WHY,
          note=f"K̄p = 2 × {_p.stiffness_lbf_in:,.0f} lbf/in × 0.0013 in / (14.7 psi × 1 in²)")(
        lambda p=_p: p.support_stiffness(RIG_BEARING))
    claim(f"orings.{_slug}.cp", chapter="orings", source=_p.source, thesis=_p.thesis_cp,
          tolerance=0.01, why=_WHY,
          note=f"C̄p = 2 × 2 × {_p.damping_lbf_s_in:g} lbf s/in × C³/(μ R² L D), C = 0.0013 in")(
        lambda p=_p: p.support_damping(RIG_BEARING))


# --------------------------------------------------------------------------- worked example, 5.1.3

@claim("orings.worked_example.c_bandwidth", chapter="orings",
       source="section 5.1.3, eq. 5.1.1 (60° nitrile)", thesis=6.8, unit="lbf s/in",
       tolerance=0.05, tolerance_kind="absolute", why="printed to 2 significant figures",
       note="c = M(l_m/a)²Δω = 11.55 lb/g × (7.8/6.0)² × 2π × 21.5 c/s")
def _c_bandwidth() -> float:
    return WORKED_EXAMPLE.damping_bandwidth()


@claim("orings.worked_example.c_energy", chapter="orings",
       source="section 5.1.3, eq. 5.1.2 (60° nitrile)", thesis=4.25, unit="lbf s/in",
       tolerance=0.005, tolerance_kind="absolute", why="printed to 3 significant figures",
       expect="differs",
       note="the printed arithmetic 2 × 0.915 × 10⁴/(8.1 × 2π × 80) (P₀ over ω₀ times half the "
            "8.1e-4 in peak-to-peak reading) is 4.49, not 4.25; no lever ratio of a, b, c gives 4.25")
def _c_energy() -> float:
    return WORKED_EXAMPLE.damping_energy()


@claim("orings.worked_example.k", chapter="orings", source="section 5.1.3, eq. 5.1.3 (60° nitrile)",
       thesis=12800.0, unit="lbf/in", tolerance=50.0, tolerance_kind="absolute",
       why="printed to 3 significant figures (12,800)",
       note="k = M(l_m/a)²ω₀² = 11.55 lb/g × (7.8/6.0)² × (2π × 80 c/s)²")
def _k() -> float:
    return WORKED_EXAMPLE.stiffness()


# --------------------------------------------------------------------------- section 4.1: Kerr

def _own_damping_fractions() -> list[float]:
    """ζ = cω/(2k) (half the loss factor) of the thesis' own O-rings at the frequencies measured."""
    return [loss_factor(p.stiffness_lbf_in, p.damping_lbf_s_in, p.frequency_hz) / 2.0
            for p in fig513_points() if p.stiffness_lbf_in is not None]


@claim("orings.kerr_fraction_of_critical", chapter="orings", source="section 4.1 (Kerr [22])",
       thesis=[0.036, 0.128], tolerance=0.01, tolerance_kind="absolute",
       why="compared end by end to one percentage point: Kerr's rings are not the thesis' rings",
       expect="differs",
       note="compared with the thesis' own O-rings at their resonance (ζ = cω/2k, worked example and "
            "6.1 table): 6-19 % of critical, same order as Kerr's decay tests but both ends higher; "
            "the 15 % of K̄p = 1, C̄p = 10 (design.damping_fraction_kp1_cp10) lies inside the thesis' range")
def _kerr() -> list[float]:
    z = _own_damping_fractions()
    return [min(z), max(z)]


@claim("orings.c_over_k_within_required", chapter="orings", source="section 4.1",
       thesis="the O-rings' damping/stiffness ratios (Kerr: 1.07-1.7e-4 s) lie within the range "
              "required, 0.9-5.6e-4 s",
       note="required range from C̄p/K̄p = 4 and 25 on the design bearing; checked for Kerr's "
            "printed ratios and for the thesis' own O-rings (worked example, 6.1 table)")
def _c_over_k() -> tuple[str, bool]:
    lo, hi = (DESIGN_BEARING.damping_to_stiffness_time(r) for r in (4.0, 25.0))
    own = [p.damping_lbf_s_in / p.stiffness_lbf_in for p in fig513_points() if p.stiffness_lbf_in]
    kerr = [1.07e-4, 1.7e-4]
    holds = all(lo <= x <= hi for x in kerr + own)
    return (f"required {lo:.2e}-{hi:.2e} s; Kerr 1.07e-4-1.7e-4 s; thesis' O-rings "
            f"{min(own):.2e}-{max(own):.2e} s: {'all within' if holds else 'not all within'}", holds)


# --------------------------------------------------------------------------- Fig. 5.1.3 trend

@claim("orings.fig513_trend", chapter="orings", source="section 5.1.3, Fig. 5.1.3",
       thesis="stiffness increases and damping decreases as the frequency of loading increases",
       note="power laws through the two 60° nitrile points (80 and 158 c/s; 2 parameters, 2 points)")
def _trend() -> tuple[str, bool]:
    klaw, claw, _ = frequency_laws("nitrile 60")
    return (f"60° nitrile: k ∝ f^{klaw.exponent:.3f}, c ∝ f^{claw.exponent:.3f}",
            klaw.exponent > 0 and claw.exponent < 0)


# --------------------------------------------------------------------------- energy vs bandwidth

#: reading errors of the study: 3 % per amplitude reading (meter), 0.2 c/s per frequency reading
READING_ERRORS = {"amplitude_error": 0.03, "frequency_error_hz": 0.2}


@lru_cache(maxsize=None)
def energy_vs_bandwidth() -> dict:
    """Summaries of the Monte-Carlo reduction study (cached): viscous O-ring with the worked
    example's k and c, and the frequency-dependent 60° nitrile of :func:`support_at`."""
    w = WORKED_EXAMPLE
    viscous = ViscousSupport(w.stiffness(), w.damping_bandwidth())
    rubber = support_at("nitrile 60")
    return {"viscous": reduction_error_study(viscous, w.apparatus, **READING_ERRORS).summary(),
            "rubber": reduction_error_study(rubber, w.apparatus, **READING_ERRORS).summary()}


@claim("orings.energy_always_below", chapter="orings", source="section 5.1.3",
       thesis="the energy method (5.1.2) gives damping always below the bandwidth method (5.1.1)",
       note="holds only for the frequency-dependent rubber: the rising stiffness widens the "
            "resonance, so 5.1.1 reads high; for a viscous O-ring the two straddle each other")
def _always_below() -> tuple[str, bool]:
    s = energy_vs_bandwidth()
    v, r = s["viscous"], s["rubber"]
    return (f"energy < bandwidth in {100 * r['fraction_energy_below']:.0f} % of curves for the "
            f"frequency-dependent nitrile (mean ratio {r['ratio_mean']:.2f}), "
            f"{100 * v['fraction_energy_below']:.0f} % for a viscous O-ring",
            r["fraction_energy_below"] >= 0.95)


@claim("orings.energy_less_consistent", chapter="orings", source="section 5.1.3",
       thesis="the energy method gives results which are less consistent than the bandwidth method",
       expect="differs",
       note="with reading errors alone (3 % amplitude, 0.2 c/s) the energy estimate scatters about "
            "half as much; it is less consistent only if the force itself varies between tests")
def _less_consistent() -> tuple[str, bool]:
    v = energy_vs_bandwidth()["viscous"]
    return (f"scatter (coefficient of variation): energy {v['energy_cv']:.3f}, "
            f"bandwidth {v['bandwidth_cv']:.3f}", v["energy_cv"] > v["bandwidth_cv"])
