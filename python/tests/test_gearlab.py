"""The Python package against the CLI it shares its core with.

Run from the repository root after `pip install ./python`: `python -m pytest python/tests`.
"""

import json
import pathlib
import threading
import time

import numpy as np
import pytest

import gearlab

ROOT = pathlib.Path(__file__).resolve().parents[2]
SPECS = sorted((ROOT / "specs").glob("*.yaml"))


@pytest.fixture(autouse=True)
def at_root(monkeypatch):
    # Specs name their data files relative to themselves; the goldens were made from the root.
    monkeypatch.chdir(ROOT)


def test_the_shipped_specs_are_all_here():
    assert len(SPECS) >= 18


@pytest.mark.parametrize("spec", SPECS, ids=[p.stem for p in SPECS])
def test_every_shipped_spec_gives_the_clis_results_json(spec, shipped):
    report = shipped(spec)
    golden = json.loads((ROOT / "reports" / spec.stem / "results.json").read_text())
    assert report.to_dict() == golden
    assert report.ids == [a["id"] for a in golden["analyses"]]
    # Each analysis's result (parsed on its own, when first asked for) is its object of results.json.
    for a in golden["analyses"]:
        if a["id"] not in report.failed:
            assert report[a["id"]].to_dict() == a


def test_modal_results_are_arrays_of_the_documented_shape_and_dtype():
    report = gearlab.load("specs/test-rig.yaml").run(analyses=["modes"])
    modal = report["modes"]
    n = len(modal.dofs)
    f = modal.modes.frequency_hz
    assert f.dtype == np.float64 and f.shape == (n,)
    assert np.all(np.diff(f) >= 0), "ascending"
    assert modal.modes.damping_ratio.shape == (n,)
    assert modal.modes.multiplicity.dtype == np.int64
    assert modal.planet_angles_deg.dtype == np.float64
    assert isinstance(modal.frame, str) and isinstance(modal.coriolis, bool)
    # Field access by key and by attribute agree; to_dict is the plain JSON.
    assert modal["frame"] == modal.frame
    assert modal.to_dict()["modes"][0]["frequency_hz"] == f[0]
    with pytest.raises(AttributeError, match="no field"):
        modal.no_such_field


def test_campbell_branches_are_a_branch_by_speed_matrix():
    report = gearlab.load("specs/campbell-four-planet.yaml").run()
    c = report["campbell"]
    speeds = c.speeds_rpm
    freqs = c.branches.frequencies_hz
    assert speeds.dtype == np.float64 and speeds.ndim == 1
    assert freqs.shape == (len(c.branches), len(speeds))
    assert np.isfinite(freqs).all()


def test_psds_are_arrays_against_their_frequencies():
    report = gearlab.load("specs/spinning-test.yaml").run()
    spectra = next(report[i] for i in report.ids if report[i].kind == "spectra")
    rec = spectra.recordings[0]
    f = rec.frequencies_hz
    assert f.dtype == np.float64 and f[0] == 0.0
    for name in spectra.channels:
        psd = rec.channels[name]
        assert psd.shape == f.shape and psd.dtype == np.float64
        assert np.nanmin(psd) > 0


def test_a_spec_error_is_a_spec_error_with_its_line_and_column(tmp_path, monkeypatch):
    text = "title: bad\ngear:\n  planets: 3\n  carrier: {mass: 1.0}\nanalyses: [{id: m, kind: modal}]\n"
    with pytest.raises(gearlab.SpecError) as e:
        gearlab.loads(text, "bad.yaml").validate()
    # Line 4, column 13: the first key of the carrier's mapping, which lacks `inertia_r2`. The name is
    # made absolute when the spec is loaded (from the folder it was loaded in).
    where = str(ROOT / "bad.yaml")
    assert (e.value.file, e.value.line, e.value.column) == (where, 4, 13)
    assert e.value.path == "gear.carrier"
    assert str(e.value).startswith(where + ":4:13: `gear.carrier`: missing field `inertia_r2`")
    message = str(e.value).replace(where, "bad.yaml")
    # An unknown analysis id names the ones there are.
    with pytest.raises(gearlab.SpecError, match="ids: modes, modes-fixed"):
        gearlab.load("specs/test-rig.yaml").run(analyses=["nope"])
    # A value set from Python is checked as `over:` checks its cases.
    with pytest.raises(gearlab.SpecError) as e:
        gearlab.load("specs/test-rig.yaml").with_value("gear.mesh.sun_planet.k", -1.0).validate()
    assert e.value.path == "gear.mesh.sun_planet.k"
    # The same text as the CLI prints (after its `error: `).
    cli = ROOT / "target" / "release" / "gearlab"
    if cli.exists():
        import subprocess

        monkeypatch.chdir(tmp_path)
        (tmp_path / "bad.yaml").write_text(text)
        p = subprocess.run([str(cli), "validate", "bad.yaml"], capture_output=True, text=True)
        assert p.returncode == 2
        assert p.stderr.strip() == "error: " + message


def test_with_value_in_a_loop_gives_the_frequencies_of_over():
    values = np.linspace(1e8, 1e9, 100)
    base = gearlab.load("specs/test-rig.yaml")
    text = base.text.replace(
        "kind: modal\n", "kind: modal\n    over: {path: gear.mesh.sun_planet.k, values: " + json.dumps(list(values)) + "}\n", 1
    )
    over = gearlab.loads(text, "specs/test-rig.yaml").run(analyses=["modes"])["modes"]
    assert len(over.cases) == 100
    for v, case in zip(values, over.cases):
        one = base.with_value("gear.mesh.sun_planet.k", v).run(analyses=["modes"])["modes"]
        assert np.array_equal(one.modes.frequency_hz, case.modes.frequency_hz)


def test_the_gil_is_released_during_a_long_campbell_sweep():
    text = (ROOT / "specs" / "campbell-four-planet.yaml").read_text().replace("points: 201", "points: 20001", 1)
    spec = gearlab.loads(text, "specs/campbell-four-planet.yaml")
    counts = []
    done = threading.Event()

    def count():
        n = 0
        while not done.is_set():
            n += 1
            if n % 1000 == 0:
                counts.append((time.perf_counter(), n))

    t = threading.Thread(target=count)
    t0 = time.perf_counter()
    t.start()
    spec.run(analyses=["campbell"])
    t1 = time.perf_counter()
    done.set()
    t.join()
    during = [n for (at, n) in counts if t0 < at < t1]
    assert t1 - t0 > 0.2, "the sweep is long enough to tell"
    # With the GIL held the counting thread would stall for the whole run.
    assert len(during) > 50, f"the other thread counted {len(during)} thousands in {t1 - t0:.2f} s"


def test_write_keeps_the_clis_safety(tmp_path):
    report = gearlab.load("specs/test-rig.yaml").run()
    out = report.write(tmp_path / "r")
    assert (pathlib.Path(out) / "index.html").is_file()
    assert json.loads((pathlib.Path(out) / "results.json").read_text()) == report.to_dict()
    mine = tmp_path / "mine"
    mine.mkdir()
    (mine / "notes.txt").write_text("keep me")
    with pytest.raises(gearlab.OutputError, match="nothing was written"):
        report.write(mine)
    assert (mine / "notes.txt").read_text() == "keep me"
    # Rewriting a report gearlab made is allowed.
    report.write(tmp_path / "r")


def test_reports_show_inline_in_a_notebook():
    report = gearlab.load("specs/test-rig.yaml").run()
    page = report.html()
    assert page.startswith("<!DOCTYPE html>") and "<svg" in page
    assert "srcdoc=" in report._repr_html_()
    one = report.analysis_html("modes")
    assert "modes-fixed" not in one.split("srcdoc=", 1)[1].split("<main>", 1)[1]


def test_from_dict_and_the_schema():
    spec = gearlab.Spec.from_dict(
        {
            "title": "from a dict",
            "gear": {
                "planets": 3,
                "carrier": {"mass": 5.43, "inertia_r2": 6.29, "bearing": {"k": 1e8}, "torsion": {"k": 0}},
                "ring": {"mass": 2.35, "inertia_r2": 3.0, "bearing": {"k": 1e8}, "torsion": {"k": 1e9}},
                "sun": {"mass": 0.4, "inertia_r2": 0.39, "bearing": {"k": 1e8}, "torsion": {"k": 0}},
                "planet": {"mass": 0.66, "inertia_r2": 0.61, "bearing": {"k": 1e8}},
                "mesh": {"sun_planet": {"k": 5e8}, "ring_planet": {"k": 5e8}},
                "pressure_angle_deg": 24.6,
            },
            "analyses": [{"id": "m", "kind": "modal"}],
        }
    )
    r = spec.run()
    assert r["m"].modes.frequency_hz.shape == (3 * 6,)
    schema = gearlab.results_schema()
    assert schema["$schema"].startswith("http://json-schema.org/draft-07")


def test_the_example_runs(capsys, tmp_path, monkeypatch):
    import runpy

    monkeypatch.chdir(tmp_path)  # where it writes its figure
    runpy.run_path(str(ROOT / "python" / "examples" / "mesh_stiffness_sweep.py"), run_name="__main__")
    out = capsys.readouterr().out
    assert "mesh_stiffness_sweep.png" in out or "k_sp =" in out


def test_a_failed_analysis_raises_the_exception_class_of_its_kind_of_error():
    # The undamped gear's dynamic stiffness is singular at 0 Hz (its rigid-body mode): the FRF fails with a
    # singular matrix, the modal analysis still runs.
    text = (ROOT / "specs" / "lin-parker-two-planet.yaml").read_text().split("analyses:")[0] + (
        "analyses:\n"
        "  - {id: h, kind: frf, frame: fixed, frequency_hz: [0, 100], points: [{body: sun, dir: u}]}\n"
        "  - {id: modes, kind: modal}\n"
    )
    report = gearlab.loads(text, "specs/undamped.yaml").run()
    assert set(report.failed) == {"h"}
    with pytest.raises(gearlab.SingularError) as e:
        report["h"]
    assert isinstance(e.value, gearlab.AnalysisError) and e.value.analysis == "h"
    assert "singular at 0" in str(e.value)
    assert report.to_dict()["analyses"][0]["failure"] == "singular"
    assert len(report["modes"].modes) == 15
    # Every kind of failure the core names has its class, each an AnalysisError.
    schema = gearlab.results_schema()
    failed = next(v for v in schema["properties"]["analyses"]["items"]["oneOf"] if "failure" in v["properties"])
    for kind in failed["properties"]["failure"]["enum"]:
        if kind not in ("spec", "io", "template", "usage"):
            assert issubclass(gearlab._ANALYSIS_ERRORS[kind], gearlab.AnalysisError), kind


def test_a_progress_callback_hears_every_loop_to_its_end():
    text = (ROOT / "specs" / "campbell-four-planet.yaml").read_text().replace("points: 201", "points: 4001", 1)
    spec = gearlab.loads(text, ROOT / "specs" / "campbell-four-planet.yaml")
    heard = []
    report = spec.run(progress=lambda label, done, total: heard.append((label, done, total)))
    assert heard, "no progress was reported"
    labels = {h[0] for h in heard}
    for label in labels:
        mine = [h for h in heard if h[0] == label]
        assert [h[1] for h in mine] == sorted(h[1] for h in mine), f"{label}: progress went back"
        assert mine[-1][1] == mine[-1][2], f"{label}: the last call was not the end ({mine[-1]})"
    assert report["campbell"].speeds_rpm.size == 4001


def test_an_exception_in_the_progress_callback_stops_the_run():
    text = (ROOT / "specs" / "campbell-four-planet.yaml").read_text().replace("points: 201", "points: 100000", 1)
    spec = gearlab.loads("limits: {memory_mib: 8192}\n" + text, ROOT / "specs" / "campbell-four-planet.yaml")

    raised = []

    def stop(label, done, total):
        if done > 0:
            raised.append((time.perf_counter(), done, total))
            raise RuntimeError("enough")

    with pytest.raises(RuntimeError, match="enough"):
        spec.run(progress=stop)
    t1 = time.perf_counter()
    # The run stopped at its next step, far from the end of its 100,000 speeds, and returned at once.
    (at, done, total) = raised[0]
    assert done < total
    assert t1 - at < 0.5, f"{t1 - at:.2f} s from the callback's exception to the caller"


def test_run_many_gives_each_specs_report_in_order():
    specs = [ROOT / "specs" / "test-rig.yaml", gearlab.load("specs/campbell-four-planet.yaml")]
    reports = gearlab.run_many(specs, workers=2)
    assert [r.to_dict()["title"] for r in reports] == [
        json.loads((ROOT / "reports" / s / "results.json").read_text())["title"] for s in ("test-rig", "campbell-four-planet")
    ]
    assert reports[0].to_dict() == json.loads((ROOT / "reports" / "test-rig" / "results.json").read_text())
    with pytest.raises(gearlab.SpecError, match="workers"):
        gearlab.run_many(specs, workers=0)
    with pytest.raises(gearlab.SpecError, match="progress"):
        gearlab.load("specs/test-rig.yaml").run(progress="yes")


def test_progress_true_shows_tqdm_bars_where_tqdm_is_installed(capfd):
    pytest.importorskip("tqdm")
    text = (ROOT / "specs" / "campbell-four-planet.yaml").read_text().replace("points: 201", "points: 4001", 1)
    gearlab.loads(text, ROOT / "specs" / "campbell-four-planet.yaml").run(progress=True)
    err = capfd.readouterr().err
    assert "it/s" in err or "4001/4001" in err, err[-500:]
