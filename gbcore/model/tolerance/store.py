"""The study's results on disk: one Parquet file per chunk of designs, written as each chunk finishes.

A directory holds one study.  ``study.json`` names it: the nominal bearing,
the tolerances, N, the seed and the chunk size, and the study's id (a SHA-256
of all of them and gbcore's version).  Chunk ``k`` holds the designs
``k × chunk`` to ``(k + 1) × chunk − 1``: their sample index, their factors and
their results, with the study id in the file's metadata.  A chunk is written to
a temporary name and renamed into place, so that a study killed at any moment
(SIGKILL included) leaves whole chunks only; run again, it reads them and
computes only the chunks that are missing.

A chunk is taken only when its study id, its sample indices and its factors
(bit for bit) are those the study's spec and seed give: no design is counted
twice or taken from another study; chunk files that fail the check are left
alone and named in one warning.  A directory whose ``study.json`` describes
another study is refused.

Examples
--------
>>> from gbcore.model.tolerance.store import study_id
>>> study_id({"samples": 8, "seed": 0}) == study_id({"seed": 0, "samples": 8})
True
"""
from __future__ import annotations

import hashlib
import json
import os
import warnings
from pathlib import Path

import numpy as np

__all__ = ["ChunkStore", "study_id"]

SPEC_FILE = "study.json"


def study_id(spec: dict) -> str:
    """The SHA-256 of a study's spec (canonical JSON).

    Examples
    --------
    >>> i = study_id({"samples": 8, "seed": 0})
    >>> len(i), i == study_id({"samples": 8, "seed": 1})       # 64 hex digits; another seed, another study
    (64, False)
    """
    return hashlib.sha256(json.dumps(spec, sort_keys=True, ensure_ascii=True).encode()).hexdigest()


class ChunkStore:
    """The chunk files of one study in a directory (created if missing).

    Examples
    --------
    A chunk of three designs written and read back; the directory then refuses another study:

    >>> import pathlib, tempfile
    >>> import numpy as np, pandas as pd
    >>> frame = pd.DataFrame({"sample": np.arange(3), "f_clearance": [0.98, 1.01, 1.02],
    ...                       "onset_rpm": [35900.0, 35100.0, 34800.0]})
    >>> expected = {0: (np.arange(3), frame[["f_clearance"]].to_numpy())}
    >>> with tempfile.TemporaryDirectory() as d:
    ...     store = ChunkStore(d, {"samples": 2, "seed": 0})
    ...     store.write(0, frame)
    ...     held = ChunkStore(d, {"samples": 2, "seed": 0}).read(expected)   # a second run of the same study
    ...     files = sorted(p.name for p in pathlib.Path(d).iterdir())
    ...     try:
    ...         ChunkStore(d, {"samples": 4, "seed": 0})
    ...     except ValueError as exc:
    ...         refused = str(exc).split(" (")[0].replace(d, "DIR")
    >>> files, held[0]["onset_rpm"].tolist()
    (['chunk-000000.parquet', 'study.json'], [35900.0, 35100.0, 34800.0])
    >>> refused
    "--out 'DIR' holds another study"
    """

    def __init__(self, directory, spec: dict):
        self.dir = Path(directory)
        self.spec = spec
        self.id = study_id(spec)
        if self.dir.exists() and not self.dir.is_dir():
            raise ValueError(f"--out {str(self.dir)!r} is a file, not a directory")
        try:
            self.dir.mkdir(parents=True, exist_ok=True)
        except OSError as exc:
            raise ValueError(f"--out {str(self.dir)!r} cannot be created: {exc.strerror or exc}") from None
        if not os.access(self.dir, os.W_OK):
            raise ValueError(f"--out {str(self.dir)!r} cannot be written")
        spec_path = self.dir / SPEC_FILE
        if spec_path.exists():
            try:
                held = json.loads(spec_path.read_text()).get("id")
            except (OSError, ValueError):
                held = None
            if held != self.id:
                raise ValueError(f"--out {str(self.dir)!r} holds another study (its {SPEC_FILE} differs: other "
                                 "file, tolerances, samples, seed or gbcore version); give an empty directory")
        else:
            self._write_atomic(spec_path, json.dumps({"id": self.id, "spec": self.spec}, indent=1).encode())
        for tmp in self.dir.glob("*.tmp"):          # left by a run killed while writing
            tmp.unlink(missing_ok=True)

    def path(self, chunk: int) -> Path:
        return self.dir / f"chunk-{chunk:06d}.parquet"

    @staticmethod
    def _write_atomic(path: Path, data: bytes) -> None:
        tmp = path.with_name(path.name + f".{os.getpid()}.tmp")
        with open(tmp, "wb") as fh:
            fh.write(data)
            fh.flush()
            os.fsync(fh.fileno())
        os.replace(tmp, path)

    def write(self, chunk: int, frame) -> None:
        """Write one chunk's results (a DataFrame with ``sample`` and the factor columns) atomically."""
        import pyarrow as pa
        import pyarrow.parquet as pq

        table = pa.Table.from_pandas(frame, preserve_index=False)
        table = table.replace_schema_metadata({**(table.schema.metadata or {}), b"gbcore_study": self.id.encode(),
                                               b"gbcore_chunk": str(chunk).encode()})
        sink = pa.BufferOutputStream()
        pq.write_table(table, sink)
        self._write_atomic(self.path(chunk), sink.getvalue().to_pybytes())

    def read(self, expected: dict) -> dict:
        """The chunks already on disk that belong to this study: {chunk: DataFrame}.

        ``expected`` maps each chunk to its (sample indices, factors); a file whose study id, indices or
        factors differ is not taken, and all such files are named in one warning.
        """
        import pyarrow.parquet as pq

        held, foreign = {}, []
        for path in sorted(self.dir.glob("chunk-*.parquet")):
            try:
                chunk = int(path.stem.split("-")[1])
                table = pq.read_table(path)
                meta = table.schema.metadata or {}
                frame = table.to_pandas()
                ok = (meta.get(b"gbcore_study") == self.id.encode() and chunk in expected
                      and meta.get(b"gbcore_chunk") == str(chunk).encode())
                if ok:
                    idx, x = expected[chunk]
                    cols = [c for c in frame.columns if c.startswith("f_")]
                    ok = (np.array_equal(frame["sample"].to_numpy(), idx)
                          and np.array_equal(frame[cols].to_numpy(float), x))
            except (ValueError, OSError, KeyError, IndexError) as exc:    # unreadable: not this study's
                ok = False
                del exc
            if ok:
                held[chunk] = frame
            else:
                foreign.append(path.name)
        if foreign:
            warnings.warn(f"{len(foreign)} chunk file(s) in {str(self.dir)!r} do not belong to this study "
                          f"(another study id, or samples that differ from its spec and seed) and are ignored: "
                          f"{', '.join(foreign[:5])}{' ...' if len(foreign) > 5 else ''}", stacklevel=2)
        return held
