title: bad
system:
  mass:      [[1, 0], [0, 2]]
  stiffness: [[6, -4], [-4, 10]]
analyses:
  - id: modes
    kind: modal
