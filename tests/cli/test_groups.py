"""``python -m gbcore groups``: the design bearing's groups, bad input, and a start that imports no solver."""
import json
from tests.helpers import cli


run = cli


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
