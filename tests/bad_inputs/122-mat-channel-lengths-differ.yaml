title: MAT-file channels of different lengths
recordings:
  - id: r
    file: data/signals.mat
    sample_rate_hz: 1000
    channels: {a: acc_x, b: short}
analyses:
  - {id: psd, kind: spectra, recordings: [r], resolution_hz: 10}
