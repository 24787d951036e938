title: bad
recordings:
  - id: r
    simulate: {sample_rate_hz: 200, duration_s: 2, seed: 1, sources: [{name: s, kind: sine, frequency_hz: 20, amplitude: 1}], mixing: {a: [1]}}
analyses:
  - id: p
    kind: spectra
    recordings: [r]
    resolution_hz: 1
    units: {acceleration: g, velocity: mm/s}
