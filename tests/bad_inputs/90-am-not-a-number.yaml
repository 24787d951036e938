title: 90-am-not-a-number
recordings:
  - id: r
    simulate:
      sample_rate_hz: 1600
      duration_s: 4
      sources:
        - {name: s, kind: sine, frequency_hz: 100, amplitude: 1, am: {frequency_hz: .nan, depth: .inf}}
      mixing: {a: [1]}
analyses:
  - {id: psd, kind: spectra, recordings: [r], resolution_hz: 1}
