"""Film models and ledger judges (gbcore.model.film_models): two sets of names, each error naming both."""
import pytest

from gbcore.model.film_models import FILM_MODELS, LEDGER_JUDGES, resolve_film_model, unknown_film_model, unknown_judge
from tests.helpers import cli


@pytest.mark.parametrize("value", ["bogus", "thesis program", "full film"])
def test_an_unknown_film_model_lists_the_film_models_and_the_judges(value):
    with pytest.raises(ValueError) as err:
        resolve_film_model(value)
    msg = str(err.value)
    assert msg == unknown_film_model(value)
    assert msg.startswith("film_model must be one of the film models") and repr(value) in msg
    assert all(repr(k) in msg for k in FILM_MODELS) and all(repr(j) in msg for j in LEDGER_JUDGES)
    assert ("a judge of the ledger" in msg) == (value in LEDGER_JUDGES)


@pytest.mark.parametrize("value", ["bogus", "printout", "concentric"])
def test_an_unknown_judge_lists_the_judges_and_the_film_models(value):
    msg = unknown_judge(value, "--model")
    assert msg.startswith("--model must be one of the ledger's judges") and repr(value) in msg
    assert all(repr(k) in msg for k in FILM_MODELS) and all(repr(j) in msg for j in LEDGER_JUDGES)
    assert ("a film model" in msg) == (value in FILM_MODELS)


@pytest.mark.parametrize("args, option", [(("ledger", "--model", "printout"), "--model"),
                                          (("threshold", "--film-model", "thesis program"), "--film-model")])
def test_the_command_line_refuses_a_name_of_the_other_set_in_one_line(args, option):
    r = cli(*args)
    lines = [ln for ln in r.stderr.splitlines() if ln.strip()]
    assert r.returncode == 2 and len(lines) == 1 and option in lines[0], r.stderr
    assert "judges" in lines[0] and "film models" in lines[0]
