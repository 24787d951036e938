"""`result.plot()`: each figure draws the result's own numbers with the report's colours (the data of
every line equals the arrays of results.json), on a given Axes or a new figure."""

import pathlib

import numpy as np
import pytest

import gearlab
from _oracles import need

matplotlib = need("matplotlib")
matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

ROOT = pathlib.Path(__file__).resolve().parents[2]
BLUE, VERMILLION = "#0072b2", "#d55e00"


@pytest.fixture(autouse=True)
def at_root(monkeypatch):
    monkeypatch.chdir(ROOT)
    yield
    plt.close("all")


def test_a_campbell_plot_draws_every_branch_in_its_types_colour_and_the_excitations():
    report = gearlab.load("specs/test-rig-speed.yaml").run(analyses=["campbell-zoom"])
    r = report["campbell-zoom"]
    fig, ax = plt.subplots()
    assert r.plot(ax=ax) is ax
    d = r.to_dict()
    lines = ax.get_lines()
    branches = lines[: len(d["branches"])]
    for line, b in zip(branches, d["branches"]):
        assert np.array_equal(line.get_xdata(), np.array(d["speeds_rpm"]))
        assert np.array_equal(line.get_ydata(), np.array(b["frequencies_hz"], dtype=float))
        want = {"rotational": BLUE, "translational": VERMILLION}.get(b["type"])
        if want:
            assert matplotlib.colors.to_hex(line.get_color()) == want
    dashed = [l for l in lines if l.get_linestyle() == "--"]
    assert len(dashed) == len(d["excitations"])
    crossings = [l for l in lines if l.get_label() == "crossing"]
    assert crossings and len(crossings[0].get_xdata()) == len(d["crossings"])
    assert ax.get_xlabel() == "Carrier speed (rpm)" and ax.get_ylabel() == "Natural frequency (Hz)"


def test_the_other_kinds_plot_their_numbers():
    speed = gearlab.load("specs/test-rig-speed.yaml").run(analyses=["damping", "poles", "receptances"])
    ax = speed["damping"].plot()
    d = speed["damping"].to_dict()
    # The first mode drawn is the first with an oscillation (real pole pairs have no damping ratio).
    first = next(m for m in d["modes"] if not all(m["real_pole"]))
    want = np.where(first["real_pole"], np.nan, 100 * np.array(first["damping_ratio"], dtype=float))
    assert np.allclose(ax.get_lines()[0].get_ydata(), want, equal_nan=True)
    ax = speed["poles"].plot()
    p = np.array(speed["poles"].to_dict()["poles"][0], dtype=float)
    assert np.array_equal(ax.get_lines()[0].get_xdata(), p[:, 0])
    ax = speed["receptances"].plot()
    assert ax.get_xscale() == "log" and len(ax.get_lines()) >= 1
    ident = gearlab.load("specs/test-rig-identification.yaml").run(analyses=["identify-low"])
    ax = ident["identify-low"].plot()
    assert ax.get_ylabel() == "Model order"
    selected = [l for l in ax.get_lines() if l.get_label() == "selected"]
    assert len(selected[0].get_xdata()) == len(ident["identify-low"].modes)
    rig = gearlab.load("specs/test-rig.yaml").run(analyses=["sensors"])
    ax = rig["sensors"].plot()
    assert np.array_equal(ax.get_images()[0].get_array(), np.array(rig["sensors"].to_dict()["mac"]))
    psd = gearlab.load("specs/pca-carrier-planet.yaml").run(analyses=["psd"])
    ax = psd["psd"].plot()
    assert ax.get_yscale() == "log" and len(ax.get_lines()) >= 4


def test_a_kind_without_a_plot_says_which_have_one():
    r = gearlab.load("specs/test-rig.yaml").run(analyses=["modes"])["modes"]
    with pytest.raises(gearlab.UnsupportedError, match="campbell"):
        r.plot()
