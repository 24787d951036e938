# Campbell diagram of the Lin & Parker gear with four planets (thesis figures 3-20 and 3-21).
title: Campbell diagram, Lin & Parker gear with four planets
description: >
  Undamped natural frequencies against carrier speed in the rotating frame with Coriolis and centripetal
  terms. Every translational pair splits (727.3 Hz becomes 711.9 and 742.6 Hz at 1,000 rpm); rotational and
  planet modes do not split and only soften by the centripetal term: about 0.02 % at 2,000 rpm, 0.13 % at
  5,000 rpm and 2 % at 20,000 rpm.
reproduces: Thesis figures 3-20 and 3-21 (section 3.4.3)
gear:
  planets: 4
  pressure_angle_deg: 24.6
  # Table 3-1 prints 3.43 kg; 5.43 kg reproduces Table 3-2.
  carrier: {mass: 5.43, inertia_r2: 6.29, bearing: {k: 1.0e8}}
  ring:    {mass: 2.35, inertia_r2: 3.00, bearing: {k: 1.0e8}, torsion: {k: 1.0e9}}
  sun:     {mass: 0.40, inertia_r2: 0.39, bearing: {k: 1.0e8}}
  planet:  {mass: 0.66, inertia_r2: 0.61, bearing: {k: 1.0e8}}
  mesh:    {sun_planet: {k: 5.0e8}, ring_planet: {k: 5.0e8}}
  # The thesis's model, which its printed values come from: no geometric stiffness of the pins'
  # centrifugal preload (gearlab's default adds it; its rigid-body mode then no longer diverges).
  centrifugal_preload: false
analyses:
  - id: campbell
    expect:
      # Figures 3-20/3-21: all six translational pairs split with speed.
      splits[*].type: [translational, translational, translational, translational, translational, translational]
    kind: campbell
    speeds_rpm: {from: 0, to: 20000, points: 201}
    table_speeds_rpm: [1000, 2000, 5000, 20000]
    max_step_rpm: 50
    zoom: {speed_rpm: [0, 5000], frequency_hz: [600, 1200]}
