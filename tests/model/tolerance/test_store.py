"""A tolerance study's chunks on disk: a killed run resumes with the missing chunks only; another study's chunk is refused."""
import os
import signal
import subprocess
import sys
import time
import warnings
import pandas as pd
import pytest

import gbcore
from tests.helpers import ROOT
from tests.model.tolerance.test_study import FILE


def test_a_study_killed_mid_run_resumes_with_only_the_missing_chunks(tmp_path):
    """SIGKILL a real run once it has written a chunk; the same study again computes the rest only and gives
    exactly the uninterrupted answer."""
    out = tmp_path / "study"
    cmd = [sys.executable, "-m", "gbcore", "tolerance", str(FILE), "--samples", "64", "--seed", "3",
           "--scheduler", "synchronous", "--chunk-groups", "2", "--out", str(out)]
    proc = subprocess.Popen(cmd, cwd=ROOT, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    try:
        deadline = time.monotonic() + 120
        while not list(out.glob("chunk-*.parquet")) and time.monotonic() < deadline and proc.poll() is None:
            time.sleep(0.01)
        os.kill(proc.pid, signal.SIGKILL)
    finally:
        proc.wait()
    done = {p.name: (p.stat().st_ino, p.stat().st_mtime_ns) for p in out.glob("chunk-*.parquet")}
    assert 1 <= len(done) < 32, "the run was killed before its first chunk or after its last"
    resumed = gbcore.tolerance_study(FILE, samples=64, seed=3, scheduler="synchronous", chunk_groups=2, out=out)
    whole = gbcore.tolerance_study(FILE, samples=64, seed=3, scheduler="synchronous", chunk_groups=2)
    assert resumed.as_dict() == whole.as_dict()
    pd.testing.assert_frame_equal(resumed.frame, whole.frame)
    for name, stamp in done.items():          # the chunks written before the kill were read, not computed again
        p = out / name
        assert (p.stat().st_ino, p.stat().st_mtime_ns) == stamp
    assert len(list(out.glob("chunk-*.parquet"))) == 32 and not list(out.glob("*.tmp"))


def test_a_chunk_of_another_study_is_ignored_with_one_warning_and_another_study_is_refused(tmp_path):
    out = tmp_path / "study"
    gbcore.tolerance_study(FILE, samples=4, seed=1, scheduler="synchronous", chunk_groups=2, out=out)
    other = tmp_path / "other"
    gbcore.tolerance_study(FILE, samples=4, seed=2, scheduler="synchronous", chunk_groups=2, out=other)
    (out / "chunk-000001.parquet").unlink()
    (other / "chunk-000001.parquet").rename(out / "chunk-000001.parquet")
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        again = gbcore.tolerance_study(FILE, samples=4, seed=1, scheduler="synchronous", chunk_groups=2, out=out)
    assert len(caught) == 1 and "chunk-000001.parquet" in str(caught[0].message)
    whole = gbcore.tolerance_study(FILE, samples=4, seed=1, scheduler="synchronous", chunk_groups=2)
    pd.testing.assert_frame_equal(again.frame, whole.frame)
    with pytest.raises(ValueError, match="holds another study"):
        gbcore.tolerance_study(FILE, samples=4, seed=9, scheduler="synchronous", chunk_groups=2, out=out)
