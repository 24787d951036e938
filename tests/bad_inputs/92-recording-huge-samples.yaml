title: 92-recording-huge-samples
recordings:
  - id: r
    file: data/huge-values.csv
    time_column: t
    channels: {a: a}
analyses:
  - {id: psd, kind: spectra, recordings: [r], resolution_hz: 1}
