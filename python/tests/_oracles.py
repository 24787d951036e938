"""The optional modules a test compares with (pandas, xarray, pyuff, npTDMS, scipy): required where
GEARLAB_REQUIRE_PYTHON_ORACLES is set (.ci/run sets it, so a missing one fails the build instead of
skipping in silence), else a missing one skips the tests that need it."""

import os

import pytest


def need(module):
    if os.environ.get("GEARLAB_REQUIRE_PYTHON_ORACLES"):
        return __import__(module, fromlist=["_"])
    return pytest.importorskip(module)
