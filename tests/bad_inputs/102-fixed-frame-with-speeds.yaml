title: fixed frame with speeds
gear:
  planets: 2
  pressure_angle_deg: 20
  carrier: {mass: 1.00, inertia_r2: 2.41, bearing: {k: 0.965e6, c: 19.65}}
  ring:    {mass: 4.30, inertia_r2: 6.22, bearing: {k: 1.64e7, c: 53.22}, torsion: {k: 2.54e8, c: 661}}
  sun:     {mass: 2.00, inertia_r2: 1.00, bearing: {k: 1.02e6, c: 28.57}}
  planet:  {mass: 0.432, inertia_r2: 0.23, bearing: {k: 3.82e4, c: 2.56}}
  mesh:    {sun_planet: {k: 1.25e7}, ring_planet: {k: 1.25e7}}
analyses:
  - id: control
    kind: pole_placement
    # The fixed frame has no speed terms: the speeds would be silently ignored.
    frame: fixed
    speeds_rpm: [100, 500]
    actuators: [{body: sun, dir: x}, {body: sun, dir: y}]
    assign_poles: ["-7 ± 265i", "-15.661 ± 800i"]
