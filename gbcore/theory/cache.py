"""Results computed once per code version: a disk cache keyed by gbcore's own source and the inputs.

A function decorated with :func:`disk_cached` stores its result on disk under
a key made of

* the SHA-256 of every ``.py`` file of the installed gbcore package (path and
  contents), so that any change to the code gives new keys and a stale result
  can never be served;
* the versions of Python, numpy, scipy, numba and sympy, the machine's architecture, and the SIMD kernels
  numpy and OpenBLAS are told to use (``$NPY_DISABLE_CPU_FEATURES``, ``$OPENBLAS_CORETYPE``, which the
  Makefile sets on x86_64: the last digits of some results depend on them, and the notebooks' stored
  outputs are compared to nine decimals);
* the function's name and the pickled arguments.

The ledger, the book's notebooks and the command line share it.  It lives in
``$GBCORE_CACHE`` if that is set (``GBCORE_CACHE=off`` turns it off), else in
``~/.cache/gbcore``.  A cache that cannot be read or written is simply not used:
the result is computed.  The test suite turns the cache off, so that what is
under test always runs in full.

.. rubric:: Examples

>>> import os, tempfile
>>> os.environ["GBCORE_CACHE"] = tempfile.mkdtemp()
>>> calls = []
>>> @disk_cached("square")
... def square(x):
...     calls.append(x)
...     return x * x
>>> square(3), square(3), len(calls)
(9, 9, 1)
>>> os.environ["GBCORE_CACHE"] = "off"
"""
from __future__ import annotations

import functools
import hashlib
import importlib.metadata
import os
import pickle
import platform
import tempfile
from pathlib import Path

__all__ = ["cache_dir", "source_hash", "disk_cached", "clear", "ARITHMETIC_ENV", "CACHE_ENV"]

#: the environment variable that names the cache directory ("off" disables the cache)
CACHE_ENV = "GBCORE_CACHE"
_PACKAGE = Path(__file__).resolve().parents[1]
#: environment variables that choose the SIMD kernels numpy and OpenBLAS compute with (part of every key)
ARITHMETIC_ENV = ("NPY_DISABLE_CPU_FEATURES", "OPENBLAS_CORETYPE")


def cache_dir() -> Path | None:
    """The cache directory, or None when the cache is off."""
    value = os.environ.get(CACHE_ENV)
    if value is not None and value.strip().lower() in ("off", "0", "no", "false", ""):
        return None
    if value:
        return Path(value)
    base = os.environ.get("XDG_CACHE_HOME") or str(Path.home() / ".cache")
    return Path(base) / "gbcore"


@functools.lru_cache(maxsize=1)
def source_hash() -> str:
    """SHA-256 of gbcore's source (every .py file, path and bytes), of the versions it runs on and of :data:`ARITHMETIC_ENV`."""
    h = hashlib.sha256()
    for path in sorted(_PACKAGE.rglob("*.py")):
        h.update(str(path.relative_to(_PACKAGE)).encode())
        h.update(b"\0")
        h.update(path.read_bytes())
        h.update(b"\0")
    versions = [platform.python_version(), platform.machine()]
    versions += [f"{name}={os.environ.get(name, '')}" for name in ARITHMETIC_ENV]
    for name in ("numpy", "scipy", "numba", "sympy"):
        try:      # the installed version, read without importing the package (sympy's import alone is 0.3 s)
            versions.append(f"{name} {importlib.metadata.version(name)}")
        except importlib.metadata.PackageNotFoundError:
            versions.append(f"{name} absent")
    h.update(";".join(versions).encode())
    return h.hexdigest()


def _key(name: str, args: tuple, kwargs: dict) -> str:
    h = hashlib.sha256(source_hash().encode())
    h.update(name.encode())
    h.update(pickle.dumps((args, sorted(kwargs.items())), protocol=4))
    return h.hexdigest()


def disk_cached(name: str):
    """Decorator: store the function's result on disk, once per code version and arguments.

    Parameters
    ----------
    name : str
        A stable name for the function's results (part of the key and the directory).
    """
    def decorate(fn):
        @functools.wraps(fn)
        def wrapper(*args, **kwargs):
            root = cache_dir()
            if root is None:
                return fn(*args, **kwargs)
            try:
                key = _key(name, args, kwargs)
            except (pickle.PicklingError, TypeError, AttributeError):
                return fn(*args, **kwargs)
            path = root / name.replace("/", "_") / f"{key}.pkl"
            try:
                with open(path, "rb") as f:
                    return pickle.load(f)
            except (OSError, EOFError, pickle.UnpicklingError, AttributeError, ImportError, ValueError):
                pass
            value = fn(*args, **kwargs)
            try:
                path.parent.mkdir(parents=True, exist_ok=True)
                fd, tmp = tempfile.mkstemp(dir=path.parent, suffix=".tmp")
                with os.fdopen(fd, "wb") as f:
                    pickle.dump(value, f, protocol=4)
                os.replace(tmp, path)
            except (OSError, pickle.PicklingError, TypeError, AttributeError):
                pass
            return value

        wrapper.uncached = fn
        return wrapper

    return decorate


def clear() -> int:
    """Remove every cached result; returns how many files were removed."""
    root = cache_dir()
    if root is None or not root.exists():
        return 0
    n = 0
    for path in root.rglob("*.pkl"):
        try:
            path.unlink()
            n += 1
        except OSError:
            pass
    return n
