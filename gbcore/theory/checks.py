"""Every input check of gbcore, with one message format.

A bad value is a :class:`ValueError` whose message names the parameter, shows
the value and states the valid range::

    supply_pressure P̄s must be a number >= 1; got 0.5

Every layer uses these functions (the theory, the physical-units model, the
thesis' cases, the command line); the command line only maps parameter names
to its option names.  Numbers must be real numbers (``int``, ``float`` or a
numpy scalar, never ``bool`` or a string); arrays must hold finite numbers.

Examples
--------
>>> check_number("load W̄", 0.2, low=0.0, low_open=True)
0.2
>>> check_number("load W̄", -1.0, low=0.0, low_open=True)
Traceback (most recent call last):
...
ValueError: load W̄ must be a number > 0; got -1.0
>>> check_integer("increments m", 10)
10
>>> check_choice("feed", "orifice", ("orifice", "inherent"))
'orifice'
>>> check_range("lambda_range", (0.2, 8.0))
(0.2, 8.0)
"""
from __future__ import annotations

import math
from numbers import Integral, Real

import numpy as np

__all__ = ["describe", "check_number", "check_positive", "check_non_negative", "check_integer", "check_choice",
           "check_bool", "check_range", "check_array", "check_finite"]


def describe(low: float | None = None, high: float | None = None, low_open: bool = False,
             high_open: bool = False, kind: str = "a number", unit: str = "") -> str:
    """The valid range in words, e.g. ``"a number in [0, 1)"`` or ``"a number > 0 (rpm)"``.

    Examples
    --------
    >>> describe(0, 1, high_open=True)
    'a number in [0, 1)'
    >>> describe(low=0, low_open=True, unit="rpm")
    'a number > 0 (rpm)'
    >>> describe()
    'a finite number'
    """
    u = f" ({unit})" if unit else ""
    if low is not None and high is not None:
        return f"{kind} in {'(' if low_open else '['}{low:g}, {high:g}{')' if high_open else ']'}{u}"
    if low is not None:
        return f"{kind} {'>' if low_open else '>='} {low:g}{u}"
    if high is not None:
        return f"{kind} {'<' if high_open else '<='} {high:g}{u}"
    return f"a finite {kind[2:] if kind.startswith('a ') else kind}{u}"


def _is_real(value) -> bool:
    return isinstance(value, (Real, np.floating, np.integer)) and not isinstance(value, (bool, np.bool_))


def check_number(name: str, value, *, low: float | None = 0.0, high: float | None = None,
                 low_open: bool = False, high_open: bool = False, allow_inf: bool = False,
                 unit: str = "") -> float:
    """``value`` as a float, or ValueError unless it is a real number in the stated range.

    Parameters
    ----------
    name : str
        The parameter as the user knows it, with its thesis symbol (``"load W̄"``).
    value
        What was given.
    low, high : float or None
        Bounds (None: unbounded on that side).  The default ``low = 0`` makes
        a plain call a non-negativity check.
    low_open, high_open : bool
        Whether a bound itself is excluded.
    allow_inf : bool
        Admit +∞ (a rigid support, for example); NaN is never admitted.
    unit : str
        The unit, shown in the message.

    Returns
    -------
    float

    Examples
    --------
    >>> check_number("speed N", 3000, unit="rpm")
    3000.0
    >>> check_number("support stiffness K", float("inf"), allow_inf=True)
    inf
    >>> check_number("speed N", -1, unit="rpm")
    Traceback (most recent call last):
    ...
    ValueError: speed N must be a number >= 0 (rpm); got -1
    """
    rng = describe(low, high, low_open, high_open, unit=unit)
    if allow_inf:
        rng += " or inf"
    if not _is_real(value):
        raise ValueError(f"{name} must be {rng}; got {value!r}")
    v = float(value)
    if math.isnan(v) or (math.isinf(v) and not (allow_inf and v > 0)):
        raise ValueError(f"{name} must be {rng}; got {value!r}")
    if math.isinf(v):
        return v
    if low is not None and (v < low or (low_open and v == low)):
        raise ValueError(f"{name} must be {rng}; got {value!r}")
    if high is not None and (v > high or (high_open and v == high)):
        raise ValueError(f"{name} must be {rng}; got {value!r}")
    return v


def check_positive(name: str, value, unit: str = "") -> float:
    """``value`` as a float, or ValueError unless it is a finite number > 0.

    Examples
    --------
    >>> check_positive("clearance C", 1e-3, unit="in")
    0.001
    >>> check_positive("clearance C", 0, unit="in")
    Traceback (most recent call last):
    ...
    ValueError: clearance C must be a number > 0 (in); got 0
    """
    return check_number(name, value, low=0.0, low_open=True, unit=unit)


def check_non_negative(name: str, value, unit: str = "") -> float:
    """``value`` as a float, or ValueError unless it is a finite number ≥ 0.

    Examples
    --------
    >>> check_non_negative("eccentricity ε", 0)
    0.0
    >>> check_non_negative("eccentricity ε", -0.1)
    Traceback (most recent call last):
    ...
    ValueError: eccentricity ε must be a number >= 0; got -0.1
    """
    return check_number(name, value, low=0.0, unit=unit)


def check_finite(name: str, value) -> float:
    """``value`` as a float, or ValueError unless it is a finite real number (any sign).

    Examples
    --------
    >>> check_finite("offset x", -2)
    -2.0
    >>> check_finite("offset x", float("nan"))
    Traceback (most recent call last):
    ...
    ValueError: offset x must be a finite number; got nan
    """
    return check_number(name, value, low=None)


def check_integer(name: str, value, *, low: int = 1, high: int | None = None) -> int:
    """``value`` as an int, or ValueError unless it is a whole number (not a bool) in [low, high].

    Examples
    --------
    >>> check_integer("increments m", 10)
    10
    >>> check_integer("increments m", 2.0)
    Traceback (most recent call last):
    ...
    ValueError: increments m must be a whole number >= 1; got 2.0
    >>> check_integer("increments m", 20, high=12)
    Traceback (most recent call last):
    ...
    ValueError: increments m must be a whole number in [1, 12]; got 20
    """
    rng = describe(low, high, kind="a whole number")
    if isinstance(value, (bool, np.bool_)) or not isinstance(value, (Integral, np.integer)):
        raise ValueError(f"{name} must be {rng}; got {value!r}")
    v = int(value)
    if v < low or (high is not None and v > high):
        raise ValueError(f"{name} must be {rng}; got {value!r}")
    return v


def check_choice(name: str, value, choices) -> str:
    """``value`` unchanged, or ValueError unless it is one of ``choices``.

    Examples
    --------
    >>> check_choice("feed", "inherent", ("orifice", "inherent"))
    'inherent'
    >>> check_choice("feed", "jet", ("orifice", "inherent"))
    Traceback (most recent call last):
    ...
    ValueError: feed must be one of ['orifice', 'inherent']; got 'jet'
    """
    choices = tuple(choices)
    if not isinstance(value, str) or value not in choices:
        raise ValueError(f"{name} must be one of {list(choices)}; got {value!r}")
    return value


def check_bool(name: str, value) -> bool:
    """``value`` unchanged, or ValueError unless it is True or False.

    Examples
    --------
    >>> check_bool("choked_without_sqrt_k", np.bool_(False))
    False
    >>> check_bool("choked_without_sqrt_k", 1)
    Traceback (most recent call last):
    ...
    ValueError: choked_without_sqrt_k must be True or False; got 1
    """
    if not isinstance(value, (bool, np.bool_)):
        raise ValueError(f"{name} must be True or False; got {value!r}")
    return bool(value)


def check_range(name: str, rng, *, low: float = 0.0, low_open: bool = True,
                high: float | None = None, max_ratio: float | None = None) -> tuple[float, float]:
    """A window ``(lo, hi)`` of finite numbers with low < lo < hi (default: 0 < lo < hi), and hi ≤ ``high`` if given,
    or ValueError.

    With ``max_ratio`` (for a window searched on a geometric grid, whose size grows as log(hi/lo)), hi/lo must
    not exceed it either.

    Examples
    --------
    >>> check_range("lambda_range", (0.2, 8))
    (0.2, 8.0)
    >>> check_range("lambda_range", (0.2, 1e9), high=1e4)
    Traceback (most recent call last):
    ...
    ValueError: lambda_range must be a pair (LO, HI) with 0 < LO < HI <= 10000, both finite; got (0.2, 1000000000.0)
    >>> check_range("gamma_range", (1e-300, 1.5), max_ratio=1e13)
    Traceback (most recent call last):
    ...
    ValueError: gamma_range must be a pair (LO, HI) with 0 < LO < HI, HI/LO <= 1e+13, both finite; got (1e-300, 1.5)
    """
    bound = (f"{low:g} {'<' if low_open else '<='} LO < HI" + ("" if high is None else f" <= {high:g}")
             + ("" if max_ratio is None else f", HI/LO <= {max_ratio:g}"))
    try:
        lo, hi = rng
    except (TypeError, ValueError):
        raise ValueError(f"{name} must be a pair (LO, HI) with {bound}; got {rng!r}") from None
    if not (_is_real(lo) and _is_real(hi)):
        raise ValueError(f"{name} must be a pair (LO, HI) with {bound}; got {rng!r}")
    lo, hi = float(lo), float(hi)
    if (not (math.isfinite(lo) and math.isfinite(hi)) or lo < low or (low_open and lo == low) or hi <= lo
            or (high is not None and hi > high) or (max_ratio is not None and hi > max_ratio * lo)):
        raise ValueError(f"{name} must be a pair (LO, HI) with {bound}, both finite; got {rng!r}")
    return lo, hi


def check_array(name: str, value, *, low: float | None = 0.0, high: float | None = None,
                low_open: bool = False, high_open: bool = False) -> np.ndarray:
    """``value`` as a float ndarray, or ValueError unless every element is finite and in the range.

    Examples
    --------
    >>> check_array("compressibility Λ", [0.5, 2.0], high=1e4)
    array([0.5, 2. ])
    >>> check_array("compressibility Λ", np.geomspace(1.0, 1e5, 11), high=1e4)
    Traceback (most recent call last):
    ...
    ValueError: compressibility Λ must be a number or an array of numbers in [0, 10000]; got an array with 2 element(s) outside, e.g. 31622.8
    """
    rng = describe(low, high, low_open, high_open, kind="numbers")
    try:
        a = np.asarray(value, dtype=float)
    except (TypeError, ValueError):
        raise ValueError(f"{name} must be a number or an array of {rng}; got {value!r}") from None
    if isinstance(value, (bool, str)) or a.dtype.kind == "b":
        raise ValueError(f"{name} must be a number or an array of {rng}; got {value!r}")
    bad = ~np.isfinite(a)
    if low is not None:
        bad |= (a <= low) if low_open else (a < low)
    if high is not None:
        bad |= (a >= high) if high_open else (a > high)
    if np.any(bad):
        if a.ndim == 0:
            raise ValueError(f"{name} must be a number or an array of {rng}; got {float(a)!r}")
        # (a short array as the list of its numbers, not numpy's repr "array([5.e-01, 1.e+05])")
        shown = (repr([float(x) for x in a.flat]) if a.size <= 6 else
                 f"an array with {int(np.sum(bad))} element(s) outside, e.g. {float(a[bad].flat[0]):g}")
        raise ValueError(f"{name} must be a number or an array of {rng}; got {shown}")
    return a
