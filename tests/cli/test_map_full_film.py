"""``python -m gbcore map --film full``: its curves traced through the window, and a bad --kp-count refused."""
from tests.helpers import cli, cli_json
from tests.theory.test_full_film_search import GAMMAS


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
