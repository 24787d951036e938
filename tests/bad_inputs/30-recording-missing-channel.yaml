title: bad recording
recordings:
  - id: r
    file: data/ok.csv
    time_column: t
    channels: {a: b}
analyses:
  - {id: psd, kind: spectra, recordings: [r], resolution_hz: 100}
