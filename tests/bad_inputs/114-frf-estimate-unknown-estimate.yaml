title: a bearing stiffness from an estimate the spec does not make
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
  - {id: frf, kind: frf_estimate, recordings: [h], references: [force], responses: [acc], trigger: {level: 0.05}, record_s: 0.5}
  - {id: k, kind: bearing_stiffness, frf: {estimate: frf-x}, stiffness_band_hz: [20, 50]}
