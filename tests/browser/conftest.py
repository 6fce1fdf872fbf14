"""Fixtures of the browser tests: Debian's chromium driven by playwright, the built book on a local
HTTP server, and Voila on a free loopback port.

These tests run under ``make test`` (target ``browser-test``, which first installs chromium if it is
missing and builds the book) with ``GBCORE_BROWSER_TESTS=1``.  A plain ``pytest`` skips them, saying
so; with the variable set, a missing chromium or an unbuilt book is a failure, not a skip.
"""
from __future__ import annotations

import functools
import http.server
import os
import signal
import socket
import subprocess
import sys
import threading
import time
import urllib.request
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]
HTML = ROOT / "_build" / "html"
SCREENSHOTS = ROOT / "_build" / "screenshots"
#: a full-page screenshot of every page (`make screenshots`): 2-4 s a page, for a person to look at, so not
#: taken by `make test`, whose checks do not read them
FULL_PAGE_SCREENSHOTS = os.environ.get("GBCORE_SCREENSHOTS") == "1"
CHROMIUM = os.environ.get("GBCORE_CHROMIUM", "/usr/bin/chromium")
#: flags for a headless chromium that makes no request of its own (no updates, sync or metrics)
CHROMIUM_FLAGS = ["--headless", "--no-sandbox", "--disable-gpu", "--disable-background-networking",
                  "--disable-component-update", "--disable-sync"]
ENABLED = os.environ.get("GBCORE_BROWSER_TESTS") == "1"


def pytest_collection_modifyitems(config, items):
    if ENABLED:
        return
    skip = pytest.mark.skip(reason="browser tests run under `make test` (make browser-test); "
                                   "set GBCORE_BROWSER_TESTS=1 to run them directly")
    here = Path(__file__).parent
    for item in items:
        if here in Path(str(item.fspath)).parents:
            item.add_marker(skip)


@pytest.fixture(scope="session")
def browser():
    if not Path(CHROMIUM).exists():
        pytest.fail(f"{CHROMIUM} not found: run `make browser-deps` (apt-get install chromium)")
    from playwright.sync_api import sync_playwright

    with sync_playwright() as p:
        b = p.chromium.launch(executable_path=CHROMIUM, headless=True, args=CHROMIUM_FLAGS)
        yield b
        b.close()


def free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


class _QuietHandler(http.server.SimpleHTTPRequestHandler):
    def log_message(self, *args):
        pass


@pytest.fixture(scope="session")
def book_url():
    """The built book (``make book``) served from _build/html on 127.0.0.1."""
    if not (HTML / "index.html").exists():
        pytest.fail(f"{HTML} has no built book: run `make book` first")
    server = http.server.ThreadingHTTPServer(("127.0.0.1", 0),
                                             functools.partial(_QuietHandler, directory=str(HTML)))
    thread = threading.Thread(target=server.serve_forever, daemon=True)
    thread.start()
    yield f"http://127.0.0.1:{server.server_address[1]}"
    server.shutdown()
    server.server_close()


@pytest.fixture
def voila():
    """Factory: ``voila(notebook)`` starts Voila on that notebook on a free loopback port, returns its URL.

    Every server started is terminated (and its kernels with it) when the test ends.
    """
    procs = []
    exe = Path(sys.executable).parent / "voila"

    def start(notebook: str) -> str:
        port = free_port()
        log = open(ROOT / "_build" / f"voila-{Path(notebook).stem}.log", "w")
        proc = subprocess.Popen([str(exe), str(ROOT / notebook), "--no-browser", "--Voila.ip=127.0.0.1",
                                 f"--port={port}"], cwd=ROOT, stdout=log, stderr=subprocess.STDOUT,
                                start_new_session=True)
        procs.append((proc, log))
        url = f"http://127.0.0.1:{port}"
        deadline = time.time() + 60
        while time.time() < deadline:
            if proc.poll() is not None:
                pytest.fail(f"voila exited with {proc.returncode}; see {log.name}")
            try:
                with urllib.request.urlopen(f"{url}/voila/static/", timeout=2):
                    pass
                return url
            except urllib.error.HTTPError:
                return url          # the server answers (404 on the folder is fine)
            except OSError:
                time.sleep(0.3)
        pytest.fail(f"voila did not listen on {url} within 60 s; see {log.name}")

    yield start
    for proc, log in procs:
        # the server and the kernels it started share the session (process group) created for it
        os.killpg(proc.pid, signal.SIGTERM)
        try:
            proc.wait(timeout=20)
        except subprocess.TimeoutExpired:
            os.killpg(proc.pid, signal.SIGKILL)
            proc.wait()
        log.close()
