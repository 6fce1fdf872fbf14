"""The full film's threshold checked in time: the growth sign of transient orbits bisected in Λ."""
import pytest

from gbcore.verify import full_film as ff
from gbcore.verify import orbit_threshold as ot


def test_orbit_thresholds_agree_with_the_full_film_not_the_linearization():
    design, rig = ot.orbit_cross_check()
    for r in (design, rig):
        a, b = r.bracket
        assert b / a <= 1.02 + 1e-12 and a <= r.compressibility <= b
        assert [g < 0 for lam, g in r.orbits if lam <= a] == [True] * sum(lam <= a for lam, _ in r.orbits)
        assert abs(r.gap_percent) < 2.0                       # orbit against the full film, same grid
    assert rig.eccentricity > 0.3
    # at ε₀ ≈ 0.31 the orbits side with the full film: the linearized threshold is more than 5 % off
    assert abs(rig.linearized_gap_percent) > 5.0
    assert rig.as_dict()["lambda_orbit"] == rig.compressibility


def test_a_bracket_without_a_sign_change_is_refused():
    with pytest.raises(ValueError, match="bracket"):
        ot.orbit_threshold(ff.design_case(), bracket=(1.1, 1.2))
    with pytest.raises(ValueError, match="decaying to growing"):
        ot.orbit_threshold(ff.design_case(), bracket=(0.99, 1.05))
