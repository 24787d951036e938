title: a UFF units dataset (164) with a zero length factor
analyses:
  - id: fit
    kind: modal_parameters
    frf: {file: data/frf-bad-164.uff}
    bands: {mode 1: [90, 112]}
