"""``python -m gbcore SUB`` in a real process, once per subcommand: what only a process shows.

Every other test of the command line calls its entry point in the test's own process (``tests.helpers.cli``),
which is fast; this file checks, once for each subcommand, that the real command refuses bad input with exit
status 2 and one line on standard error (no traceback from the interpreter, nothing on standard output), and that
a real command's JSON is strict.
"""
from __future__ import annotations

import pytest

from gbcore.cli import SUBCOMMANDS
from tests.helpers import EXAMPLES, cli_process, strict_json

#: one bad input per subcommand, and what its error line must name
BAD = {
    "ledger": (("ledger", "--id", "nope"), "--id"),
    "groups": (("groups", "--clearance", "-0.001"), "--clearance"),
    "film": (("film", "--ps", "abc", "--eps", "0.1"), "--ps"),
    "threshold": (("threshold", "--Q", "1e300"), "--Q"),
    "map": (("map", "--kp-range", "5", "5"), "--kp-range"),
    "reynolds": (("reynolds", "--lam", "1", "--eps", "1.0"), "--eps"),
    "oring": (("oring", "show", "--material", "rubber"), "--material"),
    "ausman": (("ausman", "steady", "--load-param", "0", "--H", "1"), "--load-param"),
    "rig": (("rig", "table", "--efficiency", "5"), "--efficiency"),
    "design": (("design", EXAMPLES / "rig.toml", "--speed", "-3"), "--speed"),
    "orbit": (("orbit", "--lambda", "-1"), "--lambda"),
    "sweep": (("sweep", EXAMPLES / "rig.toml", "nosuch", "1"), "QUANTITY"),
    "validity": (("validity", "--bogus"), "--bogus"),
    "tolerance": (("tolerance", "/nonexistent.toml"), "design file"),
}


def test_every_subcommand_has_its_case():
    assert set(BAD) == set(SUBCOMMANDS)


@pytest.mark.parametrize("sub", list(SUBCOMMANDS))
def test_a_real_process_refuses_bad_input_with_one_line_and_exit_2(sub):
    args, option = BAD[sub]
    r = cli_process(*args, timeout=60)
    lines = r.stderr.strip().splitlines()
    assert r.returncode == 2, (args, r.returncode, r.stderr)
    assert len(lines) == 1 and "Traceback" not in r.stderr, r.stderr
    assert lines[0].startswith("gbcore") and "error" in lines[0] and option in lines[0], lines[0]
    assert r.stdout == ""


def test_a_real_process_prints_strict_json():
    r = cli_process("groups", "--json", timeout=60)
    assert r.returncode == 0 and r.stderr == "", r.stderr
    d = strict_json(r.stdout)
    assert abs(d["Q"] - 524.9) / 524.9 < 5e-3
