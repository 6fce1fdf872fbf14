"""Every tolerance of a quantitative ledger row is accounted for by the reason the row gives for it.

A row's ``why`` names where its allowed gap comes from: the precision the thesis printed its number
to (half a unit of the last printed digit), an uncertainty it states (``±0.5 %``, ``±2,500 rpm``,
``moves it by < 0.0003``, ``about 4e-4``), the thesis' own "about N" (a unit of N's last digit), or
an exact value (round-off only).  The tolerance may
not exceed the sum of what the reason names; a tolerance loosened without a new reason fails here.
(The rows' numbers are not computed: this reads the declarations only.)
"""
from __future__ import annotations

import math
import re

import pytest

from gbcore import ledger


def _numbers(thesis) -> list[float] | None:
    """The thesis value(s) of a quantitative row, or None for a sentence or an identity."""
    if isinstance(thesis, bool) or thesis is None or isinstance(thesis, str):
        return None
    if isinstance(thesis, (int, float)):
        return [float(thesis)]
    if isinstance(thesis, (list, tuple)) and thesis and all(isinstance(x, (int, float)) for x in thesis):
        return [float(x) for x in thesis]
    return None


ROWS = [c for c in ledger.declared() if _numbers(c.thesis) is not None and c.tolerance is not None]

_NUM = r"(\d[\d,]*(?:\.\d+)?(?:e[-+]?\d+)?)"


def _half_unit_decimals(x: float) -> float:
    """Half a unit of the last decimal of ``x`` as written shortest (0.45 -> 0.005, 2.0 -> 0.05)."""
    text = repr(float(x))
    decimals = len(text.split(".")[1]) if "." in text and "e" not in text else 0
    return 0.5 * 10.0 ** -decimals


def reason_allows(c) -> float:
    """The largest gap the row's reason accounts for, in the row's own tolerance kind (``inf`` never)."""
    values = _numbers(c.thesis)
    scale = max(abs(v) for v in values)
    quoted = re.compile(r"(?:^|(?<=[\s(]))'[^']*'(?=[\s,.;:)]|$)")
    words = " ".join(quoted.findall(c.why.lower()))
    why = quoted.sub("", c.why.lower())      # the thesis' own words quoted in the reason are not uncertainties
    relative = c.tolerance_kind == "relative"

    def gap(absolute: float) -> float:
        return absolute / scale if relative else absolute

    def percent(p: float) -> float:
        # a percentage is relative in a relative row; in an absolute one, of the value (points for a fraction)
        return p / 100.0 if relative else p / 100.0 * max(scale, 1.0)

    total = 0.0
    for m in re.finditer(r"(?:about|approximately|around)\D{0,8}?(\d+(?:\.(\d+))?)\s*(%|per cent)?", words):
        unit = 10.0 ** -len(m.group(2) or "")                 # 'about 15 per cent': ±1 %; 'approximately 0.6': ±0.1
        total += percent(unit) if m.group(3) else gap(unit)
    for m in re.finditer(r"(±|<|~|about|by)\s*" + _NUM + r"\s*(%|per cent)?", why):
        x = float(m.group(2).replace(",", ""))
        total += percent(x) if m.group(3) else gap(x)
    for m in re.finditer(r"(?<![±<~\d.])\b" + _NUM + r"\s*(%|per cent)", why):     # "10 %" with no sign
        total += percent(float(m.group(1).replace(",", "")))
    for m in re.finditer(r"(?<![±<~\d.])\b(\d(?:\.\d+)?e[-+]?\d+)", why):        # "1e-4 relative", "(~3e-5)"
        total += float(m.group(1)) if not relative or "relative" in why else gap(float(m.group(1)))
    for m in re.finditer(r"(\d) decimals?", why):
        total += gap(0.5 * 10.0 ** -int(m.group(1)))
    for m in re.finditer(r"(\d)(?:-\d)? (?:significant )?figures?", why):
        digits = int(m.group(1))
        total += max(gap(0.5 * 10.0 ** (math.floor(math.log10(abs(v))) - digits + 1)) for v in values if v)
    if "half a printed digit" in why:
        total += max(gap(_half_unit_decimals(v)) for v in values)
    if re.search(r"\bexact\b|round-off", why):
        total += 1e-12
    return total


def test_the_reasons_are_read():
    assert len(ROWS) >= 40
    q = next(c for c in ROWS if c.id == "design.Q")          # "±0.2 %" and "±0.5 %"
    assert reason_allows(q) == pytest.approx(0.002 + 0.005 + 0.5 / 524.9)   # and the "3 significant figures"
    zeta = next(c for c in ROWS if c.id == "design.damping_fraction_kp1_cp10")   # 'about 15 per cent'
    assert reason_allows(zeta) == pytest.approx(0.01)


#: rows whose tolerance is wider than anything their reason names (found by this test; the reasons or the
#: tolerances are for the rows' authors to mend): strict, so that a mended row must leave this list
UNACCOUNTED = {
    "stability.printout.kp10.threshold": "0.002 against < 0.0003 + about 0.0004 (+ 0.0005 for ε0's 3 decimals)",
    "stability.printout.kp4.threshold": "0.005 against < 0.0003 + about 0.003 (+ 0.0005 for ε0's 3 decimals)",
    "rig.conical_to_translational": "0.02 against ratios printed to 2 decimals (0.005)",
}


@pytest.mark.parametrize("c", [pytest.param(c, marks=pytest.mark.xfail(strict=True, reason=UNACCOUNTED[c.id]))
                               if c.id in UNACCOUNTED else c for c in ROWS], ids=[c.id for c in ROWS])
def test_a_tolerance_never_exceeds_what_its_reason_accounts_for(c):
    allowed = reason_allows(c)
    assert c.tolerance <= allowed * (1 + 1e-9), (c.id, c.tolerance, c.tolerance_kind, allowed, c.why)
