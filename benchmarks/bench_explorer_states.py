"""Benchmark: the figures of the explorers' precomputed states, drawn once on an Agg canvas against ``savefig`` (one core).

Run from the repository root::

    .venv/bin/python benchmarks/bench_explorer_states.py

The static book holds 171 precomputed states of five explorers, each a palette PNG made by
:func:`gbcore.views.widgets.quantised_png`.  It draws the figure once on an Agg canvas and quantises
its pixels.  The baseline is what it did before, run here in the same process on the same figures:
``savefig`` to a PNG (which, for a figure with a layout engine, draws it twice: once only to lay it
out), decoded again, then quantised.  For the first ``STATES`` states of each explorer the views are
computed first (not timed), then each figure is made and turned into a PNG both ways, alternately;
the two PNGs must be the same bytes.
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


def main() -> None:
    print(f"{'explorer':<24} {'states':>6} {'savefig':>9} {'one draw':>9} {'ratio':>6}")
    total_base = total_new = 0.0
    for label, page in PAGES:
        base = new = 0.0
        states = views_of(page)
        for draw, v in states:
            t0 = time.perf_counter()
            a = savefig_png(draw(v))
            t1 = time.perf_counter()
            b = widgets.quantised_png(draw(v))
            t2 = time.perf_counter()
            if a != b:
                raise SystemExit(f"{label}: the two PNGs of a state differ")
            base += t1 - t0
            new += t2 - t1
        total_base += base
        total_new += new
        print(f"{label:<24} {len(states):>6} {base:>8.2f}s {new:>8.2f}s {base / new:>5.2f}x")
    print(f"{'all':<24} {'':>6} {total_base:>8.2f}s {total_new:>8.2f}s {total_base / total_new:>5.2f}x"
          "  (figure made and turned into a PNG; the PNGs identical)")


if __name__ == "__main__":
    main()
