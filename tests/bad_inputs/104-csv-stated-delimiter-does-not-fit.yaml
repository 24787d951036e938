title: a semicolon file read with a stated comma separator
recordings:
  - id: r
    file: data/semicolon.csv
    time_column: t
    channels: {a: a}
    delimiter: ","
analyses:
  - {id: psd, kind: spectra, recordings: [r], resolution_hz: 100}
