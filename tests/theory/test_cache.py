"""The results cache: one computation per code version and arguments, never a stale result, and nothing read
that this user's gbcore did not write."""
import math
import os
import pickle
import warnings

import pytest

from gbcore.theory import cache


@pytest.fixture
def counted(tmp_path, monkeypatch):
    monkeypatch.setenv("GBCORE_CACHE", str(tmp_path))
    monkeypatch.setenv("XDG_CONFIG_HOME", str(tmp_path / "config"))   # the secret: this test's own
    calls = []

    @cache.disk_cached("test-square")
    def square(x, power=2):
        calls.append((x, power))
        return x ** power
    return square, calls


def test_computed_once_per_arguments(counted):
    square, calls = counted
    assert [square(3), square(3), square(4), square(3, power=3)] == [9, 9, 16, 27]
    assert calls == [(3, 2), (4, 2), (3, 3)]


def test_a_change_of_source_is_a_new_key(counted, monkeypatch):
    square, calls = counted
    square(5)
    monkeypatch.setattr(cache, "source_hash", lambda: "another version of gbcore")
    square(5)
    assert calls == [(5, 2), (5, 2)]


def test_off_computes_every_time(counted, monkeypatch):
    square, calls = counted
    monkeypatch.setenv("GBCORE_CACHE", "off")
    square(2), square(2)
    assert calls == [(2, 2), (2, 2)] and cache.cache_dir() is None


def _entry(tmp_path, x, power=2):
    key = cache._key("test-square", (x,), {"power": power} if power != 2 else {})
    return tmp_path / "test-square" / f"{key}{cache.ENTRY_SUFFIX}"


def _served_after(square, calls, x, n_calls, why=""):
    """Call square(x): one CacheWarning (saying ``why``), the true value, computed again; then served silently
    from the new entry."""
    with pytest.warns(cache.CacheWarning, match=f"ignored and is recomputed and replaced: .*{why}") as record:
        assert square(x) == x * x
    assert len([w for w in record if issubclass(w.category, cache.CacheWarning)]) == 1
    assert len(calls) == n_calls + 1
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        assert square(x) == x * x                     # the replaced entry is good: read, no warning
    assert len(calls) == n_calls + 1


def test_an_unreadable_entry_is_recomputed_and_replaced_with_one_warning(counted, tmp_path):
    square, calls = counted
    square(6)
    _entry(tmp_path, 6).write_bytes(b"not an entry")
    _served_after(square, calls, 6, 1)


def test_a_valid_pickle_at_a_key_path_is_never_served(counted, tmp_path):
    """Any pickle at the key's path was served before (a cached inf turned ledger rows to "differs")."""
    square, calls = counted
    square(7)
    _entry(tmp_path, 7).write_bytes(pickle.dumps(math.inf))
    _served_after(square, calls, 7, 1)


class _Payload:
    """Unpickling this would create a file: the proof that a file from a shared directory ran code."""

    def __reduce__(self):
        return (open, (os.environ["GBCORE_TEST_MARK"], "w"))


def test_an_entry_that_would_run_code_is_never_unpickled(counted, tmp_path, monkeypatch):
    square, calls = counted
    mark = tmp_path / "ran"
    monkeypatch.setenv("GBCORE_TEST_MARK", str(mark))
    square(8)
    path = _entry(tmp_path, 8)
    evil = pickle.dumps(_Payload())
    good = path.read_bytes()
    head = good[:good.index(b"\n", len(cache._MAGIC)) + 1]
    # the old format, and the new one with a header copied from a good entry (its length fixed up)
    for data in (evil, head.replace(f'"length": {len(good) - len(head)}'.encode(), f'"length": {len(evil)}'.encode())
                 + evil):
        path.write_bytes(data)
        with pytest.warns(cache.CacheWarning):
            assert square(8) == 64
        assert not mark.exists()


@pytest.mark.parametrize("fault, why", [("flip a byte", "checksum"), ("truncate", "it declares"),
                                        ("another key", "another key"), ("another secret", "checksum"),
                                        ("no header", "header")])
def test_an_altered_entry_is_ignored_recomputed_and_replaced(counted, tmp_path, fault, why):
    square, calls = counted
    square(3), square(4)
    path = _entry(tmp_path, 3)
    data = path.read_bytes()
    if fault == "flip a byte":
        data = data[:-1] + bytes([data[-1] ^ 1])
    elif fault == "truncate":
        data = data[:-3]
    elif fault == "another key":                     # a good entry, stored under another key
        data = _entry(tmp_path, 4).read_bytes()
    elif fault == "another secret":                  # signed by someone else's gbcore
        cache._write(path, "test-square", path.stem, 9, b"x" * 32)
        data = path.read_bytes()
    else:
        data = cache._MAGIC + data[data.index(b"\n", len(cache._MAGIC)) + 1:]
    path.write_bytes(data)
    assert not cache.is_cached("test-square", (3,))
    _served_after(square, calls, 3, 2, why)
    assert cache.is_cached("test-square", (3,))


def test_an_entry_carries_its_key_and_the_checksum_of_its_payload(counted, tmp_path):
    import json

    square, _ = counted
    square(5)
    path = _entry(tmp_path, 5)
    data = path.read_bytes()
    assert data.startswith(cache._MAGIC)
    head, _, payload = data[len(cache._MAGIC):].partition(b"\n")
    header = json.loads(head)
    assert header["key"] == path.stem and header["name"] == "test-square" and header["length"] == len(payload)
    assert header["hmac"] == cache._signature(path.stem, payload, cache.secret())
    assert pickle.loads(payload) == 25


def test_a_secret_others_can_read_is_not_trusted(counted, tmp_path):
    square, calls = counted
    assert cache.secret() is not None
    secret = tmp_path / "config" / "gbcore" / "cache-secret"
    assert secret.stat().st_mode & 0o777 == 0o600
    secret.chmod(0o644)
    assert cache.secret() is None
    square(2), square(2)                               # the cache is not used: computed each time, nothing written
    assert calls == [(2, 2), (2, 2)] and not list(tmp_path.rglob(f"*{cache.ENTRY_SUFFIX}"))
    assert not cache.is_cached("test-square", (2,))


def test_is_cached_sees_only_good_entries(counted, tmp_path):
    square, _ = counted
    assert not cache.is_cached("test-square", (11,))
    square(11)
    assert cache.is_cached("test-square", (11,)) and not cache.is_cached("test-square", (11,), {"power": 3})
    assert cache.clear() == 1 and not cache.is_cached("test-square", (11,))


def test_source_hash_changes_with_the_bytes_of_a_source_file(tmp_path, monkeypatch):
    """Same files, same paths, same lengths: one byte of one file changed gives another hash (a result computed
    by other code is never served); renaming a file does too."""
    pkg = tmp_path / "pkg"
    (pkg / "sub").mkdir(parents=True)
    (pkg / "a.py").write_text("x = 1\n")
    (pkg / "sub" / "b.py").write_text("y = 2\n")
    monkeypatch.setattr(cache, "_PACKAGE", pkg)
    cache.source_hash.cache_clear()
    try:
        first = cache.source_hash()
        (pkg / "sub" / "b.py").write_text("y = 3\n")
        cache.source_hash.cache_clear()
        second = cache.source_hash()
        (pkg / "sub" / "b.py").rename(pkg / "sub" / "c.py")
        cache.source_hash.cache_clear()
        third = cache.source_hash()
    finally:
        cache.source_hash.cache_clear()
    assert len({first, second, third}) == 3


def test_source_hash_covers_every_module():
    h = cache.source_hash()
    assert len(h) == 64 and h == cache.source_hash()


@pytest.mark.parametrize("name", cache.ARITHMETIC_ENV)
def test_source_hash_changes_with_the_simd_kernels_asked_for(monkeypatch, name):
    """A result computed with numpy's or OpenBLAS's other kernels (last digits differ) is never served."""
    cache.source_hash.cache_clear()
    monkeypatch.setenv(name, "one setting")
    first = cache.source_hash()
    cache.source_hash.cache_clear()
    monkeypatch.setenv(name, "another setting")
    try:
        assert cache.source_hash() != first
    finally:
        cache.source_hash.cache_clear()
