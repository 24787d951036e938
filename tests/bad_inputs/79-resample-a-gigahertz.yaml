title: 79-resample-a-gigahertz
recordings:
  - id: r
    file: data/long.csv
    time_column: t
    channels: {a: a}
    resample_hz: 1.0e9
analyses:
  - {id: psd, kind: spectra, recordings: [r], resolution_hz: 1}
