title: bad recording id
recordings:
  - id: r
    file: data/ok.csv
    time_column: t
    channels: {a: a}
analyses:
  - {id: psd, kind: spectra, recordings: [q], resolution_hz: 500}
