title: an frf of a train in one fixed frame
train:
  input: motor
  output: load
  stages:
    - id: reducer
      fixed: ring
      planetary:
        planets: 4
        teeth: {sun: 24, planet: 40, planet_ring_side: 20, ring: 84}
        module_mm: 2
        pressure_angle_deg: 20
        carrier: {mass: 5.43, inertia_r2: 6.29, bearing: {k: 1.0e8}}
        ring:    {mass: 2.35, inertia_r2: 3.00, bearing: {k: 1.0e8}, torsion: {k: 1.0e9}}
        sun:     {mass: 0.40, inertia_r2: 0.39, bearing: {k: 1.0e8}}
        planet:  {mass: 0.95, inertia_r2: 0.82, bearing: {k: 1.0e8}}
        mesh:    {sun_planet: {k: 5.0e8}, ring_planet: {k: 4.0e8}}
  inertias:
    - {id: motor, inertia: 0.012}
    - {id: load, inertia: 0.9}
  shafts:
    - {between: [motor, reducer.sun], k: 2.0e4}
    - {between: [reducer.carrier, load], k: 1.5e5}
analyses:
  - id: h
    kind: frf
    frame: fixed
    speeds_rpm: [0, 1000]
    frequency_hz: {from: 10, to: 2000, points: 100}
    points: [{body: reducer.sun, dir: x}]
