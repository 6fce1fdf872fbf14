"""The test rig (chapter 4) and theory against experiment (chapter 6): data, groups, thresholds, turbine."""
import math
from dataclasses import replace

import numpy as np
import pytest

from gbcore.theory import film, stability as st
from gbcore.model.bearing import AIR, Gas
from gbcore.thesis import rig, turbine
from gbcore.thesis.cases import RIG_GROUPS, TABLE_I
from gbcore.model import units
from gbcore.theory.feeding import line_feed_factor
from gbcore.verify import eigenvalues as eig

# --------------------------------------------------------------------------- Table I and the groups


def test_table_i_data_and_units():
    t = TABLE_I
    assert (t.bearing_diameter_in, t.bearing_length_in) == (1.0, 1.0)
    assert (t.clearance_thrust_end_in, t.clearance_free_end_in) == (0.00128, 0.00132)
    assert (t.feed, t.feed_holes, t.feed_hole_diameter_in) == ("inherent", 8, 0.0135)
    assert (t.rotor_weight_lbf, t.bearing_weight_lbf, t.rotor_transverse_inertia_lb_in2) == (5.7, 1.1, 27.8)
    assert t.bearing_spacing_in == 8.0 and t.orings_per_bearing == 2
    assert t.mean_clearance_in == pytest.approx(0.0013, rel=1e-12)
    rows = t.rows()
    assert {r["field"] for r in rows} >= {"clearance_free_end_in", "rotor_weight_lbf", "feed_hole_diameter_in"}
    assert all("unit" in r and r["description"] for r in rows)
    assert dict((r["field"], r["unit"]) for r in rows)["rotor_transverse_inertia_lb_in2"] == "lb in²"
    with pytest.raises(ValueError, match="clearance_free_end_in"):
        replace(t, clearance_free_end_in=-1e-3)


def _si_groups():
    """The section 6.1 groups computed independently in SI units (no gbcore.model.units)."""
    mu = 2.62e-9 * 6894.757293168361          # Pa s
    pa = 14.7 * 6894.757293168361             # Pa
    C = 0.0013 * 0.0254
    d = 0.0135 * 0.0254
    R = 0.5 * 0.0254
    L = D = 1.0 * 0.0254
    srt = math.sqrt(287.05 * 293.15)
    m = 2.85 * 0.45359237                     # kg
    lam_s = 6 * mu * 8 * d * srt / (pa * C**2)
    q = 2 * m * pa * C**5 / (mu**2 * R**4 * L * D)
    w = 2.85 * 4.4482216152605 / (pa * L * D)
    return lam_s, q, w


def test_groups_from_table_against_an_independent_si_computation():
    g = rig.table_groups()
    lam_s, q, w = _si_groups()
    assert g.feeding_parameter == pytest.approx(lam_s, rel=1e-9)
    assert g.rotor_mass == pytest.approx(q, rel=1e-12)
    assert g.load == pytest.approx(w, rel=1e-9)
    assert g.mass_ratio == pytest.approx(1.1 / 2.85, rel=1e-12)
    assert g.line_feed_factor == pytest.approx(1 - 2 / 8 * math.log(2 * math.sinh(8 * 0.00675 / 1.0)), rel=1e-12)


def test_gap_closers_reproduce_the_printed_groups():
    c = rig.gap_closers()
    t = TABLE_I
    fixed_mu = Gas.air(c.temperature_fixed_viscosity_c, viscosity=AIR.viscosity)
    assert rig.table_groups(gas=fixed_mu).feeding_parameter == pytest.approx(0.82, rel=1e-9)
    assert rig.table_groups(gas=Gas.air(c.temperature_sutherland_c)).feeding_parameter == \
        pytest.approx(0.82, rel=1e-8)
    assert rig.table_groups(gas=Gas.air(20.0, viscosity=c.viscosity_for_feeding_reyn * units.PASCAL_SECOND_PER_REYN)).feeding_parameter == \
        pytest.approx(0.82, rel=1e-9)
    assert rig.table_groups(replace(t, clearance_thrust_end_in=c.clearance_for_feeding_in,
                                    clearance_free_end_in=c.clearance_for_feeding_in)).feeding_parameter == \
        pytest.approx(0.82, rel=1e-9)
    assert rig.table_groups(replace(t, rotor_weight_lbf=c.rotor_weight_for_q_lbf)).rotor_mass == \
        pytest.approx(1920.0, rel=1e-9)
    assert rig.table_groups(gas=Gas.air(20.0, viscosity=c.viscosity_for_q_reyn * units.PASCAL_SECOND_PER_REYN)).rotor_mass == \
        pytest.approx(1920.0, rel=1e-9)
    assert rig.table_groups(replace(t, rotor_weight_lbf=c.rotor_weight_for_load_lbf)).load == \
        pytest.approx(0.195, rel=1e-9)
    assert line_feed_factor(8, c.hole_diameter_for_line_feed_in / 2 / 0.5, 1.0) == pytest.approx(1.46, abs=1e-9)
    # the numbers the ledger notes quote
    assert c.temperature_fixed_viscosity_c == pytest.approx(50.4, abs=0.1)
    assert c.temperature_sutherland_c == pytest.approx(30.7, abs=0.2)
    assert c.rotor_weight_for_q_lbf == pytest.approx(5.83, abs=0.005)
    assert c.viscosity_for_q_reyn == pytest.approx(2.59e-9, rel=2e-3)
    assert c.hole_diameter_for_line_feed_in == pytest.approx(0.0198, abs=5e-5)
    assert c.clearance_for_feeding_in == pytest.approx(0.00127, abs=5e-6)


def test_sutherland_viscosity_near_the_thesis_value_and_rising():
    assert units.air_viscosity_reyn(20.0) == pytest.approx(units.AIR_VISCOSITY_REYN, rel=0.005)
    assert units.air_viscosity_reyn(80.0) > units.air_viscosity_reyn(20.0)
    assert units.reyn_from_pascal_second(1.716e-5) == pytest.approx(units.air_viscosity_reyn(0.0), rel=1e-12)


def test_supports_thesis_and_computed_agree_and_rigid():
    for name in ("silicon 75", "nitrile 60", "nitrile 75", "nitrile 90", "viton 60"):
        a, b = rig.support(name), rig.support(name, "computed")
        assert b.support_stiffness == pytest.approx(a.support_stiffness, rel=0.01)
        assert b.support_damping == pytest.approx(a.support_damping, rel=0.01)
    assert math.isinf(rig.support("rigid").support_stiffness)
    with pytest.raises(ValueError, match="rigid"):
        rig.support("rubber")
    with pytest.raises(ValueError, match="values"):
        rig.support("viton 60", values="guess")


def test_choked_over_the_test_range_with_the_thesis_lambda():
    for p in np.arange(30.0, 80.1, 5.0):
        assert rig.case_groups("rigid", p).film_parameters().feed_solution().choked
    # the source/sink λ unchokes the holes at 30 psig only
    g = RIG_GROUPS.with_(line_feed_factor=rig.table_groups().line_feed_factor)
    assert not rig.case_groups("rigid", 30.0, g).film_parameters().feed_solution().choked
    assert all(rig.case_groups("rigid", p, g).film_parameters().feed_solution().choked for p in (35.0, 45.0, 80.0))


# --------------------------------------------------------------------------- Fig. 6.2.1


def test_film_stiffness_is_the_hydrostatic_stiffness_in_lbf_per_in():
    k = rig.film_stiffness_lbf_in(45.0, 0.6)
    kbar = film.hydrostatic_stiffness(film.FilmParameters(units.supply_pressure_ratio(45.0), 1.0, 0.82,
                                                          "inherent", 1.46, 0.6))
    assert k == pytest.approx(kbar * 14.7 * 1.0 * 1.0 / 0.0013, rel=1e-12)
    p = np.arange(30.0, 80.1, 10.0)
    curves = [rig.film_stiffness_lbf_in(p, cd) for cd in (0.6, 0.8, 1.0)]
    for c in curves:
        assert np.all(np.diff(c) > 0)                       # stiffer with supply pressure
    assert np.all(curves[0] < curves[1]) and np.all(curves[1] < curves[2])   # and with C_D
    with pytest.raises(ValueError, match="discharge_coefficient"):
        rig.film_stiffness_lbf_in(45.0, -0.6)


# --------------------------------------------------------------------------- Fig. 6.3.1


def test_threshold_units_and_an_independent_eigenvalue_check():
    t = rig.threshold_at("viton 60", 45.0)
    b = TABLE_I.bearing()
    assert b.compressibility(t.speed_rpm) == pytest.approx(t.compressibility, rel=1e-12)
    assert t.whirl_frequency_hz == pytest.approx(t.gamma * t.speed_rpm / 60.0, rel=1e-12)
    assert (t.whirl, t.mode) == ("forward", "rotor")
    # the eigenvalues of the linear system, with the film at the mode's own frequency, cross zero there too
    g = rig.case_groups("viton 60", 45.0)
    lf = st.LoadedFilm(g.film_parameters(), load=0.195)
    rotor = g.rotor()
    lam, gam = eig.modal_threshold(lf, rotor, (t.compressibility * 0.97, t.compressibility * 1.03), t.gamma)
    assert lam == pytest.approx(t.compressibility, rel=1e-6)
    assert gam == pytest.approx(t.gamma, rel=1e-5)
    assert st.is_stable(lf, rotor, 0.99 * t.compressibility)
    assert not st.is_stable(lf, rotor, 1.01 * t.compressibility)


def test_thresholds_rise_with_pressure_and_orings_beat_the_rigid_bearing():
    p = (30.0, 55.0, 80.0)
    rigid = [t.speed_rpm for t in rig.threshold_curve("rigid", p)]
    for name in ("silicon 75", "nitrile 60", "nitrile 75", "nitrile 90", "viton 60"):
        c = [t.speed_rpm for t in rig.threshold_curve(name, p)]
        assert c[0] < c[1] < c[2]
        assert all(a > r for a, r in zip(c, rigid))
    assert rigid[0] < rigid[1] < rigid[2]


def test_the_numbers_the_ledger_notes_quote():
    v45, v55 = rig.threshold_at("viton 60", 45.0), rig.threshold_at("viton 60", 55.0)
    assert v45.speed_rpm == pytest.approx(36700, abs=100)
    assert v55.speed_rpm == pytest.approx(42200, abs=100)
    assert rig.threshold_at("silicon 75", 45.0).gamma == pytest.approx(0.224, abs=0.0015)
    assert v45.synchronous_rpm["lower"] == pytest.approx(8460, abs=20)
    cd45 = rig.discharge_coefficient_for_speed("viton 60", 45.0, 40000.0)
    cd55 = rig.discharge_coefficient_for_speed("viton 60", 55.0, 50000.0)
    assert cd45 == pytest.approx(0.66, abs=0.005) and cd55 == pytest.approx(0.70, abs=0.008)
    other = rig.threshold_at("viton 60", 45.0, groups=RIG_GROUPS.with_(discharge_coefficient=cd55))
    assert other.speed_rpm == pytest.approx(42500, abs=600)
    # synchronous speeds 3-5 % low at 65 psig, C_D = 0.65 raises them by only 1-2 %
    g65 = RIG_GROUPS.with_(discharge_coefficient=0.65)
    for name, hz in (("silicon 75", 128.0), ("nitrile 60", 158.0), ("nitrile 75", 155.0), ("nitrile 90", 167.0)):
        f = rig.synchronous_speeds(name, 65.0)["translational_lower"] / 60.0
        assert -0.05 < f / hz - 1 < -0.03
        assert 0.005 < rig.synchronous_speeds(name, 65.0, groups=g65)["translational_lower"] / 60.0 / f - 1 < 0.025
    rigid = rig.threshold_curve("rigid", (30.0, 80.0))
    assert rigid[0].gamma == pytest.approx(0.40, abs=0.005) and rigid[1].gamma == pytest.approx(0.46, abs=0.005)


def test_conical_mode_mass_and_ratio():
    t = TABLE_I
    assert t.conical_weight_per_bearing_lbf() == pytest.approx(27.8 / 32.0, rel=1e-12)
    assert t.conical_weight_per_bearing_lbf(2.0) == pytest.approx(25.8 / 32.0, rel=1e-12)
    with pytest.raises(ValueError, match="polar_inertia"):
        t.conical_weight_per_bearing_lbf(30.0)
    r = rig.conical_rotor(RIG_GROUPS, "viton 60")
    assert r.rotor_mass == pytest.approx(1920.0 * (27.8 / 32.0) / 2.85, rel=1e-12)
    assert r.mass_ratio * r.rotor_mass == pytest.approx(0.385 * 1920.0, rel=1e-12)   # the sleeve is unchanged
    # rigid support: ω ∝ √(K_f/m), so the ratio is close to √(m_r/m_c) = 1.811 (K_f varies a little with Λ)
    s = rig.synchronous_speeds("rigid", 65.0)
    assert s["conical_lower"] / s["translational_lower"] == pytest.approx(math.sqrt(2.85 / (27.8 / 32.0)), rel=0.02)
    assert s["translational_upper"] is None
    # gyroscopic stiffening raises the conical speed
    assert rig.synchronous_speeds("rigid", 65.0, polar_inertia_lb_in2=2.0)["conical_lower"] > s["conical_lower"]


# --------------------------------------------------------------------------- section 4.2.2


def test_petroff_is_shear_stress_times_surface_speed():
    n = 30000.0
    w = n * 2 * math.pi / 60
    mu, R, L, C = 2.62e-9, 0.5, 1.0, 0.0013
    torque = mu * w * R / C * (2 * math.pi * R * L) * R
    assert turbine.petroff_power_loss(n, 2 * R, L, C, mu) == pytest.approx(torque * w, rel=1e-12)
    assert turbine.petroff_power_loss(2 * n, 1.0, 1.0, C) == pytest.approx(4 * turbine.petroff_power_loss(n, 1.0, 1.0, C))
    with pytest.raises(ValueError, match="clearance_in"):
        turbine.petroff_power_loss(n, 1.0, 1.0, 0.0)


def test_turbine_power_jet_and_balance():
    tb = turbine.DRIVE_TURBINE
    # jet velocity against the SI energy equation V² = 2 c_p T0 (1 − r^{−(k−1)/k})
    cp = 1.4 * 287.05 / 0.4
    v_si = math.sqrt(2 * cp * 293.15 * (1 - 6.1 ** (-0.4 / 1.4)))
    assert tb.jet_velocity_in_s() * 0.0254 == pytest.approx(v_si, rel=1e-12)
    # mass flow: 6.8 ft³/min of air at 14.7 psi, 20 °C
    rho_si = 14.7 * 6894.757293168361 / (287.05 * 293.15)
    mdot_si = rho_si * 6.8 * 0.3048**3 / 60
    assert tb.mass_flow() * 4.4482216152605 / 0.0254 == pytest.approx(mdot_si, rel=1e-9)
    n_run = tb.runaway_speed_rpm()
    assert tb.power(0.0) == 0.0 and tb.power(n_run) == pytest.approx(0.0, abs=1e-9)
    assert tb.power(n_run / 2) == pytest.approx(tb.mass_flow() * tb.jet_velocity_in_s() ** 2 / 2, rel=1e-12)
    n_bal = turbine.turbine_balance_speed(tb)
    assert tb.power(n_bal) == pytest.approx(turbine.bearing_friction_power(n_bal), rel=1e-8)
    assert 100000 < n_bal < n_run
    # round trip: the efficiency that balances at a turbine's own balance speed is its efficiency
    half = replace(tb, efficiency=0.3)
    assert turbine.efficiency_for_speed(turbine.turbine_balance_speed(half)) == pytest.approx(0.3, rel=1e-6)
    assert turbine.efficiency_for_speed(42500.0) == pytest.approx(0.022, abs=0.001)
    with pytest.raises(ValueError, match="efficiency"):
        replace(tb, efficiency=1.5)
