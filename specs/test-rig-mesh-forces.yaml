# Dynamic mesh forces of the thesis's test rig under load (beyond the thesis): rectangular mesh-stiffness
# waves from the contact ratios (teeth of Table 4-3), a 5 µm transmission error, tooth separation.
title: Test rig dynamic mesh forces and tooth separation
description: >
  Dynamic factor, planet load sharing and tooth separation of the two-planet test rig with time-varying
  mesh stiffness (30 % peak to peak) and a 5 µm transmission error at the mesh frequency, phased by the tooth
  counts, sun driven with the ring fixed: against the input torque at 100 rpm carrier (the 1 hp motor gives
  about 24 N·m on the sun there), where the teeth start to separate at light load as chapter 6 observes
  ("insufficient load to keep the mating teeth together"), and against carrier speed at 10 N·m.
reproduces: "Not a thesis table: section 6.4's light-load observation, computed (tests/mesh_forces.rs checks the static forces and the linear limit)"
gear:
  planets: 2
  pressure_angle_deg: 20
  teeth: {sun: 95, planet: 45, ring: 185}
  module_mm: 1.5
  carrier: {mass: 1.00, inertia_r2: 2.41, bearing: {k: 0.965e6}}
  ring:    {mass: 4.30, inertia_r2: 6.22, bearing: {k: 1.64e7}, torsion: {k: 2.54e8}}
  sun:     {mass: 2.00, inertia_r2: 1.00, bearing: {k: 1.02e6}}
  # Planet mass 0.432 kg (printed 0.43), see test-rig.yaml.
  planet:  {mass: 0.432, inertia_r2: 0.23, bearing: {k: 3.82e4}}
  # Mesh damping (not in the thesis): about 2 % of critical in the mesh-dominated modes.
  mesh:    {sun_planet: {k: 1.25e7, c: 100}, ring_planet: {k: 1.25e7, c: 100}}
analyses:
  - id: against-load
    kind: mesh_forces
    carrier_rpm: [100]
    torque_nm: [0.1, 0.2, 0.5, 1, 2, 5, 10, 24]
    transmission_error_m: 5e-6
  - id: against-speed
    kind: mesh_forces
    carrier_rpm: [25, 50, 75, 100, 150, 200, 300, 400, 600, 800, 1000]
    torque_nm: [10]
    transmission_error_m: 5e-6
