# Mesh dynamics of Lin & Parker's benchmark gear (thesis Table 3-1) with four planets (beyond the thesis):
# Parker's planet-phasing rule and the parametric instability of time-varying mesh stiffness.
title: Lin & Parker gear, planet phasing and parametric stability
description: >
  The four-planet Lin & Parker benchmark gear with tooth counts that give its base diameters (Table 3-1:
  sun 77.4, planet 100.3, ring 275.0 mm) within 1.6 % and assemble with four equally spaced planets: sun 39, planet 51, ring 141 teeth, module 2.15 mm,
  24.6° pressure angle. Which mesh harmonics can excite which mode family (Parker 2000: with 39 sun teeth
  and four planets the first harmonic drives translational modes only, the fourth rotational ones), and the
  Floquet stability chart of rectangular mesh-stiffness waves from the contact ratios over mesh frequencies
  of 0.5 to 6 kHz (the primary regions at twice the lowest translational, rotational and planet modes),
  with the planets phased by the tooth counts against the same gear meshing in phase, undamped as in Lin &
  Parker's studies.
reproduces: "Not a thesis table: Parker's phasing rule and a Floquet chart (tests/parametric.rs checks the rule against the modal forces and the multipliers against a direct time integration)"
gear:
  planets: 4
  pressure_angle_deg: 24.6
  # Lin & Parker give base diameters, not tooth counts; these fit them (see the description).
  teeth: {sun: 39, planet: 51, ring: 141}
  module_mm: 2.15
  # Thesis Table 3-1 prints the carrier mass as 3.43 kg, a typo: 5.43 kg, see lin-parker-1999.yaml.
  carrier: {mass: 5.43, inertia_r2: 6.29, bearing: {k: 1.0e8}}
  ring:    {mass: 2.35, inertia_r2: 3.00, bearing: {k: 1.0e8}, torsion: {k: 1.0e9}}
  sun:     {mass: 0.40, inertia_r2: 0.39, bearing: {k: 1.0e8}}
  planet:  {mass: 0.66, inertia_r2: 0.61, bearing: {k: 1.0e8}}
  mesh:    {sun_planet: {k: 5.0e8}, ring_planet: {k: 5.0e8}}
analyses:
  - id: phasing
    kind: kinematics
    fixed: ring
    input: {member: sun, rpm: 1000}
    mesh_harmonics: 8
  - id: stability
    kind: parametric_stability
    mesh_frequency_hz: {from: 500, to: 6000, points: 221}
    variation: [0.1, 0.2, 0.3]
    damping: false
