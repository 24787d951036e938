title: an overload on a channel the test does not have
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
      overload: {hit: 2, channel: acc_y, level: 0.5}
analyses:
  - {id: psd, kind: spectra, recordings: [h], resolution_hz: 10}
