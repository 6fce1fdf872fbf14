"""The test suite computes everything it checks: the results cache of gbcore.theory.cache is off.

The whole ledger, which ``tests/ledger`` computes in full in a fresh interpreter with an empty cache of
its own, is afterwards copied into the results cache as it was set before the suite turned it off (the
path kept in :data:`RESULTS_CACHE_ENV`), so that the notebooks executed after the suite (``make test``
runs nbval next) read those values instead of computing them a second time.  The suite itself never
reads that cache.
"""
import os
import shutil
import tempfile

from gbcore.theory.cache import CACHE_ENV, cache_dir

#: the environment variable holding the user's results cache ("off" if it is off), set once by the first
#: process (xdist's workers inherit it after the cache has been turned off here)
RESULTS_CACHE_ENV = "GBCORE_TESTS_RESULTS_CACHE"
if RESULTS_CACHE_ENV not in os.environ:
    _user = cache_dir()
    os.environ[RESULTS_CACHE_ENV] = "off" if _user is None else str(_user)
os.environ[CACHE_ENV] = "off"

#: a directory the processes of one run share (the cold ledger of ``tests.helpers.cold_ledger``), made by the
#: first process and removed by it when the run ends
SHARED_ENV = "GBCORE_TESTS_SHARED"
_OWNS_SHARED = SHARED_ENV not in os.environ
if _OWNS_SHARED:
    os.environ[SHARED_ENV] = tempfile.mkdtemp(prefix="gbcore-tests-")


def pytest_sessionfinish(session):
    if _OWNS_SHARED and not hasattr(session.config, "workerinput"):
        shutil.rmtree(os.environ[SHARED_ENV], ignore_errors=True)


# Property tests draw the same examples on every run (a run that fails can be run again and fails again; a CI run
# does not fail on a case no earlier run met); ``pytest --hypothesis-profile=explore`` draws new ones, more of them.
from hypothesis import settings  # noqa: E402

settings.register_profile("repeatable", derandomize=True)
settings.register_profile("explore", derandomize=False, max_examples=500)
settings.load_profile("repeatable")
