"""``python -m gbcore tolerance``: the JSON, and every class of bad input as one line naming the key, exit 2."""
import json

import pytest

from gbcore.cli import main
from tests.helpers import EXAMPLES

RIG = (EXAMPLES / "rig.toml").read_text()


def _file(tmp_path, table: str):
    p = tmp_path / "bad.toml"
    p.write_text(RIG + "\n[tolerances]\n" + table + "\n")
    return str(p)


def test_json_is_strict_and_complete(capsys):
    assert main(["tolerance", str(EXAMPLES / "rig-tolerances.toml"), "--samples", "4", "--seed", "2",
                 "--scheduler", "synchronous", "--json"]) == 0
    d = json.loads(capsys.readouterr().out)
    assert d["designs"] == 28 and d["failed"] == 0 and set(d["sobol"]) == set(d["tolerances"])
    assert set(d["onset_quantiles"]) == {"p05", "p50", "p95"} and len(d["unstable_ci"]) == 2


@pytest.mark.parametrize("table,key", [
    ('clearance = { distribution = "normal", relative_sd = -0.02, truncate_sd = 3 }', "tolerances.clearance"),
    ('clearance = { distribution = "uniform", relative_half_width = 5.0 }', "tolerances.clearance"),
    ('roundness = { distribution = "uniform", relative_half_width = 0.1 }', "tolerances.roundness"),
    ('clearance = { distribution = "normal", relative_sd = 0.02, truncate = 3 }', "tolerances.clearance.truncate"),
    ('clearance = { distribution = "gamma", relative_sd = 0.02 }', "tolerances.clearance.distribution"),
    ('clearance = { distribution = "normal", relative_sd = 0.02 }', "tolerances.clearance"),
    ('clearance = { distribution = "normal", relative_sd = 0.4, truncate_sd = 3 }', "tolerances.clearance"),
    ('discharge_coefficient = { distribution = "uniform", relative_half_width = 0.8 }',
     "tolerances.discharge_coefficient"),
], ids=["negative-width", "absurd-width", "unknown-quantity", "unknown-field", "unknown-distribution",
        "untruncated-normal", "reaches-zero", "cd-above-one"])
def test_bad_input_is_one_line_naming_the_key(tmp_path, capsys, table, key):
    assert main(["tolerance", _file(tmp_path, table), "--samples", "4", "--scheduler", "synchronous"]) == 2
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and key in err and "Traceback" not in err, err


@pytest.mark.parametrize("args,option", [(["--samples", "12"], "--samples"), (["--seed", "-1"], "--seed"),
                                         (["--workers", "0"], "--workers"),
                                         (["--scheduler", "nowhere"], "--scheduler")])
def test_bad_options_are_one_line_naming_the_option(capsys, args, option):
    assert main(["tolerance", str(EXAMPLES / "rig-tolerances.toml"), *args]) == 2
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and option in err, err


def test_a_foreign_chunk_in_out_is_one_warning_line(tmp_path, capsys):
    args = ["tolerance", str(EXAMPLES / "rig-tolerances.toml"), "--samples", "2", "--scheduler", "synchronous",
            "--chunk-groups", "1", "--json"]
    assert main(args + ["--seed", "1", "--out", str(tmp_path / "a")]) == 0
    assert main(args + ["--seed", "2", "--out", str(tmp_path / "b")]) == 0
    (tmp_path / "b" / "chunk-000000.parquet").rename(tmp_path / "a" / "chunk-000000.parquet")
    capsys.readouterr()
    assert main(args + ["--seed", "1", "--out", str(tmp_path / "a")]) == 0
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and "warning" in err and "chunk-000000.parquet" in err, err
