"""The command line front door."""
import json
from tests.helpers import cli


run = cli


def test_help_lists_subcommands():
    r = run("--help")
    assert r.returncode == 0
    for name in ("ledger", "groups"):
        assert name in r.stdout


def test_groups_json_design_bearing():
    r = run("groups", "--json", "--speed", "30000", "--supply", "58.8")
    assert r.returncode == 0, r.stderr
    d = json.loads(r.stdout)
    assert abs(d["Q"] - 524.9) / 524.9 < 5e-3
    assert abs(d["ps"] - 5.0) < 1e-12
    assert d["lambda"] > 0


def test_bad_input_exit_2_no_traceback():
    r = run("groups", "--clearance", "-0.001")
    assert r.returncode == 2
    assert "clearance" in r.stderr and "Traceback" not in r.stderr


def test_unknown_subcommand_exit_2():
    r = run("frobnicate")
    assert r.returncode == 2


def test_groups_imports_only_what_it_needs():
    """A command that computes no film starts as fast as numpy: it imports neither numba nor scipy (nor ROSS)."""
    import subprocess
    import sys

    from tests.helpers import ROOT

    code = ("import runpy, sys\n"
            "sys.argv = ['gbcore', 'groups', '--json']\n"
            "try:\n"
            "    runpy.run_module('gbcore', run_name='__main__')\n"
            "except SystemExit as e:\n"
            "    assert not e.code, e.code\n"
            "print(sorted(m for m in ('numba', 'scipy', 'ross', 'matplotlib') if m in sys.modules))\n")
    r = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, cwd=ROOT, timeout=60)
    assert r.returncode == 0, r.stderr
    assert r.stdout.strip().splitlines()[-1] == "[]"


def test_a_reader_that_stops_early_is_not_an_error():
    """``python -m gbcore ... | head``: a closed pipe ends the command quietly, exit status 0, no traceback."""
    import subprocess
    import sys

    from tests.helpers import ROOT

    code = ("import os, sys\n"
            "r, w = os.pipe(); os.close(r)\n"          # a reader that has already gone
            "sys.stdout = os.fdopen(w, 'w')\n"
            "from gbcore.cli import main\n"
            "sys.stderr.write(f'exit {main([\"groups\", \"--json\"])}')\n")
    r = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, cwd=ROOT, timeout=60)
    assert r.returncode == 0 and r.stderr == "exit 0", r.stderr


def test_a_result_that_is_not_finite_is_an_error_in_text_as_in_json(monkeypatch, capsys):
    """A NaN or an infinity anywhere in a result is one error line, exit 2, whichever the output: the text
    formatter would print "nan" as a number, so the guard must not rest on the JSON encoder alone."""
    from gbcore import cli as front
    from gbcore.cli import groups

    for result, where in (({"Q": float("nan")}, "Q"), ({"a": [1.0, {"b": float("inf")}]}, "a[1].b")):
        monkeypatch.setattr(groups, "run", lambda args, r=result: r)
        monkeypatch.setattr(groups, "fmt", lambda out: repr(out))
        for extra in ([], ["--json"]):
            assert front.main(["groups", *extra]) == 2
            out = capsys.readouterr()
            assert out.out == "" and len(out.err.strip().splitlines()) == 1, out
            assert f"the result {where} is not a finite number" in out.err, out.err


def test_without_a_top_speed_the_search_reaches_twice_the_operating_speed(tmp_path):
    """The rig's onset is at 35,399 rpm: at 20,000 rpm with no max_speed it lies in the window (up to twice the
    speed), and the margin to it is reported; at 15,000 rpm it lies beyond (30,000 rpm) and is not claimed."""
    from tests.cli.test_fuzz import design_file
    from tests.helpers import cli_json

    path = design_file(tmp_path / "rig.toml", {"operation.max_speed": "REMOVE", "operation.speed": "20000.0"})
    d = cli_json("design", path)
    assert d["search_rpm"][1] == 40000.0
    assert [round(t["speed_rpm"]) for t in d["thresholds"] if t["kind"] == "onset"] == [35399]
    assert round(d["operating"]["nearest_threshold_rpm"]) == 35399
    d = cli_json("design", path, "--speed", "18000")
    assert [round(t["speed_rpm"]) for t in d["thresholds"] if t["kind"] == "onset"] == [35399]
    d = cli_json("design", path, "--speed", "15000")
    assert d["thresholds"] == [] and d["operating"]["stable_to_rpm"] == 30000.0
