# The test rig with the measured, anisotropic bearing stiffnesses of Table 4-4, in the fixed frame.
# Reproduces the predicted column of thesis Table 5-9 (to 0.25 %).
title: Test rig, anisotropic bearings (Tables 4-4, 4-5)
description: >
  Natural frequencies of the two-planet test rig with the estimated horizontal and vertical bearing
  stiffnesses of thesis Table 4-4 on the carrier, ring and sun, in the fixed frame of reference.
  The planets lie on the x axis (ψ = 0°, 180°).
reproduces: Thesis Table 5-9, predicted column
gear:
  planet_angles_deg: [0, 180]
  pressure_angle_deg: 20
  carrier: {mass: 1.00, inertia_r2: 2.41, bearing: {kx: 0.50e6, ky: 1.43e6}}
  ring:    {mass: 4.30, inertia_r2: 6.22, bearing: {kx: 16.4e6, ky: 16.4e6}, torsion: {k: 2.54e8}}
  sun:     {mass: 2.00, inertia_r2: 1.00, bearing: {kx: 0.68e6, ky: 1.35e6}}
  # Table 4-4 lists anisotropic planet bearings (0.027/0.049 MN/m); Table 5-9 is reproduced with the
  # isotropic 3.82e4 N/m pins of Table 4-6. Planet mass 0.432 kg (printed 0.43), I/r² 0.23 (Table 4-5: 0.22).
  planet:  {mass: 0.432, inertia_r2: 0.23, bearing: {k: 3.82e4}}
  mesh:    {sun_planet: {k: 1.25e7}, ring_planet: {k: 1.25e7}}
analyses:
  - id: modes
    expect:
      # Thesis Table 5-9, predicted column, within 0.25 %.
      modes[*].frequency_hz: [0, 34.6, 42.3, 46.1, 92.0, 121.9, 122.9, 195.4, 298.8, 310.9, 959.7, 1237.3, 1311.1, 1778.8, 1830.5]
      modes[*].type: [rotational, rotational, translational, rotational, translational, translational, translational, translational, translational, translational, rotational, translational, rotational, translational, rotational]
      rel_tol: 0.0025
    kind: modal
    frame: fixed
    shapes: [3, 5, 6, 10]
