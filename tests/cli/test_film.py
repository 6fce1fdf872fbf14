"""``python -m gbcore film``: its JSON equals the library's at an ε₀ or a load, and bad input is one line, exit 2."""
import json

import numpy as np
import pytest

from gbcore.theory import film
from tests.helpers import cli
from tests.theory.test_film import DESIGN


# --------------------------------------------------------------------------- CLI

def _cli(*args):
    return cli("film", *args)


def test_cli_json_eps():
    r = _cli("--ps", "5", "--ld", "1", "--feed-param", "1", "--feed", "orifice", "--line-feed", "1.5",
             "--cd", "1", "--lambda", "1", "--eps", "0.136", "--gamma", "0.5", "--json")
    assert r.returncode == 0, r.stderr
    out = json.loads(r.stdout)
    k, c = film.dynamic_coefficients(DESIGN, 1.0, 0.136, 0.5)
    np.testing.assert_allclose(out["K"], k, rtol=1e-12)
    np.testing.assert_allclose(out["C"], c, rtol=1e-12)
    s = film.steady_state(DESIGN, 1.0, 0.136)
    assert out["load"] == pytest.approx(float(s.load)) and out["attitude_deg"] == pytest.approx(float(s.attitude_deg))


def test_cli_load_solves_for_eps():
    r = _cli("--lambda", "0.6", "--load", "0.2", "--gamma", "0.692", "--json")
    assert r.returncode == 0, r.stderr
    out = json.loads(r.stdout)
    assert out["load"] == pytest.approx(0.2, rel=1e-12)
    assert out["eps0"] == pytest.approx(float(film.eccentricity_for_load(DESIGN, 0.6, 0.2).eccentricity))
    text = _cli("--lambda", "0.6", "--load", "0.2")
    assert text.returncode == 0 and "attitude" in text.stdout and "K  =" in text.stdout


@pytest.mark.parametrize("args,needle", [
    (("--eps", "1.0"), "--eps"),
    (("--eps", "-0.1"), "--eps"),
    (("--eps", "0.1", "--ps", "0.5"), "--ps"),
    (("--eps", "0.1", "--ld", "0"), "--ld"),
    (("--eps", "0.1", "--lambda", "-1"), "--lambda"),
    (("--eps", "0.1", "--gamma", "-1"), "--gamma"),
    (("--eps", "0.1", "--feed", "porous"), "--feed"),
    (("--ps", "1", "--lambda", "0", "--load", "0.2"), "cannot carry"),
])
def test_cli_bad_input_exits_2_without_traceback(args, needle):
    r = _cli(*args)
    assert r.returncode == 2
    assert needle in r.stderr and "Traceback" not in r.stderr
