title: bad recording
recordings:
  - id: r
    file: ../fixtures/welch.json
    time_column: t
    channels: {a: a}
analyses:
  - {id: psd, kind: spectra, recordings: [r], resolution_hz: 100}
