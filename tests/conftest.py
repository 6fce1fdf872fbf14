"""The test suite computes everything it checks: the results cache of gbcore.theory.cache is off."""
import os

os.environ["GBCORE_CACHE"] = "off"
