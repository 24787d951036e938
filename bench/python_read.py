"""Workload 10 of the benchmark suite: reading instrument files from Python, `gearlab.read` beside the
readers a Python user has, on the same files, each reader in a fresh child process (its time, best of three,
and its peak memory). Writes the files first (pyuff writes the UFF, npTDMS the TDMS), checks that the
values agree, and prints JSON.

Usage: python_read.py [MB]   (default 100: a UFF 58b file of about that size; TDMS the same values)
"""

import json
import os
import subprocess
import sys
import tempfile

import numpy as np

MB = float(sys.argv[1]) if len(sys.argv) > 1 else 100.0  # (the writer child gets: MB --write DIR)
N_FUNCTIONS = 50
N = int(MB * 1e6 / 8 / N_FUNCTIONS)  # float64 values per function

CHILD = r"""
import json, resource, sys, time
import numpy as np
what, path = sys.argv[1], sys.argv[2]
def gearlab_read():
    import gearlab
    f = gearlab.read(path)
    return [c.values for c in f]
def pyuff_read():
    import pyuff
    sets = pyuff.UFF(path).read_sets()
    sets = [sets] if isinstance(sets, dict) else sets
    return [np.asarray(s["data"]) for s in sets if s.get("type") == 58]
def nptdms_read():
    import nptdms
    f = nptdms.TdmsFile.read(path)
    return [c[:] for g in f.groups() for c in g.channels()]
fn = {"gearlab": gearlab_read, "pyuff": pyuff_read, "nptdms": nptdms_read}[what]
best = float("inf")
for _ in range(3):
    t = time.perf_counter()
    arrays = fn()
    best = min(best, time.perf_counter() - t)
total = float(sum(float(np.sum(a)) for a in arrays))
first = [float(x) for x in arrays[0][:5]]
print(json.dumps({"seconds": best, "max_rss_mb": resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024.0,
                  "arrays": len(arrays), "sum": total, "first": first}))
"""


def child(what, path):
    r = subprocess.run([sys.executable, "-c", CHILD, what, path], capture_output=True, text=True)
    if r.returncode != 0:
        return {"error": r.stderr.strip().splitlines()[-1] if r.stderr.strip() else f"exit {r.returncode}"}
    return json.loads(r.stdout)


def write(tmp):
    """Writes the files (in a child process of its own, so that the readers' children, forked from this
    small process, count only their own memory)."""
    import pyuff

    rng = np.random.default_rng(1)
    uff = os.path.join(tmp, "time-58b.uff")
    u = pyuff.UFF(uff)
    data = [rng.standard_normal(N) for _ in range(N_FUNCTIONS)]
    sets = [
        pyuff.prepare_58(
            binary=1,
            func_type=1,
            rsp_node=k + 1,
            rsp_dir=3,
            ref_node=0,
            ref_dir=0,
            id1=f"channel {k + 1}",
            data=d,
            x=np.arange(N) / 51200.0,
            abscissa_spacing=1,
            abscissa_min=0.0,
            abscissa_inc=1 / 51200.0,
            abscissa_spec_data_type=17,
            ordinate_spec_data_type=12,
            orddenom_spec_data_type=0,
            z_axis_spec_data_type=0,
            ord_data_type=4,
        )
        for k, d in enumerate(data)
    ]
    u.write_sets(sets, mode="add")
    try:
        import nptdms
    except ImportError:
        return
    with nptdms.TdmsWriter(os.path.join(tmp, "time.tdms")) as w:
        w.write_segment([nptdms.ChannelObject("g", f"c{k}", d, properties={"wf_increment": 1 / 51200.0}) for k, d in enumerate(data)])


def main():
    tmp = tempfile.mkdtemp()
    subprocess.run([sys.executable, __file__, str(MB), "--write", tmp], check=True)
    uff = os.path.join(tmp, "time-58b.uff")
    out = {"uff_mb": os.path.getsize(uff) / 1e6, "functions": N_FUNCTIONS, "values": N}
    g = child("gearlab", uff)
    p = child("pyuff", uff)
    out["uff"] = {"gearlab": g, "pyuff": p}
    ok = "error" not in g and "error" not in p and g["arrays"] == p["arrays"] == N_FUNCTIONS
    out["uff_equal"] = bool(ok and abs(g["sum"] - p["sum"]) <= 1e-9 * max(1.0, abs(p["sum"])) and g["first"] == p["first"])
    tdms = os.path.join(tmp, "time.tdms")
    if os.path.exists(tdms):
        out["tdms_mb"] = os.path.getsize(tdms) / 1e6
        g = child("gearlab", tdms)
        p = child("nptdms", tdms)
        out["tdms"] = {"gearlab": g, "nptdms": p}
        ok = "error" not in g and "error" not in p and g["arrays"] == p["arrays"]
        out["tdms_equal"] = bool(ok and abs(g["sum"] - p["sum"]) <= 1e-9 * max(1.0, abs(p["sum"])) and g["first"] == p["first"])
    for f in os.listdir(tmp):
        os.remove(os.path.join(tmp, f))
    os.rmdir(tmp)
    print(json.dumps(out))


if len(sys.argv) > 3 and sys.argv[2] == "--write":
    write(sys.argv[3])
else:
    main()
