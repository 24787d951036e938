# Bearing stiffness and modal parameters identified from receptances (thesis 4.4, 5.1): synthetic FRFs
# with known parameters and 5 % noise (specs/data/make_synthetic_frfs.py), because the thesis publishes no
# FRF data. Carrier on its bearing: k = 0.965e6 N/m, m = 1.0 kg, η = 0.02. Sun point receptance: modes at
# 92, 195, 311 Hz with loss factors 0.03, 0.02, 0.015.
title: Bearing stiffness and modal parameters from receptances (synthetic data)
description: >
  The stiffness and mass lines of a measured point receptance give the bearing stiffness and the effective
  mass (figure 4-8); circle fits give each resonance's frequency, loss factor, modal diameter and phase
  (Tables 5-1 to 5-8). The FRFs are synthetic, generated from known parameters with 5 % complex noise, so
  the report shows how well the methods recover them.
reproduces: Thesis sections 4.4 and 5.1 (methods), with synthetic data
analyses:
  - id: carrier-bearing
    kind: bearing_stiffness
    frf: {file: data/carrier_bearing_frf.csv, frequency: frequency_hz, real: re, imag: im}
    stiffness_band_hz: [20, 50]
    mass_band_hz: [300, 500]
  - id: sun-modes
    kind: modal_parameters
    frf: {file: data/sun_point_frf.csv, frequency: frequency_hz, real: re, imag: im}
    bands: {mode 1: [86, 98], mode 2: [187, 203], mode 3: [302, 320]}
