"""O-ring dynamic tests (chapter 5.1) and supports (sections 4.1, 6.1, 6.3)."""
import math

import numpy as np
import pytest

from gbcore.thesis import oring_tests as o
from gbcore.thesis.cases import RIG_BEARING
from gbcore.model import units
from gbcore.model import supports

APP = o.THESIS_APPARATUS


# --------------------------------------------------------------------------- apparatus

def test_equivalent_system_from_lagrange():
    # M_eq, F_eq from the beam's kinetic energy and virtual work, done independently here
    app = o.LeverApparatus(5.0, 8.0, 10.0, 4.0, 3.0, 1.0, 0.5)
    m = 4.0 / units.GRAVITY_IN_S2
    theta_dot = 0.3
    kinetic = 0.5 * m * (8.0 * theta_dot) ** 2          # mass at 8 in
    x_dot = 5.0 * theta_dot                             # O-ring coordinate
    assert app.equivalent_mass() == pytest.approx(2 * kinetic / x_dot**2, rel=1e-12)
    # virtual work P0 * 10 dθ = F_eq * 5 dθ
    assert app.equivalent_force() == pytest.approx(0.5 * 10.0 / 5.0)
    assert float(app.oring_displacement(app.pickup_displacement(2e-4))) == pytest.approx(2e-4)
    assert float(app.pickup_displacement(1e-4)) == pytest.approx(1e-4 * 4.0 / 5.0)


def test_apparatus_validation_names_parameter():
    with pytest.raises(ValueError, match="oring_arm_in"):
        o.LeverApparatus(0.0, 7.8, 6.0, 6.0, 10.0, 1.55, 0.915)
    with pytest.raises(ValueError, match="added_weight_lbf"):
        o.LeverApparatus(6.0, 7.8, 6.0, 6.0, 10.0, -1.0, 0.915)


def test_worked_example_numbers():
    w = o.WORKED_EXAMPLE
    assert w.apparatus.weight_lbf == pytest.approx(11.55)
    # the factor ((a + b)/a)² = 1.69 of both eq. 5.1.1 and eq. 5.1.3
    assert w.apparatus.equivalent_mass() * units.GRAVITY_IN_S2 / 11.55 == pytest.approx(1.69)
    assert round(w.damping_bandwidth(), 1) == 6.8
    assert round(w.stiffness(), -2) == 12800
    # the printed arithmetic of eq. 5.1.2, evaluated: not the printed 4.25 (honest gap)
    assert w.damping_energy() == pytest.approx(2 * 0.915e4 / (8.1 * 2 * math.pi * 80), rel=1e-12)
    assert abs(w.damping_energy() - 4.25) > 0.2


# --------------------------------------------------------------------------- reductions

def test_reductions_invert_a_viscous_oscillator():
    k, c = 12800.0, 6.8
    meq = APP.equivalent_mass()
    fn = math.sqrt(k / meq) / (2 * math.pi)
    zeta = c / (2 * math.sqrt(k * meq))
    # exact half-power frequencies of the displacement response
    r = [1 - 2 * zeta**2 + s * 2 * zeta * math.sqrt(1 - zeta**2) for s in (-1, 1)]
    f1, f2 = (fn * math.sqrt(x) for x in r)
    fpk = fn * math.sqrt(1 - 2 * zeta**2)
    # eq. 5.1.1 is exact for the velocity bandwidth; for displacement it errs by O(ζ²)
    assert o.damping_from_bandwidth(meq, f2 - f1) == pytest.approx(c, rel=2 * zeta**2)
    assert o.damping_from_bandwidth(meq, f2 - f1) != pytest.approx(c, rel=1e-4)
    assert o.stiffness_from_resonance(meq, fn) == pytest.approx(k, rel=1e-12)
    # energy at the natural frequency: amplitude F/(cω_n) gives c back exactly
    x_n = APP.equivalent_force() / (c * 2 * math.pi * fn)
    assert o.damping_from_energy(APP.equivalent_force(), x_n, fn) == pytest.approx(c, rel=1e-12)
    # the numerical reduction of a dense noise-free curve reproduces the analytic half-power points
    red = o.reduce_model(supports.ViscousSupport(k, c), APP, n_points=4001)
    assert red.lower_hz == pytest.approx(f1, rel=1e-4) and red.upper_hz == pytest.approx(f2, rel=1e-4)
    assert red.resonance_hz == pytest.approx(fpk, rel=1e-4)


def test_forced_response_limits_and_phase():
    k, c, m, F = 1.0e4, 5.0, 0.05, 1.0
    fn = math.sqrt(k / m) / (2 * math.pi)
    r = o.forced_response([1e-3, fn, 1e4], k, c, m, F)
    assert r.amplitude_in[0] == pytest.approx(F / k, rel=1e-6)                    # static
    assert r.amplitude_in[1] == pytest.approx(F / (c * 2 * math.pi * fn), rel=1e-12)
    assert r.amplitude_in[2] == pytest.approx(F / (m * (2 * math.pi * 1e4) ** 2), rel=1e-3)
    assert np.degrees(r.phase_rad) == pytest.approx([0.0, 90.0, 180.0], abs=0.1)
    with pytest.raises(ValueError, match="frequency_hz"):
        o.forced_response([-1.0], k, c, m, F)


def test_hysteretic_peak_at_natural_frequency():
    s = supports.HystereticSupport(12800.0, 0.27)
    red = o.reduce_model(s, APP, n_points=4001)
    fn = o.resonance_frequency(s, APP.equivalent_mass())
    assert red.resonance_hz == pytest.approx(fn, rel=1e-4)   # unlike viscous damping
    assert red.damping_energy_lbf_s_in == pytest.approx(float(s.damping(fn)), rel=1e-4)


def test_rising_stiffness_inflates_bandwidth_damping():
    # k ∝ f^α flattens k − Mω² near resonance, widening the half-power band by ~2/(2 − α)
    alpha = 0.3
    s = supports.PowerLawSupport(supports.PowerLaw(80.0, 12800.0, alpha), supports.PowerLaw(80.0, 2.0, 0.0))
    red = o.reduce_model(s, APP, n_points=4001)
    fn = o.resonance_frequency(s, APP.equivalent_mass())
    assert red.damping_bandwidth_lbf_s_in / 2.0 == pytest.approx(2 / (2 - alpha), rel=0.02)
    assert red.damping_energy_lbf_s_in == pytest.approx(2.0, rel=0.01)
    assert fn == pytest.approx(80.0 * (APP.equivalent_mass() * (2 * math.pi * 80) ** 2 / 12800.0)
                               ** (1 / (alpha - 2)), rel=1e-9)


def test_curve_without_peak_or_too_short_is_not_reduced():
    f = np.linspace(15, 300, 20)
    falling = 1e-3 / (1 + f / 50.0)
    with pytest.raises(o.ResonanceCurveError) as e:
        o.reduce_resonance_curve(f, falling)
    assert e.value.reason == "no_clear_peak"
    # a peak that never falls to 1/√2 on one side
    shallow = 1.0 + 0.1 * np.exp(-((f - 150) / 60) ** 2)
    with pytest.raises(o.ResonanceCurveError) as e:
        o.reduce_resonance_curve(f, shallow)
    assert e.value.reason == "no_clear_peak"
    with pytest.raises(o.ResonanceCurveError) as e:
        o.reduce_resonance_curve([70, 75, 80, 85], [1, 2, 3, 2])
    assert e.value.reason == "too_few_points"
    with pytest.raises(ValueError, match="amplitude_kind"):
        o.reduce_resonance_curve(f, falling, amplitude_kind="rms")


def test_peak_to_peak_halves_energy_amplitude_only():
    f = np.linspace(50, 110, 31)
    a = o.apparatus_response(f, supports.ViscousSupport(12800.0, 6.8), APP).amplitude_in
    r1 = o.reduce_resonance_curve(f, a)
    r2 = o.reduce_resonance_curve(f, 2 * a, amplitude_kind="peak_to_peak")
    assert r2.damping_energy_lbf_s_in == pytest.approx(r1.damping_energy_lbf_s_in)
    assert r2.damping_bandwidth_lbf_s_in == pytest.approx(r1.damping_bandwidth_lbf_s_in)
    r3 = o.reduce_resonance_curve(f, 2 * a)
    assert r3.damping_energy_lbf_s_in == pytest.approx(r1.damping_energy_lbf_s_in / 2)


# --------------------------------------------------------------------------- supports and table

def test_support_parameters_through_units():
    kp, cp = supports.support_parameters(17300.0, 5.4, RIG_BEARING)
    assert kp == pytest.approx(units.support_stiffness_parameter(2 * 17300.0, 1.0, 1.0, 0.0013))
    assert cp == pytest.approx(units.support_damping_parameter(2 * 5.4, 1.0, 1.0, 0.0013, 2.62e-9))
    # one O-ring is half of two; C̄p ∝ C³
    kp1, cp1 = supports.support_parameters(17300.0, 5.4, RIG_BEARING, n_rings=1)
    assert (kp1, cp1) == pytest.approx((kp / 2, cp / 2))
    with pytest.raises(ValueError, match="n_rings"):
        supports.support_parameters(1.0, 1.0, RIG_BEARING, n_rings=0)


@pytest.mark.parametrize("row", o.oring_table_rows(), ids=lambda r: r["material"])
def test_table_recomputed(row):
    assert row["kp"] == pytest.approx(row["thesis_kp"], rel=0.01)
    assert row["cp"] == pytest.approx(row["thesis_cp"], rel=0.01)


def test_oring_lookup():
    assert supports.oring("Nitrile 60°").stiffness_lbf_in == 17300.0
    assert supports.oring("viton 60") is supports.VITON_60
    with pytest.raises(ValueError, match="material"):
        supports.oring("butyl 70")


# --------------------------------------------------------------------------- frequency law

def test_power_law_fit_recovers_law_and_counts_dof():
    f = np.array([60.0, 90.0, 150.0, 240.0])
    law, dof = supports.fit_power_law(f, 3.0 * f**0.25)
    assert law.exponent == pytest.approx(0.25) and dof == 2
    assert float(law(100.0)) == pytest.approx(3.0 * 100**0.25)
    with pytest.raises(ValueError, match="distinct"):
        supports.fit_power_law([80.0, 80.0], [1.0, 2.0])


def test_nitrile60_laws_pass_through_thesis_points():
    klaw, claw, dof = o.frequency_laws("nitrile 60")
    assert dof == 0
    assert float(klaw(80.0)) == pytest.approx(12800.0) and float(klaw(158.0)) == pytest.approx(17300.0)
    assert float(claw(80.0)) == pytest.approx(6.8) and float(claw(158.0)) == pytest.approx(5.4)
    assert klaw.exponent > 0 > claw.exponent
    with pytest.raises(ValueError, match="nitrile 75"):
        o.frequency_laws("nitrile 75")


def test_springpot_exponent():
    assert supports.springpot_exponent(0.0) == 0.0
    assert supports.springpot_exponent(math.tan(0.3 * math.pi / 2)) == pytest.approx(0.3)


# --------------------------------------------------------------------------- study

def test_study_noise_free_viscous_agrees_and_noise_scatters():
    s = supports.ViscousSupport(12800.0, 6.8)
    clean = o.reduction_error_study(s, APP, n_curves=5, amplitude_error=0.0).summary()
    assert clean["bandwidth_cv"] == 0.0
    assert clean["energy_mean"] == pytest.approx(1.0, abs=0.02)
    noisy = o.reduction_error_study(s, APP, n_curves=200, amplitude_error=0.03).summary()
    assert 0.2 < noisy["fraction_energy_below"] < 0.8         # neither method systematically low
    assert noisy["energy_cv"] < noisy["bandwidth_cv"]
    # a force that varies from test to test hurts only the energy method
    forced = o.reduction_error_study(s, APP, n_curves=200, amplitude_error=0.03, force_error=0.1).summary()
    assert forced["energy_cv"] > noisy["energy_cv"] * 2
    assert forced["bandwidth_cv"] == pytest.approx(noisy["bandwidth_cv"], rel=1e-9)


def test_study_reproducible_and_validates():
    s = supports.ViscousSupport(12800.0, 6.8)
    a = o.reduction_error_study(s, APP, n_curves=20, seed=3)
    b = o.reduction_error_study(s, APP, n_curves=20, seed=3)
    assert np.array_equal(a.damping_energy, b.damping_energy)
    with pytest.raises(ValueError, match="n_points"):
        o.reduction_error_study(s, APP, n_points=3)


def test_viton_like_model_has_no_clear_peak():
    with pytest.raises(o.ResonanceCurveError):
        o.reduce_model(o.support_at("viton 60"), APP.with_weight(10.0, 0.457))
