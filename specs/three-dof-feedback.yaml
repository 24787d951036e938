# The constrained three-degree-of-freedom system of thesis sections 7.1.1 and 7.2.1: displacement and
# velocity feedback on masses 1 and 3, and the receptance method recovering those gains from two of the
# closed-loop pole pairs.
title: Three-DOF system, feedback and pole placement (sections 7.1.1, 7.2.1)
description: >
  m = (1, 2, 4) kg, c = (0.4, 0.6, 0.8) N·s/m, k = (2, 4, 6) N/m. With G_d = diag(0.5, 0.7) and
  G_v = diag(0.7, 0.4) on masses 1 and 3 the poles move from −0.0171 ± 0.4350i, −0.2750 ± 1.8949i,
  −0.6579 ± 2.8643i to −0.0707 ± 0.5777i, −0.4248 ± 1.9600i, −0.8545 ± 2.8143i; assigning two of those
  pairs recovers the gains.
reproduces: Thesis sections 7.1.1 and 7.2.1
system:
  mass:      [[1, 0, 0], [0, 2, 0], [0, 0, 4]]
  damping:   [[1.0, -0.6, 0], [-0.6, 1.4, -0.8], [0, -0.8, 0.8]]
  stiffness: [[6, -4, 0], [-4, 10, -6], [0, -6, 6]]
analyses:
  - id: feedback
    kind: pole_placement
    actuators: [{dof: 1}, {dof: 3}]
    gains: {stiffness: [0.5, 0.7], damping: [0.7, 0.4]}
    excitation: {force: {at: {dof: 1}, amplitude_n: 1}}
    frequency_rad_s: {from: 0.05, to: 4, points: 400}
  - id: receptance-method
    expect:
      # Section 7.2.1: the receptance method's gains for the 3-DOF example (printed to 4 figures).
      cases[0].gains.stiffness: [0.5, 0.6997]
      cases[0].gains.damping: [0.6999, 0.4000]
      rel_tol: 0.0005
    kind: pole_placement
    actuators: [{dof: 1}, {dof: 3}]
    assign_poles: ["-0.0707 ± 0.5777i", "-0.8545 ± 2.8143i"]
