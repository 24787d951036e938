title: 81-spectra-mesh-harmonics
recordings:
  - id: r
    file: data/long.csv
    time_column: t
    channels: {a: a}
analyses:
  - {id: psd, kind: spectra, recordings: [r], resolution_hz: 1, mesh_harmonics: 4294967295}
