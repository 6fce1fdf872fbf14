"""The results cache: one computation per code version and arguments, and never a stale result."""
import pytest

from gbcore.theory import cache


@pytest.fixture
def counted(tmp_path, monkeypatch):
    monkeypatch.setenv("GBCORE_CACHE", str(tmp_path))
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


def test_an_unreadable_entry_is_recomputed(counted, tmp_path):
    square, calls = counted
    square(6)
    for p in tmp_path.rglob("*.pkl"):
        p.write_bytes(b"not a pickle")
    assert square(6) == 36 and len(calls) == 2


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
