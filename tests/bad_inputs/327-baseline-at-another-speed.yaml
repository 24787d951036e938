title: bad
gear:
  planets: 2
  pressure_angle_deg: 20
  teeth: {sun: 95, planet: 45, ring: 185}
  module_mm: 1
  carrier: {mass: 1.00, inertia_r2: 2.41, bearing: {k: 0.965e6, damping_ratio: 0.02}, torsion: {k: 1e6, damping_ratio: 0.02}}
  ring:    {mass: 4.30, inertia_r2: 6.22, bearing: {k: 1.64e7, damping_ratio: 0.02}, torsion: {k: 2.54e8, damping_ratio: 0.02}}
  sun:     {mass: 2.00, inertia_r2: 1.00, bearing: {k: 1.02e6, damping_ratio: 0.02}, torsion: {k: 1e6, damping_ratio: 0.02}}
  planet:  {mass: 0.432, inertia_r2: 0.23, bearing: {k: 3.82e4, damping_ratio: 0.02}}
  mesh:    {sun_planet: {k: 1.25e7, c: 80}, ring_planet: {k: 1.25e7, c: 80}}
recordings:
  - id: base
    gear_test: {carrier_rpm: 100, torque_nm: 20, duration_s: 24, sample_rate_hz: 4096, sensors: {ring: {ring_angle_deg: 90}}}
  - id: fast
    gear_test: {carrier_rpm: 150, torque_nm: 20, duration_s: 16, sample_rate_hz: 4096, sensors: {ring: {ring_angle_deg: 90}}}
analyses:
  - id: m
    kind: condition_monitoring
    recordings: [fast]
    baseline: [base]
    channel: ring
    tacho: {channel: tacho}
