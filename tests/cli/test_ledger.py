"""``python -m gbcore ledger``: a bad id is one line and exit 2; one chapter as JSON and as text."""
import pytest

from tests.helpers import cli, cli_json


@pytest.mark.parametrize("bad", ["", "nope", "design"])
def test_cli_unknown_or_empty_id_is_one_line_and_exit_2(bad):
    out = cli("ledger", "--id", bad)
    assert out.returncode == 2
    lines = out.stderr.strip().splitlines()
    assert len(lines) == 1 and "--id" in lines[0] and "<chapter>.<name>" in lines[0]


def test_cli_json_one_chapter():
    rows = cli_json("ledger", "--chapter", "design")
    assert rows and {r["chapter"] for r in rows} == {"design"}


def test_cli_table_and_summary():
    out = cli("ledger", "--chapter", "design")
    assert out.returncode == 0, out.stderr
    assert "design.Q" in out.stdout and "entries" in out.stdout
    out = cli("ledger", "--chapter", "design", "--summary")
    assert out.returncode == 0, out.stderr
    assert "predictions" in out.stdout and "input: " in out.stdout and "quantitative" in out.stdout
