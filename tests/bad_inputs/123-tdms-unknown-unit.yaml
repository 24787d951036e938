title: a TDMS channel in a unit gearlab does not convert
recordings:
  - id: r
    file: data/signals.tdms
    channels: {a: other/acc_x}
analyses:
  - {id: psd, kind: spectra, recordings: [r], resolution_hz: 10}
