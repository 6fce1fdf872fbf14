"""pint at the door of Bearing and Support; the low-supply warning; a hand-built support's label; the report."""
import warnings

import pint
import pytest

import gbcore
from gbcore.model.bearing import Bearing, Support

U = pint.UnitRegistry()
FED = dict(feed="inherent", feed_holes=8, feed_hole_diameter=0.34e-3, discharge_coefficient=0.6)


def si_bearing(**kw):
    base = dict(diameter=0.0254, length=0.0254, clearance=33e-6, rotor_mass=1.3, sleeve_mass=0.5,
                supply_gauge_pressure=3.0e5, **FED)
    return Bearing(**{**base, **kw})


def test_quantities_are_converted_to_si_in_bearing_and_with_():
    b = Bearing(diameter=1 * U.inch, length=25.4 * U.mm, clearance=1.3e-3 * U.inch, rotor_mass=2.85 * U.lb,
                sleeve_mass=1.1 * U.lb, supply_gauge_pressure=45 * U.psi, feed="inherent", feed_holes=8,
                feed_hole_diameter=0.0135 * U.inch, discharge_coefficient=0.6, line_feed_factor=1.46,
                support=Support(2 * 15800 * U.lbf / U.inch, 2 * 11.6 * U.lbf * U.s / U.inch))
    ref = Bearing.from_inch(diameter=1.0, length=1.0, clearance=0.0013, rotor_mass=2.85, sleeve_mass=1.1,
                            supply_gauge_psi=45.0, feed="inherent", feed_holes=8, feed_hole_diameter=0.0135,
                            discharge_coefficient=0.6, line_feed_factor=1.46, support=Support.from_inch(31600, 23.2))
    for k, v in ref.groups().as_dict().items():
        assert b.groups().as_dict()[k] == pytest.approx(v, rel=1e-12), k
    assert b.with_(supply_gauge_pressure=3 * U.bar).supply_gauge_pressure == pytest.approx(3.0e5)


@pytest.mark.parametrize("field,value,unit", [("clearance", 33 * U.kg, "m"), ("supply_gauge_pressure", 3 * U.m, "Pa"),
                                              ("speed_rpm", 2 * U.N, "rpm")])
def test_a_wrong_dimension_is_one_line_naming_the_field(field, value, unit):
    with pytest.raises(ValueError, match=rf"^{field} must be a quantity in {unit} .*; got {value.magnitude:g} ") as e:
        si_bearing(**{field: value})
    assert "\n" not in str(e.value) and str(value.magnitude) in str(e.value)


def test_a_supply_below_1_kpa_warns_of_bar_or_psi():
    with pytest.warns(UserWarning, match="below 1 kPa gauge: was it given in bar or psi"):
        si_bearing(supply_gauge_pressure=3.0)
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        si_bearing()
        si_bearing(supply_gauge_pressure=0.0, feed_holes=None, feed_hole_diameter=None)    # self-acting: no word


def test_a_hand_built_support_has_a_label_and_the_report_reads_no_file():
    s = Support(2.0e6, 500.0)
    assert s.label == "stiffness 2e+06 N/m, damping 500 N s/m"
    a = gbcore.analyse(si_bearing(support=s), speed_rpm=20000)
    text = a.report()
    assert "support: stiffness 2e+06 N/m" in text and "file in" not in text and "(given in SI units)" in text
    assert "file in inch units" in gbcore.analyse(Bearing.from_toml("examples/rig.toml"), speed_rpm=30000).report()
    assert a.searched_to_rpm == pytest.approx(40000.0)
    if a.first_onset_rpm is None:
        assert f"no onset up to {a.searched_to_rpm:,.0f} rpm" in text or "no threshold up to" in text


def test_the_discharge_coefficient_default_is_stated():
    assert Bearing.__dataclass_fields__["discharge_coefficient"].default == 1.0
    assert "default 1.0" in Bearing.__doc__ and "0.6" in Bearing.__doc__


def test_a_gas_takes_quantities_too():
    from gbcore.model.bearing import Gas

    g = Gas(viscosity=0.018 * U.mPa * U.s, temperature=U.Quantity(20.0, "degC"), ambient_pressure=1.0 * U.atm)
    assert (g.viscosity, g.temperature, g.ambient_pressure) == pytest.approx((1.8e-5, 293.15, 101325.0))
    with pytest.raises(ValueError, match="^temperature must be a quantity in K"):
        Gas(viscosity=1.8e-5, temperature=3 * U.m)
