"""``python -m gbcore oring``: a material's properties, a resonance curve reduced, bad input as one line, exit 2."""
import json

import numpy as np
import pytest

from gbcore.thesis import oring_tests as o
from gbcore.model import supports
from tests.helpers import EXAMPLES, cli
from tests.thesis.test_oring_tests import APP
EXAMPLE = EXAMPLES / "oring_resonance_nitrile60.csv"


# --------------------------------------------------------------------------- CLI

def _cli(*args):
    return cli("oring", *args)


def test_cli_show_material_json():
    out = _cli("--material", "nitrile 60", "--json")
    assert out.returncode == 0, out.stderr
    row = json.loads(out.stdout)["orings"][0]
    assert row["stiffness_lbf_in"] == 17300.0
    assert row["kp"] == pytest.approx(3.06, rel=0.01) and row["cp"] == pytest.approx(72.4, rel=0.01)


def test_cli_reduce_csv(tmp_path):
    f = np.linspace(50, 115, 14)
    a = o.apparatus_response(f, supports.ViscousSupport(12800.0, 6.8), APP).amplitude_in
    p = tmp_path / "curve.csv"
    p.write_text("frequency,amplitude\n" + "".join(f"{x},{y}\n" for x, y in zip(f, a)))
    out = _cli("reduce", "--csv", str(p), "--json")
    assert out.returncode == 0, out.stderr
    r = json.loads(out.stdout)
    assert r["status"] == "reduced"
    assert r["damping_bandwidth_lbf_s_in"] == pytest.approx(6.8, rel=0.05)
    assert r["damping_energy_lbf_s_in"] == pytest.approx(6.8, rel=0.05)
    assert r["stiffness_lbf_in"] == pytest.approx(12800.0 * (1 - 2 * 0.134**2), rel=0.02)


def test_cli_reduce_reports_no_peak_and_short_curves(tmp_path):
    p = tmp_path / "viton.csv"
    p.write_text("".join(f"{x},{1e-3 / (1 + x / 50)}\n" for x in range(15, 300, 15)))
    out = _cli("reduce", "--csv", str(p), "--json")
    assert out.returncode == 0
    r = json.loads(out.stdout)
    assert r["status"] == "no_clear_peak" and "stiffness_lbf_in" not in r
    q = tmp_path / "short.csv"
    q.write_text("70,1\n75,2\n80,3\n85,2\n")
    assert json.loads(_cli("reduce", "--csv", str(q), "--json").stdout)["status"] == "too_few_points"
    txt = _cli("reduce", "--csv", str(q)).stdout
    assert "not reduced" in txt


def test_cli_bad_input_exits_2(tmp_path):
    out = _cli("--material", "butyl")
    assert out.returncode == 2 and "material" in out.stderr
    out = _cli("reduce", "--csv", str(tmp_path / "missing.csv"))
    assert out.returncode == 2 and "--csv" in out.stderr
    out = _cli("reduce")
    assert out.returncode == 2 and "--csv" in out.stderr
    bad = tmp_path / "bad.csv"
    bad.write_text("freq,amp\n80,abc\n")
    out = _cli("reduce", "--csv", str(bad))
    assert out.returncode == 2 and "line 2 of" in out.stderr
    out = _cli("reduce", "--csv", str(bad), "--weight", "-1")
    assert out.returncode == 2 and "loading_weight_lbf" in out.stderr


def test_example_csv_reduces():
    out = _cli("reduce", "--csv", str(EXAMPLE), "--json")
    r = json.loads(out.stdout)
    assert r["status"] == "reduced" and r["energy_to_bandwidth"] < 0.8
