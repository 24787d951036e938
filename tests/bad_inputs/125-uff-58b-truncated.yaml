title: a binary UFF file cut inside its values
recordings:
  - id: r
    file: data/truncated-58b.uff
    channels: {a: 1}
analyses:
  - {id: psd, kind: spectra, recordings: [r], resolution_hz: 10}
