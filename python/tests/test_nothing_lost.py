"""Nothing lost from Python either (issue 43): the report-folder rules, thread-safe writes, strict value
types, fork and Ctrl-C, bounded messages, picklable reports.

Run from the repository root after `pip install ./python`: `python -m pytest python/tests`.
"""

import copy
import html
import json
import multiprocessing
import os
import pathlib
import pickle
import shutil
import signal
import sys
import threading
import time

import numpy as np
import pytest

import gearlab

ROOT = pathlib.Path(__file__).resolve().parents[2]
RIG = ROOT / "specs" / "test-rig.yaml"


@pytest.fixture(autouse=True)
def at_root(monkeypatch):
    monkeypatch.chdir(ROOT)


def _project(tmp_path):
    """A user's project: its spec inside a folder that holds an earlier report."""
    proj = tmp_path / "proj"
    (proj / "reports").mkdir(parents=True)
    return proj


def test_an_input_is_protected_after_the_working_folder_changes(tmp_path, monkeypatch):
    # 1a: the spec sits in an earlier report folder; the report is written there after an os.chdir.
    proj = _project(tmp_path)
    r1 = proj / "reports" / "r1"
    gearlab.load(RIG).run(analyses=["modes"]).write(r1)
    shutil.copy(RIG, r1 / "spec.yaml")
    monkeypatch.chdir(proj)
    report = gearlab.load("reports/r1/spec.yaml").run(analyses=["modes"])
    monkeypatch.chdir(tmp_path)
    with pytest.raises(gearlab.OutputError, match="an input of this command"):
        report.write(r1)
    assert (r1 / "spec.yaml").read_text() == RIG.read_text()
    # The same through run(out=...), refused before anything is computed.
    monkeypatch.chdir(proj)
    spec = gearlab.load("reports/r1/spec.yaml")
    monkeypatch.chdir(tmp_path)
    t0 = time.perf_counter()
    with pytest.raises(gearlab.OutputError, match="an input of this command"):
        spec.run(out=r1)
    assert (r1 / "spec.yaml").is_file()


def test_run_refuses_a_users_folder_before_computing(tmp_path):
    mine = tmp_path / "mine"
    mine.mkdir()
    (mine / "notes.txt").write_text("keep")
    text = (ROOT / "specs" / "campbell-four-planet.yaml").read_text().replace("points: 201", "points: 20001", 1)
    spec = gearlab.loads(text, ROOT / "specs" / "campbell-four-planet.yaml")
    t0 = time.perf_counter()
    with pytest.raises(gearlab.OutputError, match="nothing was written"):
        spec.run(out=mine)
    # A 20,001-speed Campbell takes seconds; the refusal comes first.
    assert time.perf_counter() - t0 < 1.0
    assert (mine / "notes.txt").read_text() == "keep"


@pytest.mark.parametrize("mine", ["figures/my-annotated-plot.png", "tables/measurements-2019.csv", "notes.md"])
def test_an_old_report_with_a_users_file_anywhere_in_it_is_refused(tmp_path, mine):
    # 1b: the legacy-report rule checks the whole tree, for Python as for the CLI.
    report = gearlab.load(RIG).run(analyses=["modes"])
    old = tmp_path / "old"
    report.write(old)
    page, results = (old / "index.html").read_bytes(), (old / "results.json").read_bytes()
    shutil.rmtree(old)
    old.mkdir()
    (old / "index.html").write_bytes(page)
    (old / "results.json").write_bytes(results)
    for f in ["tables/table-1.csv", "figures/figure-1-1.svg"]:
        (old / f).parent.mkdir(parents=True, exist_ok=True)
        (old / f).write_text("x")
    (old / mine).parent.mkdir(parents=True, exist_ok=True)
    (old / mine).write_text("mine")
    with pytest.raises(gearlab.OutputError, match="nothing was written"):
        report.write(old)
    assert (old / mine).read_text() == "mine"


def test_two_threads_writing_one_folder_leave_one_whole_report(tmp_path):
    # 1c: each round, two threads write different reports into one folder at once; the folder then holds
    # one of them whole (its results.json, index.html and files agree), the other writer succeeded before
    # or after it, or got a clear OutputError.
    a = gearlab.load(RIG).run(analyses=["modes"])
    b = gearlab.load(ROOT / "specs" / "lin-parker-1999.yaml").run()
    files = {r.title: sorted(n for n, _ in r._native.files()) for r in (a, b)}
    out = tmp_path / "shared"
    for round_ in range(12):
        errors = []

        def write(r):
            try:
                r.write(out)
            except gearlab.OutputError as e:
                errors.append(str(e))

        ts = [threading.Thread(target=write, args=(r,)) for r in (a, b)]
        for t in ts:
            t.start()
        for t in ts:
            t.join()
        assert len(errors) < 2, errors
        assert all("another gearlab run is writing" in e for e in errors), errors
        title = json.loads((out / "results.json").read_text())["title"]
        assert title in (a.title, b.title)
        assert html.escape(title, quote=False) in (out / "index.html").read_text(), "index.html of another report"
        have = sorted(
            str(p.relative_to(out)) for p in out.rglob("*") if p.is_file() and p.name != ".gearlab-report"
        )
        assert have == files[title], f"round {round_}: a mix of two reports"
        leftovers = [p.name for p in tmp_path.iterdir() if p.name != "shared"]
        assert leftovers == [], leftovers


def test_results_are_copies_and_arrays_read_only():
    # 2: mutating what a result gives changes no later read.
    report = gearlab.load(RIG).run(analyses=["modes"])
    d = report["modes"].to_dict()
    d["modes"][0]["frequency_hz"] = -1.0
    assert report["modes"].to_dict()["modes"][0]["frequency_hz"] != -1.0
    assert report.to_dict()["analyses"][0]["modes"][0]["frequency_hz"] != -1.0
    f = report["modes"].modes.frequency_hz
    with pytest.raises(ValueError):
        f[0] = 0.0
    g = f.copy()
    g[0] = 0.0  # a copy is the caller's own


@pytest.mark.parametrize("value", [True, "2e8", b"2e8", 2e8 + 1j, None, [2e8], float("nan"), 10**400])
def test_with_value_takes_real_numbers_only(value):
    spec = gearlab.load(RIG)
    with pytest.raises(gearlab.SpecError) as e:
        spec.with_value("gear.mesh.sun_planet.k", value).validate()
    assert e.value.path == "gear.mesh.sun_planet.k"
    assert len(str(e.value)) < 300


@pytest.mark.parametrize("value", [np.float64(2e8), np.float32(2e8), np.int64(200_000_000), 200_000_000])
def test_with_value_takes_numpy_scalars(value):
    spec = gearlab.load(RIG).with_value("gear.mesh.sun_planet.k", value)
    assert spec.validate()["title"]


def _gear():
    return {
        "planets": 3,
        "carrier": {"mass": 5.43, "inertia_r2": 6.29, "bearing": {"k": 1e8}},
        "ring": {"mass": 2.35, "inertia_r2": 3.0, "bearing": {"k": 1e8}, "torsion": {"k": 1e9}},
        "sun": {"mass": 0.4, "inertia_r2": 0.39, "bearing": {"k": 1e8}},
        "planet": {"mass": 0.66, "inertia_r2": 0.61, "bearing": {"k": 1e8}},
        "mesh": {"sun_planet": {"k": 5e8}, "ring_planet": {"k": 5e8}},
        "pressure_angle_deg": 24.6,
    }


def test_from_dict_refuses_what_is_not_plain_json_with_the_path():
    cyclic = {"title": "c", "analyses": []}
    cyclic["self"] = cyclic
    cases = [
        ({"title": "t", "gear": {**_gear(), "carrier": {**_gear()["carrier"], "mass": "5.43"}}}, "gear.carrier.mass"),
        ({"title": b"t"}, "title"),
        ({"title": "t", (1, 2): 3}, ""),
        ({"title": "t", "gear": {**_gear(), "planets": float("nan")}}, "gear.planets"),
        ({"title": "t", "gear": {**_gear(), "pressure_angle_deg": 24.6 + 1j}}, "gear.pressure_angle_deg"),
        (cyclic, "self"),
    ]
    for d, path in cases:
        with pytest.raises(gearlab.SpecError) as e:
            gearlab.Spec.from_dict(d)
        assert e.value.path == path, (path, str(e.value))
    # NumPy values and tuples are plain numbers and lists.
    d = {"title": "np", "gear": {**_gear(), "planets": np.int64(3)}, "analyses": ({"id": "m", "kind": "modal"},)}
    d["gear"]["carrier"] = {**d["gear"]["carrier"], "mass": np.float64(5.43)}
    r = gearlab.Spec.from_dict(d).run()
    assert r["m"].modes.frequency_hz.shape == (18,)


def test_a_selected_analysis_keeps_what_it_depends_on():
    # 4: `validation` of test-rig-identification takes the identification's modes.
    spec = gearlab.load(ROOT / "specs" / "test-rig-validation.yaml")
    ids = spec.validate()["analyses"]
    kinds = {a["id"]: a["kind"] for a in ids}
    chosen = [i for i, k in kinds.items() if k == "validation"]
    assert chosen
    r = spec.run(analyses=chosen[:1])
    assert r.ids == chosen[:1]
    assert not r.failed, r.failed


def test_messages_are_bounded_and_names_may_be_paths(tmp_path):
    # 4: a 100 MB line gives a short message; a Path names a spec.
    line = "title: " + "x" * (20 << 20) + " : y\nanalyses: [{id: m, kind: modal}]\n"
    with pytest.raises(gearlab.SpecError) as e:
        gearlab.loads(line, tmp_path / "long.yaml").validate()
    assert len(str(e.value)) < 5000
    spec = gearlab.loads(RIG.read_text(), pathlib.Path("specs") / "test-rig.yaml")
    assert spec.name == str(ROOT / "specs" / "test-rig.yaml")


def test_a_report_pickles_and_deep_copies_and_writes_the_same_folder(tmp_path):
    report = gearlab.load(RIG).run(analyses=["modes"])
    for other in (pickle.loads(pickle.dumps(report)), copy.deepcopy(report)):
        assert other.to_dict() == report.to_dict()
        assert np.array_equal(other["modes"].modes.frequency_hz, report["modes"].modes.frequency_hz)
        a, b = tmp_path / "a", tmp_path / "b"
        report.write(a)
        other.write(b)
        files = sorted(str(p.relative_to(a)) for p in a.rglob("*") if p.is_file())
        assert files == sorted(str(p.relative_to(b)) for p in b.rglob("*") if p.is_file())
        for f in files:
            assert (a / f).read_bytes() == (b / f).read_bytes(), f
        shutil.rmtree(a)
        shutil.rmtree(b)


def _campbell_in_child(q):
    try:
        r = gearlab.load(ROOT / "specs" / "campbell-four-planet.yaml").run()
        q.put(len(r["campbell"].branches))
    except Exception as e:  # pragma: no cover - reported to the parent
        q.put(repr(e))


@pytest.mark.skipif(not hasattr(os, "fork"), reason="fork is POSIX")
def test_a_campbell_runs_in_a_forked_child_after_a_run_in_the_parent():
    # 3: the run's threads are its own, so a child made by fork computes with fresh ones.
    gearlab.load(ROOT / "specs" / "campbell-four-planet.yaml").run()
    ctx = multiprocessing.get_context("fork")
    q = ctx.Queue()
    p = ctx.Process(target=_campbell_in_child, args=(q,))
    p.start()
    p.join(60)
    alive = p.is_alive()
    if alive:
        p.kill()
    assert not alive, "the child hung"
    assert isinstance(q.get(timeout=5), int)


def test_ctrl_c_stops_a_long_campbell_within_half_a_second(tmp_path):
    # 3: a 150,000-speed Campbell (several seconds), interrupted by SIGINT a second after it started,
    # raises KeyboardInterrupt within 0.5 s and writes nothing.
    text = (ROOT / "specs" / "campbell-four-planet.yaml").read_text().replace("points: 201", "points: 150000", 1)
    spec = gearlab.loads("limits: {memory_mib: 8192}\n" + text, ROOT / "specs" / "campbell-four-planet.yaml")
    out = tmp_path / "out"
    fired = []

    def interrupt():
        fired.append(time.perf_counter())
        os.kill(os.getpid(), signal.SIGINT)

    timer = threading.Timer(1.0, interrupt)
    timer.start()
    t0 = time.perf_counter()
    with pytest.raises(KeyboardInterrupt):
        spec.run(out=out)
    t1 = time.perf_counter()
    timer.cancel()
    assert fired, "the run ended before the interrupt"
    assert t1 - fired[0] < 0.5, f"{t1 - fired[0]:.2f} s from Ctrl-C to KeyboardInterrupt"
    assert not out.exists()
    # The next run is not affected.
    assert gearlab.load(RIG).run(analyses=["modes"])["modes"].modes.frequency_hz.size > 0


def test_two_threads_run_two_specs_at_once():
    text = (ROOT / "specs" / "campbell-four-planet.yaml").read_text().replace("points: 201", "points: 6001", 1)
    spec = gearlab.loads(text, ROOT / "specs" / "campbell-four-planet.yaml")
    results = []
    ts = [threading.Thread(target=lambda: results.append(spec.run())) for _ in range(2)]
    for t in ts:
        t.start()
    for t in ts:
        t.join()
    assert len(results) == 2
    assert results[0].to_dict() == results[1].to_dict()


def test_one_analysis_of_an_id_that_slugs_shows_inline():
    # Section anchors are the report's unique slugs; analysis_html finds them through the contents.
    gear = RIG.read_text()
    gear = gear[gear.index("gear:") : gear.index("analyses:")]
    ids = ["a b", "a/b", "a.b"]
    text = "title: t\n" + gear + "analyses:\n" + "".join(f'  - {{id: "{i}", kind: modal}}\n' for i in ids)
    r = gearlab.loads(text, ROOT / "specs" / "x.yaml").run()
    pages = [r.analysis_html(i) for i in ids]
    assert len(set(pages)) == 3
