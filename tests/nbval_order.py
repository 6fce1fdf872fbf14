"""pytest plugin of ``make nbval``: the notebooks that took longest when their outputs were stored run first.

nbval runs each notebook in one process (``--dist loadfile``, two processes on two cores), and
pytest-xdist hands the notebooks out in the order of the collection (``--no-loadscope-reorder``; by
default it would order them by their number of cells, which says little about their time).  Longest
first keeps a long notebook from starting last, while the other process has nothing left to run.
The time of a notebook is the sum of its cells' execution times stored with its outputs (the
``execution`` metadata nbclient records); a notebook without them counts as the longest.
"""
from __future__ import annotations

from pathlib import Path

from book.build import stored_seconds


def pytest_collection_modifyitems(session, config, items):
    seconds = {}
    for item in items:
        path = Path(str(item.fspath))
        if path.suffix == ".ipynb" and path not in seconds:
            seconds[path] = stored_seconds(path)
    if seconds:
        items.sort(key=lambda item: -seconds.get(Path(str(item.fspath)), 0.0))    # stable: cells keep their order
