"""Sphinx extension of the API reference: signatures and values as a reader reads them.

- A parameter whose name starts with an underscore (a dataclass's private cache, ``_cache=<factory>``) is
  internal: it is left out of the signature drawn for the reader.
- A module constant whose value prints longer than :data:`LONGEST_VALUE` characters (the design bearing dumped
  as ``Bearing(diameter=0.0254, ... viscosity=1.8064264108101107e-05 ...)``) is shown by its name and docstring
  alone; a short one (``MAX_COMPRESSIBILITY = 10000.0``) keeps its value.

- A one-line summary in a table of modules or names is the first sentence of a docstring: "Fig." and "eq."
  (and their plurals, "ch." and "cf.") do not end it ("Synchronous whirl speeds (Fig. 3.4.11) ..." was cut to
  "Synchronous whirl speeds (Fig.").

Defaults are drawn as written in the source (``bearing=DESIGN_BEARING``: ``autodoc_preserve_defaults`` in
_config.yml), not as the repr of the object they name.
"""
from __future__ import annotations

from sphinx.ext import autosummary
from sphinx.ext.autodoc import DataDocumenter
from sphinx.util.inspect import object_description

#: the longest value of a module constant drawn beside its name
LONGEST_VALUE = 60
#: abbreviations that end no sentence of a summary (added to autosummary's own: "e.g.", "i.e.", "et al.")
ABBREVIATIONS = ("Fig.", "Figs.", "fig.", "figs.", "eq.", "eqs.", "Eq.", "Eqs.", "ch.", "cf.", "App.", "No.")


def parameters(signature: str) -> list[str]:
    """The top-level comma-separated pieces of ``"(a, b=f(1, 2), *, c=[1, 2])"`` (brackets and quotes nest)."""
    inner, out, depth, start, quote = signature.strip()[1:-1], [], 0, 0, ""
    for i, ch in enumerate(inner):
        if quote:
            quote = "" if ch == quote and inner[i - 1] != "\\" else quote
        elif ch in "'\"":
            quote = ch
        elif ch in "([{":
            depth += 1
        elif ch in ")]}":
            depth -= 1
        elif ch == "," and depth == 0:
            out.append(inner[start:i].strip())
            start = i + 1
    tail = inner[start:].strip()
    return out + ([tail] if tail else [])


def public_signature(signature: str) -> str:
    """``signature`` without its parameters named with a leading underscore."""
    kept = [p for p in parameters(signature) if not p.lstrip("*").startswith("_")]
    if kept and kept[-1] == "*":            # (a bare * left with no keyword after it)
        kept.pop()
    return "(" + ", ".join(kept) + ")"


def _process_signature(app, what, name, obj, options, signature, return_annotation):
    if signature and "_" in signature:
        return public_signature(signature), return_annotation
    return None


class ShortValueDataDocumenter(DataDocumenter):
    """A module constant with its value beside its name only when the value is short."""

    priority = DataDocumenter.priority + 1

    def should_suppress_value_header(self) -> bool:
        if super().should_suppress_value_header():
            return True
        try:
            return len(object_description(self.object)) > LONGEST_VALUE
        except Exception:
            return False


def setup(app):
    # (autosummary reads the tuple when it extracts each summary: extending it here is enough)
    autosummary.WELL_KNOWN_ABBREVIATIONS = tuple(dict.fromkeys(autosummary.WELL_KNOWN_ABBREVIATIONS + ABBREVIATIONS))
    app.connect("autodoc-process-signature", _process_signature)
    app.add_autodocumenter(ShortValueDataDocumenter, override=True)
    return {"parallel_read_safe": True, "parallel_write_safe": True}
