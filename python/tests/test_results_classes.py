"""The typed result classes (gearlab/results.py, generated from the results schema): current with the
schema, the class of every shipped spec's every result, every property readable and equal to results.json,
and meaningful to a type checker (mypy --strict accepts a right use and refuses a wrong one)."""

import os
import pathlib
import subprocess
import sys

import numpy as np
import pytest

import gearlab
from gearlab import results
from _oracles import need

ROOT = pathlib.Path(__file__).resolve().parents[2]
SPECS = sorted((ROOT / "specs").glob("*.yaml"))


@pytest.fixture(autouse=True)
def at_root(monkeypatch):
    monkeypatch.chdir(ROOT)


def test_the_classes_are_what_the_schema_gives():
    r = subprocess.run([sys.executable, str(ROOT / "python" / "gen_results.py"), "--check"], capture_output=True, text=True)
    assert r.returncode == 0, r.stderr


def same(value, raw):
    if raw is None:
        return value is None
    if isinstance(value, (gearlab.Records, list)):
        return len(value) == len(raw) and all(same(v, x) for v, x in zip(value, raw))
    if isinstance(value, gearlab.Result):
        return value.to_dict() == raw
    if isinstance(value, np.ndarray):
        want = np.array([np.nan if x is None else x for x in np.ravel(np.array(raw, dtype=object))], dtype=value.dtype)
        return np.array_equal(value.ravel(), want, equal_nan=value.dtype.kind == "f")
    return value == raw


@pytest.mark.parametrize("spec", SPECS, ids=[p.stem for p in SPECS])
def test_every_result_is_its_kinds_class_and_every_property_reads(spec, shipped):
    report = shipped(spec)
    for id in report.ids:
        if id in report.failed:
            continue
        r = report[id]
        cls = results.KINDS[r.to_dict()["kind"]]
        assert type(r) is cls
        assert report.result(id, cls) is not None
        raw = r.to_dict()
        for name in dir(cls):
            if isinstance(getattr(cls, name, None), property) and not name.startswith("_"):
                assert same(getattr(r, name), raw.get(name)), f"{spec.stem} {id}.{name}"


def test_a_result_of_another_kind_is_refused():
    report = gearlab.load("specs/test-rig.yaml").run(analyses=["modes"])
    with pytest.raises(TypeError, match="modal"):
        report.result("modes", results.CampbellResult)
    modes = report.result("modes", results.ModalResult).modes
    assert isinstance(modes[0], results.ModeResult) and modes[0].type in ("rotational", "translational")
    assert "Hz" in (results.ModeResult.frequency_hz.__doc__ or "")


def test_mypy_strict_checks_uses_of_the_typed_results(tmp_path):
    need("mypy")
    good = tmp_path / "good.py"
    good.write_text(
        "import gearlab\n"
        "from gearlab.results import CampbellResult\n\n"
        "report = gearlab.load('specs/campbell-four-planet.yaml').run()\n"
        "c = report.result('campbell', CampbellResult)\n"
        "first: str = c.branches[0].type\n"
        "speeds = c.speeds_rpm\n"
        "print(first, speeds.shape, c.max_step_rpm)\n"
    )
    bad = tmp_path / "bad.py"
    bad.write_text(good.read_text().replace("first: str = c.branches[0].type", "first: int = c.branches[0].type"))
    env = {**os.environ, "MYPY_CACHE_DIR": str(tmp_path / "cache")}
    run = lambda p: subprocess.run([sys.executable, "-m", "mypy", "--strict", "--ignore-missing-imports", str(p)], capture_output=True, text=True, env=env)
    ok = run(good)
    assert ok.returncode == 0, ok.stdout
    wrong = run(bad)
    assert wrong.returncode != 0 and "bad.py:6" in wrong.stdout, wrong.stdout
