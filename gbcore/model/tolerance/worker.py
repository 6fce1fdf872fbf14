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
    """Load the compiled film kernel in this process (once; later calls return at once).

    Examples
    --------
    >>> from gbcore.theory import film
    >>> warm()
    True
    >>> film._kernel().__name__          # the module of compiled kernels, now loaded in this process
    'gbcore.theory.film_kernel'
    """
    from ...theory import film

    film._kernel()
    return True


class WarmKernels(WorkerPlugin):
    """A Dask worker plugin: each worker loads the compiled kernels once, as it starts.

    Registered with a client (``client.register_plugin(WarmKernels())``), its ``setup`` runs on every
    worker.

    Examples
    --------
    Called here as a worker would call it, as it starts:

    >>> from distributed.diagnostics.plugin import WorkerPlugin
    >>> from gbcore.theory import film
    >>> plugin = WarmKernels()
    >>> plugin.name, isinstance(plugin, WorkerPlugin)
    ('gbcore-warm-kernels', True)
    >>> plugin.setup(worker=None)
    >>> film._kernel_module is not None
    True
    """

    name = "gbcore-warm-kernels"

    def setup(self, worker):
        warm()
