title: a UFF recording that cannot be read
recordings:
  - id: r
    file: data/truncated.uff
    channels: {a: carrier_radial}
analyses:
  - {id: psd, kind: spectra, recordings: [r], resolution_hz: 10}
