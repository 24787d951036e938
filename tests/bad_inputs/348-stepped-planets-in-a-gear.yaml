title: stepped planets written in a plain gear
gear:
  planets: 4
  pressure_angle_deg: 20
  teeth: {sun: 24, planet: 40, planet_ring_side: 20, ring: 84}
  module_mm: 2
  carrier: {mass: 5.43, inertia_r2: 6.29, bearing: {k: 1.0e8}}
  ring:    {mass: 2.35, inertia_r2: 3.00, bearing: {k: 1.0e8}, torsion: {k: 1.0e9}}
  sun:     {mass: 0.40, inertia_r2: 0.39, bearing: {k: 1.0e8}}
  planet:  {mass: 0.95, inertia_r2: 0.82, bearing: {k: 1.0e8}}
  mesh:    {sun_planet: {k: 5.0e8}, ring_planet: {k: 4.0e8}}
analyses:
  - {id: modes, kind: modal}
