# Pole assignment with four actuators, carrier and sun in x and y (thesis section 7.6.1).
title: Pole placement on carrier and sun, four actuators (section 7.6.1)
description: >
  Four pole pairs assigned with actuators on the carrier and the sun in x and y. The thesis prints the last
  pair as +34.651 ± 1081.7i, a sign typo: with it every real solution has a negative damping gain; −34.651 is
  used. The diagonal-gain equations are multi-affine with many real solutions (24 with four actuators, two
  with all gains positive); the thesis's branch is selected by starting from its printed gains (with G33 =
  0.011549e6 for the misprinted 0.01549e6), and the other solutions found are listed.
reproduces: Thesis section 7.6.1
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
  - id: carrier-sun-fixed
    expect:
      # Section 7.6.1, the thesis's solution branch (conventions.md): G ≈ diag(123664, 128828, 11541, 285335),
      # F ≈ diag(49.90, 49.73, 68.02, 93.63).
      cases[0].gains.stiffness: [123664, 128828, 11541, 285335]
      cases[0].gains.damping: [49.90, 49.73, 68.02, 93.63]
      rel_tol: 0.0005
    kind: pole_placement
    frame: fixed
    actuators: [{body: carrier, dir: x}, {body: carrier, dir: y}, {body: sun, dir: x}, {body: sun, dir: y}]
    assign_poles: ["-2.9588 ± 278.11i", "-23.326 ± 705.97i", "-27.170 ± 762.17i", "-34.651 ± 1081.7i"]
    initial_gains: {stiffness: [0.12366e6, 0.12871e6, 0.011549e6, 0.28533e6], damping: [49.8991, 49.8148, 68.0236, 93.6318]}
    starts: 200
    excitation: {transmission_error: {mesh: sun_planet, planet: 1, amplitude_m: 1.05e-3, force: printed, unit_force: true}}
    frequency_rad_s: {from: 1, to: 2000, points: 1000}
  - id: printed-gains
    kind: pole_placement
    frame: fixed
    actuators: [{body: carrier, dir: x}, {body: carrier, dir: y}, {body: sun, dir: x}, {body: sun, dir: y}]
    # The printed (rounded) gains, G33 corrected: their poles are 707.17 and 762.33 where 705.97 and 762.17
    # were assigned.
    gains: {stiffness: [0.12366e6, 0.12871e6, 0.011549e6, 0.28533e6], damping: [49.8991, 49.8148, 68.0236, 93.6318]}
  - id: carrier-sun-rotating
    kind: pole_placement
    frame: rotating
    speeds_rpm: [100]
    actuators: [{body: carrier, dir: x}, {body: carrier, dir: y}, {body: sun, dir: x}, {body: sun, dir: y}]
    gains: {stiffness: [0.12366e6, 0.12871e6, 0.011549e6, 0.28533e6], damping: [49.8991, 49.8148, 68.0236, 93.6318]}
  - id: printed-gains-as-printed
    kind: pole_placement
    frame: fixed
    actuators: [{body: carrier, dir: x}, {body: carrier, dir: y}, {body: sun, dir: x}, {body: sun, dir: y}]
    # The gains exactly as printed (G33 = 0.01549e6): the 705.97 and 762.17 rad/s pairs come out near
    # 707.17 and 762.33 — the misprint shows.
    gains: {stiffness: [0.12366e6, 0.12871e6, 0.01549e6, 0.28533e6], damping: [49.8991, 49.8148, 68.0236, 93.6318]}
