"""A bearing analysed over the values of one quantity: :func:`~gbcore.model.sweep.sweep` and its
:class:`~gbcore.model.sweep.Sweep`.

The quantity is a field of :class:`gbcore.model.bearing.Bearing` (``clearance``,
``supply_gauge_pressure``, ...) or the support's ``support_stiffness`` (N/m) or
``support_damping`` (N s/m); each point is exactly :func:`gbcore.model.analysis.analyse`
of the bearing with that one value changed.  Points that share their film (a
change of the support alone) share its impedance grid, built once.

For example:

The rig bearing (its O-rings give 4,063 N s/m) with less and more support damping:

>>> import gbcore
>>> b = gbcore.Bearing.from_toml("examples/rig.toml")
>>> s = gbcore.sweep(b, speed_rpm=30000, support_damping=[2000.0, 8000.0])
>>> f = s.to_frame()
>>> list(f.columns[:4])
['support_damping', 'first_onset_rpm', 'searched_to_rpm', 'stable']
>>> [round(x) for x in f["first_onset_rpm"]], list(f["stable"]), list(f["searched_to_rpm"])
([29550, 35648], [False, True], [100000.0, 100000.0])

Examples
--------
>>> from gbcore.model.bearing import Bearing
>>> from gbcore.model.sweep import sweep
>>> # N s/m
>>> s = sweep(Bearing.from_toml("examples/rig.toml"), speed_rpm=30000,
...           support_damping=[2000.0, 4000.0])
>>> [round(a.first_onset_rpm) for a in s.analyses]
[29550, 35301]
"""
from __future__ import annotations

from dataclasses import dataclass, fields, replace

from .analysis import Analysis, analyse
from .bearing import Bearing, Support

__all__ = ["sweep", "Sweep", "SUPPORT_QUANTITIES"]

#: the support's quantities a sweep may vary (SI: N/m and N s/m), besides the bearing's own fields
SUPPORT_QUANTITIES = {"support_stiffness": "stiffness", "support_damping": "damping"}
#: the fields of a bearing a sweep does not vary (not numbers of the bearing; the speed is the sweep's own argument)
_NOT_SWEPT = ("support", "gas", "title", "note", "source", "unit_system", "speed_rpm")


@dataclass(frozen=True)
class Sweep:
    """One bearing analysed at each value of one quantity (:func:`sweep`).

    Attributes
    ----------
    quantity : str
        The quantity varied (a field of :class:`~gbcore.model.bearing.Bearing`, or ``support_stiffness`` /
        ``support_damping``), in SI.
    values : tuple
        Its values, one per point.
    analyses : tuple of Analysis
        :func:`~gbcore.model.analysis.analyse` at each value.
    speed_rpm : float or None
        The operating speed of every point.

    Examples
    --------
    >>> import gbcore
    >>> b = gbcore.Bearing.from_toml("examples/rig.toml")
    >>> s = sweep(b, speed_rpm=30000, supply_gauge_pressure=[2.5e5, 3.5e5])      # Pa gauge
    >>> s.quantity, len(s.analyses), s.analyses[1] == gbcore.analyse(b.with_(supply_gauge_pressure=3.5e5),
    ...                                                               speed_rpm=30000)
    ('supply_gauge_pressure', 2, True)
    """

    quantity: str
    values: tuple
    analyses: tuple
    speed_rpm: float | None = None

    def rows(self) -> list[dict]:
        """One dict per value: the value, ``first_onset_rpm`` (None: no onset up to ``searched_to_rpm``),
        ``searched_to_rpm``, ``stable`` and ``margin_rpm``/``margin_percent`` at the operating speed (None
        without one), the onset's whirl frequency (Hz) and mode, and ``valid``."""
        out = []
        for v, a in zip(self.values, self.analyses):
            t, op = a.first_onset, a.verdict
            out.append({self.quantity: v, "first_onset_rpm": a.first_onset_rpm, "searched_to_rpm": a.searched_to_rpm,
                        "stable": None if op is None else op.stable,
                        "margin_rpm": None if op is None else op.margin_rpm,
                        "margin_percent": None if op is None else op.margin_percent,
                        "whirl_frequency_hz": None if t is None else t.whirl_frequency_hz,
                        "mode": None if t is None else t.mode, "valid": a.valid})
        return out

    def to_frame(self):
        """:meth:`rows` as a :class:`pandas.DataFrame`, one row per value (None in a number column as NaN)."""
        import pandas as pd

        frame = pd.DataFrame(self.rows())
        for column in ("first_onset_rpm", "searched_to_rpm", "margin_rpm", "margin_percent", "whirl_frequency_hz"):
            frame[column] = frame[column].astype(float)          # None (no onset, no speed) as NaN
        return frame

    def plot(self, ax=None):
        """The first onset speed against the quantity (pandas' plotting, on matplotlib); returns the Axes.

        The top of the search is drawn dashed: a value with no onset up to it has no point.
        """
        frame = self.to_frame()
        ax = frame.plot(x=self.quantity, y="first_onset_rpm", marker="o", ax=ax, label="first onset")
        frame.plot(x=self.quantity, y="searched_to_rpm", style="--", color="0.6", ax=ax, label="top of the search")
        if self.speed_rpm is not None:
            ax.axhline(self.speed_rpm, color="k", lw=0.8, label="operating speed")
        ax.set_ylabel("speed, rpm")
        ax.legend()
        return ax


def _point(bearing: Bearing, quantity: str, value) -> Bearing:
    if quantity in SUPPORT_QUANTITIES:
        s = bearing.support
        support = replace(s, **{SUPPORT_QUANTITIES[quantity]: value},
                          label=f"{s.label}, {quantity.replace('_', ' ')} {value:g}" if s.label else "")
        return bearing.with_(support=support)
    return bearing.with_(**{quantity: value})


def sweep(bearing: Bearing, speed_rpm: float | None = None, **quantity) -> Sweep:
    """The bearing analysed at each value of one quantity (see the module's introduction).

    Parameters
    ----------
    bearing : Bearing
    speed_rpm : float, optional
        The operating speed of every point (default the bearing's).
    **quantity
        Exactly one ``name=values``: a field of :class:`~gbcore.model.bearing.Bearing` or
        ``support_stiffness`` / ``support_damping``, with an iterable of its values (SI, or pint Quantities
        where the bearing takes them).

    Returns
    -------
    Sweep
        Point by point equal to :func:`~gbcore.model.analysis.analyse` of the changed bearing.

    Examples
    --------
    >>> import gbcore
    >>> b = gbcore.Bearing.from_toml("examples/rig.toml")
    >>> f = sweep(b, speed_rpm=30000, support_stiffness=[2.0e6, 2.0e7]).to_frame()     # N/m
    >>> [round(x) for x in f["first_onset_rpm"]], list(f["stable"])   # the softer support whirls later
    ([63226, 22824], [True, False])
    >>> sweep(b, colour=[1])  # doctest: +ELLIPSIS
    Traceback (most recent call last):
    ...
    ValueError: quantity must be one of ['diameter', ...]; got 'colour'
    """
    if not isinstance(bearing, Bearing):
        raise ValueError(f"bearing must be a Bearing; got {type(bearing).__name__}")
    names = tuple(f.name for f in fields(Bearing) if f.name not in _NOT_SWEPT) + tuple(SUPPORT_QUANTITIES)
    if len(quantity) != 1:
        raise ValueError(f"sweep takes exactly one quantity, one of {list(names)}; got {sorted(quantity)}")
    (name, values), = quantity.items()
    if name not in names:
        raise ValueError(f"quantity must be one of {list(names)}; got {name!r}")
    values = tuple(values) if not isinstance(values, str) else (values,)
    if not values:
        raise ValueError(f"{name} needs at least one value")
    if name in SUPPORT_QUANTITIES and bearing.support.rigid and name == "support_damping":
        raise ValueError("support_damping of a rigid support does nothing: give support_stiffness too")
    analyses: list[Analysis] = [analyse(_point(bearing, name, v), speed_rpm=speed_rpm) for v in values]
    return Sweep(name, values, tuple(analyses), speed_rpm if speed_rpm is not None else bearing.speed_rpm)
