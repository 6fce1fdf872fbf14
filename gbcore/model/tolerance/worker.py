"""What a Dask worker of a tolerance study loads once: the compiled film kernel.

:class:`WarmKernels` is registered with the study's client
(:func:`gbcore.model.tolerance.study.tolerance_study`): every worker, those that
join later included, loads the kernel as it starts, from numba's on-disk cache
(compiled once per machine), so that no task pays for it.

Examples
--------
>>> from gbcore.model.tolerance.worker import warm
>>> # the film kernel is loaded (from numba's cache once it is compiled)
>>> warm()
True
"""
from __future__ import annotations

from distributed.diagnostics.plugin import WorkerPlugin

__all__ = ["WarmKernels", "warm"]


def warm() -> bool:
    """Load the compiled film kernel in this process (once; later calls return at once)."""
    from ...theory import film

    film._kernel()
    return True


class WarmKernels(WorkerPlugin):
    """A Dask worker plugin: each worker loads the compiled kernels once, as it starts."""

    name = "gbcore-warm-kernels"

    def setup(self, worker):
        warm()
