# Mesh stiffness fitted to measured natural frequencies (thesis 4.5, eq. 4.19, figure 4-13, tables B1, B2).
title: Mesh stiffness from measured natural frequencies (section 4.5, tables B1 and B2)
description: >
  The sun–planet mesh stiffness is fitted with the ring removed (the thesis's test without the ring) to the
  four frequencies of table B1, both meshes tied. At 1×10⁷ N/m the ring-less model reproduces B1's
  predicted column (51.0, 92.0, 121.9, 1394 Hz), so model and pairing are right; but the continuous minimum
  of eq. 4.19 lies at 6.17×10⁶ N/m (only the mesh mode depends on the mesh stiffness): 1×10⁷ is what a
  decade grid returns. The ring–planet fit of table B2 (1.5×10⁷ N/m) cannot be reproduced: its predicted
  519 and 712 Hz modes do not exist in the printed model (see the model frequencies listed).
reproduces: Thesis section 4.5, figure 4-13, tables B1 and B2
gear:
  planet_angles_deg: [0, 180]
  pressure_angle_deg: 20
  # The Table 5-9 parameter set: Table 4-4 anisotropy on carrier, ring and sun; isotropic planet pins.
  carrier: {mass: 1.00, inertia_r2: 2.41, bearing: {kx: 0.50e6, ky: 1.43e6}}
  ring:    {mass: 4.30, inertia_r2: 6.22, bearing: {kx: 16.4e6, ky: 16.4e6}, torsion: {k: 2.54e8}}
  sun:     {mass: 2.00, inertia_r2: 1.00, bearing: {kx: 0.68e6, ky: 1.35e6}}
  planet:  {mass: 0.432, inertia_r2: 0.23, bearing: {k: 3.82e4}}
  mesh:    {sun_planet: {k: 1.25e7}, ring_planet: {k: 1.25e7}}
analyses:
  - id: sun-planet-fit
    expect:
      # Section 4.5: the continuous minimum of eq. 4.19 over table B1's modes is 6.17e6 N/m (±1 %); a decade
      # grid gives the thesis's 1e7, where the ring-less model gives B1's predicted column within 2 %.
      parameters[0].value: {value: 6.17e6, rel_tol: 0.01}
      decade_grid.value: {value: 1.0e7, rel_tol: 0}
      evaluated[0].predicted_hz: {value: [51.0, 92.0, 121.9, 1394], rel_tol: 0.02}
    kind: fit
    parameters:
      - {path: gear.mesh.sun_planet.k, tie: [gear.mesh.ring_planet.k], bounds: [1.0e6, 1.0e9], scale: log}
    measured_hz: [62.5, 85.7, 134, 1097]
    pairing: nearest
    model: {remove: [ring]}
    curves: [[1, 2, 3]]
    evaluate_at: [1.0e7]
  - id: ring-planet-fit
    kind: fit
    parameters:
      - {path: gear.mesh.ring_planet.k, bounds: [1.0e6, 1.0e9], scale: log}
    measured_hz: [47.5, 90.66, 515, 1117]
    pairing: nearest
    curves: [[1, 2, 3]]
    evaluate_at: [1.5e7]
  - id: mesh-sensitivity
    kind: sensitivity
    parameters: [gear.mesh.sun_planet.k, gear.mesh.ring_planet.k]
    range: {from: 1.0e6, to: 1.0e9, points: 61}
