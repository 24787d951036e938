title: a time column for an Axivity file
recordings:
  - id: r
    file: data/corrupt.cwa
    time_column: t
    channels: {a: x}
analyses:
  - {id: psd, kind: spectra, recordings: [r], resolution_hz: 10}
