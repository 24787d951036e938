"""Natural frequencies of the test rig against the sun–planet mesh stiffness, coloured by mode type.

    pip install ./python matplotlib
    python python/examples/mesh_stiffness_sweep.py          # writes mesh_stiffness_sweep.png

Every point is one gearlab run from Python (the same core and checks as the CLI); the arrays come
straight from the typed modal results.
"""

import pathlib

import numpy as np

import gearlab

spec = gearlab.load(pathlib.Path(__file__).resolve().parents[2] / "specs" / "test-rig.yaml")
stiffness = np.geomspace(1e7, 1e10, 60)  # N/m
freqs, types = [], []
for k in stiffness:
    modes = spec.with_value("gear.mesh.sun_planet.k", k).run(analyses=["modes"])["modes"].modes
    freqs.append(modes.frequency_hz)
    types.append(modes.type)
freqs = np.array(freqs)  # value × mode, Hz
types = np.array(types)

try:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
except ImportError:
    plt = None

if plt is None:
    print("matplotlib is not installed; the first rows of the sweep:")
    for k, f in zip(stiffness[:5], freqs[:5]):
        print(f"k_sp = {k:9.3g} N/m: " + " ".join(f"{x:8.2f}" for x in f[1:7]) + " Hz")
else:
    colours = {"rotational": "#0072b2", "translational": "#d55e00", "planet": "#009e73", "mixed": "#cc79a7"}
    fig, ax = plt.subplots(figsize=(7, 4.5), dpi=150)
    for kind, colour in colours.items():
        sel = types == kind
        if sel.any():
            x = np.broadcast_to(stiffness[:, None], freqs.shape)[sel]
            ax.scatter(x, freqs[sel], s=6, color=colour, label=kind)
    ax.set_xscale("log")
    ax.set_xlabel("Sun–planet mesh stiffness (N/m)")
    ax.set_ylabel("Natural frequency (Hz)")
    ax.set_title("Test rig: natural frequencies against the sun–planet mesh stiffness")
    ax.legend(frameon=False)
    fig.tight_layout()
    fig.savefig("mesh_stiffness_sweep.png")
    print("mesh_stiffness_sweep.png")
