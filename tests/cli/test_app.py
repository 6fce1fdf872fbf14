"""The command line's entry point: help, an unknown subcommand, a closed pipe, a result that is not finite."""
from tests.cli.test_groups import run


def test_help_lists_subcommands():
    r = run("--help")
    assert r.returncode == 0
    for name in ("ledger", "groups"):
        assert name in r.stdout


def test_unknown_subcommand_exit_2():
    r = run("frobnicate")
    assert r.returncode == 2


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
