"""Start-up that does not depend on the shell: the environment carries its byte-code, and the command line
imports scipy only where a computation uses it."""
from __future__ import annotations

import importlib.util
import os
import subprocess
import sys

from tests.helpers import ROOT


def _importers(importtime: str) -> dict[str, str]:
    """{module: the module that imported it} from the output of ``python -X importtime`` (nesting by indent)."""
    rows = []
    for line in importtime.splitlines():
        if not line.startswith("import time:") or "|" not in line or line.rstrip().endswith("imported package"):
            continue
        name = line.split("|")[2]
        stripped = name.lstrip()
        if stripped == "imported package":
            continue
        rows.append(((len(name) - len(stripped)) // 2, stripped.strip()))
    parent = {}
    # a module is printed after everything it imported; its importer is the next row printed one level up
    for i, (depth, name) in enumerate(rows):
        parent[name] = next((n for d, n in rows[i + 1:] if d < depth), "")
    return parent


def test_importers_of_an_importtime_log():
    log = "\n".join(["import time:   1 |   1 |     scipy._lib", "import time:   2 |   3 |   scipy",
                     "import time:   1 |   4 | numba", "import time:   1 |   1 |   scipy.optimize",
                     "import time:   1 |   2 | gbcore.theory.bad"])
    assert _importers(log) == {"scipy._lib": "scipy", "scipy": "numba", "numba": "", "scipy.optimize":
                               "gbcore.theory.bad", "gbcore.theory.bad": ""}


def test_every_command_module_imports_scipy_only_through_numba():
    """Importing every subcommand's module (all a command does before it computes) brings in scipy only through
    numba (which checks scipy's version and links its BLAS): no gbcore module imports scipy at module level on the
    command line's path; the solvers import it inside the functions that use it."""
    code = ("import gbcore.cli as c\n"
            "for name in c.SUBCOMMANDS:\n"
            "    c._module(name)\n"
            "import gbcore.theory.stability, gbcore.model.analysis\n")
    r = subprocess.run([sys.executable, "-X", "importtime", "-c", code], capture_output=True, text=True, cwd=ROOT,
                       timeout=120)
    assert r.returncode == 0, r.stderr[-2000:]
    parent = _importers(r.stderr)
    assert any(m.startswith("gbcore.") for m in parent), "the log was not parsed"
    direct = sorted(f"{p} imports {m}" for m, p in parent.items()
                    if m.split(".")[0] == "scipy" and p.split(".")[0] not in ("scipy", "numba"))
    assert not direct, direct


def test_the_environment_holds_the_byte_code_of_its_packages():
    """`make env` installs byte-code (uv --compile-bytecode, compileall): with PYTHONDONTWRITEBYTECODE set, a process
    still reads scipy and numba compiled instead of compiling them from source."""
    for name in ("scipy", "scipy.optimize", "scipy.sparse", "numba", "numba.core.typing", "numpy", "pint"):
        source = importlib.util.find_spec(name).origin
        assert os.path.exists(importlib.util.cache_from_source(source)), f"{name}: no byte-code beside {source}"
