"""What several test files share: the repository root and one way to run the command line."""
from __future__ import annotations

import json
import os
import shutil
import subprocess
import sys
import tempfile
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


def publish_results(computed: Path) -> int:
    """Copy results a test computed in full under the cache directory ``computed`` into the user's results cache.

    Only files the user's cache lacks are copied (each through a temporary name and an atomic rename, so a
    reader never sees half a file); the keys carry gbcore's source hash, so what is copied is what this
    code computes.  Nothing is copied when the user's cache is off (see ``tests/conftest.py``).  Returns
    how many files were copied.
    """
    target = os.environ.get("GBCORE_TESTS_RESULTS_CACHE", "off")
    if target == "off" or not computed.is_dir():
        return 0
    n = 0
    from gbcore.theory.cache import ENTRY_SUFFIX

    for path in computed.rglob(f"*{ENTRY_SUFFIX}"):
        dest = Path(target) / path.relative_to(computed)
        if dest.exists():
            continue
        try:
            dest.parent.mkdir(parents=True, exist_ok=True)
            fd, tmp = tempfile.mkstemp(dir=dest.parent, suffix=".tmp")
            os.close(fd)
            shutil.copyfile(path, tmp)
            os.replace(tmp, dest)
            n += 1
        except OSError:
            pass
    return n
