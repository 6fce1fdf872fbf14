"""``python -m gbcore ausman``: its JSON equals the library's, and bad input is one line, exit 2."""
from __future__ import annotations

import json
import pytest

from gbcore.theory import ausman as a
from tests.helpers import cli


# --------------------------------------------------------------------------- CLI

def _cli(*args):
    return cli("ausman", *args)


def test_cli_steady_json():
    p = _cli("steady", "--load-param", "0.2", "--H", "1.0", "--json")
    assert p.returncode == 0, p.stderr
    o = json.loads(p.stdout)
    s = a.journal_position(0.2, 1.0)
    assert o["eps0"] == pytest.approx(s.eccentricity) and o["attitude_deg"] == pytest.approx(s.attitude_deg)


def test_cli_zones_json_translatory():
    p = _cli("zones", "--mode", "translatory", "--load-param", "0.2", "--mass-param", "0.454",
             "--mass-ratio", "0.1", "--stiffness", "0.3", "--damping", "0.03",
             "--h-range", "0.3", "12", "--json")
    assert p.returncode == 0, p.stderr
    z = json.loads(p.stdout)["zones"]
    ref = a.whirl_zones(a.WhirlSystem("translatory", 0.2, 0.454, 0.1, stiffness=0.3, damping=0.03),
                        (0.3, 12.0))
    assert len(z) == len(ref) >= 1
    assert z[0]["onset"] == pytest.approx(ref[0].onset, rel=1e-9)
    assert set(z[0]) >= {"onset", "cessation", "whirl_onset", "whirl_cessation"}


@pytest.mark.parametrize("args", [
    ["steady", "--load-param", "0", "--H", "1"],
    ["zones", "--mode", "translatory", "--load-param", "0.2", "--mass-param", "0.454",
     "--stiffness", "-1", "--damping", "0.1", "--h-range", "0.3", "5"],
    ["zones", "--mode", "conical", "--load-param", "0.2", "--rigid", "--h-range", "5", "5"],
])
def test_cli_bad_input_exit_2(args):
    p = _cli(*args)
    assert p.returncode == 2 and "error" in p.stderr and "Traceback" not in p.stderr
