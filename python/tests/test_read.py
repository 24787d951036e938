"""`gearlab.read` against the readers a Python user has: pyuff (UFF), npTDMS (TDMS), scipy.io.loadmat
(MAT level 5) and scipy.io.wavfile (WAV), on the real files of the corpus (tests/fixtures/corpus/) and the
fixtures written by those libraries. Values agree to 1e-12 relative to each array's largest (the same
numbers, read by two programs), names and rates exactly.

The oracles are required where GEARLAB_REQUIRE_PYTHON_ORACLES is set (.ci/run sets it), else a missing one
skips its test.
"""

import pathlib
import warnings

import numpy as np
import pytest

import gearlab
from _oracles import need

ROOT = pathlib.Path(__file__).resolve().parents[2]
FIX = ROOT / "tests" / "fixtures"
CORPUS = FIX / "corpus"


def close(a, b, rel=1e-12):
    a, b = np.asarray(a), np.asarray(b)
    assert a.shape == b.shape, (a.shape, b.shape)
    scale = max(float(np.abs(b).max()) if b.size else 0.0, 1e-300)
    return float(np.abs(a - b).max() if a.size else 0.0) <= rel * scale


UFF_FILES = [FIX / "pyuff-58b.uff", FIX / "pyuff-frf.uff", FIX / "pyuff-time.uff", FIX / "pyuff-header-units.uff"] + [
    CORPUS / "pyuff" / n for n in ("Sample_UFF58b_bin.uff", "binary8byte.uff", "sample_dataset58_psd.uff", "non_ascii_header.uff", "time-history-not-all-columns-filled.uff")
]


@pytest.mark.parametrize("path", UFF_FILES, ids=[p.name for p in UFF_FILES])
def test_uff_58_reads_as_pyuff_reads_it(path):
    pyuff = need("pyuff")
    sets = pyuff.UFF(str(path)).read_sets()
    sets = [sets] if isinstance(sets, dict) else sets
    theirs = [s for s in sets if s.get("type") == 58]
    ours = gearlab.read(path)
    assert ours.format == "UFF"
    assert len(ours) == len(theirs)
    for mine, s in zip(ours, theirs):
        assert mine.function_type == s["func_type"]
        assert mine.name == s["id1"].strip() or mine.meta["id_lines"][0] == s["id1"].rstrip()
        assert mine.response["node"] == s["rsp_node"] and mine.response["direction"] == s["rsp_dir"]
        assert mine.reference["node"] == s["ref_node"] and mine.reference["direction"] == s["ref_dir"]
        assert close(mine.x, s["x"]), path
        assert np.iscomplexobj(mine.values) == np.iscomplexobj(s["data"])
        assert close(mine.values, s["data"]), path


TDMS_FILES = [FIX / "nptdms.tdms", CORPUS / "nptdms" / "raw1.tdms", CORPUS / "nptdms" / "big_endian.tdms"]


@pytest.mark.parametrize("path", TDMS_FILES, ids=[p.name for p in TDMS_FILES])
def test_tdms_reads_as_nptdms_reads_it(path):
    nptdms = need("nptdms")
    f = nptdms.TdmsFile.read(str(path))
    theirs = {f"{g.name}/{c.name}": c for g in f.groups() for c in g.channels()}
    ours = gearlab.read(path)
    assert ours.format == "TDMS"
    assert ours.names, path
    for mine in ours:
        c = theirs[mine.name]
        assert close(mine.values, np.asarray(c[:], dtype=float)), mine.name
        inc = c.properties.get("wf_increment")
        if inc:
            assert mine.sample_rate_hz == pytest.approx(1.0 / inc, rel=1e-15)


MAT_FILES = [FIX / "scipy-v5.mat", FIX / "scipy-v5-compressed.mat"] + [
    CORPUS / "scipy-mat" / n for n in ("little_endian.mat", "big_endian.mat", "test3dmatrix_7.4_GLNX86.mat", "testdouble_7.1_GLNX86.mat", "test3dmatrix_6.1_SOL2.mat")
]


@pytest.mark.parametrize("path", MAT_FILES, ids=[p.name for p in MAT_FILES])
def test_mat_reads_as_scipy_loadmat_reads_it(path):
    sio = need("scipy.io")
    theirs = {k: v for k, v in sio.loadmat(str(path)).items() if not k.startswith("__")}
    ours = gearlab.read(path)
    assert ours.format.startswith("MAT")
    assert ours.names, path
    for mine in ours:
        v = np.asarray(theirs[mine.name])
        want = v.reshape(v.shape[0], -1, order="F") if v.ndim > 2 else v
        assert close(mine.values, want.astype(float)), mine.name


WAV_FILES = [CORPUS / "scipy-wav" / n for n in ("test-44100Hz-le-1ch-4bytes.wav", "test-44100Hz-2ch-32bit-float-le.wav", "test-44100Hz-2ch-32bit-float-be.wav")]


@pytest.mark.parametrize("path", WAV_FILES, ids=[p.name for p in WAV_FILES])
def test_wav_reads_as_scipy_wavfile_reads_it(path):
    wavfile = need("scipy.io.wavfile")
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        rate, d = wavfile.read(str(path))
    d = d[:, None] if d.ndim == 1 else d
    full = d.astype(float) / 2.0 ** (8 * d.dtype.itemsize - 1) if d.dtype.kind == "i" else d.astype(float)
    ours = gearlab.read(path)
    assert len(ours) == d.shape[1]
    for k, mine in enumerate(ours):
        assert mine.sample_rate_hz == rate
        assert close(mine.values, full[:, k])


def test_a_csv_reads_every_column(tmp_path):
    p = tmp_path / "run.csv"
    t = np.arange(50) / 100.0
    a = np.sin(2 * np.pi * 5 * t)
    p.write_text("t,accel\n" + "".join(f"{float(x)!r},{float(y)!r}\n" for x, y in zip(t, a)))
    ours = gearlab.read(p)
    assert ours.names == ["t", "accel"]
    assert np.array_equal(ours["t"].values, t) and np.array_equal(ours["accel"].values, a)


def test_bad_files_raise_the_packages_errors(tmp_path):
    bad = tmp_path / "bad.uff"
    bad.write_text("    -1\n    58\nnot a dataset\n")
    with pytest.raises(gearlab.SpecError) as e:
        gearlab.read(bad)
    assert "bad.uff" in str(e.value)
    with pytest.raises(gearlab.GearlabError):
        gearlab.read(tmp_path / "missing.tdms")
    big = FIX / "pyuff-58b.uff"
    with pytest.raises(gearlab.GearlabError, match="MiB|bytes|larger|budget"):
        gearlab.read(big, max_mib=1e-5)
    with pytest.raises(gearlab.GearlabError):
        gearlab.read(big, max_mib=float("nan"))
    with pytest.raises(KeyError, match="channels"):
        gearlab.read(big)["no such channel"]
    # A UFF file of geometry and modes only has no functions to give; the message lists its datasets.
    with pytest.raises(gearlab.SpecError, match="2411"):
        gearlab.read(CORPUS / "pyuff" / "heat_engine_housing.uff")


def test_matlab_subsystem_data_is_skipped_with_a_warning():
    f = gearlab.read(CORPUS / "scipy-mat" / "parabola.mat")
    assert f.names == []
    assert any("function handle" in w for w in f.warnings) and any("subsystem" in w for w in f.warnings)
