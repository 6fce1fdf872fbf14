"""The cold ledger's two processes share the slow values: each is claimed once, the worker from the front of the
list and this process, when its own values are done, from the back (``gbcore.ledger.compute``)."""
from __future__ import annotations

import os

from gbcore.ledger import compute, registry


def test_the_worker_computes_only_the_tasks_it_claims(tmp_path, monkeypatch):
    registry._load_claims()
    ids = [c.id for c in registry.declared("design")][:3]
    done = []
    monkeypatch.setattr(compute, "_book_value", lambda i, m: done.append((i, m)))
    assert compute.claim_task(str(tmp_path), 1)                      # the other process has taken the second
    compute._worker_main([str(tmp_path), *(f"{i}\treference" for i in ids)])
    assert done == [(ids[0], "reference"), (ids[2], "reference")]
    assert not any(compute.claim_task(str(tmp_path), n) for n in range(3))


class _IdleWorker:
    """A worker that has started and claims nothing until it is waited for."""

    returncode = None

    def poll(self):
        return self.returncode

    def wait(self):
        self.returncode = 0
        return 0

    def kill(self):
        self.returncode = -9


def test_this_process_takes_the_tasks_the_worker_has_not_claimed_from_the_back(monkeypatch):
    claims = registry.declared("design")
    tasks = [(c.id, "reference") for c in claims[:4]]
    seen = {}

    def start(claims_dir, _tasks):
        seen["dir"] = claims_dir
        return _IdleWorker()

    monkeypatch.setattr(compute, "worker_tasks", lambda _claims: tasks)
    monkeypatch.setattr(compute, "_start_worker", start)
    calls = []
    monkeypatch.setattr(compute, "_book_value", lambda i, m: calls.append((i, m)))
    rows = compute.ledger("design")
    assert [r.id for r in rows] == [c.id for c in claims]
    assert calls == tasks[::-1]                 # each once, from the back (the worker claimed none)
    assert not os.path.exists(seen["dir"])           # the claim files are cleaned up
