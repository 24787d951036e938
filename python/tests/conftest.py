"""Shared by the package's tests: each shipped spec is run once per session (several test files compare
its report with the published one), and the same `Report` is handed to each (reports are read-only:
results are copies)."""

import os
import pathlib

import pytest

import gearlab

ROOT = pathlib.Path(__file__).resolve().parents[2]
_REPORTS: dict = {}


@pytest.fixture(scope="session")
def shipped():
    """`shipped(path)`: the report of a shipped spec (run from the repository root, as the goldens were)."""

    def get(spec):
        spec = pathlib.Path(spec)
        if spec.stem not in _REPORTS:
            here = os.getcwd()
            os.chdir(ROOT)
            try:
                _REPORTS[spec.stem] = gearlab.load(os.path.relpath(spec, ROOT)).run()
            finally:
                os.chdir(here)
        return _REPORTS[spec.stem]

    return get
