"""``python -m gbcore design FILE``: JSON and text, a bad file's field named, and the front door's same answer."""
import json

import pytest

import gbcore
from tests.helpers import cli
from tests.model.test_analysis import RIG, TURBO


# --------------------------------------------------------------------------- CLI


def _run(*args):
    return cli("design", *args)


def test_cli_json_and_text():
    r = _run(str(RIG), "--json", "--speed", "40000")
    assert r.returncode == 0, r.stderr
    out = json.loads(r.stdout)
    assert out["operating"]["speed_rpm"] == 40000.0 and out["operating"]["stable"] is False
    assert out["first_onset_rpm"] == pytest.approx(35400, abs=100)
    r = _run(str(TURBO))
    assert r.returncode == 0, r.stderr
    assert "STABLE" in r.stdout and "rpm" in r.stdout and "Hz" in r.stdout


def test_cli_bad_file_exit_2_names_the_field(tmp_path):
    doc = RIG.read_text().replace("clearance = 0.0013", "clearance = -0.0013")
    f = tmp_path / "neg.toml"
    f.write_text(doc)
    r = _run(str(f))
    assert r.returncode == 2 and "bearing.clearance" in r.stderr and "Traceback" not in r.stderr
    r = _run(str(RIG), "--speed", "-3")
    assert r.returncode == 2 and "--speed" in r.stderr


# --------------------------------------------------------------------------- the front door


@pytest.mark.parametrize("path", [RIG, TURBO], ids=["rig", "turbocharger"])
def test_front_door_equals_the_design_cli(path):
    """gbcore.analyse(Bearing.from_toml(F), speed_rpm=S).first_onset_rpm is what `design F --speed S` prints."""
    speed = 30000.0 if path == RIG else 80000.0
    lib = gbcore.analyse(gbcore.Bearing.from_toml(path), speed_rpm=speed)
    r = _run(str(path), "--speed", str(speed), "--json")
    assert r.returncode == 0, r.stderr
    out = json.loads(r.stdout)
    assert lib.first_onset_rpm is not None
    assert out["first_onset_rpm"] == lib.first_onset_rpm
    assert out["operating"]["margin_rpm"] == lib.verdict.margin_rpm
