# A simulated impact-hammer test of the carrier on its bearing (thesis 4.4, figure 4-7, Table 4-4): the
# carrier and its shaft as a single-degree-of-freedom system in each direction (m = 1.00 kg, Table 4-5;
# k_cx = 0.50 MN/m and k_cy = 1.43 MN/m, Table 4-4; damping ratio 0.01 as in section 4.7). The thesis's
# analyser settings: 640 ms records at 10 kHz (6400 points, 1.5625 Hz resolution), coherence ≥ 90 %,
# clipped records rejected. The response rings for about 0.7 s (σ = ζ·ω_n = 7 s⁻¹), longer than a record,
# so an exponential window (τ = 0.1 s) closes it; its added loss factor 2/(τ·ω_n) is taken out again.
# Hits 2 s apart, so each record starts at rest. Six hits per direction; hit 3 of the x test is a double hit and hit 5 overloads
# the accelerometer, so both are found and rejected. The bearing stiffnesses are then identified from the
# estimated FRFs exactly as from a measured file.
title: Hammer test of the carrier bearing (simulated), FRF estimation and bearing stiffness
description: >
  Half-sine hammer impacts (0.5 ms, about 200 N) on the carrier in x and in y, force and accelerations
  with noise 60 dB below their peaks, simulated on the single-degree-of-freedom model of figure 4-7(b). The
  FRFs are estimated as a signal analyser does (trigger, force and exponential windows, H1/H2/Hv,
  coherence, double-hit and overload rejection), and the stiffness and mass lines of the estimated point
  receptances give the bearing stiffnesses of Table 4-4.
reproduces: Thesis section 4.4 (Table 4-4, carrier), figures 4-7 and 4-8, with simulated measurements
system:
  # DOF 1: carrier x, DOF 2: carrier y (uncoupled, as the test set-up of figure 4-7 makes them).
  mass: [[1.00, 0], [0, 1.00]]
  stiffness: [[0.50e6, 0], [0, 1.43e6]]
  # c = 2·0.01·√(k·m)
  damping: [[14.142, 0], [0, 23.917]]
recordings:
  - id: hammer-x
    hammer_test:
      excitation: {dof: 1}
      responses: {acc_x: {dof: 1}}
      sample_rate_hz: 10000
      hits: 6
      spacing_s: 2.0
      double_hit: {hit: 3, delay_s: 0.004, ratio: 0.3}
      overload: {hit: 5, channel: acc_x, level: 0.6}
      seed: 11
  - id: hammer-y
    hammer_test:
      excitation: {dof: 2}
      responses: {acc_y: {dof: 2}}
      sample_rate_hz: 10000
      hits: 5
      spacing_s: 2.0
      seed: 12
analyses:
  - id: frf-x
    kind: frf_estimate
    recordings: [hammer-x]
    references: [force]
    responses: [acc_x]
    trigger: {level: 0.05, pretrigger_s: 0.005}
    record_s: 0.64
    force_window_s: 0.01
    exponential_window_s: 0.1
    band_hz: [5, 1000]
    expect:
      averages: 4
  - id: frf-y
    kind: frf_estimate
    recordings: [hammer-y]
    references: [force]
    responses: [acc_y]
    trigger: {level: 0.05, pretrigger_s: 0.005}
    record_s: 0.64
    force_window_s: 0.01
    exponential_window_s: 0.1
    band_hz: [5, 1000]
  - id: carrier-x
    kind: bearing_stiffness
    frf: {estimate: frf-x}
    stiffness_band_hz: [20, 50]
    mass_band_hz: [300, 500]
    expect:
      # Table 4-4: K_cx = 0.50 MN/m; m = 1.00 kg; η = 2ζ = 0.02 once the exponential window's share is out.
      stiffness_n_per_m: {value: 0.50e6, rel_tol: 0.02}
      mass_kg: {value: 1.0, rel_tol: 0.02}
      loss_factor: {value: 0.02, rel_tol: 0.1}
  - id: carrier-y
    kind: bearing_stiffness
    frf: {estimate: frf-y}
    stiffness_band_hz: [20, 80]
    mass_band_hz: [400, 600]
    expect:
      # Table 4-4: K_cy = 1.43 MN/m.
      stiffness_n_per_m: {value: 1.43e6, rel_tol: 0.02}
      mass_kg: {value: 1.0, rel_tol: 0.02}
      loss_factor: {value: 0.02, rel_tol: 0.1}
