title: a stage picked from a spec without a train
gear:
  planets: 3
  pressure_angle_deg: 24.6
  carrier: {mass: 5.43, inertia_r2: 6.29, bearing: {k: 1.0e8}}
  ring:    {mass: 2.35, inertia_r2: 3.00, bearing: {k: 1.0e8}, torsion: {k: 1.0e9}}
  sun:     {mass: 0.40, inertia_r2: 0.39, bearing: {k: 1.0e8}}
  planet:  {mass: 0.66, inertia_r2: 0.61, bearing: {k: 1.0e8}}
  mesh:    {sun_planet: {k: 5.0e8}, ring_planet: {k: 5.0e8}}
analyses:
  - id: modes
    kind: modal
    stage: low_speed
