"""What several test files share: the repository root and two ways to run the command line (in this process, and
in a real one)."""
from __future__ import annotations

import contextlib
import functools
import io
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
    """``python -m gbcore ARGS...`` run in this process: the exit status, stdout and stderr it would give.

    The command line's entry point :func:`gbcore.cli.main` is called with standard output and error captured
    (argparse's exits, ``--help`` and a usage error, are its ``SystemExit``) from the repository root, as the
    real command would run there; ``timeout`` is kept for the call's signature (a command in this process is
    not stopped).  What only a real process shows (its start-up, a traceback the interpreter prints, the exit
    status ``python -m gbcore`` returns) is checked once per subcommand with :func:`cli_process`.
    """
    from gbcore.cli import main

    out, err = io.StringIO(), io.StringIO()
    here = os.getcwd()
    os.chdir(ROOT)
    try:
        with contextlib.redirect_stdout(out), contextlib.redirect_stderr(err):
            try:
                code = main([str(a) for a in args])
            except SystemExit as exc:
                code = exc.code if isinstance(exc.code, int) else (0 if exc.code is None else 1)
    finally:
        os.chdir(here)
    return subprocess.CompletedProcess(["gbcore", *map(str, args)], code, out.getvalue(), err.getvalue())


def cli_process(*args: str, timeout: float = 120.0) -> subprocess.CompletedProcess:
    """``python -m gbcore ARGS...`` in a fresh process (stdout and stderr captured as text)."""
    return subprocess.run([sys.executable, "-m", "gbcore", *map(str, args)], capture_output=True, text=True,
                          timeout=timeout, cwd=ROOT)


def cli_json(*args: str, timeout: float = 120.0):
    """The parsed JSON of a successful ``python -m gbcore ARGS... --json`` (in this process; asserts exit status 0),
    read strictly: a ``NaN`` or an ``Infinity`` in it is an error."""
    r = cli(*args, "--json", timeout=timeout)
    assert r.returncode == 0, r.stderr
    return strict_json(r.stdout)


def strict_json(text: str):
    """``json.loads`` that refuses ``NaN``, ``Infinity`` and ``-Infinity`` (which Python's reader accepts)."""
    def refuse(name):
        raise ValueError(f"the JSON holds {name}")

    return json.loads(text, parse_constant=refuse)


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


#: what the fresh interpreter of :func:`cold_ledger` runs: the whole ledger, pickled to the file named by its argument
_COLD_LEDGER = ("import pickle, sys\nfrom gbcore import ledger\nrows = ledger.ledger()\n"
                "with open(sys.argv[1], 'wb') as f:\n    pickle.dump(rows, f)\n")


@functools.lru_cache(maxsize=1)
def cold_ledger() -> tuple:
    """The whole ledger, computed once per test run and cold, as a reader's first ``ledger`` computes it.

    A fresh interpreter computes it with an empty results cache of its own (so nothing is read that this run did
    not compute, and the ROSS rows come from the second process the ledger starts); its results are then left in
    the user's cache for the notebooks (:func:`publish_results`).  The test processes of one run share it: the
    first to ask computes it under a lock, and the others wait for it and read what it wrote, so that the suite
    computes the ledger once however its files are spread over the processes.
    """
    import fcntl
    import pickle

    # (the run's shared directory, made and removed by tests/conftest.py)
    shared = Path(os.environ.get("GBCORE_TESTS_SHARED") or tempfile.mkdtemp(prefix="gbcore-tests-"))
    rows_file = shared / "rows.pkl"
    with open(shared / "lock", "w") as lock:
        fcntl.flock(lock, fcntl.LOCK_EX)
        try:
            if not rows_file.exists():
                with tempfile.TemporaryDirectory() as tmp:
                    tmp = Path(tmp)
                    r = subprocess.run([sys.executable, "-c", _COLD_LEDGER, str(tmp / "rows.pkl")],
                                       capture_output=True, text=True, timeout=900, cwd=ROOT,
                                       env={**os.environ, "GBCORE_CACHE": str(tmp / "cache")})
                    assert r.returncode == 0, r.stderr[-4000:]
                    os.replace(tmp / "rows.pkl", rows_file)
                    publish_results(tmp / "cache")
        finally:
            fcntl.flock(lock, fcntl.LOCK_UN)
    return tuple(pickle.loads(rows_file.read_bytes()))
