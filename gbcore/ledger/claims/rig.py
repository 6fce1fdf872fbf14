"""Ledger: the test rig (chapter 4, Table I) and theory against experiment (chapters 5.4 and 6).

Every book value is computed live by :mod:`gbcore.thesis.rig` with the clean theory
(:data:`gbcore.theory.film.REFERENCE`, inherent compensation, C_D = 0.6) and the
groups section 6.1 prints (:data:`gbcore.thesis.cases.RIG_GROUPS`), except the
section 6.1 groups themselves, which are computed from Table I.  Fig. 5.4.1's
measured points are not in the OCR text as numbers: the experiment enters only
through the statements of sections 5.4, 6.1 and 6.3 that survive.
"""
from __future__ import annotations

from functools import lru_cache

from ...model.bearing import Groups
from ...thesis import rig, turbine
from ..registry import claim

_PRESSURES = (30.0, 40.0, 50.0, 60.0, 70.0, 80.0)


@lru_cache(maxsize=1)
def _groups() -> Groups:
    return rig.table_groups()


# --------------------------------------------------------------------------- section 6.1: the groups

@claim("rig.feeding_parameter", chapter="rig", source="section 6.1 (Λs = 6μNd√(ℜT)/(paC²) = 0.82)",
       thesis=0.82, tolerance=0.005, tolerance_kind="absolute", why="printed to 2 decimals",
       expect="differs",
       note="Table I (8 holes of 0.0135 in, C = 0.0013 in) with air at 20 °C and μ = 2.62e-9 reyn gives 0.780, "
            "4.8 % low; 0.82 needs μ√T 5.1 % larger: supply air at 50 °C with μ fixed, or at 31 °C with "
            "Sutherland's μ(T) (the air was not cooled, section 4.3), or C = 0.00127 in")
def _feeding() -> float:
    return _groups().feeding_parameter


@claim("rig.load", chapter="rig", source="section 6.1 (W̄ = W/(paLD) = 0.195)", thesis=0.195,
       tolerance=0.009, why="Table I gives the rotor mass to 2 figures (5.7 lb, ±0.9 %)",
       note="W̄ = 2.85 lbf/(14.7 psi × 1 in²) = 0.194 with half the 5.7 lb rotor per bearing; "
            "0.195 exactly needs a 5.73 lb rotor")
def _load() -> float:
    return _groups().load


@claim("rig.line_feed_factor", chapter="rig", source="section 6.1 (λ = 1.46)", thesis=1.46,
       tolerance=0.005, tolerance_kind="absolute", why="printed to 2 decimals", expect="differs",
       note="the source/sink formula 2.3.25a with N = 8, a = d/2 = 0.00675 in, L/D = 1 gives 1.556; 1.46 needs "
            "d = 0.0198 in; with either value the restrictors are choked from 35 to 80 psig, where λ has no effect "
            "(with 1.556 they just unchoke at 30 psig)")
def _line_feed() -> float:
    return _groups().line_feed_factor


@claim("rig.Q", chapter="rig", source="section 6.1 (Q = 1920)", thesis=1920.0, tolerance=0.01,
       why="Table I's 5.7 lb carries ±0.9 % and μ = 2.62e-9 reyn ±0.2 %", expect="differs",
       note="Q = 2m_r paC⁵/(μ²R⁴LD) from Table I is 1878, 2.2 % low; 1920 needs a 5.83 lb rotor, or "
            "μ = 2.59e-9 reyn (1.1 % lower, the opposite of what Λs asks); chapter 6 curves use 1920")
def _q() -> float:
    return _groups().rotor_mass


@claim("rig.mass_ratio", chapter="rig", source="section 6.1 (m̄ = mb/mr = 0.385)", thesis=0.385,
       tolerance=0.005, why="printed to 3 figures; Table I's 5.7 lb (±0.9 %) leaves the last digit uncertain",
       note="m̄ = 1.1 lb / 2.85 lb = 0.386; 0.385 exactly needs a 5.714 lb rotor")
def _mass_ratio() -> float:
    return _groups().mass_ratio


# --------------------------------------------------------------------------- section 6.3: predictions

@claim("rig.viton_threshold_45psig", chapter="rig", source="section 6.3 (60° Viton, K̄p = 2.80, C̄p = 156)",
       thesis=40000.0, unit="rpm", tolerance=2500.0, tolerance_kind="absolute",
       why="printed as round thousands, read as ±2,500 rpm (nearest 5,000)", expect="differs",
       note="the clean theory with the section 6.1 groups and C_D = 0.6 gives 36,700 rpm (8 % low); "
            "C_D = 0.66 would give 40,000 rpm")
def _viton45() -> float:
    return rig.threshold_at("viton 60", 45.0).speed_rpm


@claim("rig.viton_threshold_55psig", chapter="rig", source="section 6.3 (60° Viton, K̄p = 2.80, C̄p = 156)",
       thesis=50000.0, unit="rpm", tolerance=2500.0, tolerance_kind="absolute",
       why="printed as round thousands, read as ±2,500 rpm (nearest 5,000)", expect="differs",
       note="the clean theory gives 42,200 rpm (16 % low); C_D = 0.70 would give 50,000 rpm, but then 45 psig "
            "gives 42,500 rather than 40,000: no single C_D matches both figures")
def _viton55() -> float:
    return rig.threshold_at("viton 60", 55.0).speed_rpm


@claim("rig.silicon_gamma_45psig_predicted", chapter="rig", source="section 6.3 (predicted, 75° silicon)",
       thesis=0.21, tolerance=0.005, tolerance_kind="absolute", why="printed to 2 decimals", expect="differs",
       note="the clean theory gives γ = 0.224 at the threshold (31,500 rpm), between the thesis' prediction "
            "0.21 and the observed 0.25")
def _si_gamma() -> float:
    return rig.threshold_at("silicon 75", 45.0).gamma


@claim("rig.silicon_gamma_45psig_observed", chapter="rig", source="sections 5.4 and 6.3 (observed, 75° silicon)",
       thesis=0.25, tolerance=0.02, tolerance_kind="absolute",
       why="'observed to be close to 0.25' on an oscilloscope, not measured (section 5.4)", expect="differs",
       note="the book's threshold γ = 0.224 is 10 % below the observation, closer to it than the thesis' own 0.21")
def _si_gamma_obs() -> float:
    return rig.threshold_at("silicon 75", 45.0).gamma


@claim("rig.viton_stable_42500_45psig", chapter="rig", source="sections 5.4 and 7 (experiment)",
       thesis="with 60° Viton O-rings the bearing is stable up to the rig's maximum speed, 42,500 rpm, "
              "at 45 psig", expect="differs",
       note="the clean theory puts the Viton threshold at 45 psig (36,700 rpm) below 42,500 rpm, and so does the "
            "thesis' own 40,000 rpm; the experiment gives only a lower bound on the true threshold")
def _viton_stable() -> tuple[str, bool]:
    t = rig.threshold_at("viton 60", 45.0)
    speed = turbine.RIG_MAXIMUM_SPEED_RPM
    stable = t.speed_rpm is None or t.speed_rpm > speed
    return (f"book threshold at 45 psig: {t.speed_rpm:,.0f} rpm, so "
            f"{'stable' if stable else 'unstable'} at {speed:,.0f} rpm", stable)


@claim("rig.viton_whirl_ratio_45psig", chapter="rig", source="sections 5.4 and 7 (experiment)",
       thesis=5.2, tolerance=0.05, tolerance_kind="absolute", why="printed to 2 figures", expect="differs",
       note="42,500 rpm over the book's synchronous whirl speed at 45 psig (8,460 rpm) is 5.02; the 5.2 implies "
            "a measured synchronous speed of 8,170 rpm, 3.5 % below the book's")
def _viton_ratio() -> float:
    t = rig.threshold_at("viton 60", 45.0)
    return turbine.RIG_MAXIMUM_SPEED_RPM / t.synchronous_rpm["lower"]


@claim("rig.within_10_percent", chapter="rig", source="sections 6.3 and 7",
       thesis="experiment confirms the predicted threshold speeds generally to within 10 per cent",
       expect="differs",
       note="Fig. 5.4.1's measured thresholds are not in the OCR; the one that survives as a number (Viton, stable "
            "at 42,500 rpm at 45 psig, a lower bound) is above the book's 36,700 rpm by more than 10 %; "
            "the thesis' own 40,000 rpm is within 6 % of it")
def _within10() -> tuple[str, bool]:
    t = rig.threshold_at("viton 60", 45.0)
    gap = 1.0 - t.speed_rpm / turbine.RIG_MAXIMUM_SPEED_RPM
    return (f"book Viton threshold at 45 psig is {100 * gap:.1f} % below the measured lower bound "
            f"{turbine.RIG_MAXIMUM_SPEED_RPM:,.0f} rpm", gap <= 0.10)


# --------------------------------------------------------------------------- section 6.1 table: synchronous whirl

for _material, _hz in (("silicon 75", 128.0), ("nitrile 60", 158.0), ("nitrile 75", 155.0),
                       ("nitrile 90", 167.0)):
    claim(f"rig.synchronous_65psig.{_material.replace(' ', '_')}", chapter="rig",
          source="section 6.1 table (synchronous frequency estimated from Fig. 5.4.1 at 65 psig)",
          thesis=_hz, unit="Hz", tolerance=0.025,
          why="read by the thesis off its measured points of Fig. 5.4.1 at 65 psig, taken as ±2.5 %",
          expect="differs",
          note="the book's translational synchronous whirl is 3-5 % below the measured one for every material; "
               "raising C_D from 0.6 to 0.65 raises them by only 1-2 %")(
        lambda m=_material: rig.synchronous_speeds(m, 65.0)["translational_lower"] / 60.0)


@lru_cache(maxsize=1)
def _conical_ratios() -> list[float]:
    out = []
    for s in rig.FIG_631_SUPPORTS:
        for p in _PRESSURES:
            sp = rig.synchronous_speeds(s, p)
            out.append(sp["conical_lower"] / sp["translational_lower"])
    return out


@claim("rig.conical_to_translational", chapter="rig", source="section 5.4 (experiment)",
       thesis=[1.75, 1.80], tolerance=0.02, tolerance_kind="absolute",
       why="the ratios are printed to 2 decimals from measured speeds of maximum amplitude", expect="differs",
       note="book range over the six supports and 30-80 psig: nitrile and Viton 1.76-1.82, rigid 1.83, silicon "
            "only 1.62-1.68; the O-ring properties are held at the translational frequency although rubber "
            "stiffens with frequency, and gyroscopic stiffening is neglected (Table I gives no polar moment)")
def _conical() -> list[float]:
    r = _conical_ratios()
    return [min(r), max(r)]


# --------------------------------------------------------------------------- section 6.1: low damping

@lru_cache(maxsize=1)
def _rigid_curve() -> list:
    return rig.threshold_curve("rigid", _PRESSURES)


def _inside(values, lo: float, hi: float, half_digit: float) -> bool:
    return all(lo - half_digit <= v <= hi + half_digit for v in values)


@claim("rig.low_damping_gamma", chapter="rig", source="section 6.1",
       thesis="for low damping the threshold frequency ratio is usually in the range 0.45-0.50",
       expect="differs",
       note="the rig's rigid bearing (no support damping) gives γ = 0.40-0.46 at threshold over 30-80 psig "
            "(checked against 0.445-0.505, half a printed digit either side): below the range at low pressure")
def _low_gamma() -> tuple[str, bool]:
    g = [t.gamma for t in _rigid_curve()]
    return (f"rigid bearing, 30-80 psig: γ = {min(g):.3f}-{max(g):.3f}", _inside(g, 0.45, 0.50, 0.005))


@claim("rig.low_damping_whirl_ratio", chapter="rig", source="section 6.1",
       thesis="for low damping the whirl ratio is usually in the range 2.0-2.5",
       note="threshold speed over translational synchronous speed of the rig's rigid bearing, 30-80 psig "
            "(checked against 1.95-2.55, half a printed digit either side)")
def _low_ratio() -> tuple[str, bool]:
    r = [t.whirl_ratio for t in _rigid_curve()]
    return (f"rigid bearing, 30-80 psig: whirl ratio {min(r):.2f}-{max(r):.2f}", _inside(r, 2.0, 2.5, 0.05))


# --------------------------------------------------------------------------- section 4.2.2: the turbine

@claim("rig.turbine_estimate", chapter="rig", source="section 4.2.2",
       thesis="bearing power loss very small, turbine close to its runaway speed (u → Vj), "
              "probable maximum speed in excess of 100,000 rpm",
       note="Petroff's friction of two bearings against 2ηṁu(Vj − u) with η = 1, 6.8 cu ft/min of free air "
            "expanded from a pressure ratio of 6.1 at 20 °C, buckets on the 2 in diameter")
def _turbine() -> tuple[str, bool]:
    t = turbine.DRIVE_TURBINE
    n = turbine.turbine_balance_speed(t)
    frac = n / t.runaway_speed_rpm()
    loss = turbine.bearing_friction_power(100000.0) / t.power(t.runaway_speed_rpm() / 2.0)
    return (f"balance at {n:,.0f} rpm, {100 * frac:.0f} % of runaway; at 100,000 rpm the two bearings absorb "
            f"{100 * loss:.1f} % of the turbine's peak power", n > 100000.0 and frac > 0.9 and loss < 0.1)


@claim("rig.max_speed_low_efficiency", chapter="rig", source="section 5.4",
       thesis="the maximum speed reached, 42,500 rpm, implies (with Petroff's loss) a much lower turbine "
              "efficiency than assumed in the design",
       note="η = 2 % would balance Petroff's loss at 42,500 rpm; that is implausibly low for the turbine alone, "
            "so windage of rotor and buckets and the limited, fluctuating drive air (section 5.4) must share the gap")
def _efficiency() -> tuple[str, bool]:
    eta = turbine.efficiency_for_speed(turbine.RIG_MAXIMUM_SPEED_RPM)
    return (f"implied turbine efficiency {100 * eta:.1f} % against the design's 100 %",
            eta < 0.5 * turbine.DRIVE_TURBINE.efficiency)
