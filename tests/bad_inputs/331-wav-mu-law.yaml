title: a μ-law WAV file (scipy's test file), which is not PCM
recordings:
  - {id: r, file: data/ulaw.wav, channels: {a: 1}}
analyses:
  - {id: p, kind: spectra, recordings: [r], resolution_hz: 10}
