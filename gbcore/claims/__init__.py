"""Ledger claims, one module per chapter (see :mod:`gbcore.ledger`).

Each module declares its entries with :func:`gbcore.ledger.claim`; the module
names are the keys of :data:`gbcore.ledger.CHAPTERS`.
"""
