"""Workload 6 of the benchmark suite: a modal analysis of the test rig from Python (plan, run, typed
results as NumPy arrays), per call, best of five batches. Prints JSON: {"seconds": …, "calls": …}."""

import json
import sys
import time

import gearlab

spec = gearlab.load("specs/test-rig.yaml")
calls = int(sys.argv[1]) if len(sys.argv) > 1 else 200
spec.run(analyses=["modes"])  # warm
best = float("inf")
for _ in range(5):
    t = time.perf_counter()
    for _ in range(calls):
        f = spec.run(analyses=["modes"])["modes"].modes.frequency_hz
    best = min(best, (time.perf_counter() - t) / calls)
assert f.shape[0] > 0
print(json.dumps({"seconds": best, "calls": calls, "numpy": __import__("numpy").__version__}))
