title: a decimal comma cannot be read from comma-separated fields
recordings:
  - id: r
    file: data/ok.csv
    time_column: t
    channels: {a: a}
    delimiter: ","
    decimal: comma
analyses:
  - {id: psd, kind: spectra, recordings: [r], resolution_hz: 100}
