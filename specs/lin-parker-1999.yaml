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
    expect:
      # Thesis Table 3-2, printed to whole hertz: each value must round to the printed one.
      cases[0].modes[type=rotational].frequency_hz: [0, 1476, 1930, 2658, 7463, 11775]
      cases[0].modes[type=translational].frequency_hz: [743, 743, 1102, 1102, 1896, 1896, 2276, 2276, 6986, 6986, 9648, 9648]
      cases[1].modes[type=rotational].frequency_hz: [0, 1537, 1971, 2626, 7774, 13071]
      cases[1].modes[type=translational].frequency_hz: [727, 727, 1091, 1091, 1893, 1893, 2343, 2343, 7190, 7190, 10438, 10438]
      cases[2].modes[type=rotational].frequency_hz: [0, 1567, 2006, 2615, 8065, 14253]
      cases[2].modes[type=translational].frequency_hz: [710, 710, 1072, 1072, 1888, 1888, 2425, 2425, 7382, 7382, 11172, 11172]
      cases[3].modes[type=rotational].frequency_hz: [0, 1581, 2033, 2624, 8343, 15346]
      cases[3].modes[type=translational].frequency_hz: [693, 693, 1049, 1049, 1885, 1885, 2514, 2514, 7567, 7567, 11862, 11862]
      cases[3].modes[type=planet].frequency_hz: [1808, 1808, 1808, 5964, 5964, 5964, 6982, 6982, 6982]
      abs_tol: 0.5
      rel_tol: 0
    kind: modal
    frame: rotating
    speed_rpm: 0
    over: {path: gear.planets, values: [3, 4, 5, 6]}
    shapes_case: 4
    shapes: [1, 2, 6, 7, 8, 10]
  - id: modes-fixed
    expect:
      # Thesis Table 3-2, printed to whole hertz: each value must round to the printed one.
      cases[0].modes[type=rotational].frequency_hz: [0, 1476, 1930, 2658, 7463, 11775]
      cases[0].modes[type=translational].frequency_hz: [743, 743, 1102, 1102, 1896, 1896, 2276, 2276, 6986, 6986, 9648, 9648]
      cases[1].modes[type=rotational].frequency_hz: [0, 1537, 1971, 2626, 7774, 13071]
      cases[1].modes[type=translational].frequency_hz: [727, 727, 1091, 1091, 1893, 1893, 2343, 2343, 7190, 7190, 10438, 10438]
      cases[2].modes[type=rotational].frequency_hz: [0, 1567, 2006, 2615, 8065, 14253]
      cases[2].modes[type=translational].frequency_hz: [710, 710, 1072, 1072, 1888, 1888, 2425, 2425, 7382, 7382, 11172, 11172]
      cases[3].modes[type=rotational].frequency_hz: [0, 1581, 2033, 2624, 8343, 15346]
      cases[3].modes[type=translational].frequency_hz: [693, 693, 1049, 1049, 1885, 1885, 2514, 2514, 7567, 7567, 11862, 11862]
      cases[3].modes[type=planet].frequency_hz: [1808, 1808, 1808, 5964, 5964, 5964, 6982, 6982, 6982]
      abs_tol: 0.5
      rel_tol: 0
    kind: modal
    frame: fixed
    over: {path: gear.planets, values: [3, 4, 5, 6]}
    shapes: []
