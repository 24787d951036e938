"""Reads a gearlab modes file (UFF 2420, 2411, 82 and 55) with pyuff and rebuilds each mode on the model's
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
sets = pyuff.UFF(path).read_sets()
sets = sets if isinstance(sets, list) else [sets]
nodes = [s for s in sets if s["type"] == 2411][0]
pos = {int(n): (float(x), float(y), float(z)) for n, x, y, z in zip(nodes["node_nums"], nodes["x"], nodes["y"], nodes["z"])}
cs = [s for s in sets if s["type"] == 2420]
traces = [[int(n) for n in s["nodes"]] for s in sets if s["type"] == 82]
names = {1: "carrier", 2: "ring", 3: "sun"}


def body(node):
    return names.get(node, "planet%d" % (node - 3))


out = {"nodes": {str(k): v for k, v in pos.items()}, "traces": traces,
       "cs": [[list(map(float, row)) for row in m] for s in cs for m in s["CS_matrices"]],
       "disp_cs": sorted(set(int(c) for c in nodes["disp_cs"])), "modes": []}
for d in [s for s in sets if s["type"] == 55]:
    vals = {int(n): np.array([d["r1"][k], d["r2"][k], d["r3"][k]], dtype=complex) for k, n in enumerate(d["node_nums"])}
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
    out["modes"].append({"analysis_type": int(d["analysis_type"]), "freq": float(d.get("freq", float("nan")) if d["analysis_type"] == 2 else abs(complex(d["eig"])) / (2 * math.pi)),
                         "re": [z.real for z in v], "im": [z.imag for z in v], "rigid": worst})
print(json.dumps(out))
