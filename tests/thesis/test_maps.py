"""gbcore.thesis.maps: the film model by its one name (film_model); its old name variant still read."""
import pytest


def test_the_maps_take_film_model_and_still_read_variant():
    from gbcore.theory import film
    from gbcore.thesis import maps

    new = maps.first_onset(5.0, 10.0, 10.0, film_model=film.PRINTOUT_HYPOTHESIS)
    with pytest.warns(DeprecationWarning, match="film_model"):
        old = maps.first_onset(5.0, 10.0, 10.0, variant=film.PRINTOUT_HYPOTHESIS)
    assert old == new and new.compressibility != maps.first_onset(5.0, 10.0, 10.0).compressibility
    with pytest.raises(ValueError, match="not both"):
        maps.speed_line(5.0, 10.0, 10.0, variant=film.REFERENCE, film_model=film.REFERENCE)
