"""Benchmark: first paint of the static book's explorer pages, against a plain page of the same book.

Run from the repository root, on a built book (``make book`` or ``make book-stored``) and with chromium
installed (``make browser-deps``)::

    .venv/bin/python benchmarks/bench_first_paint.py [--repeat 3]

Each page is served from ``_build/html`` on 127.0.0.1 and opened in a fresh headless chromium context
(the same browser and flags as the browser tests), ``--repeat`` times; the first-contentful-paint time
the browser records (ms) and the time until the explorer's figure is shown (s) are printed, median and
worst.  The baseline, measured in the same run, is the book's front page (no explorer, no state table):
what a page of this book costs on this machine at this moment.  The browser tests check that each page
paints; how soon it does depends on the machine's load and is measured here, never asserted.
"""
from __future__ import annotations

import argparse
import functools
import http.server
import statistics
import sys
import threading
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
HTML = ROOT / "_build" / "html"
sys.path.insert(0, str(ROOT))

from tests.browser.conftest import CHROMIUM, CHROMIUM_FLAGS  # noqa: E402

#: the explorer pages (as the browser tests open them) and the baseline page
EXPLORERS = ("ch3a_gas_film", "ch3b_stability", "ch5_orings", "ch6_rig", "appendix2_ausman")
BASELINE = "index"
PAINT_JS = "() => (performance.getEntriesByName('first-contentful-paint')[0] || {}).startTime"


class _Quiet(http.server.SimpleHTTPRequestHandler):
    def log_message(self, *args):
        pass


def measure(browser, url: str, explorer: bool) -> tuple[float, float]:
    """(first paint in ms, seconds until the explorer's figure is visible, or the load for the baseline)."""
    ctx = browser.new_context(viewport={"width": 1280, "height": 1000})
    try:
        pg = ctx.new_page()
        t0 = time.perf_counter()
        pg.goto(url, wait_until="load", timeout=60_000)
        if explorer:
            ex = pg.locator(".gbcore-explorer").first
            ex.wait_for(state="visible", timeout=30_000)
            ex.locator("img").first.wait_for(state="visible", timeout=15_000)
        ready = time.perf_counter() - t0
        pg.wait_for_function(f"({PAINT_JS})() !== undefined", timeout=30_000)
        return float(pg.evaluate(PAINT_JS)), ready
    finally:
        ctx.close()


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--repeat", type=int, default=3)
    args = ap.parse_args()
    if not (HTML / "index.html").exists():
        print(f"bench_first_paint: skipped, {HTML} has no built book (run `make book-stored` first)", file=sys.stderr)
        return
    from playwright.sync_api import sync_playwright

    server = http.server.ThreadingHTTPServer(("127.0.0.1", 0), functools.partial(_Quiet, directory=str(HTML)))
    threading.Thread(target=server.serve_forever, daemon=True).start()
    base = f"http://127.0.0.1:{server.server_address[1]}"
    pages = [(BASELINE, f"{base}/index.html", False)] + [(n, f"{base}/notebooks/{n}.html", True) for n in EXPLORERS]
    try:
        with sync_playwright() as p:
            browser = p.chromium.launch(executable_path=CHROMIUM, headless=True, args=CHROMIUM_FLAGS)
            print(f"{'page':<20} {'first paint ms (median / worst)':>32} {'shown s (median / worst)':>26}")
            for name, url, explorer in pages:
                runs = [measure(browser, url, explorer) for _ in range(args.repeat)]
                paint, ready = [r[0] for r in runs], [r[1] for r in runs]
                label = f"{name} (baseline)" if not explorer else name
                print(f"{label:<20} {statistics.median(paint):>20.0f} / {max(paint):<9.0f}"
                      f"{statistics.median(ready):>16.2f} / {max(ready):<7.2f}")
            browser.close()
    finally:
        server.shutdown()
        server.server_close()


if __name__ == "__main__":
    main()
