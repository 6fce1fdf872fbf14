"""Run the suite's chosen tests against mutants of gbcore, each in a temporary copy of the tree.

Usage, from the repository root::

    .venv/bin/python -m tests.tooling.mutants [NAME ...] [--list]

Each mutant replaces one exact piece of source text in a copy of the tracked files (``git ls-files``)
made in a temporary directory, runs its tests there with this interpreter (the copy's ``gbcore`` comes
first on the path) and an empty results cache of its own, and reports ``killed`` (some test failed)
or ``SURVIVED``.  The working tree is never written to.  A mutant whose text is not found is an error
(the catalogue has gone stale), never a silent survivor.
"""
from __future__ import annotations

import argparse
import os
import shutil
import subprocess
import sys
import tempfile
from dataclasses import dataclass
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]
_TH = "gbcore/theory/stability/thresholds.py"
_HARD = ("tests/theory/stability/test_thresholds_hard_cases.py",)
_SEARCH = ("tests/theory/test_threshold_search.py",)
_SAME = "abs(lr - f[0]) < 1e-7 * max(1, lr) and abs(gr - f[1]) < 1e-7 * max(1, gr)"


@dataclass(frozen=True)
class Mutant:
    name: str
    path: str
    old: str
    new: str
    tests: tuple


CATALOGUE = (
    # the five that survived the suite in 2026-12 (searched for a differing answer: see the report of that work)
    Mutant("max_depth_1", _TH, "MAX_DEPTH = 3", "MAX_DEPTH = 1", _HARD),
    Mutant("lambda_ratio_1.08", _TH, "LAMBDA_RATIO = 1.04", "LAMBDA_RATIO = 1.08", _HARD),
    Mutant("gamma_ratio_1.05", _TH, "GAMMA_RATIO = 1.025", "GAMMA_RATIO = 1.05", _HARD),
    Mutant("min_lines_half", _TH, "MIN_LINES = (41, 61)", "MIN_LINES = (21, 31)", _HARD),
    Mutant("near_zero_0.05", _TH, "NEAR_ZERO = 0.15", "NEAR_ZERO = 0.05", _HARD),
    # a weaker search the hard cases catch: two roots merged, a root outside the window reported
    Mutant("same_root_1e-5", _TH, _SAME, _SAME.replace("1e-7", "1e-5"), _HARD),
    Mutant("window_filter_1e-3", _TH, "lo - 1e-9 <= lr <= hi + 1e-9", "lo - 1e-3 <= lr <= hi + 1e-3", _HARD),
    Mutant("window_edge_+1", _TH, "il = np.arange(max(il[0] - 1, 0), min(il[-1] + 2, lam.size))",
           "il = np.arange(max(il[0] - 1, 0), min(il[-1] + 1, lam.size))", _SEARCH),
    Mutant("design_Q_tolerance_0.5", "gbcore/ledger/claims/design.py",
           "thesis=524.9, tolerance=0.005, why=_MU_WHY", "thesis=524.9, tolerance=0.5, why=_MU_WHY",
           ("tests/ledger/claims/test_tolerance_reasons.py", "tests/ledger/test_ledger_mutants.py")),
)


def _copy_tree(dest: Path) -> None:
    files = subprocess.run(["git", "ls-files", "-z", "--cached", "--others", "--exclude-standard"], cwd=ROOT,
                           capture_output=True, check=True).stdout.split(b"\0")
    for f in files:
        f = f.decode()
        if f and not f.startswith(("notebooks/", "book/", "js/")) and (ROOT / f).is_file():
            (dest / f).parent.mkdir(parents=True, exist_ok=True)
            shutil.copy2(ROOT / f, dest / f)


def run(m: Mutant, extra: list[str] = ()) -> bool:
    """True when some test of ``m.tests`` fails on the mutant (it is killed)."""
    with tempfile.TemporaryDirectory(prefix=f"gbcore-mutant-{m.name}-") as tmp:
        tree = Path(tmp) / "tree"
        _copy_tree(tree)
        src = (tree / m.path).read_text()
        if src.count(m.old) != 1:
            raise SystemExit(f"mutant {m.name}: {m.old!r} occurs {src.count(m.old)} times in {m.path}, not once")
        missing = [t for t in m.tests if not (tree / t.split("::")[0]).is_file()]
        if missing:
            raise SystemExit(f"mutant {m.name}: no test file {missing[0]} (a missing file is not a kill)")
        (tree / m.path).write_text(src.replace(m.old, m.new))
        env = {**os.environ, "GBCORE_CACHE": str(Path(tmp) / "cache"), "PYTHONPATH": str(tree)}
        r = subprocess.run([sys.executable, "-m", "pytest", "-q", "-x", "-p", "no:nbval", "-p", "no:cacheprovider",
                            *m.tests, *extra], cwd=tree, env=env, capture_output=True, text=True)
        tail = (r.stdout.strip().splitlines() or [""])[-1]
        print(f"{m.name:26s} {'killed' if r.returncode else 'SURVIVED'}  ({tail})", flush=True)
        return r.returncode != 0


def main(argv=None) -> int:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("names", nargs="*", help="mutants to run (default: all)")
    p.add_argument("--list", action="store_true")
    a = p.parse_args(argv)
    chosen = [m for m in CATALOGUE if not a.names or m.name in a.names]
    if a.list or not chosen:
        print("\n".join(m.name for m in CATALOGUE))
        return 0 if chosen or a.list else 2
    survivors = [m.name for m in chosen if not run(m)]
    print("survivors:", ", ".join(survivors) or "none")
    return 1 if survivors else 0


if __name__ == "__main__":
    sys.exit(main())
