"""``python -m gbcore map``: the CSV it writes holds the traced boundaries, the fold included."""
from tests.cli.test_threshold import _cli


def test_cli_map_writes_csv(tmp_path):
    import csv
    out = tmp_path / "map.csv"
    r = _cli("map", "--cp", "10", "--kp-range", "1", "30", "--lambda-range", "0.3", "5", "--out", str(out))
    assert r.returncode == 0, r.stderr
    rows = list(csv.DictReader(out.open()))
    assert len(rows) > 20 and {"kp", "lambda", "gamma", "kind", "segment"} <= set(rows[0])
    kinds = {row["kind"] for row in rows}
    assert kinds == {"onset", "cessation"}   # the fold at C̄p = 10
