"""Ledger claims, one module per chapter (see :mod:`gbcore.ledger`), listed here explicitly.

Each module declares its entries with :func:`gbcore.ledger.registry.claim`; the
module names are the keys of :data:`gbcore.ledger.registry.CHAPTERS`.
Importing this package registers every claim.
"""
from . import ausman, design, film, orings, reynolds, rig, ross, stability  # noqa: F401

#: the claim modules, in book order (the keys of CHAPTERS)
MODULES = (design, film, reynolds, stability, orings, rig, ausman, ross)
