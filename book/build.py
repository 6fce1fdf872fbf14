"""Build the book: every notebook executed, as many at a time as there are cores, then every page rendered.

Run from the repository root (``make book`` and ``make book-stored`` do)::

    .venv/bin/python book/build.py            # execute every notebook, then build _build/html
    .venv/bin/python book/build.py --stored   # build from the notebooks' stored outputs, executing none
    .venv/bin/python book/build.py --in-place # execute every notebook and store its outputs in it, building nothing

Jupyter Book 1 executes the notebooks one after another while Sphinx reads the pages.  Here they are
executed first, in parallel, each in its own kernel and in its own folder exactly as Jupyter Book executes
them (:func:`jupyter_cache.executors.utils.single_nb_execution`, the widget state stored), and put into a
jupyter-cache made afresh for this build, from which the build then reads them (``nb_execution_mode:
cache``).  Nothing is reused from an earlier build: the cache is deleted first, so every page shows what
the code computes now.  A notebook that fails stops the build with its traceback.  The build is Jupyter
Book's own, ``jupyter-book build . --all -W -n --keep-going``: every page is read again (a change of
gbcore that leaves a notebook's source as it was must still reach its page), and a warning is an error.

``--in-place`` (``make notebooks``) executes the notebooks the same way, recording each cell's execution
time, and writes each back with its outputs and widget state: the stored outputs that nbval compares and
``--stored`` builds from.
"""
from __future__ import annotations

import argparse
import functools
import json
import multiprocessing
import os
import shutil
import sys
import time
from datetime import datetime
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
CACHE = ROOT / "_build" / ".jupyter_cache"
#: each notebook's longest execution time in the builds so far, so that the longest start first
TIMES = ROOT / "_build" / "notebook-seconds.json"
#: executed after all the others: the ledger page shows every chapter's rows, which the chapters compute into
#: the results cache (first, it would compute them all itself, while the chapters compute them again)
LAST = ("ledger.ipynb",)


def notebooks() -> list[Path]:
    """The notebooks of the table of contents."""
    import yaml

    toc = yaml.safe_load((ROOT / "_toc.yml").read_text())
    files = [c["file"] for part in toc["parts"] for c in part["chapters"]]
    return [ROOT / f"{f}.ipynb" for f in files if (ROOT / f"{f}.ipynb").exists()]


def stored_seconds(path: Path) -> float:
    """The sum of the execution times stored in a notebook's cells (the ``execution`` metadata nbclient records;
    inf if none is stored)."""
    total, found = 0.0, False
    for cell in json.loads(Path(path).read_text()).get("cells", []):
        t = cell.get("metadata", {}).get("execution", {})
        start, end = t.get("iopub.execute_input"), t.get("shell.execute_reply")
        if start and end:
            total += (datetime.fromisoformat(end.replace("Z", "+00:00"))
                      - datetime.fromisoformat(start.replace("Z", "+00:00"))).total_seconds()
            found = True
    return total if found else float("inf")


def _execute(path: str, record_timing: bool = False):
    """Execute one notebook in its folder; (path, executed notebook, seconds, traceback or None)."""
    import nbformat
    from jupyter_cache.executors.utils import single_nb_execution

    nb = nbformat.read(path, as_version=4)
    # (the kernel's own log says only that it listens on the loopback over TCP, once per notebook: not shown)
    result = single_nb_execution(nb, cwd=str(Path(path).parent), timeout=600, allow_errors=False,
                                 meta_override=True, record_timing=record_timing,
                                 extra_arguments=["--IPKernelApp.log_level=ERROR"])
    return path, nb, result.time, result.exc_string


def execute_all(paths: list[Path], processes: int, in_place: bool = False) -> None:
    """Execute the notebooks ``processes`` at a time, longest first, into a fresh jupyter-cache (or, ``in_place``,
    each back into its file, with its cells' execution times)."""
    import nbformat
    from jupyter_cache import get_cache
    from jupyter_cache.base import CacheBundleIn

    if not in_place:
        shutil.rmtree(CACHE, ignore_errors=True)
        cache = get_cache(str(CACHE))
    # Longest first, by the longest time a notebook has taken (the build that computed its results; from the
    # results cache every notebook is short and the order matters little), else by the times stored in its
    # cells; the LAST ones last.
    longest = json.loads(TIMES.read_text()) if TIMES.exists() else {}
    for p in paths:
        longest.setdefault(p.name, stored_seconds(p))
    order = sorted(paths, key=lambda p: (p.name in LAST, -longest[p.name]))
    times, failed = {}, []
    start = time.perf_counter()
    with multiprocessing.get_context("spawn").Pool(processes) as pool:
        run = functools.partial(_execute, record_timing=in_place)
        for path, nb, seconds, error in pool.imap_unordered(run, [str(p) for p in order], chunksize=1):
            name = Path(path).name
            times[name] = round(seconds, 1)
            if error is not None:
                failed.append(name)
                print(f"{name}: FAILED after {seconds:.1f} s\n{error}", flush=True)
                continue
            if in_place:
                nbformat.write(nb, path)
            else:
                record = cache.add_nb_to_project(path)
                cache.cache_notebook_bundle(CacheBundleIn(nb, record.uri, data={"execution_seconds": seconds}),
                                            check_validity=False, overwrite=True)
            print(f"executed {name} in {seconds:.1f} s{' (outputs stored)' if in_place else ''}", flush=True)
    if failed:
        sys.exit(f"{len(failed)} notebook(s) failed: {', '.join(failed)}")
    TIMES.parent.mkdir(parents=True, exist_ok=True)
    TIMES.write_text(json.dumps({n: round(max(t, longest.get(n, 0.0)), 1) for n, t in times.items()}, indent=1,
                                sort_keys=True))
    print(f"{len(paths)} notebooks executed in {time.perf_counter() - start:.1f} s ({processes} at a time)",
          flush=True)


def build(execution_mode: str) -> None:
    """``jupyter-book build . -W -n --keep-going`` with the notebooks' execution mode overridden."""
    import jupyter_book.sphinx as jb_sphinx
    from jupyter_book.cli.main import main

    original = jb_sphinx.build_sphinx

    def build_sphinx(*args, confoverrides=None, **kwargs):
        overrides = {**(confoverrides or {}), "nb_execution_mode": execution_mode,
                     "nb_execution_cache_path": str(CACHE)}
        return original(*args, confoverrides=overrides, **kwargs)

    jb_sphinx.build_sphinx = build_sphinx
    main(["build", str(ROOT), "--all", "-W", "-n", "--keep-going"])


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    mode = ap.add_mutually_exclusive_group()
    mode.add_argument("--stored", action="store_true", help="build from the stored outputs, executing nothing")
    mode.add_argument("--in-place", action="store_true",
                      help="execute every notebook and store its outputs in it, building nothing")
    a = ap.parse_args()
    os.chdir(ROOT)
    if a.stored:
        build("off")
        return
    paths = notebooks()
    execute_all(paths, max(1, min(os.cpu_count() or 1, len(paths))), in_place=a.in_place)
    if not a.in_place:
        build("cache")


if __name__ == "__main__":
    main()
