"""``python -m gbcore orbit``: a whirl orbit on the full transient film from the command line."""
import json

import pytest

from tests.helpers import cli, cli_json

COARSE = ("--n-theta", "24", "--n-zeta", "6")


def _strict(text):
    def bad(name):
        raise AssertionError(f"non-strict JSON constant {name}")

    return json.loads(text, parse_constant=bad)


def test_orbit_below_threshold_decays_json():
    d = cli_json("orbit", "--lambda", "0.82", "--periods", "8", *COARSE)
    assert d["valid"] and d["outcome"] == "decays"
    assert d["growth_per_period"] < 0
    assert d["growth_per_period"] == pytest.approx(d["linear_growth_per_period"], rel=5e-3)
    assert d["whirl_ratio"] == pytest.approx(d["linear_whirl_ratio"], rel=1e-3)
    assert d["grid"] == [24, 6] and d["kp"] == 10.0 and d["cp"] == 10.0
    assert 0 < d["amplitude"] < 0.01


def test_orbit_samples_are_strict_json():
    r = cli("orbit", "--lambda", "1.14", "--periods", "5", "--samples", "--json", *COARSE)
    assert r.returncode == 0, r.stderr
    d = _strict(r.stdout)
    orb = d["orbit"]
    assert len(orb["tau"]) == len(orb["journal"]) == len(orb["sleeve"]) > 100
    assert d["growth_per_period"] > 0


def test_orbit_text_output():
    r = cli("orbit", "--lambda", "1.14", "--periods", "4", *COARSE)
    assert r.returncode == 0, r.stderr
    assert "growth per period" in r.stdout and "whirl ratio" in r.stdout and "valid" in r.stdout


@pytest.mark.parametrize("args,word", [
    (("--amplitude", "1.0"), "--amplitude"), (("--amplitude", "0"), "--amplitude"),
    (("--amplitude", "-0.1"), "--amplitude"), (("--periods", "0"), "--periods"),
    (("--periods", "-5"), "--periods"), (("--n-theta", "400"), "192"), (("--n-zeta", "100"), "48"),
    (("--n-theta", "12"), "--n-theta"), (("--lambda", "0"), "--lambda"), (("--film-model", "printout"), "film"),
])
def test_bad_input_exit_2_one_line(args, word):
    argv = ["orbit"] if "--lambda" in args else ["orbit", "--lambda", "1.0"]
    r = cli(*argv, *args)
    assert r.returncode == 2, r.stdout
    lines = [ln for ln in r.stderr.splitlines() if ln.strip()]
    assert len(lines) == 1 and word in lines[0] and "Traceback" not in r.stderr


def test_orbit_is_listed_and_its_caps_are_the_integrator_caps():
    from gbcore.cli.orbit import _CAPS
    from gbcore.theory import transient

    r = cli("--help")
    assert r.returncode == 0 and "orbit" in r.stdout
    assert _CAPS == (transient.MAX_PERIODS, transient.MAX_N_THETA, transient.MAX_N_ZETA)
