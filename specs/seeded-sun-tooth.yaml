# The thesis's future work (chapter 8): a broken sun tooth, and the chapter-6 signal methods to find it.
# The two-planet test rig of Table 4-6 with its teeth (Table 4-3) as in `test-rig-run-up`: viscous damping
# (ζ = 0.02 on the bearings, 80 N·s/m on the meshes) and torsional supports of 1 MN/m on the sun (the
# motor) and the carrier (the load), since a time history needs every mode to decay. The carrier turns at
# 100 rpm (the speeds of the thesis's recordings, 89–117 rpm) under 20 N·m on the sun, with 0.5 µm of
# first-harmonic transmission error on every mesh. Three gears: healthy, a sun tooth cracked (its pair
# losing 30 % of its stiffness while engaged) and that tooth broken; a radial accelerometer on the ring
# at 90° with a Hann window as wide as the planet spacing, an accelerometer on the carrier, a carrier tacho.
title: Seeded sun-tooth faults on the test rig (simulated), found by TSA, indicators and envelope analysis
description: >
  Time-synchronous averages of the sun (over its revolutions relative to the carrier) at a ring sensor,
  twelve condition indicators against thresholds from two healthy recordings, the kurtogram's band and the
  envelope spectrum with the sun's local-fault frequency N·f_sr marked: the cracked and the broken tooth
  raise the kurtosis-type indicators of the difference signal above the baseline's and show at N·f_sr.
  The same processing on the carrier accelerometer of chapter 6, the principal components of the blocks'
  indicators separating the healthy gear from both faults, and the Welch spectra of the ring sensor
  (the healthy gear's lines only at multiples of N·f_c about the mesh frequency).
reproduces: Beyond the thesis (chapter 8 proposes seeded faults as future work)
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
  - id: healthy-a
    gear_test: &test
      carrier_rpm: 100
      torque_nm: 20
      duration_s: 24
      sample_rate_hz: 4096
      sensors:
        ring: {ring_angle_deg: 90}
        carrier x: {body: carrier, dir: x}
      noise: 0.05
      seed: 1
  - id: healthy-b
    gear_test: {<<: *test, seed: 2}
  - id: healthy
    gear_test: {<<: *test, seed: 3}
  - id: cracked
    gear_test:
      <<: *test
      seed: 4
      faults: [{member: sun, tooth: 1, crack: {stiffness_loss: 0.3}}]
  - id: broken
    gear_test:
      <<: *test
      seed: 5
      faults: [{member: sun, tooth: 1, broken: true}]
analyses:
  - id: monitor
    kind: condition_monitoring
    recordings: [healthy, cracked, broken]
    baseline: [healthy-a, healthy-b]
    channel: ring
    tacho: {channel: tacho, pulses_per_rev: 1}
    average: sun
    expect:
      # The healthy gear stays below every threshold (mean + 3σ of the baseline's blocks); the cracked and
      # the broken tooth raise alarms.
      recordings[*].verdict: [healthy, alarm, alarm]
  - id: monitor-carrier
    kind: condition_monitoring
    recordings: [healthy, cracked, broken]
    baseline: [healthy-a, healthy-b]
    channel: carrier x
    tacho: {channel: tacho, pulses_per_rev: 1}
    average: sun
    expect:
      # The accelerometer on the carrier (chapter 6's) turns with the planets, sees every planet's meshes
      # alike and finds both faults too.
      recordings[*].verdict: [healthy, alarm, alarm]
  - id: spectra
    kind: spectra
    recordings: [healthy, broken]
    channels: [ring]
    resolution_hz: 0.5
    max_frequency_hz: 700
    # The simulated ring accelerometer reads m/s²: shown in g, as test engineers read it.
    units: {acceleration: g}
