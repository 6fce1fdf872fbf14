"""The validity map: the full film's first onset against the linearized one, and where the gap passes a size."""
import math

import pytest

from gbcore.cli import validity as cli_validity
from gbcore.verify import full_film as ff
from gbcore.verify import validity_map as vm


def _point(eps, gap, ps=5.0):
    lam = 1.0
    return vm.ValidityPoint(ps, 0.2, 10.0, 10.0, lam, lam * (1 + gap / 100), 0.4, 0.4, eps, eps, gap, True)


def test_crossing_interpolates_between_neighbours_in_eps0():
    m = vm.ValidityMap(tuple(_point(e, g) for e, g in ((0.3, 7.0), (0.1, 1.0), (0.2, 3.0), (0.4, 12.0))), (48, 12))
    assert m.crossing(5.0) == pytest.approx(0.25)
    assert m.crossing(10.0) == pytest.approx(0.36)
    assert math.isinf(m.crossing(20.0))
    assert m.largest_agreeing(5.0) == 0.2
    d = m.as_dict()
    assert d["crossing_eps0"]["5"] == pytest.approx(0.25) and d["crossing_eps0"].get("20") is None
    text = cli_validity.fmt(d)
    assert "first reaches 5 % at ε0 = 0.250" in text


def test_the_design_point_is_the_design_bearings_full_film_threshold():
    (p,) = vm.bearing_points(5.0, 0.2, ((10.0, 10.0),))
    ref = ff.design_threshold()
    assert p.complete
    assert p.lambda_full == pytest.approx(ref.compressibility, rel=1e-6)
    assert p.gap_percent == pytest.approx(ref.gap_percent, rel=1e-4)
    assert p.eccentricity_full == pytest.approx(ref.eccentricity, rel=1e-6)
