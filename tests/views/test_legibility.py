"""What a reader must be able to see on every figure of the book: no legend or text block laid over the data,
no two point labels printed over each other, and symbols written as symbols (no raw ``p_a`` or ``C_D``).

The figures are those of the image comparisons under ``tests/views/plotting`` (the book's figure functions on
small synthetic inputs)
and the explorers' figures, drawn from real views at the states the static pages open with.  A line counts as
covered where any point of it, drawn as it is drawn (its segments sampled every pixel, or its markers), falls
inside a legend's frame or a text placed on the axes (a point's label, an annotation, may touch its point).
"""
from __future__ import annotations

import re

import numpy as np
import pytest

pytest.importorskip("matplotlib")
import matplotlib  # noqa: E402

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

import importlib  # noqa: E402
from types import SimpleNamespace  # noqa: E402
import pkgutil  # noqa: E402

from . import plotting as _plotting_tests  # noqa: E402

#: a label's symbol written in plain text with an underscore (p_a, C_D, Λ_lin, n_θ), outside $...$ maths
RAW_SUBSCRIPT = re.compile(r"(?<![\w\\])[^\W\d_]{1,3}_[^\W_]")
#: a legend may touch a line by this many pixels at its frame (anti-aliasing), not more
EDGE_PX = 2.0


def _synthetic():
    """The book's figure functions on the synthetic inputs of the image comparisons (name -> function)."""
    out = {}
    for info in pkgutil.iter_modules(_plotting_tests.__path__):
        mod = importlib.import_module(f"{_plotting_tests.__name__}.{info.name}")
        out.update({n: f for n, f in vars(mod).items()
                    if n.startswith("test_") and callable(f) and any(m.name == "mpl_image_compare"
                                                                     for m in getattr(f, "pytestmark", []))})
    return out


def _explorers():
    """The explorers' figures at the states their static pages open with (real, cheap computations)."""
    from gbcore.views import explore as e
    from gbcore.views.plotting import ausman, orings, rig, stability

    return {
        "stability explorer": lambda: stability.plot_stability_explorer(e.stability_view(5.0, 10.0,
                                                                                         support_stiffness=3.0)),
        "zones explorer": lambda: ausman.plot_zones_explorer(e.zones_view(0.05, 0.01)),
        "O-ring explorer": lambda: orings.plot_oring_test(e.oring_test_view("nitrile 75", 14.0)),
        # (each with the rigid bearing's curves drawn beside the support's)
        "rig explorer, nitrile 75": lambda: rig.plot_rig_explorer(e.rig_view("nitrile 75", 80.0)),
        "rig explorer, Viton 60": lambda: rig.plot_rig_explorer(e.rig_view("viton 60", 30.0)),
    }


def _orbit(n=400, growth=0.03):
    t = np.linspace(0.0, 40 * np.pi, n)
    r = 0.01 * np.exp(growth * t / (2 * np.pi))
    journal = np.stack([r * np.cos(t), r * np.sin(t)], 1)
    return SimpleNamespace(journal=journal, sleeve=0.2 * journal, compressibility=1.14, outcome="grows", min_film=0.02,
                 eccentricity=0.12, amplitude_history=0.01 * np.exp(growth * np.arange(20)),
                 growth_per_period=growth, linear=SimpleNamespace(growth_per_period=growth))


def _chapter7():
    from gbcore.views.plotting import beyond

    below = _orbit(growth=-0.03)
    contact = _orbit(growth=0.35)
    contact.journal = contact.journal / np.abs(contact.journal).max() * 0.95
    grid = SimpleNamespace(grids=[(24, 6), (48, 12), (96, 24)], compressibility=[0.9557, 0.9700, 0.9735],
                 extrapolated=[0.9748], linearized=0.9796)
    limit = SimpleNamespace(grids=[(24, 6), (48, 12), (96, 24)], gap_m100=np.array([6e-3, 1.6e-3, 4e-4]),
                  gap_m10=np.array([5.3e-3, 5e-4, 8e-4]))
    return {
        "orbits": lambda: beyond.orbits(below, _orbit()),
        "contact": lambda: beyond.contact(contact),
        "convergence": lambda: beyond.convergence(grid, limit, [1e-6, 1e-5, 1e-4], [0.03504, 0.03503, 0.03542],
                                                  0.03504),
    }


def _argand():
    """Fig. 5 of Appendix II as the page draws it: two root branches whose labelled points pass close together."""
    from gbcore.theory import ausman as a
    from gbcore.thesis import appendix2 as a2
    from gbcore.views.plotting import ausman

    base = a2.fig4_system()
    lower, upper = a.classify_zones(a.whirl_zones(base))
    return ausman.plot_argand(base, np.geomspace(0.3, 14, 300), [(lower.branch, "lower"), (upper.branch, "upper")],
                              xlim=(-0.15, 0.1), ylim=(0, 0.7))


FIGURES = {**_synthetic(), **_chapter7(), "Appendix II, Fig. 5": _argand}
EXPLORERS = _explorers()


def _line_points(line) -> np.ndarray:
    """The display coordinates of a line as drawn: its segments sampled every pixel, or its markers alone."""
    xy = line.get_transform().transform(np.column_stack(line.get_data()).astype(float))
    xy = xy[np.all(np.isfinite(xy), axis=1)]
    if line.get_linestyle() in ("None", "none", "", " ") or len(xy) < 2:
        return xy
    pts = [xy[:1]]
    for a, b in zip(xy[:-1], xy[1:]):
        n = max(1, int(np.ceil(np.hypot(*(b - a)))))
        pts.append(a + (b - a) * np.linspace(0.0, 1.0, n + 1)[1:, None])
    return np.concatenate(pts)


def covered(fig) -> list[str]:
    """What each in-axes legend or text (not a point's label) covers: one entry per covered line of data."""
    fig.canvas.draw()
    renderer = fig.canvas.get_renderer()
    out = []
    for ax in fig.axes:
        frame = ax.get_window_extent(renderer)
        boxes = []
        if ax.get_legend() is not None:
            boxes.append(("legend", ax.get_legend().get_frame().get_window_extent(renderer)))
        # (every text but a point's label, an annotation, which sits at the point it labels)
        boxes += [(f"text {t.get_text()[:30]!r}", t.get_window_extent(renderer)) for t in ax.texts
                  if not isinstance(t, matplotlib.text.Annotation) and t.get_text().strip()]
        for name, box in boxes:
            x0, y0, x1, y1 = box.x0 + EDGE_PX, box.y0 + EDGE_PX, box.x1 - EDGE_PX, box.y1 - EDGE_PX
            for line in ax.get_lines():
                if not line.get_visible():
                    continue
                p = _line_points(line)
                p = p[(p[:, 0] >= frame.x0) & (p[:, 0] <= frame.x1) & (p[:, 1] >= frame.y0) & (p[:, 1] <= frame.y1)]
                inside = (p[:, 0] > x0) & (p[:, 0] < x1) & (p[:, 1] > y0) & (p[:, 1] < y1)
                if inside.any():
                    out.append(f"{name} covers {line.get_label()!r} ({int(inside.sum())} px)")
    return out


def _drawn(ax, t) -> bool:
    """Whether a text is drawn: an annotation of a point outside the axes is not (matplotlib leaves it out)."""
    if isinstance(t, matplotlib.text.Annotation) and t.xycoords == "data":
        return bool(ax.bbox.contains(*ax.transData.transform(t.xy)))
    return True


def overlapping_labels(fig) -> list[str]:
    """Pairs of texts in one axes (point labels, annotations) printed over each other."""
    fig.canvas.draw()
    renderer = fig.canvas.get_renderer()
    out = []
    for ax in fig.axes:
        texts = [t for t in ax.texts if t.get_visible() and t.get_text().strip() and _drawn(ax, t)]
        boxes = [t.get_window_extent(renderer) for t in texts]
        for i in range(len(texts)):
            for j in range(i):
                if boxes[i].overlaps(boxes[j]):
                    out.append(f"{texts[j].get_text()!r} and {texts[i].get_text()!r}")
    return out


def raw_subscripts(fig) -> list[str]:
    """Every text of the figure (labels, titles, legends, ticks, annotations) that writes a symbol's subscript
    as a plain underscore outside maths."""
    out = []
    for t in fig.findobj(matplotlib.text.Text):
        plain = re.sub(r"\$[^$]*\$", " ", t.get_text())
        if RAW_SUBSCRIPT.search(plain):
            out.append(t.get_text())
    return out


@pytest.mark.parametrize("name", sorted(FIGURES) + sorted(EXPLORERS))
def test_a_reader_sees_the_data_and_the_symbols(name):
    """No legend or text block lies over a line of data, no two labels over each other, no raw subscript."""
    fig = (FIGURES.get(name) or EXPLORERS[name])()
    try:
        assert not covered(fig), f"{name}: {covered(fig)[:4]}"
        assert not overlapping_labels(fig), f"{name}: labels printed over each other: {overlapping_labels(fig)[:4]}"
        assert not raw_subscripts(fig), f"{name}: symbols written with a raw underscore: {raw_subscripts(fig)[:4]}"
    finally:
        plt.close(fig)


def _probe(curve_y: float, label_x: tuple, ylabel: str):
    """A figure with a flat curve at ``curve_y`` under an upper-right legend, two labels at ``label_x``."""
    from gbcore.views.plotting import new_axes

    fig, ax = new_axes()
    x = np.linspace(0.0, 1.0, 50)
    ax.plot(x, curve_y + 0 * x, label="a flat curve")
    ax.legend(loc="upper right")
    for xt, text in zip(label_x, ("0.53", "3.7")):
        ax.text(xt, 0.5, text)
    ax.set_ylabel(ylabel)
    ax.set_ylim(0, 1)
    return fig


def test_the_checks_catch_what_they_must():
    """A legend laid over a curve, two labels at one place and a raw ``p_a`` are each caught; a legend above the
    data, two labels apart and symbols written in maths or as Unicode pass."""
    fig = _probe(0.95, (0.5, 0.5), "W/(p_a L D)")
    assert covered(fig) and overlapping_labels(fig) and raw_subscripts(fig)
    plt.close(fig)
    fig = _probe(0.1, (0.1, 0.8), "W/($p_a$ L D), ε₀, K̄xx")
    assert not covered(fig) and not overlapping_labels(fig) and not raw_subscripts(fig)
    plt.close(fig)
