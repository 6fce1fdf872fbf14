"""Input checks shared by the solvers: a bad value is a ValueError naming the parameter, its value and the valid range."""
from __future__ import annotations

import math

import numpy as np


def check_number(name: str, value, *, low: float = 0.0, low_open: bool = False, allow_inf: bool = False) -> float:
    """``value`` as a float, or ValueError unless it is a finite number >= ``low`` (> ``low`` if ``low_open``).

    ``allow_inf`` admits +∞ (a rigid support, for example).
    """
    if isinstance(value, bool) or not isinstance(value, (int, float, np.floating, np.integer)):
        raise ValueError(f"{name} must be a number; got {value!r}")
    v = float(value)
    if math.isnan(v) or (math.isinf(v) and not allow_inf):
        raise ValueError(f"{name} must be finite; got {value!r}")
    if v < low or (low_open and v == low):
        rng = f"> {low:g}" if low_open else f">= {low:g}"
        raise ValueError(f"{name} must be {rng}; got {value!r} (valid range: {rng})")
    return v


def check_range(name: str, rng) -> tuple[float, float]:
    """A window (low, high) of positive numbers with low < high, or ValueError naming ``name``."""
    try:
        lo, hi = (float(x) for x in rng)
    except (TypeError, ValueError):
        raise ValueError(f"{name} must be a pair (low, high); got {rng!r}") from None
    if not (math.isfinite(lo) and math.isfinite(hi)) or lo <= 0.0 or hi <= lo:
        raise ValueError(f"{name} must satisfy 0 < low < high; got {rng!r}")
    return lo, hi
