"""Ledger claims, one module per chapter (see :mod:`gbcore.ledger`), listed here explicitly.

Each module declares its entries as tables of claims: a tuple of
``gbcore.ledger.registry.row`` records, one per claim, registered in order by
``gbcore.ledger.registry.declare`` with the keywords of :func:`gbcore.ledger.registry.claim`
that the table shares (its chapter, and a kind or a verdict where every row has it).  The
module names are the keys of :data:`gbcore.ledger.registry.CHAPTERS`, except that the
verification chapter (``"verify"``) holds both :mod:`.ross` and :mod:`.verify`.
Importing this package registers every claim.

Examples
--------
>>> from gbcore.ledger.claims import MODULES
>>> [m.__name__.rsplit(".", 1)[1] for m in MODULES]
['design', 'film', 'reynolds', 'stability', 'orings', 'rig', 'ausman', 'ross', 'verify']
"""
from . import ausman, design, film, orings, reynolds, rig, ross, stability, verify  # noqa: F401

#: the claim modules, in book order
MODULES = (design, film, reynolds, stability, orings, rig, ausman, ross, verify)
