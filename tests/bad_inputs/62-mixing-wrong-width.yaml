title: bad
recordings:
  - id: r
    simulate: {sample_rate_hz: 100, duration_s: 1, sources: [{name: s, kind: noise, amplitude: 1}], mixing: {a: [1, 2]}}
analyses:
  - {id: psd, kind: spectra, recordings: [r], resolution_hz: 10}
