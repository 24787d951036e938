title: a MAT-file v7.3 variable that holds text, not numbers
recordings:
  - id: r
    file: data/signals-v73.mat
    time_column: t
    channels: {a: units}
analyses:
  - {id: psd, kind: spectra, recordings: [r], resolution_hz: 10}
