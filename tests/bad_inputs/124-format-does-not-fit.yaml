title: a CSV file read as a MAT-file
recordings:
  - id: r
    file: data/ok.csv
    format: mat
    time_column: t
    channels: {a: x}
analyses:
  - {id: psd, kind: spectra, recordings: [r], resolution_hz: 10}
