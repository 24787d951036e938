title: bad
recordings:
  - id: r
    file: data/huge.wav
    channels: {a: 1}
analyses:
  - {id: psd, kind: spectra, recordings: [r], resolution_hz: 1}
