"""Writes the synthetic FRFs that specs/frf-identification.yaml analyses (the thesis does not publish its
measured FRFs). Known parameters, stated here and in the spec; 5 % complex noise, seeded. Run from the
repository root: python3 specs/data/make_synthetic_frfs.py"""
import numpy as np

rng = np.random.default_rng(2024)
f = np.linspace(5.0, 600.0, 4761)
w = 2 * np.pi * f

# Carrier on its bearing as an SDOF (section 4.4): k = 0.965e6 N/m, m = 1.0 kg, loss factor 0.02.
k, m, eta = 0.965e6, 1.0, 0.02
h = 1.0 / (k - m * w**2 + 1j * k * eta)
noise = 1 + 0.05 * (rng.standard_normal(f.size) + 1j * rng.standard_normal(f.size)) / np.sqrt(2)
with open("specs/data/carrier_bearing_frf.csv", "w") as out:
    out.write("frequency_hz,re,im\n")
    for fi, hi in zip(f, h * noise):
        out.write(f"{fi:.6f},{hi.real:.9e},{hi.imag:.9e}\n")

# A point receptance with three hysteretic modes (sections 5.1, 5.2): (f_r Hz, loss factor, modal constant).
modes = [(92.0, 0.03, 1.0e-6 * (2 * np.pi * 92.0) ** 2), (195.0, 0.02, 0.6e-6 * (2 * np.pi * 195.0) ** 2), (311.0, 0.015, 0.3e-6 * (2 * np.pi * 311.0) ** 2)]
h = sum(a / ((2 * np.pi * fr) ** 2 - w**2 + 1j * e * (2 * np.pi * fr) ** 2) for fr, e, a in modes)
noise = 1 + 0.05 * (rng.standard_normal(f.size) + 1j * rng.standard_normal(f.size)) / np.sqrt(2)
with open("specs/data/sun_point_frf.csv", "w") as out:
    out.write("frequency_hz,re,im\n")
    for fi, hi in zip(f, h * noise):
        out.write(f"{fi:.6f},{hi.real:.9e},{hi.imag:.9e}\n")
