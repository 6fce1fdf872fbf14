"""The API reference: every module of gbcore opens its page with an example, and the pages are the ones
book/api/generate.py writes (one per module, each listed in the table of contents under its layer).

The examples themselves run as doctests (``pytest --doctest-modules gbcore``); here it is checked that they
are there, as numpydoc ``Examples`` sections holding at least one ``>>>`` line.
"""
from __future__ import annotations

import ast
import importlib.util
import warnings
from pathlib import Path

import pytest
from numpydoc.docscrape import NumpyDocString

ROOT = Path(__file__).resolve().parents[1]
MODULES = sorted((ROOT / "gbcore").rglob("*.py"))

#: the front door's public functions and classes (``gbcore``'s own names, the records they return, the ledger's
#: entry points and the command line's), each of which shows itself in use
FRONT_DOOR = ["gbcore.model.bearing.Bearing", "gbcore.model.bearing.Groups", "gbcore.model.analysis.analyse",
              "gbcore.model.analysis.Analysis", "gbcore.model.analysis.ThresholdSpeed",
              "gbcore.model.analysis.OperatingVerdict", "gbcore.model.sweep.sweep", "gbcore.model.sweep.Sweep",
              "gbcore.model.tolerance.study.tolerance_study", "gbcore.theory.stability.thresholds.Threshold",
              "gbcore.ledger.compute.ledger", "gbcore.ledger.counts.summary", "gbcore.cli.app.main",
              "gbcore.cli.app.build_parser"]


def examples(doc: str | None) -> list[str]:
    """The lines of a docstring's numpydoc Examples section (a module's own headed sections, which numpydoc
    does not know, are ignored)."""
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", UserWarning)
        return NumpyDocString(doc or "")["Examples"]


def has_example(doc: str | None) -> bool:
    return any(line.lstrip().startswith(">>>") for line in examples(doc))


@pytest.mark.parametrize("path", MODULES, ids=lambda p: str(p.relative_to(ROOT)))
def test_every_module_docstring_has_an_examples_section(path):
    doc = ast.get_docstring(ast.parse(path.read_text()))
    assert doc, "the module has no docstring"
    assert has_example(doc), "the module's docstring has no numpydoc Examples section with a '>>>' line"


@pytest.mark.parametrize("name", FRONT_DOOR)
def test_every_front_door_name_has_an_example(name):
    module, attr = name.rsplit(".", 1)
    obj = getattr(importlib.import_module(module), attr)
    assert has_example(obj.__doc__), f"{name} has no numpydoc Examples section with a '>>>' line"


def test_the_check_finds_a_missing_example():
    assert not has_example('"""One line.\n\nNotes\n-----\n>>> 1\n"""')
    assert not has_example("A summary.\n\nExamples\n--------\nprose only, no doctest\n")
    assert has_example("A summary.\n\nExamples\n--------\n>>> 1 + 1\n2\n")


def generator():
    spec = importlib.util.spec_from_file_location("api_generate", ROOT / "book" / "api" / "generate.py")
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def test_the_api_pages_are_the_generated_ones():
    """One page per module, each listed in the table of contents under its layer: run book/api/generate.py
    after adding, removing or moving a module."""
    gen = generator()
    pages = gen.pages()
    on_disk = {p: p.read_text() for p in (ROOT / "book" / "api").glob("*.md")}
    stale = sorted(str(p.relative_to(ROOT)) for p in set(pages) | set(on_disk) if pages.get(p) != on_disk.get(p))
    assert not stale, f"pages not as book/api/generate.py writes them: {stale[:5]}"
    assert (ROOT / "_toc.yml").read_text() == gen.toc_text(), "_toc.yml's API part is not the generated one"
    documented = {p.stem for p in pages} - set(gen.LAYERS)
    modules = {".".join(p.relative_to(ROOT).with_suffix("").parts).removesuffix(".__init__") for p in MODULES}
    layers = {f"gbcore.{layer}" for layer in gen.LAYERS}
    assert documented == modules - layers - {"gbcore", "gbcore.__main__"}


def test_a_module_docstrings_examples_section_is_drawn_as_a_rubric():
    """(a section of its own on every module page would be a duplicate target named "examples")"""
    spec = importlib.util.spec_from_file_location("module_sections", ROOT / "book" / "api" / "module_sections.py")
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    lines = ["Text.", "", "Discretisation", "--------------", "A grid.", "", "Examples", "--------", ">>> 1", "1"]
    assert module.rubrics(lines) == ["Text.", "", "Discretisation", "--------------", "A grid.", "",
                                     ".. rubric:: Examples", "", ">>> 1", "1"]


def test_a_deprecated_alias_is_no_entry_of_the_reference():
    """An old name kept for old code is skipped by the reference's extension (one name per concept); the new
    name and every other member are left to autodoc."""
    spec = importlib.util.spec_from_file_location("skip_deprecated", ROOT / "book" / "api" / "skip_deprecated.py")
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    from gbcore.thesis import printout, program
    from gbcore.views.plotting import film, style

    for old, new in ((style.variant_label, style.film_model_label), (printout.fitted_variant, printout.fitted_film_model),
                     (program.variant, program.film_model_of),
                     (film.plot_variant_eccentricity, film.plot_film_model_eccentricity)):
        assert module.skip_deprecated(None, "function", old.__name__, old, False, {}) is True
        assert module.skip_deprecated(None, "function", new.__name__, new, False, {}) is None


def test_signatures_leave_out_private_parameters_and_long_values():
    """The reference draws no private parameter (``_cache=<factory>``) and no value dump of a long constant."""
    spec = importlib.util.spec_from_file_location("signatures", ROOT / "book" / "api" / "signatures.py")
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    assert module.public_signature("(params, load=None, grid=ReynoldsGrid(n_theta=48, n_zeta=12), _eps=<factory>, "
                                   "_lin=<factory>)") == "(params, load=None, grid=ReynoldsGrid(n_theta=48, n_zeta=12))"
    assert module.public_signature("(a, b='x, _y', *, _c=1)") == "(a, b='x, _y')"
    assert module.parameters("(f=g(1, (2, 3)), h=[4, 5], s=')')") == ["f=g(1, (2, 3))", "h=[4, 5]", "s=')'"]
