"""Which form of an explorer a kernel shows: live (a reader behind it) or precomputed (a page being executed).

Examples
--------
>>> from gbcore.views.widgets.mode import for_page
>>> # executed outside a reader's kernel: the static form
>>> for_page(lambda **kw: "live", lambda **kw: "static")
'static'
"""
from __future__ import annotations

import os

#: environment variable that forces the form of the explorers: ``live`` or ``static``
MODE_ENV = "GBCORE_EXPLORERS"
#: variables that Voila sets in the kernels it starts
_VOILA_ENV = ("VOILA_SERVER_URL", "VOILA_BASE_URL", "VOILA_REQUEST_URL", "VOILA_KERNEL_ID")


def _launched_by_nbconvert() -> bool:
    """Whether the process that started this kernel (``$JPY_PARENT_PID``) is ``jupyter nbconvert``."""
    pid = os.environ.get("JPY_PARENT_PID", "")
    try:
        with open(f"/proc/{int(pid)}/cmdline", "rb") as f:
            argv = f.read().split(b"\0")
    except (OSError, ValueError):
        return False
    return any(b"nbconvert" in arg for arg in argv[:3])


def live_kernel() -> bool:
    """Whether this kernel has a reader behind it (show the live explorer) or executes a page (show the precomputed one).

    ``$GBCORE_EXPLORERS`` (``live`` or ``static``) decides if set.  Otherwise
    a kernel started by Voila (``VOILA_*`` variables) is live; so is one that a
    Jupyter server started for a notebook session (``JPY_SESSION_NAME``:
    JupyterLab, Notebook 7), unless ``jupyter nbconvert --execute`` started it
    (nbconvert sets that variable too; the launching process is read from
    ``/proc``).  Jupyter Book and the book's checks set neither: their kernels execute a page.

    Returns
    -------
    bool
        True for the live form (:class:`Explorer`), False for the precomputed one (:class:`StaticExplorer`).

    Examples
    --------
    ``$GBCORE_EXPLORERS`` forces either form (``make live`` sets it to ``live``):

    >>> import os
    >>> from unittest import mock
    >>> with mock.patch.dict(os.environ, {MODE_ENV: "live"}):
    ...     live_kernel()
    True
    >>> with mock.patch.dict(os.environ, {MODE_ENV: "static", "VOILA_SERVER_URL": "http://localhost:8866/"}):
    ...     live_kernel()
    False
    """
    forced = os.environ.get(MODE_ENV, "").strip().lower()
    if forced in ("live", "static"):
        return forced == "live"
    if any(os.environ.get(name) for name in _VOILA_ENV):
        return True
    return bool(os.environ.get("JPY_SESSION_NAME")) and not _launched_by_nbconvert()


def for_page(live, static, **kw):
    """``live(**kw)`` if :func:`live_kernel`, else ``static(**kw)``: the explorer a chapter's cell shows.

    Examples
    --------
    >>> import os
    >>> from unittest import mock
    >>> def live(**kw):
    ...     return f"live explorer at {kw}"
    >>> def static(**kw):
    ...     return f"precomputed explorer at {kw}"
    >>> with mock.patch.dict(os.environ, {MODE_ENV: "live"}):
    ...     for_page(live, static, material="viton 60")
    "live explorer at {'material': 'viton 60'}"
    """
    return live(**kw) if live_kernel() else static(**kw)
