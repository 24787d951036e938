title: write asked of a recording read from a file
recordings:
  - id: r
    file: data/ok.csv
    time_column: t
    channels: {a: x}
    write: true
analyses:
  - {id: psd, kind: spectra, recordings: [r], resolution_hz: 10}
