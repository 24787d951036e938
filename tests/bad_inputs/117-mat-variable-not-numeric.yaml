title: a MAT-file variable that is a struct
recordings:
  - id: r
    file: data/signals.mat
    time_column: t
    channels: {a: info}
analyses:
  - {id: psd, kind: spectra, recordings: [r], resolution_hz: 10}
