"""``python -m gbcore sweep``: the rows of gbcore.sweep, as JSON and text; bad input one line, exit 2."""
import json

import pytest

import gbcore
from gbcore.cli import main

RIG = "examples/rig.toml"


def run(capsys, *args):
    try:
        code = main([str(a) for a in args])
    except SystemExit as exc:                      # argparse's usage errors
        code = exc.code
    out = capsys.readouterr()
    return code, out.out, out.err


def test_the_json_rows_are_those_of_gbcore_sweep(capsys):
    code, out, err = run(capsys, "sweep", RIG, "support_damping", "2000", "8000", "--speed", "30000", "--json")
    assert code == 0, err
    got = json.loads(out)
    s = gbcore.sweep(gbcore.Bearing.from_toml(RIG), speed_rpm=30000.0, support_damping=[2000, 8000])
    assert got["rows"] == s.rows() and got["quantity"] == "support_damping" and got["speed_rpm"] == 30000.0
    assert [r["stable"] for r in got["rows"]] == [False, True]


def test_the_text_has_one_row_per_value_and_names_take_names(capsys):
    code, out, err = run(capsys, "sweep", RIG, "film_model", "reference", "printout", "--speed", "30000")
    assert code == 0, err
    lines = out.splitlines()
    assert "film_model varied at 30,000 rpm" in lines[0]
    assert lines[2].split()[0] == "reference" and lines[3].split()[0] == "printout"


@pytest.mark.parametrize("args,option", [
    (("colour", "1"), "QUANTITY"), (("clearance", "-1"), "clearance"),
    (("support_damping", *["1"] * 51), "VALUE"), (("support_damping", "1", "--speed", "-5"), "--speed"),
])
def test_bad_input_is_one_line_naming_it(capsys, args, option):
    code, out, err = run(capsys, "sweep", RIG, *args)
    lines = [ln for ln in err.splitlines() if ln.strip()]
    assert code == 2 and len(lines) == 1 and option in lines[0] and "Traceback" not in err, err
