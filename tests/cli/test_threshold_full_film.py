"""``python -m gbcore threshold --film full``: the full film's onset where the linearized window has none."""
from tests.helpers import cli_json
from tests.theory.test_full_film_search import WINDOWS


def test_threshold_film_full_cli_finds_what_the_linearized_window_lacks():
    lo, hi = WINDOWS["design"]
    lin = cli_json("threshold", "--lambda-range", lo, hi)
    full = cli_json("threshold", "--film", "full", "--lambda-range", lo, hi)
    assert lin["thresholds"] == [] and lin["valid"]
    assert len(full["thresholds"]) == 1 and full["valid"]
    assert full["thresholds"][0]["lambda_linearized"] > hi
