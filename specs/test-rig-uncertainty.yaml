# Design study beyond the thesis: the test rig with ±20 % uncertainty on the two parameters the thesis
# could not measure well (mesh stiffness, section 4.4; planet bearing stiffness, section 4.5), over the
# operating range of chapter 6 (carrier 77–132 rpm, Table 6-4), with the mesh frequency and its second
# harmonic as excitations. Set beside the resonance measured at 355 Hz at 116 rpm (section 6.4.2).
title: Test rig under parameter uncertainty (resonance risk over 77–132 rpm)
description: >
  Monte Carlo study of the two-planet test rig (Table 4-6 parameters, fixed frame, undamped): the mesh
  stiffness (both meshes together) and the planet bearing stiffness are each drawn uniformly within ±20 %
  of their nominal values, 20,000 cases. For each mode (tracked by type and order) the report gives the
  spread of its frequency, which parameter drives it, and the probability that the mesh frequency
  (Z_ring × carrier speed, ring fixed) or its second harmonic comes within ±5 % of it anywhere between
  77 and 132 rpm; and whether the model can explain the resonance measured at 355 Hz and 116 rpm.
reproduces: Beyond the thesis (uncertainty on Table 4-6; operating range of Table 6-4; section 6.4.2)
gear:
  planets: 2
  pressure_angle_deg: 20
  teeth: {sun: 95, planet: 45, ring: 185}
  carrier: {mass: 1.00, inertia_r2: 2.41, bearing: {k: 0.965e6}}
  ring:    {mass: 4.30, inertia_r2: 6.22, bearing: {k: 1.64e7}, torsion: {k: 2.54e8}}
  sun:     {mass: 2.00, inertia_r2: 1.00, bearing: {k: 1.02e6}}
  # Planet mass 0.432 kg (printed 0.43), see test-rig.yaml.
  planet:  {mass: 0.432, inertia_r2: 0.23, bearing: {k: 3.82e4}}
  mesh:    {sun_planet: {k: 1.25e7}, ring_planet: {k: 1.25e7}}
analyses:
  - id: uncertainty
    expect:
      # The nominal column is thesis Table 4-7 (rigid-body mode left out, mode 12 as in test-rig.yaml); the
      # model cannot explain the 355 Hz resonance with this uncertainty.
      modes[*].nominal_hz: {value: [34.7, 44.0, 46.1, 105.7, 113.7, 162.5, 162.9, 298.7, 310.8, 959.7, 1237.2, 1311.1, 1778.8, 1830.5], abs_tol: 0.06, rel_tol: 0}
      observed[0].explained: false
    kind: study
    vary:
      - {paths: [gear.mesh.sun_planet.k, gear.mesh.ring_planet.k], label: mesh stiffness k_sp = k_rp, dist: {uniform: [1.0e7, 1.5e7]}}
      - {path: gear.planet.bearing.k, label: planet bearing k_p, dist: {uniform: [3.056e4, 4.584e4]}}
    samples: 20000
    seed: 7
    analysis: {kind: modal, frame: fixed}
    operating_range: {carrier_rpm: [77, 132], harmonics: {mesh: [1, 2]}}
    margin: 0.05
    observed:
      - {carrier_rpm: 116, frequency_hz: 355, label: "the resonance measured at 355 Hz and 116 rpm (section 6.4.2)"}
