title: bad recording
recordings:
  - id: r
    file: data/binary.csv
    time_column: t
    channels: {a: a}
analyses:
  - {id: psd, kind: spectra, recordings: [r], resolution_hz: 100}
