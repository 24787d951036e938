title: a fit given measured frequencies and identified modes
gear:
  planets: 2
  pressure_angle_deg: 20
  carrier: {mass: 1.00, inertia_r2: 2.41, bearing: {k: 0.965e6, loss_factor: 0.01}}
  ring:    {mass: 4.30, inertia_r2: 6.22, bearing: {k: 1.64e7, loss_factor: 0.01}, torsion: {k: 2.54e8, loss_factor: 0.01}}
  sun:     {mass: 2.00, inertia_r2: 1.00, bearing: {k: 1.02e6, loss_factor: 0.01}}
  planet:  {mass: 0.432, inertia_r2: 0.23, bearing: {k: 3.82e4, loss_factor: 0.01}}
  mesh:    {sun_planet: {k: 1.25e7, loss_factor: 0.01}, ring_planet: {k: 1.25e7, loss_factor: 0.01}}
analyses:
  - id: f
    kind: fit
    parameters:
      - {path: gear.planet.bearing.k, bounds: [1.0e4, 1.0e5]}
    measured_hz: [34.7, 44.0]
    measured_modes: {identification: i}
