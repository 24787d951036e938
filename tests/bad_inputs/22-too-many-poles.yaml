title: bad
system:
  mass:      [[1, 0], [0, 2]]
  stiffness: [[6, -4], [-4, 10]]
analyses:
  - id: pp
    kind: pole_placement
    actuators: [{dof: 1}]
    assign_poles: ["-1 ± 2i", "-2 ± 3i"]
