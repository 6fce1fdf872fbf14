"""One home for the fields of a point of the (Λ, γ) plane, and the records that compose a record instead of
copying its fields.

A threshold's fields are declared once, by :class:`gbcore.theory.stability.Threshold`; a place in the
(Λ, γ) plane that is not a threshold (where a search failed, a row of the thesis' printout, a film
evaluated there) by :class:`PlanePoint`.  A record that adds its own fields to one of them holds it as a
field and shows its fields as read-only attributes through :func:`composes` (``record.gamma`` is
``record.threshold.gamma``), so that no second class declares ``compressibility`` and ``gamma``
(``tests/theory/stability/test_records.py`` holds it).

For example:

>>> from dataclasses import dataclass
>>> @composes("point", PlanePoint)
... @dataclass(frozen=True)
... class Marked:
...     point: PlanePoint
...     label: str
>>> m = Marked(PlanePoint(1.5, 0.4), "here")
>>> m.compressibility, m.gamma, m.label
(1.5, 0.4, 'here')

Examples
--------
>>> from gbcore.theory.stability.records import PlanePoint
>>> p = PlanePoint(compressibility=1.1, gamma=0.48)
>>> p.compressibility, p.gamma
(1.1, 0.48)
"""
from __future__ import annotations

from dataclasses import dataclass, fields

__all__ = ["PlanePoint", "composes"]


@dataclass(frozen=True)
class PlanePoint:
    """A point of the (Λ, γ) plane that is not a threshold.

    Attributes
    ----------
    compressibility : float
        Λ = :math:`6μω/p_a (R/C)^2` (nomenclature).
    gamma : float or None
        γ = ν/ω, the whirl frequency ratio (None where it is not known).

    Examples
    --------
    >>> PlanePoint(2.0, None)
    PlanePoint(compressibility=2.0, gamma=None)
    """

    compressibility: float
    gamma: float | None


def composes(attribute: str, record: type):
    """Class decorator: every field of the dataclass ``record`` read through the field ``attribute``.

    The class must not declare those fields itself.  When ``attribute`` holds None (no threshold found),
    each of them reads None.  A record that itself composes another shows that one's fields too.

    Examples
    --------
    >>> from dataclasses import dataclass
    >>> @composes("point", PlanePoint)
    ... @dataclass(frozen=True)
    ... class Maybe:
    ...     point: PlanePoint | None
    >>> Maybe(None).gamma is None, Maybe(PlanePoint(1.0, 0.5)).gamma
    (True, 0.5)
    """
    names = [f.name for f in fields(record)] + list(getattr(record, "_composed_fields", ()))

    def decorate(cls):
        for name in names:
            if name in cls.__dataclass_fields__:
                raise TypeError(f"{cls.__name__} declares {name!r}, a field of the {record.__name__} it holds")

            def get(self, _name=name):
                inner = getattr(self, attribute)
                return None if inner is None else getattr(inner, _name)

            setattr(cls, name, property(get, doc=f"``{attribute}.{name}``: a field of the ``{record.__name__}`` this record holds."))
        cls._composed_fields = tuple(names)
        return cls

    return decorate
