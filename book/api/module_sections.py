"""Sphinx extension of the API reference: a module docstring's numpydoc sections (``Examples``, ``Notes``, ...)
drawn as headings of the docstring, not as sections of the page.

numpydoc reads the sections of a function's or a class's docstring and draws each as a rubric; a module's
docstring it leaves as reStructuredText, where ``Examples`` over a line of dashes is a section of the page, with
its own target: every module page would declare a target named ``examples`` (a duplicate label, an error of the
build).  Here those sections of a module docstring become rubrics too, as numpydoc draws them everywhere else;
a module's own headed sections (its ``Discretisation``, ...) stay sections of its page.
"""
from __future__ import annotations

import re

#: the numpydoc section names drawn as rubrics in a module docstring
NUMPYDOC_SECTIONS = ("Examples", "Notes", "References", "See Also", "Warnings")
_UNDERLINE = re.compile(r"^-{3,}\s*$")


def rubrics(lines: list[str]) -> list[str]:
    """The docstring's lines with each numpydoc section title (over its line of dashes) as a rubric.

    >>> rubrics(["Text.", "", "Examples", "--------", ">>> 1", "1"])
    ['Text.', '', '.. rubric:: Examples', '', '>>> 1', '1']
    >>> rubrics(["Discretisation", "--------------", "A grid."])
    ['Discretisation', '--------------', 'A grid.']
    """
    out: list[str] = []
    i = 0
    while i < len(lines):
        title = lines[i].strip()
        if title in NUMPYDOC_SECTIONS and i + 1 < len(lines) and _UNDERLINE.match(lines[i + 1]):
            out += [f".. rubric:: {title}", ""]
            i += 2
            continue
        out.append(lines[i])
        i += 1
    return out


def _module_docstring(app, what, name, obj, options, lines):
    if what == "module":
        lines[:] = rubrics(lines)


def setup(app):
    app.connect("autodoc-process-docstring", _module_docstring)
    return {"parallel_read_safe": True, "parallel_write_safe": True}
