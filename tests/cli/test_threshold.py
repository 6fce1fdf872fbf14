"""``python -m gbcore threshold``: its JSON equals the library's thresholds; bad input is one line, exit 2."""
import pytest

from gbcore.theory import stability as st
from tests.helpers import cli
from tests.theory.stability.test_thresholds import Q, design_film


_cli = cli


def test_cli_threshold_json_matches_library(design_film):
    import json
    r = _cli("threshold", "--kp", "10", "--cp", "10", "--lambda-range", "0.5", "2", "--json")
    assert r.returncode == 0, r.stderr
    out = json.loads(r.stdout)
    lib = st.thresholds(design_film, st.SupportedRotor(Q, 0.1, 10.0, 10.0), (0.5, 2.0))
    assert [t["lambda"] for t in out["thresholds"]] == pytest.approx([t.compressibility for t in lib], rel=1e-9)
    assert out["thresholds"][0]["mode"] == "rotor/lower"
    r = _cli("threshold", "--kp", "inf", "--cp", "0", "--json")
    assert r.returncode == 0 and json.loads(r.stdout)["kp"] == "inf"


@pytest.mark.parametrize("args, name", [
    (("threshold", "--kp", "-1"), "--kp"),
    (("threshold", "--cp", "-2"), "--cp"),
    (("threshold", "--Q", "0"), "--Q"),
    (("threshold", "--mass-ratio", "-0.1"), "--mass-ratio"),
    (("threshold", "--lambda-range", "2", "1"), "--lambda-range"),
    (("map", "--kp-range", "5", "5"), "--kp-range"),
    (("threshold", "--ps", "0.5"), "--ps"),
])
def test_cli_bad_input_exit_2(args, name):
    r = _cli(*args)
    assert r.returncode == 2 and name in r.stderr and "Traceback" not in r.stderr
