# A stepped-planet (compound) reducer: four planets of two steps on one shaft, the sun meshing with the
# large step and the ring with the small one, driven by a motor and driving a load.
title: Stepped-planet reducer — the mode structure of compound planets and their two mesh frequencies
description: >
  An illustrative compound planetary stage, not a published gear: Lin & Parker's (1999, J. Sound Vib.
  226(1), Table 1; thesis Table 3-1) masses, bearing and mesh stiffnesses, with the planets made
  stepped (Z_p1 = 40 meshing with the sun, Z_p2 = 20 with the ring, module 2 mm on both meshes, standard
  20° teeth), 2 % mesh damping, and a motor and a load on torsional shafts. The ratio sun : carrier is
  1 + Z_r·Z_p1/(Z_s·Z_p2) = 8, twice what a simple planet of the same ring and sun gives; the planets
  assemble equally spaced because (Z_s·Z_p2 + Z_r·Z_p1)/(N·gcd(Z_p1, Z_p2)) = 48 is whole. Its modes
  keep the structure Kiracofe & Parker (2007, J. Vib. Acoust. 129(1), "Structured vibration modes of
  general compound planetary gear systems") proved for compound gears: rotational, translational
  (degenerate pairs) and planet modes (multiplicity N − 3) only.
train:
  input: motor
  output: load
  stages:
    - id: reducer
      fixed: ring
      planetary:
        planets: 4
        # The centre distance m·(Z_s + Z_p1)/2 = 64 mm is also m·(Z_r − Z_p2)/2: both meshes standard.
        teeth: {sun: 24, planet: 40, planet_ring_side: 20, ring: 84}
        module_mm: 2
        pressure_angle_deg: 20
        carrier: {mass: 5.43, inertia_r2: 6.29, bearing: {k: 1.0e8}}
        ring:    {mass: 2.35, inertia_r2: 3.00, bearing: {k: 1.0e8}, torsion: {k: 1.0e9}}
        sun:     {mass: 0.40, inertia_r2: 0.39, bearing: {k: 1.0e8}}
        # A stepped planet's I/r² is on the sun-side step's base radius; both steps together.
        planet:  {mass: 0.95, inertia_r2: 0.82, bearing: {k: 1.0e8}}
        # 2 % mesh damping (a damping ratio on each mesh's equivalent mass).
        mesh:    {sun_planet: {k: 5.0e8, damping_ratio: 0.02}, ring_planet: {k: 4.0e8, damping_ratio: 0.02}}
  inertias:
    - {id: motor, inertia: 0.012}
    - {id: load, inertia: 0.9}
  shafts:
    - {id: input_shaft, between: [motor, reducer.sun], k: 2.0e4}
    - {id: output_shaft, between: [reducer.carrier, load], k: 1.5e5}
analyses:
  - id: kinematics
    kind: train_kinematics
    speed_rpm: 3000
    expect:
      # 1 + 84·40/(24·20) = 8.
      output_per_input: 0.125
      # At 3000 rpm of the sun the carrier turns 375 rpm: the sun mesh Z_s·(3000 − 375)/60 = 1050 Hz, the
      # ring mesh Z_r·375/60 = 525 Hz (Z_p1 : Z_p2 = 2 : 1), a planet −(24/40)·2625 = −1575 rpm relative.
      meshes[0].mesh_hz: 1050
      meshes[1].mesh_hz: 525
      meshes[0].planet_spin_rpm: -1575
  - id: modes
    kind: train_modal
  # The stage alone (its shafts as torsional supports): Kiracofe & Parker's structure for K = 3 central
  # members and one set of N = 4 planets, 3(N + 3) = 21 modes: 6 rotational (simple), 6 translational
  # pairs, 3 planet modes of multiplicity N − 3 = 1, nothing else.
  - id: stage-modes
    kind: modal
    stage: reducer
    frame: fixed
    expect:
      modes[type=rotational].multiplicity: [1, 1, 1, 1, 1, 1]
      modes[type=translational].multiplicity: [2, 2, 2, 2, 2, 2, 2, 2, 2, 2, 2, 2]
      modes[type=planet].multiplicity: [1, 1, 1]
  - id: campbell
    kind: train_campbell
    speeds_rpm: {from: 0, to: 6000, points: 121}
    operating_range_rpm: [1500, 4500]
    mesh_harmonics: [1, 2]
    max_frequency_hz: 3000
  # The response to a 1 µm transmission error of each mesh: the two meshes turn at two frequencies, so
  # each is an excitation of its own. The ring's translation (what a housing accelerometer sees) stays 0:
  # with 4 planets, Z_s = 24 and Z_r = 84 every harmonic's l·Z/N is whole, so by Parker's rule the mesh
  # phasing excites rotational modes only.
  - id: te-response
    kind: train_forced_response
    speeds_rpm: {from: 100, to: 6000, points: 300}
    transmission_error: {amplitude_m: 1.0e-6}
    harmonics: [1, 2]
    responses: [{body: reducer.ring, dir: x}, {body: reducer.sun, dir: u}, {body: load, dir: u}]
