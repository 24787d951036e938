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
    expect:
      # The synthetic FRF was made with k = 0.965e6 N/m (Table 4-6's carrier bearing), m = 1 kg, η = 0.02
      # (specs/data/make_synthetic_frfs.py); with its 5 % noise all three come back within 2 %.
      stiffness_n_per_m: 0.965e6
      mass_kg: 1.0
      loss_factor: 0.02
      rel_tol: 0.02
    kind: bearing_stiffness
    frf: {file: data/carrier_bearing_frf.csv, frequency: frequency_hz, real: re, imag: im}
    stiffness_band_hz: [20, 50]
    mass_band_hz: [300, 500]
  - id: sun-modes
    expect:
      # The synthetic modes: 92 Hz (η 0.03), 195 Hz (η 0.02), 311 Hz (η 0.015).
      modes[*].natural_frequency_hz: {value: [92.0, 195.0, 311.0], rel_tol: 0.005}
      modes[*].loss_factor: {value: [0.03, 0.02, 0.015], rel_tol: 0.02}
    kind: modal_parameters
    frf: {file: data/sun_point_frf.csv, frequency: frequency_hz, real: re, imag: im}
    bands: {mode 1: [86, 98], mode 2: [187, 203], mode 3: [302, 320]}
