"""Sphinx extension of the API reference: a deprecated alias is not an entry of its own.

An old name kept for old code (made by :func:`gbcore.model.film_models.deprecated_alias`, marked as PEP 702 marks a
deprecated object, with ``__deprecated__``) still imports and still works, with a DeprecationWarning naming its
new name; the reference documents only the new name, so that a reader meets one name per concept.
"""
from __future__ import annotations


def skip_deprecated(app, what, name, obj, skip, options):
    """Skip a member whose ``__deprecated__`` is set; leave every other decision to autodoc (checked in
    tests/test_api_examples.py)."""
    return True if getattr(obj, "__deprecated__", None) else None


def setup(app):
    app.connect("autodoc-skip-member", skip_deprecated)
    return {"parallel_read_safe": True, "parallel_write_safe": True}
