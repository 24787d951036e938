# The test rig (Table 4-6 parameters, 1 % damping) in the rotating frame at 0 to 2000 rpm:
# damping against speed (figure 4-14), pole map (figure 4-21), receptances (figures 4-16 to 4-19),
# and the Campbell map around the 162.5/162.9 Hz pair (figure 4-20).
title: Test rig against carrier speed (Table 4-6)
description: >
  The two-planet test rig with the isotropic parameters and viscous damping of thesis Table 4-6 in the
  rotating frame, at carrier speeds from 0 to 2000 rpm. Note the stability result: contrary to the thesis,
  the rigid-body mode of this model diverges at every speed above zero (see the pole map).
reproduces: Thesis figures 4-14, 4-16 to 4-21
gear:
  planets: 2
  pressure_angle_deg: 20
  # Teeth of Table 4-3: the Campbell crossings say which mesh harmonics the planet phasing lets excite them.
  teeth: {sun: 95, planet: 45, ring: 185}
  # Damping coefficients as printed in Table 4-6 ("using 0.01 as the damping ratio").
  carrier: {mass: 1.00, inertia_r2: 2.41, bearing: {k: 0.965e6, c: 19.65}}
  # Torsional stiffness 2.54e8 enters directly in u (N/m); torsional damping 661 = 2·0.01·√(2.54e8·4.30).
  ring:    {mass: 4.30, inertia_r2: 6.22, bearing: {k: 1.64e7, c: 53.22}, torsion: {k: 2.54e8, c: 661}}
  sun:     {mass: 2.00, inertia_r2: 1.00, bearing: {k: 1.02e6, c: 28.57}}
  # Planet mass 0.432 kg (printed 0.43) reproduces Tables 4-7 and 7-1.
  planet:  {mass: 0.432, inertia_r2: 0.23, bearing: {k: 3.82e4, c: 2.56}}
  mesh:    {sun_planet: {k: 1.25e7}, ring_planet: {k: 1.25e7}}
  # The thesis's model, to test its section 4.9 stability claim and reproduce its figures: without the
  # geometric stiffness of the pins' centrifugal preload, which gearlab adds by default and under which the
  # divergence below is gone (tests/truthful_physics.rs).
  centrifugal_preload: false
analyses:
  - id: frames
    kind: frame_comparison
    speeds_rpm: [500, 1000, 2000]
  - id: damping
    kind: damping_vs_speed
    speeds_rpm: [0, 500, 1000, 1500, 2000]
  - id: poles
    expect:
      # Section 4.9: the thesis's stability claim is false; the rigid-body rotational mode diverges (real pole
      # 17.6 s⁻¹ at 500 rpm) from the lowest speeds on.
      unstable[0].kind: divergence (real pole)
      unstable[0].mode_type: rotational
      unstable[0].pole[0]: {value: 17.6, abs_tol: 0.05}
    kind: pole_map
    speeds_rpm: [0, 500, 1000, 1500, 2000]
    search_to_rpm: 4000
  - id: receptances
    kind: frf
    frame: rotating
    speeds_rpm: [0, 500, 1000, 1500, 2000]
    frequency_hz: {from: 1, to: 400, points: 800}
    points:
      - {body: carrier, dir: x}
      - {body: carrier, dir: y}
      - {body: carrier, dir: u}
      - {body: ring, dir: x}
      - {body: ring, dir: y}
      - {body: ring, dir: u}
      - {body: sun, dir: x}
      - {body: sun, dir: y}
      - {body: sun, dir: u}
      - {body: planet1, dir: radial}
      - {body: planet1, dir: tangential}
      - {body: planet1, dir: u}
  - id: campbell-zoom
    kind: campbell
    speeds_rpm: {from: 0, to: 2000, points: 81}
    split_rel_tol: 0.01
    zoom: {speed_rpm: [0, 2000], frequency_hz: [140, 185]}
    max_frequency_hz: 400
    # Carrier orders and mesh harmonics (Z_ring = 185, the rig's ring): the mesh lines leave the frame
    # within the first few hundred rpm; every crossing with a branch is a critical speed, numbered on the
    # diagrams as in the table.
    excitations: {carrier_orders: [1, 2, 3], mesh_harmonics: [1, 2, 3], ring_teeth: 185}
    # The carrier speeds of the rig's measured recordings (chapter 6: 89 to 117 rpm).
    operating_range_rpm: [85, 120]
