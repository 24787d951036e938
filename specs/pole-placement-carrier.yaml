# Pole assignment with two actuators on the carrier (x, y), thesis section 7.5.3 and Table 7-1, and the
# closed-loop poles against speed at fixed gains (figure 7-18).
title: Pole placement on the carrier (section 7.5.3, Table 7-1, figure 7-18)
description: >
  The same poles as for the sun (−7 ± 265i, −15.661 ± 800i rad/s) assigned with actuators on the carrier in
  x and y: fixed frame, then the rotating frame at 100, 500 and 1000 rpm, and the closed-loop poles from 0
  to 2000 rpm at the 1000 rpm gains. Effort under the thesis's printed mesh excitation, per unit mesh force.
reproduces: Thesis section 7.5.3, Table 7-1 (carrier column), figure 7-18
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
  - id: carrier-fixed
    expect:
      # Section 7.5.3: gains and control forces for the carrier actuators, fixed frame.
      cases[0].gains.stiffness: [-493260.6, -404534.0]
      cases[0].gains.damping: [303.527, 12.0084]
      cases[0].effort.at_assigned_poles[0].force_n[0]: 15.588
      cases[0].effort.at_assigned_poles[1].force_n[1]: 1.0407
      rel_tol: 0.0005
    kind: pole_placement
    frame: fixed
    actuators: [{body: carrier, dir: x}, {body: carrier, dir: y}]
    assign_poles: ["-7 ± 265i", "-15.661 ± 800i"]
    # Printed: G = diag(-0.49326, -0.40454)e6, F = diag(303.53, 12.0127).
    initial_gains: {stiffness: [-0.49326e6, -0.40454e6], damping: [303.53, 12.0127]}
    excitation: {transmission_error: {mesh: sun_planet, planet: 1, amplitude_m: 1.05e-3, force: printed, unit_force: true}}
    frequency_rad_s: {from: 1, to: 2000, points: 1000}
  - id: carrier-rotating-forward
    kind: pole_placement
    frame: rotating
    speeds_rpm: [100, 500, 1000]
    actuators: [{body: carrier, dir: x}, {body: carrier, dir: y}]
    gains: {stiffness: [-493260.6, -404534.0], damping: [303.527, 12.0084]}
  - id: carrier-rotating-100
    kind: pole_placement
    frame: rotating
    speeds_rpm: [100]
    actuators: [{body: carrier, dir: x}, {body: carrier, dir: y}]
    assign_poles: ["-7.0025 ± 264.78i", "-16.271 ± 800.31i"]
    initial_gains: {stiffness: [-0.49335e6, -0.40455e6], damping: [303.41, 12.0221]}
  - id: carrier-rotating-500
    kind: pole_placement
    frame: rotating
    speeds_rpm: [500]
    actuators: [{body: carrier, dir: x}, {body: carrier, dir: y}]
    assign_poles: ["-7.0617 ± 259.58i", "-30.819 ± 809.75i"]
    initial_gains: {stiffness: [-4.9322e5, -4.0468e5], damping: [303.51, 12.0025]}
    # The control force also in the fixed frame, where stationary actuators stand (sections 1.4, 7.8).
    excitation: {transmission_error: {mesh: sun_planet, planet: 1, amplitude_m: 1.05e-3, force: printed, unit_force: true}}
    frequency_rad_s: {from: 1, to: 2000, points: 1000}
  - id: carrier-rotating-1000
    kind: pole_placement
    frame: rotating
    speeds_rpm: [1000]
    actuators: [{body: carrier, dir: x}, {body: carrier, dir: y}]
    assign_poles: ["-7.2383 ± 242.82i", "-58.474 ± 853.38i"]
    initial_gains: {stiffness: [-4.9332e5, -4.0455e5], damping: [303.46, 12.0327]}
    excitation: {transmission_error: {mesh: sun_planet, planet: 1, amplitude_m: 1.05e-3, force: printed, unit_force: true}}
    frequency_rad_s: {from: 1, to: 2000, points: 1000}
    speed_sweep_rpm: {from: 0, to: 2000, points: 81}
  - id: where-to-actuate
    expect:
      # Section 7.5.3's conclusion: the carrier is the better place for the actuators.
      recommended: carrier.x + carrier.y
    kind: actuator_comparison
    candidates:
      - [{body: sun, dir: x}, {body: sun, dir: y}]
      - [{body: carrier, dir: x}, {body: carrier, dir: y}]
    assign_poles: ["-7 ± 265i", "-15.661 ± 800i"]
    excitation: {transmission_error: {mesh: sun_planet, planet: 1, amplitude_m: 1.05e-3, force: printed, unit_force: true}}
    frequency_rad_s: {from: 1, to: 2000, points: 1000}
