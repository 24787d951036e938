title: a MAC sensor mapped to a body the gear does not have
gear:
  planets: 3
  pressure_angle_deg: 20
  teeth: {sun: 30, planet: 21, ring: 72}
  module_mm: 2
  carrier: {mass: 5.43, inertia_r2: 6.29, bearing: {k: 1e8}}
  ring:    {mass: 2.35, inertia_r2: 3.00, bearing: {k: 1e8}, torsion: {k: 1e9}}
  sun:     {mass: 0.4, inertia_r2: 0.39, bearing: {k: 1e8}}
  planet:  {mass: 0.66, inertia_r2: 0.61, bearing: {k: 1e8}}
  mesh:    {sun_planet: {k: 5e8}, ring_planet: {k: 5e8}}
analyses:
  - id: s
    kind: mac
    sensors:
      - {body: sun, dir: x, channel: acc1}
      - {body: planet5, dir: radial, channel: acc2}
