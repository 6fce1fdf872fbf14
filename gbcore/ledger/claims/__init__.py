"""Ledger claims, one module per chapter (see :mod:`gbcore.ledger`), listed here explicitly.

Each module declares its entries with :func:`gbcore.ledger.registry.claim`; the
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
