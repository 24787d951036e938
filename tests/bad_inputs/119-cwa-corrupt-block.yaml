title: an Axivity file with a corrupt block
recordings:
  - id: r
    file: data/corrupt.cwa
    channels: {a: x}
analyses:
  - {id: psd, kind: spectra, recordings: [r], resolution_hz: 10}
