"""Reads a gearlab modes file (UFF 2420, 2411, 82 and 55 with pyuff; or its MAT level-5 twin with
scipy.io.loadmat, where the path ends in .mat) and rebuilds each mode on the model's
coordinates from the nodal translations alone: a body's x and y from its centre node, its u = r*theta from
its rim nodes (each rim node's motion relative to the centre, along the rim's tangent), a planet's radial and
tangential components from its centre's angle. Input (argv): the file and the model's coordinates, comma
separated. Output (JSON): the nodes, the trace lines, the coordinate systems and, per mode, its frequency,
the rebuilt shape (re, im) and the largest departure of a rim node from rigid-body motion."""
import json
import math
import sys

import numpy as np
import pyuff

path, dofs = sys.argv[1], sys.argv[2].split(",")
names = {1: "carrier", 2: "ring", 3: "sun"}


def body(node):
    return names.get(node, "planet%d" % (node - 3))


def from_uff(path):
    """Nodes, trace lines, coordinate systems and modes (analysis type, frequency, translations) by pyuff."""
    sets = pyuff.UFF(path).read_sets()
    sets = sets if isinstance(sets, list) else [sets]
    nodes = [s for s in sets if s["type"] == 2411][0]
    pos = {int(n): (float(x), float(y), float(z)) for n, x, y, z in zip(nodes["node_nums"], nodes["x"], nodes["y"], nodes["z"])}
    cs = [s for s in sets if s["type"] == 2420]
    out = {"nodes": {str(k): v for k, v in pos.items()}, "traces": [[int(n) for n in s["nodes"]] for s in sets if s["type"] == 82],
           "cs": [[list(map(float, row)) for row in m] for s in cs for m in s["CS_matrices"]],
           "disp_cs": sorted(set(int(c) for c in nodes["disp_cs"])), "modes": []}
    modes = []
    for d in [s for s in sets if s["type"] == 55]:
        vals = {int(n): np.array([d["r1"][k], d["r2"][k], d["r3"][k]], dtype=complex) for k, n in enumerate(d["node_nums"])}
        freq = float(d.get("freq", float("nan")) if d["analysis_type"] == 2 else abs(complex(d["eig"])) / (2 * math.pi))
        modes.append((int(d["analysis_type"]), freq, vals))
    return pos, out, modes


def from_mat(path):
    """The same from gearlab's MAT level-5 file, read by scipy.io.loadmat."""
    from scipy.io import loadmat
    m = loadmat(path)
    ids = [int(n) for n in m["node"].ravel()]
    pos = {n: tuple(float(v) for v in m["node_xyz"][k]) for k, n in enumerate(ids)}
    dof_node, dof_dir = m["dof_node"].ravel().astype(int), m["dof_dir"].ravel().astype(int)
    out = {"nodes": {str(k): v for k, v in pos.items()}, "traces": [[int(a), int(b)] for a, b in m["trace_lines"]],
           "rows": [[int(a), int(b)] for a, b in zip(dof_node, dof_dir)], "modes": []}
    complex_ = "pole" in m
    modes = []
    for j in range(m["shapes"].shape[1]):
        col = m["shapes"][:, j]
        vals = {n: np.zeros(3, dtype=complex) for n in ids}
        for r, (n, d) in enumerate(zip(dof_node, dof_dir)):
            vals[int(n)][d - 1] = col[r]
        freq = abs(complex(m["pole"].ravel()[j])) / (2 * math.pi) if complex_ else float(m["frequency_hz"].ravel()[j])
        modes.append((3 if complex_ else 2, freq, vals))
    return pos, out, modes


pos, out, modes = from_mat(path) if path.endswith(".mat") else from_uff(path)
for analysis_type, freq, vals in modes:
    shape, worst = {}, 0.0
    scale = max(abs(v).max() for v in vals.values()) or 1.0
    for c in [n for n in vals if n < 1000]:
        cx, cy, _ = pos[c]
        x, y = vals[c][0], vals[c][1]
        rims = [n for n in vals if n // 1000 == c]
        us = []
        for r in rims:
            rx, ry, _ = pos[r]
            phi = math.atan2(ry - cy, rx - cx)
            rel = vals[r][:2] - vals[c][:2]
            u = -rel[0] * math.sin(phi) + rel[1] * math.cos(phi)
            us.append(u)
            # Rigid body: the rim's motion relative to the centre is along the tangent only.
            radial = rel[0] * math.cos(phi) + rel[1] * math.sin(phi)
            worst = max(worst, abs(radial) / scale)
        u = np.mean(us) if us else 0.0
        worst = max([worst] + [abs(v - u) / scale for v in us])
        b = body(c)
        if b.startswith("planet"):
            psi = math.atan2(cy, cx)
            shape[b + ".radial"] = x * math.cos(psi) + y * math.sin(psi)
            shape[b + ".tangential"] = -x * math.sin(psi) + y * math.cos(psi)
        else:
            shape[b + ".x"], shape[b + ".y"] = x, y
        shape[b + ".u"] = u
    v = [complex(shape.get(k, 0.0)) for k in dofs]
    out["modes"].append({"analysis_type": analysis_type, "freq": freq, "re": [z.real for z in v], "im": [z.imag for z in v], "rigid": worst})
print(json.dumps(out))
