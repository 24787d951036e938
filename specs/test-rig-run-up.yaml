# A simulated run-up of the test rig against its Campbell diagram (beyond the thesis, whose chapter 6
# records at fixed speeds): the rig of Table 4-6 with its teeth (Table 4-3), viscous damping (ζ = 0.02 on
# the bearings, 80 N·s/m on the meshes) and torsional supports of 1 MN/m on the sun (the motor) and the
# carrier (the load), since a time history needs every mode to decay. A 1 µm transmission error on every
# mesh at the mesh frequency (185 × the carrier speed, the ring fixed) while the carrier ramps from 300 to
# 700 rpm in 20 s, four accelerometers and a 60-pulse carrier tacho, sampled at 16,384 Hz.
title: Test rig run-up (simulated), order tracking against the Campbell diagram
description: >
  The speed from a tacho channel, the speed–frequency map of the accelerations with the mesh order and the
  model's natural frequencies over it, computed order tracking of the first mesh harmonic, and the
  resonances of the order cuts against the model's crossings. With two planets and 95 sun teeth the
  planet-phasing rule lets the first mesh harmonic excite only translational modes: the order cuts peak at
  the translational crossings and not at the rotational ones.
reproduces: Beyond the thesis (chapter 6 records at fixed speeds); the crossings of the model's Campbell diagram
gear:
  planets: 2
  pressure_angle_deg: 20
  teeth: {sun: 95, planet: 45, ring: 185}
  module_mm: 1
  carrier: {mass: 1.00, inertia_r2: 2.41, bearing: {k: 0.965e6, damping_ratio: 0.02}, torsion: {k: 1e6, damping_ratio: 0.02}}
  ring:    {mass: 4.30, inertia_r2: 6.22, bearing: {k: 1.64e7, damping_ratio: 0.02}, torsion: {k: 2.54e8, damping_ratio: 0.02}}
  sun:     {mass: 2.00, inertia_r2: 1.00, bearing: {k: 1.02e6, damping_ratio: 0.02}, torsion: {k: 1e6, damping_ratio: 0.02}}
  planet:  {mass: 0.432, inertia_r2: 0.23, bearing: {k: 3.82e4, damping_ratio: 0.02}}
  mesh:    {sun_planet: {k: 1.25e7, c: 80}, ring_planet: {k: 1.25e7, c: 80}}
recordings:
  - id: run-up
    run_up:
      carrier_rpm: [300, 700]
      duration_s: 20
      sample_rate_hz: 16384
      transmission_error_um: 1
      responses:
        sun x: {body: sun, dir: x}
        sun y: {body: sun, dir: y}
        ring y: {body: ring, dir: y}
        planet radial: {body: planet1, dir: radial}
      pulses_per_rev: 60
      noise: 0.001
      seed: 3
analyses:
  - id: modes
    kind: modal
    frame: fixed
    shapes: []
  - id: orders
    kind: run_up
    recording: run-up
    tacho: {channel: tacho, pulses_per_rev: 60}
    mesh_harmonics: [1]
    expect:
      # The excited (translational) crossings of 1× mesh, 1237.1 and 1778.8 Hz: the order cuts peak within
      # 2 % of the predicted speeds.
      crossings[*].excited: [false, true, false, true, false]
      crossings[*].predicted_rpm: {value: [311.3, 401.2, 425.6, 576.9, 593.9], rel_tol: 0.001}
