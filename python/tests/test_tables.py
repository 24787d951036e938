"""DataFrames and xarray objects of results against the report's own CSVs and results.json.

Every shipped spec is run; each analysis's DataFrames are compared cell by cell with the CSVs of its
published report (reports/<spec>/), read here with Python's csv module: a number equal as a float, an empty
cell missing, true/false as bool, text as text. Gridded results round-trip through xarray to the arrays of
results.json.
"""

import csv
import math
import pathlib

import numpy as np
import pytest

import gearlab
from _oracles import need

pd = need("pandas")
xr = need("xarray")

ROOT = pathlib.Path(__file__).resolve().parents[2]
SPECS = sorted((ROOT / "specs").glob("*.yaml"))


@pytest.fixture(autouse=True)
def at_root(monkeypatch):
    monkeypatch.chdir(ROOT)


def published_csvs(stem):
    """Every CSV of a published report (tables, figure data, files beside it, simulated recordings): path
    (relative to the report) → rows of text cells."""
    base = ROOT / "reports" / stem
    out = {}
    for p in sorted(base.rglob("*.csv")):
        rel = p.relative_to(base).as_posix()
        with open(p, newline="", encoding="utf-8") as f:
            out[rel] = list(csv.reader(f))
    return out


def same_cell(text, value, where):
    if text == "":
        assert value is None or (isinstance(value, float) and math.isnan(value)) or pd.isna(value), where
    elif isinstance(value, (bool, np.bool_)):
        assert text == ("true" if value else "false"), where
    elif isinstance(value, (int, float, np.integer, np.floating)):
        assert float(text) == float(value), f"{where}: {text} != {value!r}"
    else:
        assert str(value) == text, f"{where}: {text!r} != {value!r}"


def assert_frame_is_csv(df, rows, where):
    header, body = rows[0], rows[1:]
    assert list(df.columns) == header, where
    assert len(df) == len(body), where
    for j, name in enumerate(header):
        col = df[name].tolist()
        for i, r in enumerate(body):
            same_cell(r[j] if j < len(r) else "", col[i], f"{where} row {i + 1} column {name}")


@pytest.mark.parametrize("spec", SPECS, ids=[p.stem for p in SPECS])
def test_every_result_to_pandas_equals_its_csvs_cell_by_cell(spec, shipped):
    report = shipped(spec)
    csvs = published_csvs(spec.stem)
    seen = set()
    for id in report.ids:
        if id in report.failed:
            continue
        for name, df in report[id].frames().items():
            path = df.attrs["csv"]
            assert path in csvs, f"{id}/{name}: {path} is not in the published report"
            assert_frame_is_csv(df, csvs[path], f"{spec.stem} {path}")
            assert df.attrs["caption"], path
            seen.add(path)
        main = report[id].to_pandas() if report[id].frames() else None
        if main is not None:
            assert not main.attrs["csv"].endswith("table-0.csv") or len(report[id].frames()) == 1
    for name, df in report.tables().items():
        assert_frame_is_csv(df, csvs[df.attrs["csv"]], f"{spec.stem} {name}")
        seen.add(df.attrs["csv"])
    # Every data CSV of the report is some result's DataFrame.
    assert seen == set(csvs), sorted(set(csvs) - seen)


def test_mode_types_are_categorical_and_mode_numbers_whole():
    df = gearlab.load("specs/test-rig.yaml").run(analyses=["modes"])["modes"].to_pandas()
    assert df.attrs["csv"] == "tables/modes/table-1.csv"
    assert df["type"].dtype == "category"
    assert list(df["type"].cat.categories) == ["rotational", "translational"]
    assert df["mode"].dtype == np.int64 and df["frequency_hz"].dtype == np.float64
    assert df["frequency_hz"].iloc[1] == pytest.approx(34.66765990857538, rel=1e-15)


def test_a_campbell_to_xarray_round_trips_its_branches():
    report = gearlab.load("specs/campbell-four-planet.yaml").run()
    d = report["campbell"].to_dict()
    da = report["campbell"].to_xarray()
    f = da["frequency_hz"]
    assert f.dims == ("speed_rpm", "branch") and f.attrs["units"] == "Hz"
    assert np.array_equal(f["speed_rpm"].values, np.array(d["speeds_rpm"]))
    assert np.array_equal(f.values.T, np.array([b["frequencies_hz"] for b in d["branches"]]))
    assert list(f["type"].values) == [b["type"] for b in d["branches"]]
    # Round trip: the branch × speed matrix of the result, back from the DataArray.
    assert np.array_equal(report["campbell"].branches.frequencies_hz, f.transpose("branch", "speed_rpm").values)


def test_an_frf_to_xarray_is_speed_by_frequency_by_channel():
    report = gearlab.load("specs/test-rig-identification.yaml").run(analyses=["planet-test"])
    d = report["planet-test"].to_dict()
    ds = report["planet-test"].to_xarray()
    assert ds["magnitude_db"].dims == ("speed_rpm", "frequency_hz", "channel")
    assert list(ds["channel"].values) == [c["label"] for c in d["curves"]]
    for c, curve in enumerate(d["curves"]):
        for s, at in enumerate(curve["speeds"]):
            assert np.array_equal(ds["magnitude_db"].values[s, :, c], np.array(at["magnitude_db"]))
            assert np.array_equal(ds["phase_deg"].values[s, :, c], np.array(at["phase_deg"]))


def test_spectra_and_damping_to_xarray():
    report = gearlab.load("specs/pca-carrier-planet.yaml").run()
    sid = next(i for i in report.ids if report[i].kind == "spectra")
    d = report[sid].to_dict()
    da = report[sid].to_xarray()
    assert da.dims == ("recording", "channel", "frequency_hz")
    rec = d["recordings"][0]
    for c, ch in enumerate(d["channels"]):
        assert np.array_equal(da.values[0, c], np.array(rec["channels"][ch]))
    speed = gearlab.load("specs/test-rig-speed.yaml").run(analyses=["damping"])
    dd = speed["damping"].to_dict()
    ds = speed["damping"].to_xarray()
    assert np.array_equal(ds["damping_ratio"].values.T, np.array([m["damping_ratio"] for m in dd["modes"]], dtype=float))
    assert np.array_equal(ds["speed_rpm"].values, np.array(dd["speeds_rpm"]))


def test_a_study_to_xarray_is_case_by_mode_from_its_cases():
    text = (ROOT / "specs" / "test-rig-uncertainty.yaml").read_text().replace("samples: 20000", "samples: 200\n    write_samples: true", 1)
    report = gearlab.loads(text, ROOT / "specs" / "test-rig-uncertainty.yaml").run()
    sid = next(i for i in report.ids if report[i].kind == "study")
    samples = report[sid].frames()["study/samples"]
    da = report[sid].to_xarray()
    assert da.dims == ("case", "mode") and da.shape[0] == 200
    assert np.array_equal(da.values, samples[[c for c in samples.columns if c.endswith(" (Hz)")]].to_numpy(dtype=float), equal_nan=True)
    # Without its cases a study says how to get them.
    plain = gearlab.load("specs/test-rig-uncertainty.yaml")
    with pytest.raises(gearlab.UnsupportedError, match="write_samples"):
        gearlab.loads(plain.text.replace("samples: 20000", "samples: 50", 1), plain.name).run()[sid].to_xarray()


def test_a_result_that_is_not_gridded_says_so():
    report = gearlab.load("specs/test-rig.yaml").run(analyses=["modes"])
    with pytest.raises(gearlab.UnsupportedError, match="to_pandas"):
        report["modes"].to_xarray()
    with pytest.raises(KeyError, match="table-1"):
        report["modes"].to_pandas("table-9")
    with pytest.raises(TypeError):
        report["modes"].modes[0].frames()


def test_frames_survive_pickle():
    import pickle

    report = gearlab.load("specs/test-rig.yaml").run(analyses=["modes"])
    copy = pickle.loads(pickle.dumps(report))
    assert copy["modes"].to_pandas().equals(report["modes"].to_pandas())
