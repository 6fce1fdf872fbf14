"""A log axis labelled by plain_log_axis has at least three tick labels, however short its range."""
import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import pytest  # noqa: E402

from gbcore.views.plotting import plain_log_axis, reader_label  # noqa: E402


@pytest.mark.parametrize("lo, hi", [(9000.0, 20000.0), (50.0, 300.0), (0.5, 232.0), (0.003, 1.0), (1.2, 1.9), (5100.0, 23000.0), (0.7, 3.0)])
def test_at_least_three_labels(lo, hi):
    fig, ax = plt.subplots()
    ax.set_yscale("log")
    ax.plot([0, 1], [lo, hi])
    ax.set_ylim(lo, hi)
    plain_log_axis(ax, "y")
    fig.canvas.draw()
    labels = [t.get_text() for t in ax.get_yticklabels() if t.get_text() and lo <= t.get_position()[1] <= hi]
    plt.close(fig)
    assert len(labels) >= 3, labels


def test_reader_label_writes_symbols_in_maths_once():
    assert reader_label("C_D = 0.6, f_n and $C_D$; P0c stays") == "$C_D$ = 0.6, $f_n$ and $C_D$; P0c stays"


def test_the_old_name_of_the_film_model_label_warns_and_gives_the_same_label():
    from gbcore.theory import film
    from gbcore.views.plotting import film_model_label, variant_label

    with pytest.warns(DeprecationWarning, match="variant_label is deprecated: call film_model_label"):
        old = variant_label(film.PRINTOUT_HYPOTHESIS)
    assert old == film_model_label(film.PRINTOUT_HYPOTHESIS) == "thesis program"
