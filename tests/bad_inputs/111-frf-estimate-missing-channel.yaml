title: an FRF estimate of a channel the recording lacks
system:
  mass: [[1.0]]
  stiffness: [[5.0e5]]
  damping: [[14.1]]
recordings:
  - id: h
    hammer_test:
      excitation: {dof: 1}
      responses: {acc: {dof: 1}}
      sample_rate_hz: 10000
      spacing_s: 1.0
analyses:
  - {id: frf, kind: frf_estimate, recordings: [h], references: [hammer], responses: [acc], trigger: {level: 0.05}, record_s: 0.5}
