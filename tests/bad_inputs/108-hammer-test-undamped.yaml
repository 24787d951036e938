title: a hammer test on an undamped system
system:
  mass: [[1.0]]
  stiffness: [[5.0e5]]
recordings:
  - id: h
    hammer_test:
      excitation: {dof: 1}
      responses: {acc: {dof: 1}}
      sample_rate_hz: 10000
      spacing_s: 1.0
analyses:
  - {id: psd, kind: spectra, recordings: [h], resolution_hz: 10}
