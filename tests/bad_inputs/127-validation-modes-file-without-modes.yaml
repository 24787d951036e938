title: measured modes from a file that holds none
gear:
  planets: 2
  pressure_angle_deg: 20
  carrier: {mass: 1.00, inertia_r2: 2.41, bearing: {k: 0.965e6}}
  # Ring torsional stiffness: printed 2.54e8 N·m/rad; it enters directly as 2.54e8 N/m in u
  # (dividing by the base radius squared misses Table 4-7 by up to 326 %).
  ring:    {mass: 4.30, inertia_r2: 6.22, bearing: {k: 1.64e7}, torsion: {k: 2.54e8}}
  sun:     {mass: 2.00, inertia_r2: 1.00, bearing: {k: 1.02e6}}
  # Planet mass: printed 0.43 kg; 0.432 kg reproduces Tables 4-7 and 7-1 to the printed digits
  # (0.43 is off by up to 0.33 %). I/r² 0.23 as in Table 4-6 (Table 4-5 prints 0.22).
  planet:  {mass: 0.432, inertia_r2: 0.23, bearing: {k: 3.82e4}}
  mesh:    {sun_planet: {k: 1.25e7}, ring_planet: {k: 1.25e7}}
analyses:
  - id: v
    kind: validation
    measured_modes: {file: data/frf-only.uff}
