# Pole assignment with two actuators on the sun gear (x, y), thesis sections 7.5.1 and 7.5.2, Table 7-1.
title: Pole placement on the sun gear (sections 7.5.1, 7.5.2, Table 7-1)
description: >
  The test rig (Table 4-6, fixed frame) with actuators on the sun in x and y and collocated sensors. The
  poles −7 ± 265i and −15.661 ± 800i rad/s are assigned; the gains are validated by the closed-loop state
  matrix; the control effort is computed under the thesis's printed mesh excitation vector (eq. 7.11) per
  unit mesh force, which is how its "absolute" forces were obtained. Then the rotating frame at 100, 500
  and 1000 rpm: the fixed-frame gains give the closed-loop poles of section 7.5.2 and Table 7-1, and
  assigning those poles in the rotating frame recovers the gains.
reproduces: Thesis sections 7.5.1, 7.5.2 and Table 7-1 (sun column)
gear:
  planets: 2
  pressure_angle_deg: 20
  carrier: {mass: 1.00, inertia_r2: 2.41, bearing: {k: 0.965e6, c: 19.65}}
  ring:    {mass: 4.30, inertia_r2: 6.22, bearing: {k: 1.64e7, c: 53.22}, torsion: {k: 2.54e8, c: 661}}
  sun:     {mass: 2.00, inertia_r2: 1.00, bearing: {k: 1.02e6, c: 28.57}}
  # Planet mass 0.432 kg (printed 0.43) reproduces the chapter 7 poles to all printed digits.
  planet:  {mass: 0.432, inertia_r2: 0.23, bearing: {k: 3.82e4, c: 2.56}}
  mesh:    {sun_planet: {k: 1.25e7}, ring_planet: {k: 1.25e7}}
  # The thesis's model, which its printed values come from: no geometric stiffness of the pins'
  # centrifugal preload (gearlab's default adds it; its rigid-body mode then no longer diverges).
  centrifugal_preload: false
analyses:
  - id: sun-fixed
    expect:
      # Section 7.5.1: gains and control forces for the sun actuators, fixed frame (printed to 5 figures).
      cases[0].gains.stiffness: [0.28162e6, -0.87076e6]
      cases[0].gains.damping[1]: 9.4773
      cases[0].effort.at_assigned_poles[0].force_n[1]: 115.25
      cases[0].effort.at_assigned_poles[1].force_n[0]: 2.283
      rel_tol: 0.0005
    kind: pole_placement
    frame: fixed
    actuators: [{body: sun, dir: x}, {body: sun, dir: y}]
    assign_poles: ["-7 ± 265i", "-15.661 ± 800i"]
    # The thesis's printed gains as the start: G = diag(0.28162, -0.87076)e6, F = diag(34.9973, 9.4773).
    initial_gains: {stiffness: [0.28162e6, -0.87076e6], damping: [34.9973, 9.4773]}
    excitation: {transmission_error: {mesh: sun_planet, planet: 1, amplitude_m: 1.05e-3, force: printed, unit_force: true}}
    frequency_rad_s: {from: 1, to: 2000, points: 1000}
  - id: sun-rotating-forward
    kind: pole_placement
    frame: rotating
    speeds_rpm: [100, 500, 1000]
    actuators: [{body: sun, dir: x}, {body: sun, dir: y}]
    gains: {stiffness: [281616.9, -870762.8], damping: [34.9932, 9.4773]}
  - id: sun-rotating-100
    kind: pole_placement
    frame: rotating
    speeds_rpm: [100]
    actuators: [{body: sun, dir: x}, {body: sun, dir: y}]
    assign_poles: ["-6.9108 ± 264.18i", "-15.659 ± 800.2i"]
    initial_gains: {stiffness: [0.28161e6, -0.87076e6], damping: [34.9977, 9.4808]}
    excitation: {transmission_error: {mesh: sun_planet, planet: 1, amplitude_m: 1.05e-3, force: printed, unit_force: true}}
    frequency_rad_s: {from: 1, to: 2000, points: 1000}
  - id: sun-rotating-500
    kind: pole_placement
    frame: rotating
    speeds_rpm: [500]
    actuators: [{body: sun, dir: x}, {body: sun, dir: y}]
    # Table 7-1 prints 249.18, a transposition of 249.81.
    assign_poles: ["-6.3618 ± 249.81i", "-15.579 ± 804.89i"]
    initial_gains: {stiffness: [2.8163e5, -8.7077e5], damping: [35.0022, 9.4758]}
  - id: sun-rotating-1000
    kind: pole_placement
    frame: rotating
    speeds_rpm: [1000]
    actuators: [{body: sun, dir: x}, {body: sun, dir: y}]
    assign_poles: ["-6.2341 ± 219i", "-15.35 ± 819i"]
    initial_gains: {stiffness: [2.8163e5, -8.7075e5], damping: [34.9992, 9.4797]}
