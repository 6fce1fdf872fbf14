"""A tolerance study is reproducible: the same seed gives the same answer, in this process or on a Dask cluster."""
import json

import numpy as np
import pandas as pd

import gbcore
from tests.helpers import EXAMPLES

FILE = EXAMPLES / "rig-tolerances.toml"


def test_same_seed_same_answer_other_seed_other_designs():
    a = gbcore.tolerance_study(FILE, samples=4, seed=11, scheduler="synchronous")
    b = gbcore.tolerance_study(FILE, samples=4, seed=11, scheduler="synchronous")
    c = gbcore.tolerance_study(FILE, samples=4, seed=12, scheduler="synchronous")
    assert a.as_dict() == b.as_dict()
    pd.testing.assert_frame_equal(a.frame, b.frame)
    assert not np.array_equal(a.frame.filter(like="f_").to_numpy(), c.frame.filter(like="f_").to_numpy())
    json.dumps(a.as_dict(), allow_nan=False)


def test_a_local_cluster_of_two_workers_gives_the_answer_of_this_process():
    """The default engine (a LocalCluster of two worker processes) and a running scheduler given by its
    address give, chunk for chunk, the answer of this process alone."""
    from distributed import LocalCluster

    local = gbcore.tolerance_study(FILE, samples=8, seed=5, scheduler="synchronous", chunk_groups=2)
    dist = gbcore.tolerance_study(FILE, samples=8, seed=5, workers=2, chunk_groups=2)
    assert dist.as_dict() == local.as_dict()
    pd.testing.assert_frame_equal(dist.frame, local.frame)
    with LocalCluster(n_workers=2, threads_per_worker=1, processes=False, dashboard_address=None) as cluster:
        remote = gbcore.tolerance_study(FILE, samples=8, seed=5, scheduler=cluster.scheduler_address,
                                        chunk_groups=2)
    assert remote.as_dict() == local.as_dict()
