# Predicted against measured natural frequencies of the two-planet test rig (thesis Table 5-9).
title: Test rig, predicted against measured (Table 5-9)
description: >
  Fixed-frame predictions with the anisotropic bearings of Table 4-4 beside the natural frequencies
  measured by modal testing (chapter 5), with the % difference as Table 5-9 defines it
  (|predicted − measured| / measured).
reproduces: Thesis Table 5-9
gear:
  planet_angles_deg: [0, 180]
  pressure_angle_deg: 20
  carrier: {mass: 1.00, inertia_r2: 2.41, bearing: {kx: 0.50e6, ky: 1.43e6, c: 19.65}}
  ring:    {mass: 4.30, inertia_r2: 6.22, bearing: {kx: 16.4e6, ky: 16.4e6, c: 53.22}, torsion: {k: 2.54e8, c: 661}}
  sun:     {mass: 2.00, inertia_r2: 1.00, bearing: {kx: 0.68e6, ky: 1.35e6, c: 28.57}}
  # Planet pins isotropic 3.82e4 N/m (Table 4-6); planet mass 0.432 kg (printed 0.43), I/r² 0.23.
  # Damping coefficients of Table 4-6 (they do not change the undamped predictions; the receptance needs them).
  planet:  {mass: 0.432, inertia_r2: 0.23, bearing: {k: 3.82e4, c: 2.56}}
  mesh:    {sun_planet: {k: 1.25e7}, ring_planet: {k: 1.25e7}}
analyses:
  - id: table-5-9
    expect:
      # Thesis Table 5-9, % difference column, to 0.25 percentage points.
      rows[4..10].difference_percent: [1.48, 15.17, 14.47, 4.14, 8.65, 12.83]
      rows[11..15].difference_percent: [10.77, 2.25, 8.43, 7.74]
      abs_tol: 0.25
      rel_tol: 0
    kind: validation
    measured:
      - {mode: 5, hz: 90.66}
      - {mode: 6, hz: 143.70}
      - {mode: 7, hz: 143.70}
      - {mode: 8, hz: 187.64}
      - {mode: 9, hz: 275.00}
      - {mode: 10, hz: 356.64}
      - {mode: 12, hz: 1117.00}
      - {mode: 13, hz: 1341.23}
      - {mode: 14, hz: 1640.57}
      - {mode: 15, hz: 1984.00}
    # The thesis's measured receptances are not published as data: the overlay uses the synthetic sun
    # receptance of specs/data (known modes at 92, 195, 311 Hz) to show the comparison, not the thesis's.
    receptances:
      - {frf: {file: data/sun_point_frf.csv, frequency: frequency_hz, real: re, imag: im}, at: {body: sun, dir: x}}
  - id: sensitivity
    kind: sensitivity
    parameters: [gear.mesh.sun_planet.k, gear.sun.bearing.kx, gear.planet.bearing.k]
