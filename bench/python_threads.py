"""Workload 11 of the benchmark suite: two specs from two Python threads at once against the same two in
a row, each run on one core of its own (RAYON_NUM_THREADS=1, set by the caller), so the ratio shows the GIL
released while Rust computes. A 6001-speed Campbell of the four-planet gear each. Prints JSON."""

import json
import pathlib
import threading
import time

import gearlab

ROOT = pathlib.Path(__file__).resolve().parents[1]
text = (ROOT / "specs" / "campbell-four-planet.yaml").read_text().replace("points: 201", "points: 6001", 1)
spec = gearlab.loads(text, ROOT / "specs" / "campbell-four-planet.yaml")
spec.run()  # warm


def serial():
    return [spec.run() for _ in range(2)]


def threads():
    out = []
    ts = [threading.Thread(target=lambda: out.append(spec.run())) for _ in range(2)]
    for t in ts:
        t.start()
    for t in ts:
        t.join()
    return out


best = {}
for name, fn in (("serial", serial), ("threads", threads)):
    t_best = float("inf")
    for _ in range(3):
        t = time.perf_counter()
        reports = fn()
        t_best = min(t_best, time.perf_counter() - t)
    best[name] = t_best
    assert reports[0].to_dict() == reports[1].to_dict()
print(json.dumps(best))
