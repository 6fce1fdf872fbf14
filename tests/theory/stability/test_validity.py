"""Validity is judged over everything a search looks at, and a load the film cannot carry is never stable."""
from __future__ import annotations

import numpy as np
import pytest

import gbcore
from gbcore.theory import film
from gbcore.theory import stability as stab
from gbcore.theory.stability.validity import (MAX_CARRIED_ECCENTRICITY, check_load_carried, load_capacity,
                                              validity_along)
from gbcore.thesis.cases import DESIGN_ROTOR_MASS, design_groups
from tests.helpers import EXAMPLES, cli, cli_json

ROTOR = stab.SupportedRotor(DESIGN_ROTOR_MASS, 0.1, 10.0, 10.0)


def _film(load):
    return stab.LoadedFilm(design_groups().film_parameters(), load=load)


# --------------------------------------------------------------------------- 1. validity along the whole search

def test_a_search_that_finds_nothing_where_the_film_does_not_hold_is_not_valid():
    """W̄ = 2: ε0 is 0.65-0.73 on the whole speed line and no threshold is found: not valid, and it says where."""
    d = cli_json("threshold", "--load", "2")
    assert d["thresholds"] == [] and d["valid"] is False
    assert d["beyond_validity_lambda"] == [[0.2, 8.0]] and 0.7 < d["max_eps0"] < 0.75
    assert any("Λ in [0.2, 8]" in w and "whole window" in w for w in d["warnings"]), d["warnings"]
    text = cli("threshold", "--load", "2").stdout
    assert "NOT VALID" in text and "Λ in [0.2, 8]" in text and "does not hold there" in text
    m = cli_json("map", "--load", "2")
    assert m["valid"] is False and m["beyond_validity_lambda"] == [[0.1, 10.0]], m["warnings"]


def test_the_design_bearing_is_valid_along_its_search():
    d = cli_json("threshold")
    assert d["valid"] is True and d["beyond_validity_lambda"] == [] and d["max_eps0"] < film.VALID_ECCENTRICITY


def test_the_lines_reported_beyond_validity_are_exactly_those_with_eps0_above_the_bound():
    """A load whose ε0 crosses VALID_ECCENTRICITY inside the window: the run reported is the Λ lines where an
    independent evaluation of ε0 exceeds it, and the lines either side of it do not."""
    lf = _film(0.55)
    lam = np.geomspace(0.2, 8.0, 40)
    eps = lf.eccentricity(lam)
    assert eps.min() < film.VALID_ECCENTRICITY < eps.max()        # the bound is crossed inside the window
    v = validity_along(lf, lam)
    over = lam[eps > film.VALID_ECCENTRICITY]
    assert not v.valid and v.beyond == ((over.min(), over.max()),)
    assert v.max_eccentricity == pytest.approx(eps.max(), rel=1e-12)
    assert "part of the window" in v.warnings[0]
    search = stab.search_thresholds(lf, ROTOR, (0.2, 8.0))
    lo, hi = search.validity.beyond[0]
    assert lf.eccentricity(lo) > film.VALID_ECCENTRICITY and lf.eccentricity(hi) > film.VALID_ECCENTRICITY
    outside = lam[(lam < lo * (1 - 1e-9)) | (lam > hi * (1 + 1e-9))]
    assert np.all(lf.eccentricity(outside) <= film.VALID_ECCENTRICITY + 1e-3)


def test_the_python_api_says_where_validity_fails():
    a = gbcore.analyse(gbcore.Bearing.from_toml(EXAMPLES / "rig.toml"), speed_rpm=30000)
    assert a.valid is False
    assert any(w.startswith("for Λ in [") and "part of the window searched" in w for w in a.warnings), a.warnings
    s = stab.search_thresholds(_film(2.0), ROTOR, (0.2, 8.0))
    assert s.thresholds == () and s.complete and not s.validity.valid


# --------------------------------------------------------------------------- 2. a load the film cannot carry

def test_a_load_beyond_the_films_capacity_is_refused_with_the_capacity():
    lf = _film(1e6)
    with pytest.raises(ValueError, match=r"load W̄ = 1e\+06 cannot be carried .* W̄ = 25 at Λ = 8"):
        check_load_carried(lf, np.geomspace(0.2, 8.0, 9))
    # the capacity is the load at ε0 = 0.99, and just below it the load is carried
    cap = load_capacity(lf.params, 8.0)
    assert float(_film(cap).eccentricity(8.0)) == pytest.approx(MAX_CARRIED_ECCENTRICITY, abs=1e-9)
    check_load_carried(_film(0.999 * cap), [8.0])
    with pytest.raises(ValueError, match="cannot be carried"):
        check_load_carried(_film(1.001 * cap), [8.0])
    r = cli("threshold", "--load", "1e6")
    assert r.returncode == 2 and "--load" in r.stderr and "capacity, W̄ = 25" in r.stderr, r.stderr


def test_a_design_whose_load_the_film_cannot_carry_is_never_stable(tmp_path):
    from tests.cli.test_app_fuzz import design_file

    huge = design_file(tmp_path / "huge.toml", {"rotor.load": "1e6"})
    with pytest.raises(ValueError, match=r"rotor\.load.* = 68027.2 \(1e\+06 lbf\) cannot be carried .*capacity"):
        gbcore.analyse(gbcore.Bearing.from_toml(huge))
    # carried somewhere in a wide window, but not at the operating speed: refused there, never "stable"
    heavy = design_file(tmp_path / "heavy.toml", {"rotor.load": "150", "operation.max_speed": "1e6"})
    with pytest.raises(ValueError, match=r"at the operating speed, 30,000 rpm .* \(98.4 lbf\)"):
        gbcore.analyse(gbcore.Bearing.from_toml(heavy))
    r = cli("design", huge)
    assert r.returncode == 2 and "STABLE" not in r.stdout and "rotor.load" in r.stderr


@pytest.mark.parametrize("load_lbf", [2.85, 30.0, 60.0, 90.0])
def test_a_verdict_of_stable_rests_on_a_carried_load(tmp_path, load_lbf):
    from tests.cli.test_app_fuzz import design_file

    path = design_file(tmp_path / "d.toml", {"rotor.load": repr(load_lbf)})
    try:
        a = gbcore.analyse(gbcore.Bearing.from_toml(path))
    except ValueError as exc:
        assert "cannot be carried" in str(exc) or "cannot represent" in str(exc), exc
        return
    assert a.verdict.eccentricity <= MAX_CARRIED_ECCENTRICITY
