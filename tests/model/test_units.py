"""Unit conversions against the thesis' own numbers and their inverses."""
import math

import pytest

from gbcore.model import units
from gbcore.thesis.cases import DESIGN_BEARING, RIG_BEARING


def test_design_bearing_groups_match_printout():
    # Fig. 3.3.1 prints MASS PARAM 524.9 and LOAD PARAM 0.20; section 3.4 gives mass ratio 0.1.
    g = DESIGN_BEARING.groups()
    assert g.load == pytest.approx(2.96 / 14.7)
    assert g.rotor_mass == pytest.approx(524.9, rel=5e-3)
    assert g.mass_ratio == pytest.approx(0.1)


def test_design_bearing_groups_equal_the_inch_formulas():
    # the SI inside of Bearing against the inch-lbf functions of gbcore.model.units
    g = DESIGN_BEARING.groups()
    assert g.rotor_mass == pytest.approx(units.rotor_mass_parameter(2.96, 1.0, 1.0, 0.001), rel=1e-12)
    assert g.load == pytest.approx(units.load_parameter(2.96, 1.0, 1.0), rel=1e-12)
    assert DESIGN_BEARING.compressibility(30000.0) == pytest.approx(
        units.compressibility_number(30000.0, 0.5, 0.001), rel=1e-12)


def test_rotor_mass_parameter_equals_72_form():
    # Q = 2 m p_a C^5/(mu^2 R^4 L D) must equal 72 m C w^2/(Lambda^2 p_a L D) at any speed (SI).
    b = DESIGN_BEARING
    rpm = 30000.0
    lam = b.compressibility(rpm)
    w = units.angular_speed_from_rpm(rpm)
    q72 = 72 * b.rotor_mass * b.clearance * w**2 / (lam**2 * b.gas.ambient_pressure * b.length * b.diameter)
    assert b.groups().rotor_mass == pytest.approx(q72, rel=1e-12)


def test_support_damping_equals_12_form():
    # C_p = 2 c C^3/(mu R^2 L D) must equal 12 c C w/(Lambda p_a L D) (SI).
    b = DESIGN_BEARING
    c = 3.0
    rpm = 20000.0
    lam = b.compressibility(rpm)
    w = units.angular_speed_from_rpm(rpm)
    c12 = 12 * c * b.clearance * w / (lam * b.gas.ambient_pressure * b.length * b.diameter)
    assert b.support_damping_parameter(c) == pytest.approx(c12, rel=1e-12)


def test_speed_round_trip():
    b = RIG_BEARING
    for rpm in (0.0, 1000.0, 42500.0):
        assert b.speed_rpm_at(b.compressibility(rpm)) == pytest.approx(rpm, abs=1e-9)


def test_support_round_trips():
    b = RIG_BEARING
    k = units.si_from_lbf_per_in(10800.0)
    kp = b.support_stiffness_parameter(k)
    assert units.support_stiffness_from_parameter(kp, 1.0, 1.0, 0.0013) == pytest.approx(10800.0)
    assert b.support_stiffness_from_parameter(kp) == pytest.approx(k, rel=1e-12)
    c = units.si_from_lbf_s_per_in(1.66)
    cp = b.support_damping_parameter(c)
    assert units.support_damping_from_parameter(cp, 1.0, 1.0, 0.0013) == pytest.approx(1.66)
    assert b.support_damping_from_parameter(cp) == pytest.approx(c, rel=1e-12)


def test_c_over_k_section_4_1():
    # C_p/K_p = 25, 7, 4 give c/k = 5.6, 1.6, 0.9 x 1e-4 s (section 4.1)
    got = [DESIGN_BEARING.damping_to_stiffness_time(r) for r in (25, 7, 4)]
    assert got == pytest.approx([5.6e-4, 1.6e-4, 0.9e-4], abs=0.05e-4)
    assert got[0] == pytest.approx(units.damping_to_stiffness_time(25, 0.5, 0.001), rel=1e-12)


def test_supply_pressure_ratio():
    assert units.supply_pressure_ratio(0.0) == 1.0
    assert units.supply_pressure_ratio(58.8) == pytest.approx(5.0)
    assert units.gauge_psi_from_ratio(5.0) == pytest.approx(58.8)
    with pytest.raises(ValueError, match="ratio"):
        units.gauge_psi_from_ratio(0.5)


def test_feeding_parameter_kinds():
    inh = units.feeding_parameter("inherent", 8, 0.0135, 0.0013)
    ori = units.feeding_parameter("orifice", 8, 0.0135, 0.0013)
    # orifice / inherent = (a^2/C^3) / (d/C^2) = d/(4C)
    assert ori / inh == pytest.approx(0.0135 / (4 * 0.0013))
    assert 0.7 < inh < 0.9  # the thesis' 0.82 with air at room temperature (section 6.1)
    with pytest.raises(ValueError, match="kind"):
        units.feeding_parameter("capillary", 8, 0.0135, 0.0013)


@pytest.mark.parametrize("call, name", [
    (lambda: units.compressibility_number(1000, 0.5, 0.0), "clearance_in"),
    (lambda: units.compressibility_number(1000, 0.5, -0.001), "clearance_in"),
    (lambda: units.compressibility_number(-5, 0.5, 0.001), "speed_rpm"),
    (lambda: units.compressibility_number(1000, 0.5, 0.001, viscosity_reyn=0.0), "viscosity_reyn"),
    (lambda: units.rotor_mass_parameter(2.96, 1, 1, 0.001, viscosity_reyn=-1e-9), "viscosity_reyn"),
    (lambda: units.support_damping_parameter(-1.0, 1, 1, 0.001), "damping_lbf_s_in"),
    (lambda: units.supply_pressure_ratio(-3.0), "gauge_psi"),
    (lambda: units.load_parameter(1.0, 1.0, float("nan")), "diameter_in"),
])
def test_bad_input_names_the_parameter(call, name):
    with pytest.raises(ValueError, match=name) as info:
        call()
    assert "got" in str(info.value)


def test_si_helpers():
    assert units.si_from_inch(1.0) == 0.0254
    assert units.psi_from_pascal(units.PASCAL_PER_PSI) == pytest.approx(1.0)
    assert units.reyn_from_pascal_second(1.806e-5) == pytest.approx(2.62e-9, rel=2e-3)
    assert units.lbf_per_in_from_si(175.12683524647645) == pytest.approx(1.0)
    assert math.isclose(units.weight_lbf_from_kg(0.45359237), 1.0, rel_tol=1e-9)
