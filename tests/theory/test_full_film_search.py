"""The full film searched on its own: windows with a full-film threshold and no linearized one, maps, bad input."""
import dataclasses

import numpy as np
import pytest

from gbcore.theory import full_film_search as fs
from gbcore.theory import reynolds_dynamic as rd
from gbcore.theory import stability as st
from gbcore.theory.reynolds import ReynoldsGrid
from gbcore.verify import full_film as ff
from tests.helpers import cli, cli_json

GAMMAS = (0.1, 0.8)
#: windows between each bearing's full-film onset and its linearized one (computed with both films):
#: the design bearing (full 0.9747 at ε₀ 0.12, linearized 0.9796) and the rig at 45 psig (full 0.5568 at
#: ε₀ 0.31, linearized 0.6064)
WINDOWS = {"design": (0.96, 0.978), "rig": (0.52, 0.59)}


def _case(name):
    return ff.design_case() if name == "design" else ff.rig_case()


@pytest.mark.parametrize("name", ["design", "rig"])
def test_a_window_with_a_full_film_threshold_and_no_linearized_one_finds_it(name):
    c = _case(name)
    window = WINDOWS[name]
    assert st.thresholds(st.LoadedFilm(c.params, load=c.load), c.rotor, window, GAMMAS) == []
    r = fs.search_full_film(c.params, c.rotor, window, GAMMAS, load=c.load)
    assert r.complete and r.seeded_only == ()           # found by the scan, not from a linearized seed
    assert len(r.thresholds) == 1
    t = r.thresholds[0]
    assert t.kind == "onset" and t.whirl == "forward" and t.extrapolated
    assert window[0] <= t.compressibility <= window[1]
    # the linearized counterpart lies outside the window, above the full film's threshold
    assert t.linearized_compressibility > window[1] and t.gap_percent > 0
    if name == "rig":
        assert t.eccentricity > 0.3
    # the same root as the linearized onset polished onto the full film (the former, seeded route)
    start = c.linearized_onset()
    ref = rd.converged_threshold(c.params, c.rotor, start, load=c.load)
    assert t.compressibility == pytest.approx(ref.compressibility, rel=1e-6)
    assert t.gamma == pytest.approx(ref.gamma, rel=1e-6)


def test_threshold_film_full_cli_finds_what_the_linearized_window_lacks():
    lo, hi = WINDOWS["design"]
    lin = cli_json("threshold", "--lambda-range", lo, hi)
    full = cli_json("threshold", "--film", "full", "--lambda-range", lo, hi)
    assert lin["thresholds"] == [] and lin["valid"]
    assert len(full["thresholds"]) == 1 and full["valid"]
    assert full["thresholds"][0]["lambda_linearized"] > hi


def test_a_root_without_linearized_counterpart_is_json_safe():
    t = rd.FullFilmThreshold.of(1.0, 0.5, "onset", "forward", "rotor", "lower", 0.0, 0.1, 0.0, float("nan"),
                             float("nan"), float("nan"), float("nan"), 1, (48, 12))
    d = t.as_dict()
    assert d["lambda_linearized"] is None and d["gap_percent"] is None


def test_a_window_the_full_film_cannot_carry_is_not_reported_as_empty():
    # the hydrodynamic design bearing cannot carry W̄ = 0.6 at these speeds (ε₀ would reach 1)
    p = dataclasses.replace(ff.design_case().params, supply_pressure=1.0, feeding_parameter=0.0)
    r = fs.search_full_film(p, ff.design_case().rotor, (0.05, 0.08), GAMMAS, load=0.6, grid=ReynoldsGrid(48, 12),
                            seed=False)
    assert not r.complete and r.undefined
    with pytest.raises(st.ThresholdSearchError, match="no load-carrying steady state"):
        rd.full_film_thresholds(p, ff.design_case().rotor, (0.05, 0.08), GAMMAS, load=0.6)


def test_the_map_is_the_point_by_point_thresholds():
    c = ff.design_case()
    kps = [5.0, 10.0, 40.0]
    window = (0.8, 1.6)
    m = fs.full_film_map(c.params, 524.9, 0.1, 10.0, kps, window, GAMMAS, load=c.load)
    assert m.complete and len(m.curves) == 1 and m.curves[0]["kp"] == kps
    for kp, lam, gam in zip(m.curves[0]["kp"], m.curves[0]["lambda"], m.curves[0]["gamma"]):
        rotor = st.SupportedRotor(524.9, 0.1, kp, 10.0)
        (t,) = rd.full_film_thresholds(c.params, rotor, window, GAMMAS, load=c.load)
        assert lam == pytest.approx(t.compressibility, rel=1e-6)
        assert gam == pytest.approx(t.gamma, rel=1e-6)


def test_map_film_full_cli():
    out = cli_json("map", "--film", "full", "--cp", "10", "--kp-range", "5", "20", "--kp-count", "2",
                   "--lambda-range", "0.8", "1.3", "--gamma-range", *map(str, GAMMAS), timeout=300)
    assert out["film"] == "full" and out["valid"] and len(out["points"]) == 2
    assert all(0.8 <= p["lambda"] <= 1.3 for p in out["points"])
    # traced: one curve crossing the window, ended by the window at both ends, no fold inside it
    (c,) = out["curves"]
    assert c["ends"] == ["domain", "domain"] and c["folds"] == [] and out["folds"] == []
    assert c["kp_min"] <= 5.0 and c["kp_max"] >= 20.0
    bad = cli("map", "--film", "full", "--kp-count", "1")
    assert bad.returncode == 2 and "--kp-count" in bad.stderr and "Traceback" not in bad.stderr



def test_threshold_text_output_of_a_root_without_linearized_counterpart():
    from gbcore.cli import threshold as cli_threshold

    t = rd.FullFilmThreshold.of(1.0, 0.5, "onset", "forward", "rotor", "lower", 0.0, 0.1, 0.0, float("nan"),
                             float("nan"), float("nan"), float("nan"), 1, (48, 12))
    out = {"kp": 10.0, "cp": 10.0, "Q": 524.9, "mass_ratio": 0.1, "load": 0.2, "lambda_range": [0.5, 2.0],
           "gamma_range": [0.02, 1.5], "film_model": "reference", "film": "full", "thresholds": [t.as_dict()],
           "warnings": []}
    assert "no linearized counterpart" in cli_threshold.fmt(out)
