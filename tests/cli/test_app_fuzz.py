"""Bad input on every subcommand: exit status 2, one error line naming the option, no traceback, no hang.

Every case runs ``gbcore.cli.main`` in this process (fast); ``tests/cli/test_app_process.py`` runs each
subcommand once as a real ``python -m gbcore``, to see the real exit status and standard error.  Every value of
a pool of bad ones goes into every numeric option of five subcommands (306 cases); hypothesis draws valid film inputs.  Whenever a command succeeds its
JSON must be strict (no NaN or Infinity).
"""
from __future__ import annotations

import contextlib
import io
import json

import pytest
from hypothesis import HealthCheck, example, given, settings
from hypothesis import strategies as st

from gbcore.cli import main
from tests.helpers import EXAMPLES


@pytest.fixture(scope="module", autouse=True)
def _kernels_compiled():
    """gbcore's numba kernels compiled before any command is timed.

    On a machine that has not compiled them yet (a clean clone) their first call takes ~7 s; the bound of
    10 s below is there to catch a command that hangs, not to time a one-off compilation.
    """
    for args in (["film", "--eps", "0.1"], ["film", "--load", "0.2"], ["threshold"]):
        with contextlib.redirect_stdout(io.StringIO()):
            assert main(args) == 0, args


def run(capsys, *args):
    """(exit status, stdout, stderr) of ``gbcore.cli.main(args)``."""
    try:
        code = main([str(a) for a in args])
    except SystemExit as exc:                       # argparse's usage errors
        code = exc.code
    out = capsys.readouterr()
    return code, out.out, out.err


def assert_refused(capsys, args, option):
    """Assert one clear error line naming ``option`` and exit status 2; the line."""
    code, out, err = run(capsys, *args)
    lines = [ln for ln in err.splitlines() if ln.strip()]
    assert code == 2, (args, code, out, err)
    assert len(lines) == 1, (args, err)
    assert "Traceback" not in err and "error" in lines[0], (args, err)
    assert option in lines[0], (args, option, err)
    return lines[0]


# (arguments, the option the error line must name)
CASES = [
    # the cases found by fuzzing (one per line of the list they came in)
    (("map", "--out", "/nonexistent/dir/x.csv"), "--out"),
    (("map", "--out", "/tmp"), "--out"),
    (("groups", "--json", "--clearance", "1e-300", "--speed", "30000"), "--clearance"),
    (("groups", "--clearance", "10"), "--clearance"),
    (("groups", "--json", "--speed", "1e308"), "--speed"),
    (("map", "--kp-range", "1e-300", "1e300"), "--kp-range"),
    (("threshold", "--Q", "1e300"), "--Q"),
    (("film", "--increments", "100000000", "--eps", "0.1"), "--increments"),
    (("ausman", "zones", "--mode", "translatory", "--load-param", "0.2", "--mass-param", "0.454", "--stiffness", "1",
      "--damping", "0.5", "--h-range", "0.5", "8", "--points", "10000000"), "--points"),
    (("reynolds", "--lam", "1", "--eps", "0.3", "--n-theta", "100000", "--n-zeta", "10000"), "--n-theta"),
    (("ausman", "zones", "--mode", "translatory", "--load-param", "0.2", "--mass-param", "0.454", "--rigid",
      "--stiffness", "1", "--h-range", "0.5", "8"), "--rigid"),
    (("rig", "table", "--efficiency", "5"), "--efficiency"),
    (("ausman", "steady", "--load-param", "1e6", "--H", "1e-6"), "F0"),
    (("film", "--ps", "1e300", "--eps", "0.1"), "--ps"),
    # film
    (("film", "--ps", "0.5", "--eps", "0.1"), "--ps"),
    (("film", "--ps", "nan", "--eps", "0.1"), "--ps"),
    (("film", "--ps", "abc", "--eps", "0.1"), "--ps"),
    (("film", "--ld", "0", "--eps", "0.1"), "--ld"),
    (("film", "--ld", "-1", "--eps", "0.1"), "--ld"),
    (("film", "--ld", "1e300", "--eps", "0.1"), "--ld"),
    (("film", "--feed-param", "-1", "--eps", "0.1"), "--feed-param"),
    (("film", "--feed-param", "inf", "--eps", "0.1"), "--feed-param"),
    (("film", "--feed", "capillary", "--eps", "0.1"), "--feed"),
    (("film", "--line-feed", "0", "--eps", "0.1"), "--line-feed"),
    (("film", "--cd", "1.5", "--eps", "0.1"), "--cd"),
    (("film", "--cd", "-0.5", "--eps", "0.1"), "--cd"),
    (("film", "--increments", "0", "--eps", "0.1"), "--increments"),
    (("film", "--increments", "2.5", "--eps", "0.1"), "--increments"),
    (("film", "--film-model", "tuned", "--eps", "0.1"), "--film-model"),
    (("film", "--lambda", "-1", "--eps", "0.1"), "--lambda"),
    (("film", "--lambda", "1e300", "--eps", "0.1"), "--lambda"),
    (("film", "--gamma", "-0.1", "--eps", "0.1"), "--gamma"),
    (("film", "--gamma", "inf", "--eps", "0.1"), "--gamma"),
    (("film", "--eps", "1.0"), "--eps"),
    (("film", "--eps", "-0.2"), "--eps"),
    (("film", "--load", "-1"), "--load"),
    (("film", "--load", "1e300"), "W̄"),
    (("film", "--eps", "0.1", "--load", "0.2"), "--load"),
    (("film",), "--eps"),
    # threshold
    (("threshold", "--kp", "-1"), "--kp"),
    (("threshold", "--kp", "1e300"), "--kp"),
    (("threshold", "--cp", "-1"), "--cp"),
    (("threshold", "--cp", "nan"), "--cp"),
    (("threshold", "--Q", "0"), "--Q"),
    (("threshold", "--mass-ratio", "-0.1"), "--mass-ratio"),
    (("threshold", "--load", "0"), "--load"),
    (("threshold", "--lambda-range", "5", "1"), "--lambda-range"),
    (("threshold", "--lambda-range", "0", "8"), "--lambda-range"),
    (("threshold", "--lambda-range", "0.2", "1e300"), "--lambda-range"),
    (("threshold", "--gamma-range", "0.5", "0.1"), "--gamma-range"),
    (("threshold", "--gamma-range", "0.02", "1e300"), "--gamma-range"),
    (("threshold", "--gamma-range", "1e-300", "1.5"), "--gamma-range"),       # 28,000 γ lines: 97 s
    (("threshold", "--lambda-range", "1e-300", "8"), "--lambda-range"),
    (("map", "--gamma-range", "1e-14", "1.5"), "--gamma-range"),
    (("threshold", "--ps", "0.9"), "--ps"),
    (("threshold", "--film", "exact"), "--film"),
    (("threshold", "--film", "full", "--film-model", "printout"), "--film-model"),
    # map
    (("map", "--cp", "-1"), "--cp"),
    (("map", "--kp-range", "10", "1"), "--kp-range"),
    (("map", "--lambda-range", "1", "1"), "--lambda-range"),
    (("map", "--load", "-0.2"), "--load"),
    # reynolds
    (("reynolds", "--lam", "1", "--eps", "1.0"), "--eps"),
    (("reynolds", "--lam", "-1", "--eps", "0.3"), "--lam"),
    (("reynolds", "--lam", "1e300", "--eps", "0.3"), "--lam"),
    (("reynolds", "--lam", "1", "--eps", "0.3", "--ps", "0.5"), "--ps"),
    (("reynolds", "--lam", "1", "--eps", "0.3", "--cd", "2"), "--cd"),
    (("reynolds", "--lam", "1", "--eps", "0.3", "--n-theta", "12"), "--n-theta"),
    (("reynolds", "--lam", "1", "--eps", "0.0", "--linearized"), "--linearized"),
    (("reynolds", "--eps", "0.3"), "--lam"),
    (("reynolds", "--lam", "1", "--eps", "0.3", "--tol", "0"), "--tol"),
    (("reynolds", "--lam", "1", "--eps", "0.3", "--tol", "nan"), "--tol"),
    (("reynolds", "--lam", "1", "--eps", "0.3", "--tol", "0.5"), "--tol"),
    # oring
    (("oring", "show", "--material", "rubber"), "--material"),
    (("oring", "show", "--weight", "3"), "--weight"),
    (("oring", "reduce"), "--csv"),
    (("oring", "reduce", "--csv", "/nonexistent.csv"), "--csv"),
    (("oring", "reduce", "--csv", EXAMPLES / "oring_resonance_nitrile60.csv", "--weight", "-1"), "--weight"),
    (("oring", "reduce", "--csv", EXAMPLES / "oring_resonance_nitrile60.csv", "--material", "nitrile 60"),
     "--material"),
    # ausman
    (("ausman", "steady", "--load-param", "-1", "--H", "1"), "--load-param"),
    (("ausman", "steady", "--load-param", "0.2", "--H", "0"), "--H"),
    (("ausman", "zones", "--mode", "translatory", "--load-param", "0.2", "--stiffness", "1", "--damping", "0.5",
      "--h-range", "0.5", "8"), "--mass-param"),
    (("ausman", "zones", "--mode", "translatory", "--load-param", "0.2", "--mass-param", "0.454",
      "--h-range", "0.5", "8"), "--stiffness"),
    (("ausman", "zones", "--mode", "translatory", "--load-param", "0.2", "--mass-param", "1e300", "--stiffness", "1",
      "--damping", "0.5", "--h-range", "0.5", "8"), "--mass-param"),
    (("ausman", "zones", "--mode", "conical", "--load-param", "0.2", "--mass-param", "0.454", "--rigid",
      "--h-range", "0.5", "8"), "--mass-param"),
    (("ausman", "zones", "--mode", "translatory", "--load-param", "0.2", "--mass-param", "0.454", "--rigid",
      "--h-range", "8", "0.5"), "--h-range"),
    (("ausman", "zones", "--mode", "translatory", "--load-param", "0.2", "--mass-param", "0.454", "--rigid",
      "--gyro", "0.5", "--h-range", "0.5", "8"), "--gyro"),
    # rig
    (("rig", "groups", "--temperature", "-300"), "--temperature"),
    (("rig", "groups", "--viscosity", "0"), "--viscosity"),
    (("rig", "groups", "--psig", "45"), "--psig"),
    (("rig", "thresholds", "--material", "rubber"), "--material"),
    (("rig", "thresholds", "--psig", "-5"), "--psig"),
    (("rig", "thresholds", "--psig", "1e300"), "--psig"),
    (("rig", "thresholds", "--film-model", "tuned"), "--film-model"),
    (("rig", "turbine", "--efficiency", "0"), "--efficiency"),
    (("rig", "turbine", "--material", "viton 60"), "--material"),
    (("rig", "launch"), "action"),
    (("rig", "groups", "--temperature", "1e308"), "--temperature"),           # printed an errno tuple
    (("rig", "groups", "--viscosity", "1e-300"), "--viscosity"),
    (("groups", "--length", "1e-308"), "--length"),                            # "float division by zero"
    (("groups", "--diameter", "1e308"), "--diameter"),
    (("groups", "--viscosity", "1e-300"), "--viscosity"),
    (("groups", "--viscosity", "1e300"), "--viscosity"),
    (("groups", "--ambient", "1e-300"), "--ambient"),
    (("groups", "--rotor-weight", "1e300"), "--rotor-weight"),
    (("groups", "--supply", "1e300", "--json"), "--supply"),
    (("groups", "--support-damping", "1e300", "--json"), "--support-damping"),
    # design
    (("design", "/nonexistent.toml"), "design file"),
    (("design", EXAMPLES / "rig.toml", "--speed", "-3"), "--speed"),
    (("design", EXAMPLES / "rig.toml", "--speed", "nan"), "--speed"),
    (("design", EXAMPLES / "rig.toml", "--speed", "1e9"), "--speed"),
    # orbit
    (("orbit", "--lambda", "1.0", "--amplitude", "1.0"), "--amplitude"),
    (("orbit", "--lambda", "1.0", "--periods", "0"), "--periods"),
    (("orbit", "--lambda", "1.0", "--n-theta", "100000"), "--n-theta"),
    (("orbit", "--lambda", "-1"), "--lambda"),
    # the front
    (("frobnicate",), "SUBCOMMAND"),
]


def test_there_are_enough_cases():
    assert len(CASES) >= 80


@pytest.mark.parametrize("args,option", CASES, ids=[" ".join(map(str, a))[:60] for a, _ in CASES])
def test_bad_input_is_one_clear_line(capsys, args, option):
    assert_refused(capsys, args, option)


@pytest.mark.parametrize("sub", ["threshold", "map"])
def test_a_speed_window_beyond_the_film_states_the_bound_and_the_window(capsys, sub):
    # (it was refused by the film, which named one point of the search's own grid, as numpy's repr)
    line = assert_refused(capsys, (sub, "--lambda-range", "0.2", "2e4"), "--lambda-range")
    assert "HI <= 10000" in line and "[0.2, 20000.0]" in line and "np.float64" not in line, line


def test_bad_csv_files_follow_one_rule(capsys, tmp_path):
    header_only = tmp_path / "header.csv"
    header_only.write_text("frequency,amplitude\n")
    empty = tmp_path / "empty.csv"
    empty.write_text("")
    latin = tmp_path / "latin.csv"
    latin.write_bytes("fréquence,amplitude\n80,0.01\n".encode("latin-1"))
    for f in (header_only, empty, latin):
        assert_refused(capsys, ("oring", "reduce", "--csv", f), "--csv")
    # a row in another format is named by its line in the file, not taken for a header (a one-line file was
    # reported as "a header only", a longer one as wrong from its second line on)
    semicolons = tmp_path / "semicolons.csv"
    semicolons.write_text("70;0.0011\n75;0.0014\n")
    assert "line 1 of" in assert_refused(capsys, ("oring", "reduce", "--csv", semicolons), "--csv")
    gap = tmp_path / "gap.csv"
    gap.write_text("# a curve\nfrequency,amplitude\n\n70,0.0011\n75,n/a\n")
    assert "line 5 of" in assert_refused(capsys, ("oring", "reduce", "--csv", gap), "--csv")


# --------------------------------------------------------------------------- generated cases

#: each subcommand with valid base arguments and the numeric options that may be given bad values
TARGETS = {
    "film": (["--eps", "0.2"], ["--ps", "--ld", "--feed-param", "--line-feed", "--cd", "--lambda", "--gamma"]),
    "threshold": ([], ["--ps", "--ld", "--kp", "--cp", "--Q", "--mass-ratio", "--load"]),
    "groups": ([], ["--length", "--diameter", "--clearance", "--rotor-weight", "--bearing-weight", "--viscosity",
                    "--ambient", "--speed", "--supply", "--support-stiffness", "--support-damping"]),
    "reynolds": (["--lam", "1", "--eps", "0.3", "--n-theta", "24", "--n-zeta", "6"],
                 ["--ld", "--ps", "--lambda-s", "--line-feed-factor", "--cd", "--lam", "--eps"]),
    "ausman": (["steady", "--load-param", "0.2", "--H", "1"], ["--load-param", "--H"]),
}
BAD = ["-1", "-1e300", "nan", "inf", "-inf", "1e300", "abc", "", "0x1p99999"]
#: every (subcommand, option, bad value): 306 cases, about 3 s in all, so all of them run (a sample of 40 drawn
#: at random met a different unchecked case on different runs)
BAD_VALUE_CASES = [(sub, option, value) for sub, (_, options) in sorted(TARGETS.items())
                   for option in options for value in BAD]


@pytest.mark.parametrize("sub, option, value", BAD_VALUE_CASES)
def test_every_bad_value_is_refused_or_answered_strictly(capsys, sub, option, value):
    base, _ = TARGETS[sub]
    args = [sub, *base, option, value, "--json"]
    code, out, err = run(capsys, *args)
    assert "Traceback" not in err
    if code == 0:                                    # a bad-looking value that is in fact valid (e.g. --speed inf?)
        json.loads(out, parse_constant=lambda c: pytest.fail(f"{args}: non-strict JSON constant {c}"))
    else:
        lines = [ln for ln in err.splitlines() if ln.strip()]
        assert code == 2 and len(lines) == 1, (args, code, err)
        assert option in lines[0] or "argument" in lines[0], (args, err)


@settings(max_examples=15, deadline=None, suppress_health_check=[HealthCheck.function_scoped_fixture])
@given(st.floats(1.0, 12.0), st.floats(0.3, 3.0), st.floats(0.05, 0.5), st.floats(0.0, 0.8))
@example(1.0000000000000002, 1.0, 0.5, 0.0)     # one ulp above ambient (the restrictor stiffness was infinite)
def test_valid_film_commands_print_strict_json(capsys, ps, ld, lam, eps):
    code, out, err = run(capsys, "film", "--ps", ps, "--ld", ld, "--lambda", lam, "--eps", eps, "--json")
    assert code == 0, err
    d = json.loads(out, parse_constant=lambda c: pytest.fail(f"non-strict JSON constant {c}"))
    assert d["valid"] == (eps <= 0.3)


# --------------------------------------------------------------------------- design files

def design_file(path, edits: dict) -> str:
    """``examples/rig.toml`` with ``edits`` ({"table.key": TOML value text}) applied, written to ``path``."""
    lines, table, done = [], None, set()
    for line in (EXAMPLES / "rig.toml").read_text().splitlines():
        if line.startswith("["):
            lines += [f"{k.split('.')[1]} = {v}" for k, v in edits.items() if k.split(".")[0] == table
                      and k not in done]
            done |= {k for k in edits if k.split(".")[0] == table}
            table = line.strip("[] ")
        key = line.split("=")[0].strip()
        if f"{table}.{key}" in edits and "=" in line:
            line = f"{key} = {edits[f'{table}.{key}']}"
            done.add(f"{table}.{key}")
            if edits[f"{table}.{key}"] == "REMOVE":        # the key left out of the file
                continue
        lines.append(line)
    lines += [f"{k.split('.')[1]} = {v}" for k, v in edits.items() if k.split(".")[0] == table and k not in done]
    done |= {k for k in edits if k.split(".")[0] == table}
    for k in sorted(set(edits) - done):
        lines += [f"[{k.split('.')[0]}]", f"{k.split('.')[1]} = {edits[k]}"]
    path.write_text("\n".join(lines) + "\n")
    return str(path)


def test_design_file_edits_land_in_their_table(tmp_path):
    import tomllib

    doc = tomllib.loads(open(design_file(tmp_path / "d.toml", {"rotor.load": "7.0", "operation.speed": "1.0",
                                                               "model.increments": "12"})).read())
    assert doc["rotor"]["load"] == 7.0 and doc["operation"]["speed"] == 1.0 and doc["model"]["increments"] == 12
    assert doc["rotor"]["mass_per_bearing"] == 2.85 and doc["operation"]["max_speed"] == 100000.0


#: (edits of examples/rig.toml, what the one error line must name): file keys, never an internal group
FILE_CASES = [
    ({"operation.max_speed": "1e9"}, "operation.max_speed"),              # blamed lambda_range
    ({"bearing.diameter": "10", "bearing.length": "10", "bearing.clearance": "0.0002",
      "operation.max_speed": "5e6"}, "operation.max_speed"),             # beyond Λ = 10⁴ for this bearing
    ({"bearing.diameter": "10", "bearing.length": "10", "bearing.clearance": "0.0002", "operation.speed": "3e6",
      "operation.max_speed": "REMOVE"}, "operation.speed"),
    ({"rotor.mass_per_bearing": "1e300"}, "rotor.mass_per_bearing"),      # named the group rotor_mass Q
    ({"rotor.mass_per_bearing": "1e6", "bearing.clearance": "0.01"}, "rotor.mass_per_bearing"),
    ({"bearing.feed_hole_diameter": "1e300"}, "bearing.feed_hole_diameter"),  # named feeding_parameter Λ_s
    ({"bearing.feed_holes": "1000000000000000"}, "bearing.feed_holes"),
    ({"bearing.diameter": "1e300"}, "bearing.diameter"),
    ({"bearing.diameter": "1e-300", "bearing.clearance": "1e-301"}, "bearing.diameter"),  # division by zero
    ({"bearing.length": "1e300"}, "bearing.length"),
    ({"bearing.length": "100", "bearing.diameter": "0.001", "bearing.clearance": "0.0001"}, "bearing.length"),
    ({"bearing.clearance": "1e-300"}, "bearing.clearance"),
    ({"bearing.clearance": "0.0000004"}, "bearing.clearance"),
    ({"bearing.line_feed_factor": "1e300"}, "bearing.line_feed_factor"),
    ({"gas.viscosity": "1e-300"}, "gas.viscosity"),                       # float division by zero
    ({"gas.viscosity": "1e300"}, "gas.viscosity"),                        # an errno tuple
    ({"gas.temperature": "1e308"}, "gas.temperature"),                    # named feeding_parameter Λs
    ({"gas.ambient_pressure": "1e300"}, "gas.ambient_pressure"),          # named rotor_mass Q
    ({"supply.pressure": "1e300"}, "supply.pressure"),                    # named supply_pressure P̄_s
    ({"rotor.bearing_mass": "1e300"}, "rotor.bearing_mass"),              # named mass_ratio m̄
    ({"rotor.load": "1e300"}, "rotor.load"),
    ({"support.o_rings": "1000000000000"}, "support.o_rings"),            # named support_stiffness K̄p
    ({"rotor.load": "1e6"}, "rotor.load"),                  # was "ε0 = 1.000: STABLE"
    ({"rotor.load": "150", "operation.max_speed": "1e6"}, "rotor.load"),
    ({"model.increments": "1000000000"}, "model.increments"),
    ({"model.increments": "0"}, "model.increments"),
]


@pytest.mark.parametrize("edits,name", FILE_CASES, ids=[",".join(f"{k}={v}" for k, v in e.items())[:60]
                                                       for e, _ in FILE_CASES])
def test_a_bad_design_file_names_its_key(capsys, tmp_path, edits, name):
    line = assert_refused(capsys, ("design", design_file(tmp_path / "bad.toml", edits)), name)
    assert "[" in line or "must" in line or "valid" in line, line          # and says what is valid


#: every numeric key of a design file, and values from the absurd to the plausible
_FILE_KEYS = ["bearing.diameter", "bearing.length", "bearing.clearance", "bearing.feed_holes",
              "bearing.feed_hole_diameter", "bearing.discharge_coefficient", "bearing.line_feed_factor",
              "gas.viscosity", "gas.temperature", "gas.ambient_pressure", "supply.pressure",
              "rotor.mass_per_bearing", "rotor.bearing_mass", "rotor.load", "support.o_rings",
              "operation.speed", "operation.max_speed", "model.increments"]
_FILE_VALUES = ["1e308", "1e300", "1e30", "1e9", "1e6", "1000", "3", "1", "0.01", "1e-6", "1e-30", "1e-300", "0",
                "-1", "nan", "inf", "1000000000000", "7"]


@settings(max_examples=60, deadline=None, suppress_health_check=[HealthCheck.function_scoped_fixture])
@given(st.lists(st.tuples(st.sampled_from(_FILE_KEYS), st.sampled_from(_FILE_VALUES)), min_size=1, max_size=2,
                unique_by=lambda kv: kv[0]))
@example([("bearing.diameter", "1000")])     # a bearing so large that its film is unresolved below max_speed
@example([("rotor.bearing_mass", "1e-300")])  # a sleeve so light that its mode's frequency overflowed a product
def test_any_design_file_is_answered_strictly_or_refused_naming_a_key_it_changed(capsys, tmp_path_factory, edits):
    edits = dict(edits)
    path = design_file(tmp_path_factory.mktemp("fuzz") / "d.toml", edits)
    code, out, err = run(capsys, "design", path, "--json")
    assert "Traceback" not in err, (edits, err)
    if code == 0:
        json.loads(out, parse_constant=lambda c: pytest.fail(f"{edits}: non-strict JSON constant {c}"))
        return
    lines = [ln for ln in err.splitlines() if ln.strip()]
    assert code == 2 and len(lines) == 1, (edits, code, err)
    named = [k for k in edits if k in lines[0]]
    # the line names a key the file changed (or, for a load the film cannot carry, the load it gave)
    assert named or "rotor.load" in lines[0] or "invalid TOML" in lines[0], (edits, lines[0])


def test_the_old_film_model_option_still_works_and_says_it_is_old(capsys):
    code, out, err = run(capsys, "film", "--variant", "printout", "--eps", "0.1", "--json")
    assert code == 0, err
    assert "--variant is deprecated" in err and "--film-model" in err
    new_code, new_out, _ = run(capsys, "film", "--film-model", "printout", "--eps", "0.1", "--json")
    assert new_code == 0 and new_out == out and '"film_model": "printout"' in out
