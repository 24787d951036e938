title: a UFF file of a PSD offered as an FRF (pyuff wrote it)
analyses:
  - id: fit
    kind: modal_parameters
    frf: {file: data/psd-only.uff}
    bands: {mode 1: [90, 112]}
