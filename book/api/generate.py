"""Write the API reference's pages: one page per module of gbcore, one index page per layer, and their part of
the table of contents.

Run from the repository root after adding, removing or moving a module::

    .venv/bin/python book/api/generate.py

``tests/test_api_examples.py`` fails when the pages on disk are not what this script writes.

Each module's page is its ``automodule``: the module's docstring (which ends with its Examples section) and then
its public members.  A module whose public names are imported by its package (``gbcore.theory.stability``,
``gbcore.theory.ausman``, ...) is documented where its names are used from: its own page shows its docstring and
a table of those names, each linking its entry on the package's page.  Each layer's page is the page of its
package: its docstring and a table of its modules, each with its one-line summary and a link to its page.
"""
from __future__ import annotations

import importlib
import inspect
import pkgutil
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]
API = ROOT / "book" / "api"
TOC = ROOT / "_toc.yml"
#: the line of the table of contents under which the API reference's pages are listed (the last chapter)
TOC_ANCHOR = "      - file: book/api\n"

#: each layer: its title, the sentence under it, its modules in reading order (bottom up, as the code reads)
LAYERS = {
    "theory": ("The dimensionless physics", "Numpy, scipy and numba only; nothing here knows a unit.",
               ["checks", "cache", "feeding", "gfunctions", "film", "film_kernel", "stability", "reynolds",
                "reynolds_dynamic", "transient", "full_film_search", "ausman"]),
    "model": ("Physical units", "The one layer where a bearing has dimensions; the front door lives here.",
              ["units", "bearing", "supports", "bearing_file", "film_models", "groups_si", "analysis", "sweep",
               "tolerance"]),
    "thesis": ("The thesis' cases and studies",
               "The design bearing and the rig, the printout, the maps, the O-ring tests, the rig comparison, "
               "Appendix II.",
               ["cases", "program", "printout", "maps", "oring_tests", "rig", "turbine", "appendix2", "full_film"]),
    "verify": ("Independent checks", "Never evidence of agreement with the thesis, only of the code against "
               "itself and others.",
               ["derivation", "linearization", "eigenvalues", "full_film", "ross_bridge", "ross_cases",
                "validity_map", "orbit_threshold"]),
    "ledger": ("The reproducibility ledger", "Every claim of the thesis, judged live.",
               ["registry", "claims", "compute", "counts", "values", "text", "html", "figures"]),
    "views": ("What a reader sees", "Figures, tables, explorer models and widgets; the only layer that imports "
              "matplotlib or ipywidgets.", ["plotting", "explore", "widgets"]),
    "cli": ("The command line", "`python -m gbcore SUBCOMMAND ... [--json]`: every subcommand, its options and "
            "its JSON output are described by `python -m gbcore --help` and `python -m gbcore SUBCOMMAND --help`; "
            "each subcommand has its own module.",
            ["app", "helpers", "ledger", "groups", "film", "threshold", "map", "reynolds", "oring", "ausman", "rig",
             "design", "orbit", "sweep", "validity", "tolerance"]),
}

#: the modules of a sub-package in reading order (the others follow in alphabetical order)
SUBPACKAGE_ORDER = {
    "gbcore.theory.stability": ["system", "loaded_film", "records", "thresholds", "synchronous", "boundaries",
                                "mode_kernel", "validity"],
    "gbcore.theory.ausman": ["film", "system", "roots", "zones"],
    "gbcore.model.tolerance": ["spec", "sampling", "design", "store", "result", "study", "worker"],
    "gbcore.views.plotting": ["style", "tables", "verdict", "ledger", "ledger_tables", "film", "reynolds",
                              "stability", "ross", "orings", "rig", "ausman", "beyond", "full_film", "tolerance"],
}

#: autodoc options beyond ``:members:`` (the names a module does not list in ``__all__``, or a module whose
#: name is also the name of one of its functions, indexed under the function's name)
OPTIONS = {
    "gbcore.theory.film": [":undoc-members:"],
    "gbcore.thesis.program": [":undoc-members:"],
    "gbcore.theory.reynolds": [":ignore-module-all:"],
    "gbcore.theory.stability": [":imported-members:"],
    "gbcore.theory.ausman": [":imported-members:"],
    "gbcore.ledger": [":imported-members:", ":undoc-members:"],
}
#: modules indexed under another name (a function of the same full name is documented on the package's page)
NO_INDEX = {"gbcore.theory.stability.thresholds", "gbcore.theory.ausman.roots"}
#: modules whose public names are documented on their package's page, where they are imported
DOCUMENTED_BY_PACKAGE = {
    "gbcore.theory.stability": ["system", "loaded_film", "thresholds", "synchronous", "boundaries",
                                "mode_kernel"],
    "gbcore.theory.ausman": ["film", "system", "roots", "zones"],
    "gbcore.ledger": ["registry", "claims"],
    "gbcore.views.widgets": ["live", "mode", "static"],
    "gbcore.cli": ["app", "helpers"],
}


def submodules(package: str) -> list[str]:
    """The full names of a package's modules, in reading order (``__main__`` left out)."""
    module = importlib.import_module(package)
    names = sorted(i.name for i in pkgutil.iter_modules(module.__path__) if i.name != "__main__")
    layer = package.split(".")[1] if package.count(".") == 1 else None
    order = LAYERS[layer][2] if layer else SUBPACKAGE_ORDER.get(package, [])
    unknown = [n for n in order if n not in names]
    if unknown:
        raise SystemExit(f"{package}: listed in book/api/generate.py but not found: {unknown}")
    return [f"{package}.{n}" for n in order + [n for n in names if n not in order]]


def is_package(name: str) -> bool:
    return hasattr(importlib.import_module(name), "__path__")


def page_name(module: str) -> str:
    """The module's page under book/api/ (a layer's package: the layer's page)."""
    parts = module.split(".")
    return parts[1] if len(parts) == 2 else module


def reexported(module: str) -> list[str]:
    """The public names a module defines that its package imports, in the module's source order."""
    package = module.rsplit(".", 1)[0]
    exported = set(getattr(importlib.import_module(package), "__all__", []))
    m = importlib.import_module(module)
    own = [(n, v) for n, v in vars(m).items() if not n.startswith("_") and n in exported
           and getattr(v, "__module__", None) == module]
    def line(item):
        try:
            return inspect.getsourcelines(item[1])[1]
        except (TypeError, OSError):
            return 0
    return [n for n, _ in sorted(own, key=line)]


def automodule(module: str) -> str:
    package, short = module.rsplit(".", 1)
    lines = [f".. automodule:: {module}"]
    if short in DOCUMENTED_BY_PACKAGE.get(package, []):
        if module in NO_INDEX:
            lines.append("   :no-index:")
    else:
        lines += ["   :members:"] + [f"   {o}" for o in OPTIONS.get(module, [])]
    return "```{eval-rst}\n" + "\n".join(lines) + "\n```\n"


def table(names: list[str], current: str | None = None) -> str:
    """An autosummary table of ``names`` (relative to the page's module, or to ``current``)."""
    head = f".. currentmodule:: {current}\n\n" if current else ""
    return "```{eval-rst}\n" + head + ".. autosummary::\n\n" + "".join(f"   {n}\n" for n in names) + "```\n"


def relative(modules: list[str]) -> list[str]:
    """Modules named relative to their package (the current module of the page that lists them)."""
    return [m.rsplit(".", 1)[1] for m in modules]


def module_page(module: str) -> str:
    package, short = module.rsplit(".", 1)
    text = f"# `{module}`\n\n" + automodule(module)
    if short in DOCUMENTED_BY_PACKAGE.get(package, []):
        names = reexported(module)
        if names:
            # (the table is read in its package, where its names and the names their summaries cite are documented)
            text += (f"\nIts public names are imported by {{py:mod}}`{package}` and documented on its page:\n\n"
                     + table(names, current=package))
    if is_package(module):
        text += "\n## Its modules\n\n" + table(relative(submodules(module)))
    return text


def layer_page(layer: str) -> str:
    title, intro, _ = LAYERS[layer]
    package = f"gbcore.{layer}"
    return (f"(api-{layer})=\n# `{package}`: {title}\n\n{intro}\n\n" + automodule(package)
            + "\n## Its modules\n\nEach module has its page, which opens with the module's example.\n\n"
            + table(relative(submodules(package))))


def toc_entries(package: str, indent: str) -> str:
    text = ""
    for module in submodules(package):
        # (in the navigation a module is named relative to its package, under which it is listed: the full
        # names, all alike in their first words, would be cut off where they differ)
        text += f"{indent}- file: book/api/{page_name(module)}\n{indent}  title: {module.rsplit('.', 1)[1]}\n"
        if is_package(module):
            text += f"{indent}  sections:\n" + toc_entries(module, indent + "    ")
    return text


def toc_block() -> str:
    """The API reference's part of the table of contents: the reference, its layers, their modules."""
    text = TOC_ANCHOR + "        sections:\n"
    for layer in LAYERS:
        text += f"          - file: book/api/{layer}\n            sections:\n"
        text += toc_entries(f"gbcore.{layer}", "              ")
    return text


def pages() -> dict[Path, str]:
    """Every page this script writes, by path."""
    out = {API / f"{layer}.md": layer_page(layer) for layer in LAYERS}
    for layer in LAYERS:
        stack = submodules(f"gbcore.{layer}")
        while stack:
            module = stack.pop(0)
            out[API / f"{module}.md"] = module_page(module)
            if is_package(module):
                stack = submodules(module) + stack
    return out


def toc_text() -> str:
    """_toc.yml with its API part as this script writes it."""
    text = TOC.read_text()
    head, sep, _ = text.partition(TOC_ANCHOR)
    if not sep:
        raise SystemExit(f"_toc.yml: no line {TOC_ANCHOR.strip()!r} (the API reference's chapter, listed last)")
    return head + toc_block()


def main() -> int:
    written = pages()
    for old in API.glob("*.md"):
        if old not in written:
            old.unlink()
    for path, text in written.items():
        if not path.exists() or path.read_text() != text:
            path.write_text(text)
    TOC.write_text(toc_text())
    print(f"{len(written)} pages under {API.relative_to(ROOT)}/, _toc.yml updated")
    return 0


if __name__ == "__main__":
    sys.exit(main())
