title: a MAT-file cut short
recordings:
  - id: r
    file: data/truncated.mat
    time_column: t
    channels: {a: acc_x}
analyses:
  - {id: psd, kind: spectra, recordings: [r], resolution_hz: 10}
