"""Benchmark: the figures of the explorers' precomputed states, drawn once on a shared Agg renderer, against ``savefig`` and against a new canvas per figure (one core).

Run from the repository root::

    .venv/bin/python benchmarks/bench_explorer_states.py

The static book holds 171 precomputed states of five explorers, each a palette PNG made by
:func:`gbcore.views.widgets.quantised_png`.  It draws the figure once on an Agg canvas whose
renderer is shared by every figure of the same size, and quantises its pixels.  The baselines are
what it did before, run here in the same process on the same figures: ``savefig`` to a PNG (which,
for a figure with a layout engine, draws it twice: once only to lay it out), decoded again, then
quantised; and one draw on a new ``FigureCanvasAgg`` (a new renderer, which measures every text of
the figure again).  For the first ``STATES`` states of each explorer the views are computed first
(not timed), then each figure is made and turned into a PNG the three ways, in turn; the three PNGs
must be the same bytes.
"""
from __future__ import annotations

import io
import os
import time

os.environ.setdefault("OMP_NUM_THREADS", "1")
os.environ.setdefault("MPLBACKEND", "Agg")
os.environ["GBCORE_CACHE"] = "off"                    # compute the states, do not read them back

import gbcore.views.widgets as widgets  # noqa: E402
from gbcore.views.widgets import ausman, film, orings, rig, stability  # noqa: E402

#: states per explorer
STATES = 12
PAGES = (("gas film (ch. 3)", film.film_explorer_for_page), ("stability map (ch. 3)", stability.stability_explorer_for_page),
         ("O-ring test (ch. 5)", orings.oring_explorer_for_page), ("rig threshold (ch. 6)", rig.rig_explorer_for_page),
         ("Appendix II zones", ausman.zones_explorer_for_page))


def savefig_png(fig, dpi: int = widgets.STATIC_DPI, colours: int = widgets.STATIC_COLOURS) -> bytes:
    """The baseline: ``savefig`` to PNG, decoded, quantised as :func:`~gbcore.views.widgets.quantised_png` does."""
    from PIL import Image

    return widgets.palette_png(Image.open(io.BytesIO(widgets.figure_png(fig, dpi=dpi))).convert("RGB"), colours)


def views_of(page) -> list:
    """(draw, view) of the page explorer's first :data:`STATES` states with a solution, computed without figures."""
    found = []
    original = widgets._cached_state

    def collect(view, draw, values, dpi, colours, versions):
        kw = dict(values)
        if len(found) < STATES:
            try:
                found.append((draw, view(**kw)))
            except ValueError:
                pass
        return widgets.State(kw, b"", "", "")

    widgets._cached_state = collect
    try:
        page()
    finally:
        widgets._cached_state = original
    return found


def new_canvas_png(fig, dpi: int = widgets.STATIC_DPI, colours: int = widgets.STATIC_COLOURS) -> bytes:
    """The second baseline: one draw on a new Agg canvas (and so a new renderer), quantised."""
    import matplotlib.pyplot as plt
    import numpy as np
    from matplotlib.backends.backend_agg import FigureCanvasAgg
    from PIL import Image

    plt.close(fig)
    fig.set_dpi(dpi)
    canvas = FigureCanvasAgg(fig)
    canvas.draw()
    return widgets.palette_png(Image.fromarray(np.asarray(canvas.buffer_rgba())).convert("RGB"), colours)


METHODS = (("savefig", savefig_png), ("new canvas", new_canvas_png), ("shared", widgets.quantised_png))


def main() -> None:
    print(f"{'explorer':<24} {'states':>6} " + " ".join(f"{m:>10}" for m, _ in METHODS) + "   ratios")
    totals = [0.0] * len(METHODS)
    for label, page in PAGES:
        times = [0.0] * len(METHODS)
        states = views_of(page)
        for draw, v in states:
            pngs = []
            for k, (_, method) in enumerate(METHODS):
                t0 = time.perf_counter()
                pngs.append(method(draw(v)))
                times[k] += time.perf_counter() - t0
            if len(set(pngs)) != 1:
                raise SystemExit(f"{label}: the PNGs of a state differ")
        totals = [a + b for a, b in zip(totals, times)]
        print(f"{label:<24} {len(states):>6} " + " ".join(f"{t:>9.2f}s" for t in times)
              + f"   {times[0] / times[2]:.2f}x, {times[1] / times[2]:.2f}x")
    print(f"{'all':<24} {'':>6} " + " ".join(f"{t:>9.2f}s" for t in totals)
          + f"   {totals[0] / totals[2]:.2f}x, {totals[1] / totals[2]:.2f}x"
          "  (figure made and turned into a PNG; the PNGs identical)")


if __name__ == "__main__":
    main()
