# Parametric instability of the thesis's test rig under time-varying mesh stiffness (beyond the thesis,
# which keeps the mesh stiffness constant): teeth of Table 4-3, textbook contact ratios (1.791 / 1.903).
title: Test rig parametric stability (time-varying mesh stiffness)
description: >
  Floquet multipliers of the two-planet test rig (sun 95, planet 45, ring 185 teeth, module 1.5 mm) with
  rectangular mesh-stiffness waves from the contact ratios, over carrier speeds from 10 to 2,000 rpm with
  the ring fixed (mesh frequencies up to 6.2 kHz: f_mesh = 185 × rpm / 60) and peak-to-peak variations up to
  40 % of the mean, with the planets phased by the tooth counts (Z_s·ψ_n and Z_r·ψ_n: planet 2's meshes half
  a cycle behind planet 1's), against the same gear with both planets meshing in phase; undamped, and with
  the bearing damping of Table 4-6 and mesh damping.
reproduces: "Not a thesis table: Floquet stability (tests/parametric.rs checks the multipliers against a direct time integration)"
gear:
  planets: 2
  pressure_angle_deg: 20
  teeth: {sun: 95, planet: 45, ring: 185}
  module_mm: 1.5
  # Bearing damping of Table 4-6 (1 % of critical), so that `damped` damps every mode, not the meshes only.
  carrier: {mass: 1.00, inertia_r2: 2.41, bearing: {k: 0.965e6, c: 19.65}}
  ring:    {mass: 4.30, inertia_r2: 6.22, bearing: {k: 1.64e7, c: 53.22}, torsion: {k: 2.54e8, c: 661}}
  sun:     {mass: 2.00, inertia_r2: 1.00, bearing: {k: 1.02e6, c: 28.57}}
  # Planet mass 0.432 kg (printed 0.43), see test-rig.yaml.
  planet:  {mass: 0.432, inertia_r2: 0.23, bearing: {k: 3.82e4, c: 2.56}}
  # Mesh damping (not in the thesis): about 2 % of critical in the mesh-dominated modes.
  mesh:    {sun_planet: {k: 1.25e7, c: 100}, ring_planet: {k: 1.25e7, c: 100}}
analyses:
  - id: damped
    kind: parametric_stability
    carrier_rpm: {from: 10, to: 2000, points: 399}
    variation: {from: 0.025, to: 0.4, points: 16}
    fixed: ring
    input: sun
  - id: undamped
    kind: parametric_stability
    carrier_rpm: {from: 10, to: 2000, points: 399}
    variation: {from: 0.025, to: 0.4, points: 16}
    damping: false
