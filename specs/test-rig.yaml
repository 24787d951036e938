# The thesis's two-planet test rig with the isotropic (averaged) bearing stiffnesses of Table 4-6.
# Reproduces thesis Table 4-7.
title: Test rig, isotropic bearings (Table 4-6)
description: >
  Natural frequencies and mode types of the two-planet test rig with the averaged, isotropic bearing
  stiffnesses of thesis Table 4-6, undamped, in the rotating frame at zero speed (eq. 3.56).
reproduces: Thesis Table 4-7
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
  - id: modes
    expect:
      # Thesis Table 4-7, printed to 0.1 Hz ("44" printed to whole hertz, mode 12 is 1237.146 Hz with the
      # readings that reproduce every other digit: 0.05 Hz covers the rounding, 0.06 Hz that one value).
      modes[*].frequency_hz: [0, 34.7, 44.0, 46.1, 105.7, 113.7, 162.5, 162.9, 298.7, 310.8, 959.7, 1237.2, 1311.1, 1778.8, 1830.5]
      modes[*].type: [rotational, rotational, translational, rotational, translational, translational, translational, translational, translational, translational, rotational, translational, rotational, translational, rotational]
      abs_tol: 0.06
      rel_tol: 0
    kind: modal
    frame: rotating
    speed_rpm: 0
    shapes: [2, 3, 5, 7]
  - id: modes-fixed
    expect:
      # Thesis Table 4-7, printed to 0.1 Hz ("44" printed to whole hertz, mode 12 is 1237.146 Hz with the
      # readings that reproduce every other digit: 0.05 Hz covers the rounding, 0.06 Hz that one value).
      modes[*].frequency_hz: [0, 34.7, 44.0, 46.1, 105.7, 113.7, 162.5, 162.9, 298.7, 310.8, 959.7, 1237.2, 1311.1, 1778.8, 1830.5]
      modes[*].type: [rotational, rotational, translational, rotational, translational, translational, translational, translational, translational, translational, rotational, translational, rotational, translational, rotational]
      abs_tol: 0.06
      rel_tol: 0
    kind: modal
    frame: fixed
    shapes: []
  - id: sensors
    kind: mac
    # Beyond the thesis: which modes chapter 6's rotating two-axis accelerometers (on the carrier, the sun
    # and planet 1) can tell apart by shape, and which they cannot see.
    sensors:
      - {body: carrier, dir: x, channel: carrier x}
      - {body: carrier, dir: y, channel: carrier y}
      - {body: sun, dir: x, channel: sun x}
      - {body: sun, dir: y, channel: sun y}
      - {body: planet1, dir: radial, channel: planet radial}
      - {body: planet1, dir: tangential, channel: planet tangential}
