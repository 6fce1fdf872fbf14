"""``python -m gbcore design``: the search window a design file without a top speed gets."""


def test_without_a_top_speed_the_search_reaches_twice_the_operating_speed(tmp_path):
    """The rig's onset is at 35,399 rpm: at 20,000 rpm with no max_speed it lies in the window (up to twice the
    speed), and the margin to it is reported; at 15,000 rpm it lies beyond (30,000 rpm) and is not claimed."""
    from tests.cli.test_app_fuzz import design_file
    from tests.helpers import cli_json

    path = design_file(tmp_path / "rig.toml", {"operation.max_speed": "REMOVE", "operation.speed": "20000.0"})
    d = cli_json("design", path)
    assert d["search_rpm"][1] == 40000.0
    assert [round(t["speed_rpm"]) for t in d["thresholds"] if t["kind"] == "onset"] == [35399]
    assert round(d["operating"]["nearest_threshold_rpm"]) == 35399
    d = cli_json("design", path, "--speed", "18000")
    assert [round(t["speed_rpm"]) for t in d["thresholds"] if t["kind"] == "onset"] == [35399]
    d = cli_json("design", path, "--speed", "15000")
    assert d["thresholds"] == [] and d["operating"]["stable_to_rpm"] == 30000.0
