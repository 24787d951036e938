# The NREL 5 MW reference gearbox as one train: two planetary stages and a parallel stage between the
# rotor and the generator.
title: NREL 5 MW reference gearbox — modes, Campbell diagram and resonance risk of the whole train
description: >
  Nejad, Guo, Gao & Moan (2016), "Development of a 5 MW reference gearbox for offshore wind turbines",
  Wind Energy 19, doi:10.1002/we.1884, Table V (gear data) and its bearing table, on the NREL 5 MW
  turbine of Jonkman et al. (2009), NREL/TP-500-38060, Table 1-1 (rotor inertia, rated 12.1 rpm, cut-in
  6.9 rpm). Masses, inertias, base diameters and mesh stiffnesses as derived from those tables by the
  public Drivetrain model (gfsReboucas/Drivetrain-python, MIT licence, its test data
  nrel_5mw_matlab_gear_geometry.json; ISO 6336-1 mesh stiffness c_γ·b). Planar model:
  the helix of the parallel stage (10°) is taken in its transverse plane; bearings of the central members
  are isotropic at the mean of their two radial stiffnesses (the rotating-frame equations need it);
  the rings are bolted to the housing (assumed 1e10 N/m and 1e11 N/m in u; the reference gives none).
train:
  input: rotor
  output: generator
  stages:
    - id: low_speed
      fixed: ring
      # Profile-shifted: the sun–planet centre distance 863 mm and the operating pressure angles
      # acos((r_bs + r_bp)/a) and acos((r_br − r_bp)/a) from the base diameters 803.437, 718.865 and
      # 2368.025 mm.
      centre_distance_mm: 863
      planetary:
        planets: 3
        teeth: {sun: 19, planet: 17, ring: 56}
        module_mm: 45
        pressure_angle_deg: {sun: 28.117539, ring: 17.160655}
        # I/r² = J/r_b² (carrier: J/a²); the carrier is the reference's annulus 2.6a × 1.4a × 1.2b.
        carrier: {mass: 12953.2, inertia_r2: 14119.0, bearing: {k: 2.8e9}}
        ring:    {mass: 7570.0, inertia_r2: 10652.7, bearing: {k: 1.0e10}, torsion: {k: 1.0e11}}
        sun:     {mass: 1900.1, inertia_r2: 1397.16}
        # Two planet bearings, PL-A and PL-B: radial 2 × 9.4e9, tangential 2 × 3.2e9 N/m.
        planet:  {mass: 1522.8, inertia_r2: 1214.60, bearing: {kx: 1.88e10, ky: 6.4e9}}
        mesh:    {sun_planet: {k: 1.44883e10}, ring_planet: {k: 1.44883e10}}
    - id: intermediate
      fixed: ring
      centre_distance_mm: 584
      planetary:
        planets: 3
        teeth: {sun: 18, planet: 36, ring: 93}
        module_mm: 21
        pressure_angle_deg: {sun: 24.169450, ring: 15.629489}
        carrier: {mass: 6644.5, inertia_r2: 7242.5, bearing: {k: 1.26e9}}
        ring:    {mass: 5671.9, inertia_r2: 7837.56, bearing: {k: 1.0e10}, torsion: {k: 1.0e11}}
        sun:     {mass: 372.16, inertia_r2: 280.264}
        planet:  {mass: 1517.8, inertia_r2: 1109.12, bearing: {kx: 1.2e8, ky: 2.4e9}}
        mesh:    {sun_planet: {k: 1.84559e10}, ring_planet: {k: 1.84559e10}}
    - id: high_speed
      parallel:
        module_mm: 14.2158
        centre_distance_mm: 861
        # acos((r_b1 + r_b2)/a) from the base diameters 320.026 and 1266.770 mm.
        pressure_angle_deg: 22.855969
        mesh: {k: 1.38178e10}
        gears:
          # Bearings IMS-A/B/C and HS-A/B/C summed.
          - {name: wheel, teeth: 95, mass: 3570.3, inertia: 942.889, bearing: {kx: 1.3e9, ky: 2.03e9}}
          - {name: pinion, teeth: 24, mass: 182.93, inertia: 3.71878, bearing: {kx: 2.62e9, ky: 1.023e9}}
  inertias:
    - {id: rotor, inertia: 57231535}
    - {id: generator, inertia: 534.116}
  # Solid steel shafts k = G·πd⁴/(32 L), G = 79.2 GPa: main shaft 700 × 2000 mm, then 533 × 500,
  # 333 × 666 and 333 × 1000 mm (the reference's shaft table).
  shafts:
    - {id: main_shaft, between: [rotor, low_speed.carrier], k: 9.33804e8}
    - {id: low_speed_shaft, between: [low_speed.sun, intermediate.carrier], k: 1.25555e9}
    - {id: intermediate_shaft, between: [intermediate.sun, high_speed.wheel], k: 1.43614e8}
    - {id: high_speed_shaft, between: [high_speed.pinion, generator], k: 9.56469e7}
analyses:
  - id: kinematics
    kind: train_kinematics
    speed_rpm: 12.1
    expect:
      # 1 : 96.354 (Nejad et al. 2016): (1 + 56/19)(1 + 93/18)(95/24); the parallel stage reverses.
      output_per_input: -96.35380116959064
  - id: modes
    kind: train_modal
    energy_modes: 20
  - id: campbell
    kind: train_campbell
    speeds_rpm: {from: 0, to: 12.1, points: 122}
    operating_range_rpm: [6.9, 12.1]
    mesh_harmonics: [1, 2, 3]
    max_frequency_hz: 1200
  # ±20 % on every bearing and every mesh stiffness (two factors, each on all of its group at once): how
  # far the modes move, which group each one answers to, and how often a mesh harmonic meets one over
  # the operating range.
  - id: stiffness_study
    kind: study
    samples: 400
    seed: 5
    vary:
      - label: bearing stiffness factor
        scale: true
        dist: {uniform: [0.8, 1.2]}
        paths:
          - train.stages.low_speed.carrier.bearing.k
          - train.stages.low_speed.ring.bearing.k
          - train.stages.low_speed.planet.bearing.kx
          - train.stages.low_speed.planet.bearing.ky
          - train.stages.intermediate.carrier.bearing.k
          - train.stages.intermediate.ring.bearing.k
          - train.stages.intermediate.planet.bearing.kx
          - train.stages.intermediate.planet.bearing.ky
          - train.stages.high_speed.wheel.bearing.kx
          - train.stages.high_speed.wheel.bearing.ky
          - train.stages.high_speed.pinion.bearing.kx
          - train.stages.high_speed.pinion.bearing.ky
      - label: mesh stiffness factor
        scale: true
        dist: {uniform: [0.8, 1.2]}
        paths:
          - train.stages.low_speed.mesh.sun_planet.k
          - train.stages.low_speed.mesh.ring_planet.k
          - train.stages.intermediate.mesh.sun_planet.k
          - train.stages.intermediate.mesh.ring_planet.k
          - train.stages.high_speed.mesh.k
    analysis: {kind: modal}
    operating_range:
      input_rpm: [6.9, 12.1]
      harmonics: {mesh: [1, 2, 3]}
