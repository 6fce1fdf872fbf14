"""The front door: a Bearing from TOML in physical units, validation of every field, analyse() in rpm, margins, CLI."""
import copy
import math
import tomllib

import pytest

import gbcore
from gbcore.model import units
from gbcore.model.bearing import Bearing, Support
from gbcore.thesis.cases import TABLE_I
from gbcore.thesis import rig
from gbcore.theory import stability as st
from tests.helpers import ROOT

RIG = ROOT / "examples" / "rig.toml"
TURBO = ROOT / "examples" / "turbocharger.toml"


@pytest.fixture(scope="module")
def rig_doc():
    return tomllib.loads(RIG.read_text())


@pytest.fixture(scope="module")
def rig_result():
    return gbcore.analyse(Bearing.from_toml(RIG))


def _si_version(doc):
    """The rig file rewritten in SI units by hand (independent of gbcore.model.units)."""
    inch, lb, psi, reyn = 0.0254, 0.45359237, 6894.757293168361, 6894.757293168361
    d = copy.deepcopy(doc)
    d["units"] = "SI"
    for k in ("diameter", "length", "clearance", "feed_hole_diameter"):
        d["bearing"][k] *= inch
    d["gas"]["viscosity"] *= reyn
    d["gas"]["ambient_pressure"] *= psi
    d["supply"] = {"pressure": doc["supply"]["pressure"] * psi / 1e5, "unit": "bar"}
    for k in ("mass_per_bearing", "bearing_mass"):
        d["rotor"][k] *= lb
    return d


def test_rig_example_groups_are_the_table_i_groups(rig_result):
    g, t = rig_result.groups, rig.table_groups()
    assert g.feeding_parameter == pytest.approx(t.feeding_parameter, rel=1e-12)
    assert g.rotor_mass == pytest.approx(t.rotor_mass, rel=1e-12)
    assert g.load == pytest.approx(t.load, rel=1e-12)
    assert g.mass_ratio == pytest.approx(t.mass_ratio, rel=1e-12)
    assert g.line_feed_factor == 1.46                          # given in the file
    s = rig.support("viton 60", "computed")
    assert g.support_stiffness == pytest.approx(s.support_stiffness, rel=1e-12)
    assert g.support_damping == pytest.approx(s.support_damping, rel=1e-12)
    assert g.supply_pressure == pytest.approx((45 + 14.7) / 14.7, rel=1e-12)


def test_si_and_inch_files_give_the_same_bearing(rig_doc):
    a = Bearing.from_dict(rig_doc)
    b = Bearing.from_dict(_si_version(rig_doc))
    ga, gb = a.groups().as_dict(), b.groups().as_dict()
    for k, v in ga.items():
        assert gb[k] == pytest.approx(v, rel=1e-12), k
    assert b.supply_gauge_pressure / units.PASCAL_PER_PSI == pytest.approx(45.0, rel=1e-12)


def test_threshold_is_the_rig_threshold_and_the_margin_is_consistent(rig_result):
    first = next(t for t in rig_result.thresholds if t.kind == "onset")
    s = rig.support("viton 60", "computed")
    ref = rig.threshold_at(s, 45.0, groups=rig.table_groups())
    assert first.speed_rpm == pytest.approx(ref.speed_rpm, rel=1e-8)   # λ differs but the holes are choked
    assert first.whirl_frequency_hz == pytest.approx(first.gamma * first.speed_rpm / 60.0, rel=1e-12)
    op = rig_result.verdict
    assert op.speed_rpm == 30000.0 and op.stable
    assert op.margin_rpm == pytest.approx(first.speed_rpm - 30000.0, rel=1e-12)
    assert op.margin_percent == pytest.approx(100 * (first.speed_rpm / 30000.0 - 1), rel=1e-12)
    assert rig_result.synchronous_rpm["lower"] == pytest.approx(ref.synchronous_rpm["lower"], rel=1e-6)


def test_stability_flips_at_the_threshold():
    d = Bearing.from_toml(RIG)
    onset = gbcore.analyse(d).first_onset_rpm
    below = gbcore.analyse(d, speed_rpm=0.99 * onset).verdict
    above = gbcore.analyse(d, speed_rpm=1.01 * onset).verdict
    assert below.stable and not above.stable
    assert below.margin_rpm > 0 > above.margin_rpm
    assert above.nearest_threshold_rpm == pytest.approx(onset, rel=1e-12)
    # and agrees with the chapter-3 criterion evaluated directly
    g = d.groups()
    lf = st.LoadedFilm(g.film_parameters(), load=g.load)
    assert st.is_stable(lf, g.rotor(), d.compressibility(0.99 * onset))
    assert not st.is_stable(lf, g.rotor(), d.compressibility(1.01 * onset))


def test_turbocharger_support_stabilises_what_the_rigid_bearing_cannot():
    d = Bearing.from_toml(TURBO)
    assert d.unit_system == "SI"
    assert d.clearance == 25e-6
    flexible = gbcore.analyse(d)
    rigid = gbcore.analyse(d.with_(support=Support.rigid_support()))
    assert flexible.verdict.stable and flexible.verdict.margin_rpm > 0
    assert not rigid.verdict.stable and rigid.verdict.margin_rpm < 0
    assert rigid.first_onset_rpm < 80000.0 < flexible.first_onset_rpm
    assert rigid.synchronous_rpm["upper"] is None
    # Λs of an orifice: 6μNa²√(ℜT)/(paC³) with a = d/2, computed here in SI
    lam_s = 6 * 2.09e-5 * 8 * (0.075e-3) ** 2 * math.sqrt(287.05 * 353.15) / (101325.0 * (25e-6) ** 3)
    assert flexible.groups.feeding_parameter == pytest.approx(lam_s, rel=1e-12)


def test_no_threshold_in_the_window_reports_stable_to_the_top():
    d = Bearing.from_toml(TURBO).with_(support=Support(2e6, 1500.0))
    r = gbcore.analyse(d)
    assert r.thresholds == () and r.first_onset_rpm is None
    assert r.verdict.stable and r.verdict.margin_rpm is None
    assert r.verdict.stable_to_rpm == pytest.approx(200000.0, rel=1e-9)


def test_zero_load_means_a_concentric_journal(rig_doc):
    doc = copy.deepcopy(rig_doc)
    doc["rotor"]["load"] = 0.0
    r = gbcore.analyse(Bearing.from_dict(doc))
    assert r.verdict.eccentricity == 0.0


# --------------------------------------------------------------------------- validation

REQUIRED = [("bearing", k) for k in ("diameter", "length", "clearance", "feed", "feed_holes", "feed_hole_diameter",
                                     "discharge_coefficient")] + \
           [("gas", "viscosity"), ("gas", "temperature"), ("supply", "pressure"),
            ("rotor", "mass_per_bearing"), ("rotor", "bearing_mass")]


@pytest.mark.parametrize("table,key", REQUIRED)
def test_missing_field_is_named(rig_doc, table, key):
    doc = copy.deepcopy(rig_doc)
    del doc[table][key]
    with pytest.raises(ValueError, match=rf"{table}\.{key} is missing"):
        Bearing.from_dict(doc)


NUMERIC = [("bearing", "diameter"), ("bearing", "length"), ("bearing", "clearance"),
           ("bearing", "feed_hole_diameter"), ("bearing", "discharge_coefficient"), ("bearing", "line_feed_factor"),
           ("gas", "viscosity"), ("gas", "ambient_pressure"), ("supply", "pressure"), ("rotor", "mass_per_bearing"),
           ("rotor", "bearing_mass"), ("rotor", "load"), ("operation", "speed"), ("operation", "max_speed")]


@pytest.mark.parametrize("table,key", NUMERIC)
def test_negative_field_is_named(rig_doc, table, key):
    doc = copy.deepcopy(rig_doc)
    doc[table][key] = -1.0
    with pytest.raises(ValueError, match=rf"{table}\.{key} must be"):
        Bearing.from_dict(doc)


@pytest.mark.parametrize("table,key,value,match", [
    (None, "units", "cm", "units must be one of"),
    ("supply", "unit", "atm", r"supply\.unit must be one of"),
    ("support", "material", "rubber", r"support\.material"),
    ("bearing", "feed", "porous", r"bearing\.feed must be one of"),
    ("bearing", "feed_holes", 0, r"bearing\.feed_holes must be a whole number"),
    ("bearing", "feed_holes", 2.5, r"bearing\.feed_holes must be a whole number"),
    ("bearing", "discharge_coefficient", 1.2, r"bearing\.discharge_coefficient must be a number in \(0, 1\]"),
    ("bearing", "clearance", "0.0013", r"bearing\.clearance must be a number"),
    ("bearing", "colour", "red", r"unknown key bearing\.colour"),
    ("gas", "temperature", -300.0, r"gas\.temperature must be a number > -273\.15"),
    ("model", "variant", "tuned", r"model\.variant must be one of the film models \['reference'"),
    ("model", "film_model", "tuned", r"model\.film_model must be one of the film models \['reference'"),
    ("support", "stiffness", 1000.0, "exactly one of"),
])
def test_bad_values_are_named(rig_doc, table, key, value, match):
    doc = copy.deepcopy(rig_doc)
    if table is None:
        doc[key] = value
    else:
        doc.setdefault(table, {})[key] = value
    with pytest.raises(ValueError, match=match):
        Bearing.from_dict(doc)


def test_structural_errors(rig_doc, tmp_path):
    doc = copy.deepcopy(rig_doc)
    del doc["support"]
    with pytest.raises(ValueError, match=r"\[support\] table is missing"):
        Bearing.from_dict(doc)
    doc = copy.deepcopy(rig_doc)
    doc["operation"]["max_speed"] = 20000.0
    with pytest.raises(ValueError, match=r"operation\.max_speed"):
        Bearing.from_dict(doc)
    doc = copy.deepcopy(rig_doc)
    doc["support"] = {"stiffness": 3e4}
    with pytest.raises(ValueError, match=r"support\.damping is missing"):
        Bearing.from_dict(doc)
    doc["support"] = {"rigid": False}
    with pytest.raises(ValueError, match=r"support\.rigid must be true"):
        Bearing.from_dict(doc)
    bad = tmp_path / "bad.toml"
    bad.write_text("units = \n")
    with pytest.raises(ValueError, match="invalid TOML"):
        Bearing.from_toml(bad)
    with pytest.raises(ValueError, match="cannot read design file"):
        Bearing.from_toml(tmp_path / "absent.toml")
    with pytest.raises(ValueError, match="speed_rpm"):
        gbcore.analyse(Bearing.from_dict(rig_doc), speed_rpm=-1.0)


def test_rigid_and_explicit_supports(rig_doc):
    doc = copy.deepcopy(rig_doc)
    doc["support"] = {"rigid": True}
    d = Bearing.from_dict(doc)
    assert d.support.rigid and math.isinf(d.groups().support_stiffness)
    doc["support"] = {"stiffness": 31600.0, "damping": 23.2}
    d = Bearing.from_dict(doc)
    assert d.groups().support_stiffness == pytest.approx(31600.0 * 0.0013 / 14.7, rel=1e-12)


def test_the_rig_chapter_and_the_front_door_are_one_pipeline():
    """The rig file, the rig of chapter 6 on the same groups, and the Table I bearing give one threshold."""
    b = TABLE_I.bearing(gauge_psi=45.0, support=Support.from_orings("viton 60"), line_feed_factor=1.46)
    from_file = gbcore.analyse(Bearing.from_toml(RIG), max_speed_rpm=150000.0)
    from_table = gbcore.analyse(b, max_speed_rpm=150000.0)
    assert from_table.first_onset_rpm == pytest.approx(from_file.first_onset_rpm, rel=1e-12)
