"""``python -m gbcore rig``: the groups and thresholds as JSON, and bad input as one line, exit 2."""
import json
import pytest
from gbcore.thesis import rig
from tests.helpers import cli


# --------------------------------------------------------------------------- CLI


def _run(*args):
    return cli("rig", *args)


def test_cli_groups_and_thresholds_json():
    r = _run("groups", "--json")
    assert r.returncode == 0, r.stderr
    rows = {x["group"]: x for x in json.loads(r.stdout)["rows"]}
    assert rows["feeding_parameter"]["table"] == pytest.approx(rig.table_groups().feeding_parameter)
    r = _run("thresholds", "--material", "viton 60", "--psig", "45", "--json")
    assert r.returncode == 0, r.stderr
    row = json.loads(r.stdout)["rows"][0]
    assert row["speed_rpm"] == pytest.approx(rig.threshold_at("viton 60", 45.0).speed_rpm, rel=1e-9)


def test_cli_bad_input_exit_2():
    r = _run("thresholds", "--material", "rubber")
    assert r.returncode == 2 and "material" in r.stderr and "Traceback" not in r.stderr
    r = _run("turbine", "--efficiency", "1.5")
    assert r.returncode == 2 and "--efficiency" in r.stderr
    r = _run("thresholds", "--psig", "-5")
    assert r.returncode == 2 and "--psig" in r.stderr
