title: a MAT-file v7.3 (HDF5) cut short
recordings:
  - id: r
    file: data/truncated-v73.mat
    time_column: t
    channels: {a: acc_x}
analyses:
  - {id: psd, kind: spectra, recordings: [r], resolution_hz: 10}
