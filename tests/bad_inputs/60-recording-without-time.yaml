title: bad
recordings:
  - id: r
    file: data/ok.csv
    channels: {a: a}
analyses:
  - {id: psd, kind: spectra, recordings: [r], resolution_hz: 500}
