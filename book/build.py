"""Build the book: every notebook executed, as many at a time as there are cores, while Sphinx reads the other pages.

Run from the repository root (``make book`` and ``make book-stored`` do)::

    .venv/bin/python book/build.py            # execute every notebook and build _build/html
    .venv/bin/python book/build.py --stored   # build from the notebooks' stored outputs, executing none
    .venv/bin/python book/build.py --in-place # execute every notebook and store its outputs in it, building nothing
    .venv/bin/python book/build.py --in-place notebooks/ch5_orings.ipynb   # the same for the notebooks named

Jupyter Book 1 executes the notebooks one after another while Sphinx reads the pages.  Here they are
executed in parallel, each in its own kernel and in its own folder exactly as Jupyter Book executes them
(:func:`jupyter_cache.executors.utils.single_nb_execution`, the widget state stored), and put into a
jupyter-cache made afresh for this build, from which the build then reads them (``nb_execution_mode:
cache``).  The build starts beside them: Sphinx reads every other page while the notebooks execute, and each
notebook once it has executed.  Nothing is reused from an earlier build: the cache is deleted first, so every
page shows what the code computes now.  A notebook that fails stops the build with its traceback.  The build
is Jupyter Book's own, ``jupyter-book build . --all -W -n --keep-going``: every page is read again (a change of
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
import threading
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
    files = [f for part in toc["parts"] for c in part["chapters"]
             for f in [c["file"]] + [s["file"] for s in c.get("sections", [])]]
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


class Execution:
    """The notebooks executing in the background, ``processes`` at a time and longest first, each into a fresh
    jupyter-cache (or, ``in_place``, back into its file with its cells' execution times).

    :meth:`start` returns at once; :meth:`wait_for` blocks until one notebook is in, and :meth:`finish` until all
    are, then records their times.  A notebook that fails has its traceback printed as it ends; the next
    :meth:`wait_for` or :meth:`finish` stops the process (after the others have ended) naming every one that failed.
    """

    def __init__(self, paths: list[Path], processes: int, in_place: bool = False):
        # Longest first, by the longest time a notebook has taken (the build that computed its results; from the
        # results cache every notebook is short and the order matters little), else by the times stored in its
        # cells; the LAST ones last.
        self.longest = json.loads(TIMES.read_text()) if TIMES.exists() else {}
        for p in paths:
            self.longest.setdefault(p.name, stored_seconds(p))
        self.order = sorted(paths, key=lambda p: (p.name in LAST, -self.longest[p.name]))
        self.processes, self.in_place = processes, in_place
        self.times: dict[str, float] = {}
        self.failed: list[str] = []
        self.done = {p.name: threading.Event() for p in paths}
        # (a daemon: when the build fails elsewhere and the kernels are stopped, the thread that waited on them
        # ends with the process instead of holding it open)
        self._thread = threading.Thread(target=self._run, name="execute notebooks", daemon=True)
        self._pool = None

    def start(self) -> "Execution":
        if not self.in_place:
            shutil.rmtree(CACHE, ignore_errors=True)
        self._start = time.perf_counter()
        self._thread.start()
        return self

    def _run(self) -> None:
        import nbformat
        from jupyter_cache import get_cache
        from jupyter_cache.base import CacheBundleIn

        cache = None if self.in_place else get_cache(str(CACHE))
        try:
            with multiprocessing.get_context("spawn").Pool(self.processes) as self._pool:
                run = functools.partial(_execute, record_timing=self.in_place)
                for path, nb, seconds, error in self._pool.imap_unordered(run, [str(p) for p in self.order],
                                                                          chunksize=1):
                    name = Path(path).name
                    self.times[name] = round(seconds, 1)
                    if error is not None:
                        self.failed.append(name)
                        print(f"{name}: FAILED after {seconds:.1f} s\n{error}", flush=True)
                    else:
                        if self.in_place:
                            nbformat.write(nb, path)
                        else:
                            record = cache.add_nb_to_project(path)
                            cache.cache_notebook_bundle(CacheBundleIn(nb, record.uri,
                                                                      data={"execution_seconds": seconds}),
                                                        check_validity=False, overwrite=True)
                        print(f"executed {name} in {seconds:.1f} s{' (outputs stored)' if self.in_place else ''}",
                              flush=True)
                    self.done[name].set()
        finally:
            self._seconds = time.perf_counter() - self._start
            for event in self.done.values():      # (a pool that died leaves nobody waiting)
                event.set()

    def _stop_unless(self, executed: bool) -> None:
        """Stop the process (once the other notebooks have ended) if a notebook failed or did not execute."""
        if self.failed or not executed:
            self._thread.join()
            sys.exit(f"{len(self.failed)} notebook(s) failed: {', '.join(self.failed)}" if self.failed
                     else "the notebooks' execution stopped before every notebook had executed")

    def wait_for(self, name: str) -> None:
        """Block until notebook ``name`` has executed (and is in the jupyter-cache)."""
        self.done[name].wait()
        self._stop_unless(name in self.times)

    def cancel(self) -> None:
        """Stop every kernel (the build failed elsewhere).  Not waiting for the thread: a pool's results, once it
        is terminated, never come."""
        if self._pool is not None:
            self._pool.terminate()

    def finish(self) -> None:
        """Block until every notebook has executed; record their times (the longest so far of each)."""
        self._thread.join()
        self._stop_unless(len(self.times) == len(self.done))
        TIMES.parent.mkdir(parents=True, exist_ok=True)
        TIMES.write_text(json.dumps({n: round(max(t, self.longest.get(n, 0.0)), 1) for n, t in self.times.items()},
                                    indent=1, sort_keys=True))
        print(f"{len(self.times)} notebooks executed in {self._seconds:.1f} s "
              f"({self.processes} at a time)", flush=True)


def build(execution_mode: str, execution: Execution | None = None) -> None:
    """``jupyter-book build . -W -n --keep-going`` with the notebooks' execution mode overridden.

    With an ``execution`` running, Sphinx reads every other page first, while the notebooks execute, and each
    notebook when it has executed (the notebooks last, in the order they were started)."""
    import jupyter_book.sphinx as jb_sphinx
    from jupyter_book.cli.main import main

    original, sphinx_app = jb_sphinx.build_sphinx, jb_sphinx.Sphinx

    def build_sphinx(*args, confoverrides=None, **kwargs):
        overrides = {**(confoverrides or {}), "nb_execution_mode": execution_mode,
                     "nb_execution_cache_path": str(CACHE)}
        return original(*args, confoverrides=overrides, **kwargs)

    class Sphinx(sphinx_app):
        def __init__(self, *args, **kwargs):
            super().__init__(*args, **kwargs)
            if execution is None:
                return
            notebook = {str(p.relative_to(ROOT).with_suffix("")): p.name for p in execution.order}

            def notebooks_last(app, env, docnames):
                docnames[:] = ([d for d in docnames if d not in notebook]
                               + [d for d in notebook if d in docnames])

            def wait_for_notebook(app, docname, source):
                if docname in notebook:
                    execution.wait_for(notebook[docname])

            self.connect("env-before-read-docs", notebooks_last)
            self.connect("source-read", wait_for_notebook)

    jb_sphinx.build_sphinx, jb_sphinx.Sphinx = build_sphinx, Sphinx
    finished = False
    try:
        main(["build", str(ROOT), "--all", "-W", "-n", "--keep-going"], standalone_mode=False)
        finished = True
    finally:
        if execution is not None:
            execution.finish() if finished else execution.cancel()


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    mode = ap.add_mutually_exclusive_group()
    mode.add_argument("--stored", action="store_true", help="build from the stored outputs, executing nothing")
    mode.add_argument("--in-place", action="store_true",
                      help="execute every notebook and store its outputs in it, building nothing")
    ap.add_argument("only", nargs="*", metavar="NOTEBOOK",
                    help="with --in-place: execute only these notebooks of the table of contents")
    a = ap.parse_args()
    os.chdir(ROOT)
    if a.only and not a.in_place:
        ap.error("a list of notebooks goes with --in-place only")
    if a.stored:
        build("off")
        return
    paths = notebooks()
    if a.only:
        wanted = {Path(n).resolve() for n in a.only}
        unknown = wanted - {p.resolve() for p in paths}
        if unknown:
            ap.error(f"not notebooks of the table of contents: {', '.join(sorted(map(str, unknown)))}")
        paths = [p for p in paths if p.resolve() in wanted]
    execution = Execution(paths, max(1, min(os.cpu_count() or 1, len(paths))), in_place=a.in_place).start()
    if a.in_place:
        execution.finish()
    else:
        build("cache", execution)


if __name__ == "__main__":
    main()
