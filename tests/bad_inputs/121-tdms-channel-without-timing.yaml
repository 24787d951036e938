title: a TDMS channel without waveform timing
recordings:
  - id: r
    file: data/signals.tdms
    channels: {a: untimed}
analyses:
  - {id: psd, kind: spectra, recordings: [r], resolution_hz: 10}
