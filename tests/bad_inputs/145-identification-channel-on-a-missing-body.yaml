title: a channel mapped to a body the gear does not have
gear:
  planets: 2
  pressure_angle_deg: 20
  carrier: {mass: 1.00, inertia_r2: 2.41, bearing: {k: 0.965e6, loss_factor: 0.01}}
  ring:    {mass: 4.30, inertia_r2: 6.22, bearing: {k: 1.64e7, loss_factor: 0.01}, torsion: {k: 2.54e8, loss_factor: 0.01}}
  sun:     {mass: 2.00, inertia_r2: 1.00, bearing: {k: 1.02e6, loss_factor: 0.01}}
  planet:  {mass: 0.432, inertia_r2: 0.23, bearing: {k: 3.82e4, loss_factor: 0.01}}
  mesh:    {sun_planet: {k: 1.25e7, loss_factor: 0.01}, ring_planet: {k: 1.25e7, loss_factor: 0.01}}
analyses:
  - id: t
    kind: frf
    frame: fixed
    frequency_hz: {from: 100, to: 250, points: 601}
    transfers:
      - {response: {body: carrier, dir: x}, excitation: {body: carrier, dir: x}}
      - {response: {body: carrier, dir: y}, excitation: {body: carrier, dir: x}}
  - id: i
    kind: modal_identification
    band_hz: [150, 175]
    frfs:
      - {channel: a, at: {body: planet5, dir: x}, frf: {estimate: t, response: carrier.x / carrier.x}}
