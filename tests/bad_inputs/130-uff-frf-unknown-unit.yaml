title: a UFF FRF in a unit gearlab does not convert
analyses:
  - id: fit
    kind: modal_parameters
    frf: {file: data/frf-furlong.uff}
    bands: {mode 1: [90, 112]}
