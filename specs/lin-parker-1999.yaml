# Lin & Parker's benchmark planetary gear (thesis Table 3-1), natural frequencies for 3 to 6 planets.
# Reproduces thesis Table 3-2 (and Lin & Parker 1999) to the printed digits.
title: Lin & Parker benchmark gear, 3 to 6 planets
description: >
  Natural frequencies, mode types and multiplicities of the Lin & Parker benchmark planetary gear
  with three, four, five and six equally spaced planets, in the rotating frame at zero carrier speed
  (thesis eq. 3.72), which equals the fixed frame.
reproduces: Thesis Table 3-2
gear:
  planets: 4
  pressure_angle_deg: 24.6
  # Thesis Table 3-1 prints the carrier mass as 3.43 kg, a typo: 5.43 kg (Lin & Parker) reproduces Table 3-2;
  # 3.43 kg is off by up to 12.6 % on the translational modes.
  carrier: {mass: 5.43, inertia_r2: 6.29, bearing: {k: 1.0e8}}
  # k_ru = 1000 MN·m/rad printed; it enters directly as 1e9 N/m in the u coordinate.
  ring:    {mass: 2.35, inertia_r2: 3.00, bearing: {k: 1.0e8}, torsion: {k: 1.0e9}}
  sun:     {mass: 0.40, inertia_r2: 0.39, bearing: {k: 1.0e8}}
  # Planet pins: 1e8 N/m radially and tangentially.
  planet:  {mass: 0.66, inertia_r2: 0.61, bearing: {k: 1.0e8}}
  mesh:    {sun_planet: {k: 5.0e8}, ring_planet: {k: 5.0e8}}
analyses:
  - id: modes
    kind: modal
    frame: rotating
    speed_rpm: 0
    over: {path: gear.planets, values: [3, 4, 5, 6]}
    shapes_case: 4
    shapes: [1, 2, 6, 7, 8, 10]
  - id: modes-fixed
    kind: modal
    frame: fixed
    over: {path: gear.planets, values: [3, 4, 5, 6]}
    shapes: []
