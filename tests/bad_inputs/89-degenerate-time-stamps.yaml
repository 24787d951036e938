title: 89-degenerate-time-stamps
recordings:
  - id: r
    file: data/tiny-span.csv
    time_column: t
    channels: {a: a}
analyses:
  - {id: psd, kind: spectra, recordings: [r], resolution_hz: 1}
