"""The oracle of tests/identification.rs: sdypy-EMA's LSCF (an independent implementation of the same
method) on the FRFs gearlab wrote. Reads a UFF file of FRFs (pyuff), the band, the highest polynomial order
and gearlab's identified frequencies; prints, as JSON, sdypy's natural frequencies and damping ratios of
the stable poles nearest each.

    python3 sdypy_lscf.py receptances.uff LOW HIGH ORDER F1,F2,...
"""
import json
import sys
import warnings

import numpy as np
import pyuff
from sdypy import EMA

path, low, high, order, freqs = sys.argv[1], float(sys.argv[2]), float(sys.argv[3]), int(sys.argv[4]), sys.argv[5]
sets = [s for s in pyuff.UFF(path).read_sets() if s.get("type") == 58 and s.get("func_type") == 4]
freq = np.asarray(sets[0]["x"], dtype=float)
frf = np.array([np.asarray(s["data"], dtype=complex) for s in sets])
keep = freq <= high
with warnings.catch_warnings():
    warnings.simplefilter("ignore")
    # sdypy's polynomial orders run 2, 4, …, 2·pol_order_high; gearlab's order p has p poles (one reference).
    m = EMA.Model(frf=frf[:, keep], freq=freq[keep], lower=low, upper=high, pol_order_high=order // 2, frf_form="receptance")
    m.get_poles(method="lscf", show_progress=False)
    m.select_closest_poles([float(x) for x in freqs.split(",")], f_window=2)
print(json.dumps({"frequency_hz": [float(x) for x in m.nat_freq], "damping_ratio": [float(x) for x in m.nat_xi]}))
