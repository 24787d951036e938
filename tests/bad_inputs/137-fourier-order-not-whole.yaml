title: a Fourier stiffness harmonic that is not a whole multiple of the mesh frequency (not periodic over the mesh cycle)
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
  - id: m
    kind: mesh_forces
    carrier_rpm: [100]
    torque_nm: [10]
    waveform: fourier
    fourier:
      - {order: 1, amplitude: 1}
      - {order: 1.5, amplitude: 0.3}
