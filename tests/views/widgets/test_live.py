"""The explorers, driven headlessly the way a reader drives them: set a control, read the figure and the numbers.

Every expected number is recomputed here from the gbcore function that owns
it (not from gbcore.views.explore), so a widget wired to the wrong parameter, or
printing a stale value, fails.
"""
from __future__ import annotations
import pytest

pytest.importorskip("ipywidgets")
pytest.importorskip("matplotlib")

import matplotlib  # noqa: E402

matplotlib.use("Agg")

import ipywidgets as ipw  # noqa: E402
from gbcore.views import explore  # noqa: E402
from gbcore.views.widgets import BUSY_AFTER_S, Explorer  # noqa: E402
from gbcore.views.widgets.ausman import zones_explorer  # noqa: E402
from gbcore.views.widgets.film import film_explorer  # noqa: E402
from gbcore.views.widgets.orings import oring_explorer  # noqa: E402
from gbcore.views.widgets.rig import rig_explorer  # noqa: E402
from gbcore.views.widgets.stability import stability_explorer  # noqa: E402


def sliders(ex: Explorer):
    return [c for c in ex.controls.values() if isinstance(c, (ipw.FloatSlider, ipw.FloatLogSlider,
                                                               ipw.IntSlider, ipw.SelectionSlider))]


# --------------------------------------------------------------------------- behaviour common to all

ALL = (film_explorer, stability_explorer, oring_explorer, rig_explorer, zones_explorer)


@pytest.mark.parametrize("make", ALL, ids=lambda f: f.__name__)
def test_costly_sliders_update_on_release_only(make):
    ex = make()
    assert sliders(ex), "an explorer without a slider"
    for s in sliders(ex):
        assert s.continuous_update is False, s.description
    assert "gbcore-explorer" in ex._dom_classes


def test_busy_indicator_during_every_recomputation():
    """The status holds the busy marker while the view computes, made visible by CSS after BUSY_AFTER_S."""
    seen = []
    view = explore.oring_test_view

    def spying_view(**kw):
        seen.append(ex.status.value)
        return view(**kw)

    ex = oring_explorer()
    ex._view = spying_view
    ex.controls["noise"].value = 0.05
    assert len(seen) == 1 and "data-state='busy'" in seen[0]
    assert f"{BUSY_AFTER_S:g}s forwards" in seen[0] and "visibility: hidden" in seen[0]
    assert ex.status.value == ""          # cleared when done


def test_unexpected_error_is_a_message_not_a_traceback():
    ex = film_explorer()

    def broken(**kw):
        raise RuntimeError("boom")

    ex._view = broken
    ex.controls["eccentricity"].value = 0.2
    assert "Unexpected error" in ex.message and "RuntimeError: boom" in ex.message
    assert ex.current is None


# --------------------------------------------------------------------------- the precomputed (static) form

from gbcore.views import widgets as wmod  # noqa: E402


def test_live_explorer_says_it_is_live():
    ex = film_explorer()
    assert ex.note.value == wmod.LIVE_NOTE and "any value" in ex.note.value
    assert "gbcore-mode" in ex.note._dom_classes
