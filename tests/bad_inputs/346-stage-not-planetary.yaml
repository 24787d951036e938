title: a stage that is not one of the train's
train:
  input: rotor
  output: generator
  stages:
    - id: ls
      fixed: ring
      planetary:
        planets: 3
        teeth: {sun: 21, planet: 27, ring: 75}
        module_mm: 2
        pressure_angle_deg: 20
        carrier: {mass: 5.43, inertia_r2: 6.29, bearing: {k: 1.0e8}}
        ring:    {mass: 2.35, inertia_r2: 3.00, bearing: {k: 1.0e8}, torsion: {k: 1.0e9}}
        sun:     {mass: 0.40, inertia_r2: 0.39, bearing: {k: 1.0e8}}
        planet:  {mass: 0.66, inertia_r2: 0.61, bearing: {k: 1.0e8}}
        mesh:    {sun_planet: {k: 5.0e8}, ring_planet: {k: 5.0e8}}
  inertias:
    - {id: rotor, inertia: 0.9}
    - {id: generator, inertia: 0.05}
  shafts:
    - {between: [rotor, ls.carrier], k: 2.0e5}
    - {between: [ls.sun, generator], k: 3.0e4}
analyses:
  - id: a
    kind: modal
    stage: hs
