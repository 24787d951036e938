# Kinematics of the thesis's test rig: 95/45/185 teeth, module 1.5 mm, 20°, ring fixed, carrier driven.
# Reproduces section 4.3 (Tables 4-1 to 4-3, eqs. 4.1-4.14) and the mesh frequencies of Tables 6-1 to 6-4.
title: Test rig kinematics (section 4.3, Tables 6-1 to 6-4)
description: >
  Speed ratios, mesh and planet-pass frequencies, torques, diameters and contact ratios of the two-planet
  test rig (sun 95, planet 45, ring 185 teeth, module 1.5 mm, 20° pressure angle), ring fixed, carrier
  driven at 100 rpm by the 1 hp (745.7 W) motor; and the mesh frequencies implied by the speeds measured in
  the spinning tests beside the ones read off the measured spectra.
reproduces: Thesis section 4.3 (Tables 4-1, 4-2, 4-3) and Tables 6-1 to 6-4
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
  mesh:    {sun_planet: {k: 1.25e7}, ring_planet: {k: 1.25e7}}
analyses:
  - id: kinematics
    expect:
      # Section 4.3 (Tables 4-1 to 4-3, eqs. 4.1-4.14) at 100 rpm carrier, ring fixed; textbook contact ratios.
      ratios.carrier_to_sun: {value: 0.3393, abs_tol: 0.00005}
      ratios.sun_to_carrier: {value: 2.947, abs_tol: 0.0005}
      speeds_rpm.planet_absolute: {value: -311.111, abs_tol: 0.0005}
      mesh_frequency_hz: {value: 308.3, abs_tol: 0.05}
      contact_ratio.sun_planet: {value: 1.791, abs_tol: 0.0005}
      contact_ratio.ring_planet: {value: 1.903, abs_tol: 0.0005}
      checks.ring_equals_sun_plus_two_planets: true
    kind: kinematics
    fixed: ring
    input: {member: carrier, rpm: 100}
    input_power_w: 745.7
    operating_points:
      - label: "Table 6-1 (carrier, loads 0 to 100 Ω)"
        member: carrier
        rpm: [117, 89, 91, 98, 108, 116]
        measured_mesh_hz: [357, 274, 288, 301, 331, 355]
      - label: "Table 6-2 (sun, loads 0 to 100 Ω)"
        member: sun
        rpm: [332, 261, 267, 291, 296, 343]
        measured_mesh_hz: [350, 272, 291, 304, 312, 361]
      - label: "Table 6-3 (planet, loads 0 to 100 Ω)"
        member: planet
        rpm: [352, 267, 292, 298, 338, 359]
        measured_mesh_hz: [350, 272, 287, 304, 338, 368]
      - label: "Table 6-4 (carrier, 100 Ω)"
        member: carrier
        rpm: [77, 89, 100, 110, 116, 132]
        measured_mesh_hz: [238, 274, 310, 338, 355, 404]
