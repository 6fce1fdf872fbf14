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

The cache trusts nothing it did not write.  An entry is a header and a payload
(:data:`ENTRY_SUFFIX` files): the header carries the entry's name and key, the
payload's length and an HMAC-SHA256 of the key and the payload under a secret
of the user's own (:func:`secret`: a file of random bytes readable by its owner
only, ``$XDG_CONFIG_HOME/gbcore/cache-secret``, never in the cache directory
itself).  The payload is unpickled only after all of that has been verified, so
a file dropped into a shared cache directory, a truncated or altered entry, or
an entry copied to another key is never read: it is ignored, recomputed and
replaced, with one :class:`CacheWarning` saying why.  (Pickle, which can run
code as it loads, is thus given only bytes this user's gbcore wrote.)

Examples
--------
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

import contextlib
import functools
import hashlib
import hmac
import importlib.metadata
import json
import os
import pickle
import platform
import secrets
import tempfile
import warnings
from pathlib import Path

__all__ = ["cache_dir", "source_hash", "disk_cached", "is_cached", "clear", "secret", "CacheWarning",
           "ARITHMETIC_ENV", "CACHE_ENV", "ENTRY_SUFFIX"]

#: the environment variable that names the cache directory ("off" disables the cache)
CACHE_ENV = "GBCORE_CACHE"
_PACKAGE = Path(__file__).resolve().parents[1]
#: environment variables that choose the SIMD kernels numpy and OpenBLAS compute with (part of every key)
ARITHMETIC_ENV = ("NPY_DISABLE_CPU_FEATURES", "OPENBLAS_CORETYPE")
#: the file name ending of a cache entry
ENTRY_SUFFIX = ".entry"
#: the first line of every entry (the format's version)
_MAGIC = b"gbcore-cache 2\n"


class CacheWarning(UserWarning):
    """An entry of the results cache failed its checks: it was ignored, recomputed and replaced.

    Examples
    --------
    A truncated entry is not read: the result is computed again, with one warning saying why.

    >>> import os, tempfile, warnings
    >>> from pathlib import Path
    >>> from unittest import mock
    >>> root = tempfile.mkdtemp()
    >>> @disk_cached("double")
    ... def double(x):
    ...     return 2 * x
    >>> with mock.patch.dict(os.environ, GBCORE_CACHE=root, XDG_CONFIG_HOME=tempfile.mkdtemp()):
    ...     first = double(21)
    ...     entry, = Path(root).rglob("*" + ENTRY_SUFFIX)
    ...     _ = entry.write_bytes(entry.read_bytes()[:-1])
    ...     with warnings.catch_warnings(record=True) as caught:
    ...         warnings.simplefilter("always")
    ...         again = double(21)
    >>> first, again, caught[0].category.__name__
    (42, 42, 'CacheWarning')
    >>> str(caught[0].message).rsplit(": ", 1)[1]
    'its payload holds 4 bytes, not the 5 it declares'
    """


def cache_dir() -> Path | None:
    """The cache directory, or None when the cache is off.

    Examples
    --------
    >>> import os
    >>> from unittest import mock
    >>> with mock.patch.dict(os.environ, GBCORE_CACHE="/tmp/my-gbcore-cache"):
    ...     print(cache_dir())
    /tmp/my-gbcore-cache
    >>> with mock.patch.dict(os.environ, GBCORE_CACHE="off"):
    ...     print(cache_dir())
    None
    """
    value = os.environ.get(CACHE_ENV)
    if value is not None and value.strip().lower() in ("off", "0", "no", "false", ""):
        return None
    if value:
        return Path(value)
    base = os.environ.get("XDG_CACHE_HOME") or str(Path.home() / ".cache")
    return Path(base) / "gbcore"


@functools.lru_cache(maxsize=1)
def source_hash() -> str:
    """SHA-256 of gbcore's source (every .py file, path and bytes), of the versions it runs on and of :data:`ARITHMETIC_ENV`.

    Examples
    --------
    A hexadecimal digest, computed once per process:

    >>> h = source_hash()
    >>> len(h), h == source_hash(), set(h) <= set("0123456789abcdef")
    (64, True, True)
    """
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


def _secret_path() -> Path:
    base = os.environ.get("XDG_CONFIG_HOME") or str(Path.home() / ".config")
    return Path(base) / "gbcore" / "cache-secret"


def secret() -> bytes | None:
    """The user's secret that signs cache entries (created on first use), or None when it cannot be trusted.

    It is a file of 32 random bytes, owned by this user and readable by nobody else; a file that is not
    (another owner, or readable or writable by group or others) is not trusted, and the cache is then not
    used.  It lies outside any cache directory, so that sharing a cache never shares the secret.

    Examples
    --------
    >>> import os, tempfile
    >>> from pathlib import Path
    >>> from unittest import mock
    >>> config = tempfile.mkdtemp()
    >>> with mock.patch.dict(os.environ, XDG_CONFIG_HOME=config):
    ...     key = secret()
    ...     same = secret() == key
    >>> len(key), same
    (32, True)
    >>> oct(Path(config, "gbcore", "cache-secret").stat().st_mode & 0o777)
    '0o600'
    """
    path = _secret_path()
    try:
        path.parent.mkdir(parents=True, exist_ok=True)
        try:
            fd = os.open(path, os.O_WRONLY | os.O_CREAT | os.O_EXCL, 0o600)
            with os.fdopen(fd, "wb") as f:
                f.write(secrets.token_bytes(32))
        except FileExistsError:
            pass
        st = os.stat(path, follow_symlinks=False)
        if (hasattr(os, "getuid") and st.st_uid != os.getuid()) or st.st_mode & 0o077 or not path.is_file():
            return None
        value = path.read_bytes()
    except OSError:
        return None
    return value if len(value) == 32 else None


def _signature(key: str, payload: bytes, sec: bytes) -> str:
    return hmac.new(sec, key.encode() + b"\0" + payload, hashlib.sha256).hexdigest()


def _path(root: Path, name: str, key: str) -> Path:
    return root / name.replace("/", "_") / f"{key}{ENTRY_SUFFIX}"


def _verified_payload(path: Path, name: str, key: str, sec: bytes) -> bytes | None:
    """The payload of the entry at ``path`` once its header, key, length and signature are verified.

    None when there is no entry; ValueError saying what failed when there is one that fails.
    """
    try:
        data = path.read_bytes()
    except FileNotFoundError:
        return None
    if not data.startswith(_MAGIC):
        raise ValueError("not an entry of this cache's format")
    head, sep, payload = data[len(_MAGIC):].partition(b"\n")
    try:
        header = json.loads(head) if sep else None
    except (ValueError, UnicodeDecodeError):
        header = None
    if not isinstance(header, dict):
        raise ValueError("its header cannot be read")
    if header.get("name") != name or header.get("key") != key:
        raise ValueError("it carries another key than the one it is stored under")
    if header.get("length") != len(payload):
        raise ValueError(f"its payload holds {len(payload)} bytes, not the {header.get('length')} it declares")
    if not hmac.compare_digest(str(header.get("hmac", "")), _signature(key, payload, sec)):
        raise ValueError("its checksum does not match its payload (altered, or not written by this user)")
    return payload


def _write(path: Path, name: str, key: str, value, sec: bytes) -> None:
    payload = pickle.dumps(value, protocol=4)
    header = json.dumps({"name": name, "key": key, "length": len(payload),
                         "hmac": _signature(key, payload, sec)}).encode()
    path.parent.mkdir(parents=True, exist_ok=True)
    fd, tmp = tempfile.mkstemp(dir=path.parent, suffix=".tmp")
    try:
        with os.fdopen(fd, "wb") as f:
            f.write(_MAGIC + header + b"\n" + payload)
        os.replace(tmp, path)
    except BaseException:
        with contextlib.suppress(OSError):
            os.unlink(tmp)
        raise


def is_cached(name: str, args: tuple = (), kwargs: dict | None = None) -> bool:
    """Whether the result of ``name`` for these arguments is in the cache, as an entry that passes its checks.

    Examples
    --------
    >>> import os, tempfile
    >>> os.environ["GBCORE_CACHE"] = tempfile.mkdtemp()
    >>> @disk_cached("cube")
    ... def cube(x):
    ...     return x ** 3
    >>> is_cached("cube", (2,)), cube(2), is_cached("cube", (2,))
    (False, 8, True)
    >>> os.environ["GBCORE_CACHE"] = "off"
    """
    root, sec = cache_dir(), secret()
    if root is None or sec is None:
        return False
    try:
        key = _key(name, tuple(args), dict(kwargs or {}))
        return _verified_payload(_path(root, name, key), name, key, sec) is not None
    except (ValueError, OSError, pickle.PicklingError, TypeError, AttributeError):
        return False


def disk_cached(name: str):
    """Decorator: store the function's result on disk, once per code version and arguments.

    An entry that fails its checks (see the module's introduction) is ignored, recomputed and replaced, with one
    :class:`CacheWarning`.

    Parameters
    ----------
    name : str
        A stable name for the function's results (part of the key and the directory).

    Examples
    --------
    The second call with the same arguments reads the stored result; ``uncached`` always computes.

    >>> import os, tempfile
    >>> from unittest import mock
    >>> @disk_cached("hypot")
    ... def hypot(a, b):
    ...     print("computing")
    ...     return (a * a + b * b) ** 0.5
    >>> env = {"GBCORE_CACHE": tempfile.mkdtemp(), "XDG_CONFIG_HOME": tempfile.mkdtemp()}
    >>> with mock.patch.dict(os.environ, env):
    ...     print(hypot(3, 4), hypot(3, 4))
    computing
    5.0 5.0
    >>> hypot.uncached(3, 4)
    computing
    5.0
    """
    def decorate(fn):
        @functools.wraps(fn)
        def wrapper(*args, **kwargs):
            root = cache_dir()
            sec = secret() if root is not None else None
            if sec is None:
                return fn(*args, **kwargs)
            try:
                key = _key(name, args, kwargs)
            except (pickle.PicklingError, TypeError, AttributeError):
                return fn(*args, **kwargs)
            path = _path(root, name, key)
            try:
                payload = _verified_payload(path, name, key, sec)
                if payload is not None:
                    return pickle.loads(payload)
            except ValueError as exc:
                warnings.warn(f"results cache: the entry {path} was ignored and is recomputed and replaced: {exc}",
                              CacheWarning, stacklevel=2)
            except (OSError, EOFError, pickle.UnpicklingError, AttributeError, ImportError):
                pass                    # unreadable, or signed by this user for code that has since changed
            value = fn(*args, **kwargs)
            try:
                _write(path, name, key, value, sec)
            except (OSError, pickle.PicklingError, TypeError, AttributeError):
                pass
            return value

        wrapper.uncached = fn
        return wrapper

    return decorate


def clear() -> int:
    """Remove every cached result; returns how many files were removed.

    Examples
    --------
    >>> import os, tempfile
    >>> from unittest import mock
    >>> @disk_cached("square")
    ... def square(x):
    ...     return x * x
    >>> env = {"GBCORE_CACHE": tempfile.mkdtemp(), "XDG_CONFIG_HOME": tempfile.mkdtemp()}
    >>> with mock.patch.dict(os.environ, env):
    ...     _ = square(2), square(3)
    ...     print(clear(), clear())
    2 0
    """
    root = cache_dir()
    if root is None or not root.exists():
        return 0
    n = 0
    for path in root.rglob(f"*{ENTRY_SUFFIX}"):
        try:
            path.unlink()
            n += 1
        except OSError:
            pass
    return n
