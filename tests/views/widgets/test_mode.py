"""Which form of an explorer a kernel shows: live behind a reader, precomputed on a page being executed."""
from __future__ import annotations
import os
import subprocess
import sys
import time
import pytest
from tests.views.widgets.test_static import no_reader

pytest.importorskip("ipywidgets")
pytest.importorskip("matplotlib")

import matplotlib  # noqa: E402

matplotlib.use("Agg")
from gbcore.views.widgets import live_kernel  # noqa: E402
from gbcore.views.widgets import ausman as w_ausman, film as w_film, orings as w_orings  # noqa: E402
from gbcore.views.widgets import rig as w_rig, stability as w_stability  # noqa: E402


def test_live_kernel_reads_the_environment(no_reader):
    assert live_kernel() is False
    no_reader.setenv("VOILA_SERVER_URL", "/")
    assert live_kernel() is True
    no_reader.delenv("VOILA_SERVER_URL")
    no_reader.setenv("JPY_SESSION_NAME", "/work/notebooks/ch3a_gas_film.ipynb")
    assert live_kernel() is True
    # jupyter nbconvert --execute sets JPY_SESSION_NAME too: a kernel it launched executes a page
    nbconvert = subprocess.Popen([sys.executable, "-c", "import time; time.sleep(60)  # jupyter-nbconvert"])
    try:
        no_reader.setenv("JPY_PARENT_PID", str(nbconvert.pid))
        for _ in range(200):                    # until the child has exec'd (its cmdline is then its own)
            if b"nbconvert" in open(f"/proc/{nbconvert.pid}/cmdline", "rb").read():
                break
            time.sleep(0.01)
        assert live_kernel() is False
    finally:
        nbconvert.kill()
        nbconvert.wait()
    no_reader.setenv("JPY_PARENT_PID", str(os.getpid()))          # a server's process
    assert live_kernel() is True
    no_reader.setenv("GBCORE_EXPLORERS", "static")
    assert live_kernel() is False
    no_reader.delenv("JPY_SESSION_NAME")
    no_reader.setenv("GBCORE_EXPLORERS", "live")
    assert live_kernel() is True


@pytest.mark.parametrize("module,name", [(w_film, "film_explorer"), (w_stability, "stability_explorer"),
                                         (w_orings, "oring_explorer"), (w_rig, "rig_explorer"),
                                         (w_ausman, "zones_explorer")])
def test_for_page_picks_the_form_of_the_kernel(no_reader, module, name):
    calls = []
    no_reader.setattr(module, name, lambda **kw: calls.append("live") or "live")
    no_reader.setattr(module, f"{name}_static", lambda **kw: calls.append("static") or "static")
    page = getattr(module, f"{name}_for_page")
    assert page() == "static"
    no_reader.setenv("VOILA_SERVER_URL", "/")
    assert page() == "live" and calls == ["static", "live"]
