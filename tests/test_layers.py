"""The package's layers import only downward, and the heavy or optional libraries stay in their layer.

Every ``import`` statement of every module (at module level or inside a
function) is read from the source with :mod:`ast`, relative imports resolved,
and checked against the order theory < model < thesis < verify < ledger <
views < cli.
"""
import ast
from pathlib import Path

import pytest

PACKAGE = Path(__file__).resolve().parents[1] / "gbcore"
#: the layers, lowest first; a module may import its own layer and those below it
LAYERS = ("theory", "model", "thesis", "verify", "ledger", "views", "cli")
#: third-party modules allowed only in some layers
ONLY_IN = {"matplotlib": {"views"}, "ipywidgets": {"views"}, "IPython": {"views"}, "ross": {"verify"},
           "sympy": {"verify"}}


def _modules():
    for path in sorted(PACKAGE.rglob("*.py")):
        rel = path.relative_to(PACKAGE.parent).with_suffix("")
        parts = list(rel.parts)
        if parts[-1] == "__init__":
            parts = parts[:-1]
        yield ".".join(parts), path


def _imports(name: str, path: Path):
    """(imported module, line) for every import in the file; relative imports made absolute."""
    tree = ast.parse(path.read_text(), str(path))
    package = name.split(".") if path.name == "__init__.py" else name.split(".")[:-1]
    for node in ast.walk(tree):
        if isinstance(node, ast.Import):
            for a in node.names:
                yield a.name, node.lineno
        elif isinstance(node, ast.ImportFrom):
            if node.level:
                base = package[:len(package) - (node.level - 1)]
                mod = ".".join(base + ([node.module] if node.module else []))
            else:
                mod = node.module or ""
            if node.module is None:                       # "from .. import x": x is a module of that package
                for a in node.names:
                    yield f"{mod}.{a.name}", node.lineno
            else:
                yield mod, node.lineno


def _layer(module: str) -> str | None:
    parts = module.split(".")
    if parts[0] != "gbcore" or len(parts) < 2:
        return None
    return parts[1] if parts[1] in LAYERS else None


MODULES = list(_modules())


def test_every_module_belongs_to_a_layer():
    loose = [m for m, _ in MODULES if m not in ("gbcore", "gbcore.__main__") and _layer(m) is None]
    assert loose == [], f"modules outside the layers: {loose}"


@pytest.mark.parametrize("module,path", MODULES, ids=[m for m, _ in MODULES])
def test_imports_only_downward(module, path):
    own = _layer(module)
    if own is None:                      # gbcore/__init__ (the front door) and __main__ may import any layer
        return
    bad = []
    for imported, line in _imports(module, path):
        layer = _layer(imported)
        if layer is not None and LAYERS.index(layer) > LAYERS.index(own):
            bad.append(f"line {line}: {imported} ({layer}) from {own}")
        top = imported.split(".")[0]
        if top in ONLY_IN and own not in ONLY_IN[top]:
            bad.append(f"line {line}: {imported} outside {sorted(ONLY_IN[top])}")
    assert bad == [], f"{module} imports upward or out of place:\n" + "\n".join(bad)


def test_the_rule_catches_an_upward_import(tmp_path):
    """The checker itself: a theory module that imports the model layer is caught."""
    fake = tmp_path / "gbcore" / "theory" / "bad.py"
    fake.parent.mkdir(parents=True)
    fake.write_text("from ..model import units\nimport matplotlib.pyplot as plt\n")
    found = list(_imports("gbcore.theory.bad", fake))
    assert ("gbcore.model", 1) in found and ("matplotlib.pyplot", 2) in found
    assert LAYERS.index(_layer("gbcore.model")) > LAYERS.index(_layer("gbcore.theory.bad"))
