# Lin & Parker's benchmark gear with two planets (ψ = 0°, 180°). Reproduces thesis Table 3-3.
title: Lin & Parker benchmark gear, two planets
description: >
  The Lin & Parker benchmark gear (thesis Table 3-1) with two diametrically opposed planets: fifteen modes,
  each of multiplicity one, rotational or translational; no planet modes.
reproduces: Thesis Table 3-3
gear:
  planets: 2
  pressure_angle_deg: 24.6
  # Printed 3.43 kg in Table 3-1 is a typo for 5.43 kg.
  carrier: {mass: 5.43, inertia_r2: 6.29, bearing: {k: 1.0e8}}
  ring:    {mass: 2.35, inertia_r2: 3.00, bearing: {k: 1.0e8}, torsion: {k: 1.0e9}}
  sun:     {mass: 0.40, inertia_r2: 0.39, bearing: {k: 1.0e8}}
  planet:  {mass: 0.66, inertia_r2: 0.61, bearing: {k: 1.0e8}}
  mesh:    {sun_planet: {k: 5.0e8}, ring_planet: {k: 5.0e8}}
analyses:
  - id: modes
    expect:
      # Thesis Table 3-3, printed to whole hertz.
      modes[*].frequency_hz: [0, 594, 805, 1038, 1129, 1362, 1890, 1975, 2254, 2516, 2714, 7124, 7190, 10329, 10438]
      modes[*].type: [rotational, translational, translational, translational, translational, rotational, rotational, translational, translational, translational, rotational, rotational, translational, rotational, translational]
      abs_tol: 0.5
      rel_tol: 0
    kind: modal
    frame: rotating
    speed_rpm: 0
    shapes: [2, 4, 6, 10]
