"""The reconstructed thesis program: the film model of each of the ledger's judges."""
import pytest

from gbcore.theory import film
from gbcore.thesis import program


def test_each_judge_has_its_film_model_and_a_judge_that_is_none_is_refused():
    assert program.film_model_of("reference") is film.REFERENCE
    assert program.film_model_of("thesis program") is program.PROGRAM
    with pytest.raises(ValueError, match="model must be one of"):
        program.film_model_of("full film")


def test_the_old_name_warns_and_gives_the_same_film_model():
    with pytest.warns(DeprecationWarning, match="variant is deprecated: call film_model_of"):
        assert program.variant("thesis program") is program.PROGRAM
