"""gbcore.sweep: one quantity varied, each point exactly gbcore.analyse of the changed bearing."""
import dataclasses
import math

import pytest

import gbcore
from gbcore.model.bearing import Bearing

RIG = "examples/rig.toml"


@pytest.mark.parametrize("quantity,values", [
    ("support_damping", [1500.0, 6000.0]),
    ("support_stiffness", [2.0e6, 1.0e7]),
    ("clearance", [30e-6, 36e-6]),
])
def test_each_point_is_analyse_of_the_changed_bearing(quantity, values):
    b = Bearing.from_toml(RIG)
    s = gbcore.sweep(b, speed_rpm=30000, **{quantity: values})
    frame = s.to_frame()
    assert len(frame) == len(values) and list(frame[quantity]) == values
    for i, v in enumerate(values):
        if quantity.startswith("support_"):
            changed = b.with_(support=dataclasses.replace(b.support, **{quantity.removeprefix("support_"): v}))
        else:
            changed = b.with_(**{quantity: v})
        a = gbcore.analyse(changed, speed_rpm=30000)
        assert [t.compressibility for t in s.analyses[i].thresholds] == [t.compressibility for t in a.thresholds]
        row = frame.iloc[i]
        got = row["first_onset_rpm"]
        assert (a.first_onset_rpm is None and math.isnan(got)) or got == a.first_onset_rpm
        assert row["searched_to_rpm"] == a.searched_to_rpm
        assert bool(row["stable"]) == a.verdict.stable and row["margin_rpm"] == a.verdict.margin_rpm


def test_the_damping_moves_the_onset_and_plot_returns_axes():
    import matplotlib
    matplotlib.use("Agg")
    s = gbcore.sweep(Bearing.from_toml(RIG), speed_rpm=30000, support_damping=[2000.0, 8000.0])
    onset = list(s.to_frame()["first_onset_rpm"])
    assert onset[0] < 30000 < onset[1]                 # unstable at 30,000 rpm with too little damping
    ax = s.plot()
    assert ax.get_ylabel() == "speed, rpm" and len(ax.lines) == 3


@pytest.mark.parametrize("kw,match", [
    ({}, "exactly one quantity"), ({"colour": [1]}, r"quantity must be one of \['diameter'.*; got 'colour'"),
    ({"clearance": [1e-5], "length": [0.02]}, "exactly one quantity"), ({"clearance": []}, "at least one value"),
    ({"clearance": [-1.0]}, "clearance"),
])
def test_bad_sweeps_are_named(kw, match):
    with pytest.raises(ValueError, match=match):
        gbcore.sweep(Bearing.from_toml(RIG), **kw)


def test_no_onset_up_to_the_top_of_the_search_is_nan_beside_searched_to_rpm():
    b = Bearing.from_toml(RIG).with_(speed_rpm=None, max_speed_rpm=20000.0)
    f = gbcore.sweep(b, support_damping=[3000.0]).to_frame()
    assert math.isnan(f["first_onset_rpm"][0]) and f["searched_to_rpm"][0] == pytest.approx(20000.0)
