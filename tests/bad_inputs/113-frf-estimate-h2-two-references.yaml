title: H2 with two force channels
system:
  mass: [[1.0]]
  stiffness: [[5.0e5]]
  damping: [[14.1]]
recordings:
  - id: h
    hammer_test:
      excitation: {dof: 1}
      responses: {acc: {dof: 1}, acc2: {dof: 1}}
      sample_rate_hz: 10000
      spacing_s: 1.0
analyses:
  - {id: frf, kind: frf_estimate, recordings: [h], references: [force, acc2], responses: [acc], estimator: h2}
