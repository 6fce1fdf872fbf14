"""What several test files share: the repository root and one way to run the command line."""
from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path

#: the repository root (examples/, notebooks/, the README)
ROOT = Path(__file__).resolve().parents[1]
#: the worked examples of the design calculator and the O-ring reduction
EXAMPLES = ROOT / "examples"


def cli(*args: str, timeout: float = 120.0) -> subprocess.CompletedProcess:
    """``python -m gbcore ARGS...`` in a fresh process (stdout and stderr captured as text)."""
    return subprocess.run([sys.executable, "-m", "gbcore", *map(str, args)], capture_output=True, text=True,
                          timeout=timeout, cwd=ROOT)


def cli_json(*args: str, timeout: float = 120.0):
    """The parsed JSON of a successful ``python -m gbcore ARGS... --json`` (asserts exit status 0)."""
    r = cli(*args, "--json", timeout=timeout)
    assert r.returncode == 0, r.stderr
    return json.loads(r.stdout)
