title: bad
analyses:
  - {id: c, kind: campbell, speed_rpm: {from: 0, to: 1000, points: 10}}
