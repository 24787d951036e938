title: no gear
analyses:
  - {id: modes, kind: modal}
