"""The book's build script (book/build.py): the notebooks execute in the background into a jupyter-cache, a notebook
that fails stops the build naming it, and a build that fails elsewhere stops the kernels at once.

Each test executes one or two notebooks of a line or two in real kernels (about a second each).
"""
from __future__ import annotations

import importlib
import json
import threading
import time
from pathlib import Path

import nbformat
import pytest

ROOT = Path(__file__).resolve().parents[1]


@pytest.fixture
def build(tmp_path, monkeypatch):
    """book/build.py as a module (importable by name, as the spawned workers need), writing under ``tmp_path``."""
    monkeypatch.syspath_prepend(str(ROOT / "book"))
    module = importlib.import_module("build")
    monkeypatch.setattr(module, "CACHE", tmp_path / "jupyter_cache")
    monkeypatch.setattr(module, "TIMES", tmp_path / "notebook-seconds.json")
    return module


def notebook(path: Path, *sources: str) -> Path:
    nb = nbformat.v4.new_notebook(cells=[nbformat.v4.new_code_cell(s) for s in sources])
    nb.metadata["kernelspec"] = {"name": "python3", "display_name": "Python 3", "language": "python"}
    nbformat.write(nb, path)
    return path


def test_every_notebook_is_executed_into_the_cache_and_timed(build, tmp_path):
    paths = [notebook(tmp_path / "a.ipynb", "x = 6 * 7", "print(x)"), notebook(tmp_path / "b.ipynb", "y = 1")]
    execution = build.Execution(paths, 2).start()
    execution.wait_for("a.ipynb")
    execution.finish()
    from jupyter_cache import get_cache

    cache = get_cache(str(build.CACHE))
    _, merged = cache.merge_match_into_notebook(nbformat.read(paths[0], as_version=4))
    assert merged.cells[1].outputs[0]["text"] == "42\n"
    assert sorted(json.loads(build.TIMES.read_text())) == ["a.ipynb", "b.ipynb"]


def test_a_failed_notebook_stops_the_build_naming_it(build, tmp_path, capsys):
    paths = [notebook(tmp_path / "good.ipynb", "x = 1"),
             notebook(tmp_path / "bad.ipynb", "raise RuntimeError('deliberate')")]
    execution = build.Execution(paths, 2).start()
    with pytest.raises(SystemExit, match="1 notebook\\(s\\) failed: bad.ipynb"):
        execution.wait_for("good.ipynb")        # (stops here if bad.ipynb has failed by then)
        execution.finish()
    out = capsys.readouterr().out
    assert "bad.ipynb: FAILED" in out and "deliberate" in out


def test_a_build_failing_elsewhere_stops_the_kernels_at_once(build, tmp_path):
    paths = [notebook(tmp_path / "slow.ipynb", "import time", "time.sleep(60)")]
    execution = build.Execution(paths, 1).start()
    deadline = time.monotonic() + 30
    while execution._pool is None and time.monotonic() < deadline:    # the pool is up, the kernel starting
        time.sleep(0.05)
    cancel = threading.Thread(target=execution.cancel, daemon=True)
    cancel.start()
    # (it once waited for results a terminated pool never sends: a cancel still running after a minute is that
    # hang, not a slow machine; how long a cancel takes is not asserted)
    cancel.join(timeout=60)
    assert not cancel.is_alive()
    assert "slow.ipynb" not in execution.times


@pytest.mark.parametrize("path", sorted((ROOT / "notebooks").glob("*.ipynb")), ids=lambda p: p.stem)
def test_no_stored_output_shows_a_reader_a_warning(path):
    """A warning or an error a cell wrote (a deprecation, a runtime warning, a traceback) is printed on the page a
    reader sees: none is stored in a notebook of the book."""
    nb = json.loads(path.read_text())
    written = [(i, "".join(o.get("text", "")) or o.get("ename", ""))
               for i, c in enumerate(nb["cells"]) if c["cell_type"] == "code"
               for o in c.get("outputs", [])
               if o.get("output_type") == "error" or o.get("name") == "stderr"]
    assert not written, f"cells that show the reader a warning or an error: {[(i, t[:120]) for i, t in written]}"
