"""``python -m gbcore reynolds``: its JSON equals the solver's, it takes a tolerance, bad input is one line, exit 2."""
import json
import math
import pytest
from gbcore.theory import reynolds as R
from gbcore.verify import linearization as lin
from tests.helpers import cli


def _cli(*args):
    return cli("reynolds", *args)


def test_cli_json_matches_solver():
    r = _cli("--ps", "5", "--lam", "1", "--eps", "0.3", "--linearized", "--json")
    assert r.returncode == 0, r.stderr
    d = json.loads(r.stdout)
    s = R.solve_reynolds(R.ReynoldsBearing(1.0, 5.0, 1.0), 1.0, 0.3, lin.COMPARISON_GRID)
    assert d["load"] == pytest.approx(s.load, rel=1e-12)
    assert d["attitude_deg"] == pytest.approx(math.degrees(s.attitude_angle), rel=1e-12)
    assert abs(d["load_gap_percent"]) < 5


@pytest.mark.parametrize("args,word", [(("--lam", "1", "--eps", "1.2"), "eccentricity"),
                                       (("--ps", "0.5", "--lam", "1", "--eps", "0.2"), "supply_pressure"),
                                       (("--lam", "1", "--eps", "0.2", "--n-zeta", "2"), "n-zeta")])
def test_cli_bad_input_exit_2(args, word):
    r = _cli(*args)
    assert r.returncode == 2
    assert word in r.stderr and "Traceback" not in r.stderr


def test_the_command_takes_a_tolerance():
    from tests.helpers import cli_json

    d = cli_json("reynolds", "--ld", "0.05", "--lam", "0.001", "--eps", "0.5", "--n-zeta", "24")
    assert d["tol"] == 1e-10 and d["load"] > 0
    loose = cli_json("reynolds", "--lam", "1", "--eps", "0.3", "--tol", "1e-5")
    tight = cli_json("reynolds", "--lam", "1", "--eps", "0.3", "--tol", "1e-12")
    assert tight["newton_residual"] <= 1e-12 < 1e-5 and loose["newton_residual"] <= 1e-5
    assert loose["load"] == pytest.approx(tight["load"], rel=1e-4)
