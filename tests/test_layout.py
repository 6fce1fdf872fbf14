"""The tests mirror the package: the tests of ``gbcore/a/b/c.py`` live in ``tests/a/b/test_c.py``.

Several files may test one module (``test_c_<aspect>.py``); a package's tests live in its own folder, one file
per module (its ``__init__`` only gathers the names of its modules).  A test file whose name matches no module
of the mirrored folder of gbcore fails here, so that a reader looking for the tests of a module finds them in
one place.  The few files that test no single module are named below, each with what it tests instead.
"""
from __future__ import annotations

from pathlib import Path

import pytest

from tests.helpers import ROOT

#: test files (or folders, ending in "/") that test something other than one module of gbcore, and what
WHOLE: dict[str, str] = {
    "test_layers.py": "the import rule between gbcore's layers (all of its modules)",
    "test_layout.py": "this rule",
    "test_book_build.py": "book/build.py, the book's build, outside gbcore",
    "browser/": "the built book and the live explorers in a real browser",
    "test_api_examples.py": "every module's docstring and the API reference's pages generated from them",
    "views/test_legibility.py": "every figure of the book and the explorers' figures, as a reader sees them",
    "tooling/": "the mutant runner (a tool the tests are checked with, no tests of its own)",
}


def module_of(test: Path, package: Path) -> Path | None:
    """The module of ``package`` whose tests ``test`` (a path relative to tests/) holds, or None.

    ``cli/test_map.py`` -> ``cli/map.py``; ``model/test_analysis_pieces.py`` -> ``model/analysis.py``
    (the longest module name that the file's name starts with).

    Examples
    --------
    >>> from tests.helpers import ROOT
    >>> module_of(Path("theory/stability/test_thresholds_search.py"), ROOT / "gbcore").as_posix()
    'theory/stability/thresholds.py'
    >>> module_of(Path("theory/test_stability.py"), ROOT / "gbcore") is None   # a package: its folder, not a file
    True
    """
    folder = package / test.parent
    stem = test.stem[len("test_"):]
    names = sorted((p.stem for p in folder.glob("*.py") if p.stem not in ("__init__", "__main__")),
                   key=len, reverse=True)
    name = next((n for n in names if stem == n or stem.startswith(n + "_")), None)
    return None if name is None else test.parent / f"{name}.py"


def listed_files() -> list[Path]:
    """Every test file under tests/, relative to it, less the files of :data:`WHOLE`."""
    tests = ROOT / "tests"
    out = []
    for p in sorted(tests.rglob("test_*.py")):
        rel = p.relative_to(tests)
        if rel.as_posix() in WHOLE or any(rel.as_posix().startswith(k) for k in WHOLE if k.endswith("/")):
            continue
        out.append(rel)
    return out


def test_every_test_file_is_named_after_a_module_of_its_mirrored_folder():
    files = listed_files()
    assert len(files) > 50, "the test files were not found"
    orphans = [f.as_posix() for f in files if module_of(f, ROOT / "gbcore") is None]
    assert not orphans, (f"{orphans}: name each test file after the module it tests, in the folder that mirrors "
                         "its place in gbcore (gbcore/a/b/c.py -> tests/a/b/test_c.py)")


def test_every_exception_exists():
    for name in WHOLE:
        assert (ROOT / "tests" / name).exists(), f"tests/{name} is listed as an exception but does not exist"


@pytest.mark.parametrize("path", ["theory/test_stability.py", "views/test_figures.py", "test_everything.py",
                                  "nowhere/test_film.py", "theory/test_filmy.py"])
def test_a_file_named_after_no_module_is_an_orphan(path):
    """The rule refuses what it must: a package tested as a whole, a file named after no module, a folder gbcore
    does not have, and a name that only begins like a module's."""
    assert module_of(Path(path), ROOT / "gbcore") is None


def test_a_file_named_after_a_module_or_an_aspect_of_one_is_placed():
    for path, module in (("cli/test_map.py", "cli/map.py"), ("model/test_analysis_pieces.py", "model/analysis.py"),
                         ("theory/test_film_kernel.py", "theory/film_kernel.py"),
                         ("theory/test_film.py", "theory/film.py")):
        assert module_of(Path(path), ROOT / "gbcore").as_posix() == module
