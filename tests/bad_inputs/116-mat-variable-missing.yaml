title: a MAT-file variable that is not there
recordings:
  - id: r
    file: data/signals.mat
    time_column: t
    channels: {a: acc_z}
analyses:
  - {id: psd, kind: spectra, recordings: [r], resolution_hz: 10}
