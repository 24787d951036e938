# Modal identification of the test rig from synthetic FRFs (beyond the thesis, which fits one mode per band
# by the circle fit of chapter 5): the rig of Table 4-6 with a loss factor of 0.01 on every spring, so that
# every mode has η = 0.01 (ζ ≈ 0.005), and receptances with 1 % complex noise. The rig's translational
# pairs are close: 162.49 and 162.93 Hz, the carrier moving in y and in x, 0.44 Hz apart with half-power
# bandwidths of 1.6 Hz, which a one-mode circle fit merges into one. Three of the 14 elastic modes move one
# central member alone (the sun at 113.66 Hz, the carrier at 162.49/162.93 Hz, the ring at 310.82 Hz), so
# no single test of four FRFs sees every mode: three tests of four FRFs each (a planet hammer, the carrier
# in x and y, the sun and the ring) together identify all 14.
title: Test rig, modal identification (LSCF, stabilisation diagram, MAC) from synthetic FRFs
description: >
  Multi-mode identification by the least-squares complex-frequency method on the model's receptances with
  1 % noise: a single-reference test (a hammer on planet 1, four accelerometers) over 20 to 2000 Hz in two
  bands, a two-reference test on the carrier that separates the close 162.5/162.9 Hz pair, and a
  two-reference test on the sun and the ring for the modes that move them alone: all 14 elastic modes. The identified shapes are
  paired with the model's by MAC and compared with the predictions as in Table 5-9.
reproduces: Beyond the thesis (section 5.1 identifies one mode per band); Table 4-7's frequencies
gear:
  planets: 2
  pressure_angle_deg: 20
  # Table 4-6 (as test-rig.yaml) with a loss factor 0.01 on every bearing, the ring's torsion and both meshes.
  carrier: {mass: 1.00, inertia_r2: 2.41, bearing: {k: 0.965e6, loss_factor: 0.01}}
  ring:    {mass: 4.30, inertia_r2: 6.22, bearing: {k: 1.64e7, loss_factor: 0.01}, torsion: {k: 2.54e8, loss_factor: 0.01}}
  sun:     {mass: 2.00, inertia_r2: 1.00, bearing: {k: 1.02e6, loss_factor: 0.01}}
  planet:  {mass: 0.432, inertia_r2: 0.23, bearing: {k: 3.82e4, loss_factor: 0.01}}
  mesh:    {sun_planet: {k: 1.25e7, loss_factor: 0.01}, ring_planet: {k: 1.25e7, loss_factor: 0.01}}
analyses:
  - id: modes
    kind: modal
    frame: fixed
    shapes: []
  - id: planet-test
    # The "measurement": the hammer on planet 1 (tangential), accelerometers on the sun, the carrier,
    # planet 1 and the ring; 1 Hz lines, 1 % complex noise.
    kind: frf
    frame: fixed
    frequency_hz: {from: 20, to: 2000, points: 1981}
    transfers:
      - {response: {body: sun, dir: x}, excitation: {body: planet1, dir: tangential}}
      - {response: {body: carrier, dir: y}, excitation: {body: planet1, dir: tangential}}
      - {response: {body: planet1, dir: radial}, excitation: {body: planet1, dir: tangential}}
      - {response: {body: ring, dir: u}, excitation: {body: planet1, dir: tangential}}
    noise: {level: 0.01, seed: 7}
  - id: carrier-test
    # Two references on the carrier (x and y) and two responses: the 2 × 2 FRF matrix of the close pair.
    kind: frf
    frame: fixed
    frequency_hz: {from: 100, to: 250, points: 601}
    transfers:
      - {response: {body: carrier, dir: x}, excitation: {body: carrier, dir: x}}
      - {response: {body: carrier, dir: y}, excitation: {body: carrier, dir: x}}
      - {response: {body: carrier, dir: x}, excitation: {body: carrier, dir: y}}
      - {response: {body: carrier, dir: y}, excitation: {body: carrier, dir: y}}
    noise: {level: 0.01, seed: 8}
  - id: central-test
    # Two references on the sun and the ring (x) and two responses (y): the modes that move the sun alone
    # (113.66 Hz) and the ring alone (310.82 Hz), which no planet or carrier test excites.
    kind: frf
    frame: fixed
    frequency_hz: {from: 100, to: 400, points: 1201}
    transfers:
      - {response: {body: sun, dir: y}, excitation: {body: sun, dir: x}}
      - {response: {body: ring, dir: y}, excitation: {body: sun, dir: x}}
      - {response: {body: sun, dir: y}, excitation: {body: ring, dir: x}}
      - {response: {body: ring, dir: y}, excitation: {body: ring, dir: x}}
    noise: {level: 0.01, seed: 9}
  - id: identify-low
    # Two bands, as in practice: over 20 to 2000 Hz the low modes crowd near z = 1 of the z-domain basis.
    kind: modal_identification
    band_hz: [20, 130]
    max_order: 40
    frfs:
      - {channel: sun x, at: {body: sun, dir: x}, frf: {estimate: planet-test, response: sun.x / planet1.tangential}}
      - {channel: carrier y, at: {body: carrier, dir: y}, frf: {estimate: planet-test, response: carrier.y / planet1.tangential}}
      - {channel: planet radial, at: {body: planet1, dir: radial}, frf: {estimate: planet-test, response: planet1.radial / planet1.tangential}}
      - {channel: ring u, at: {body: ring, dir: u}, frf: {estimate: planet-test, response: ring.u / planet1.tangential}}
    expect:
      # The model's modes in the band that this hammer and these accelerometers see (113.66 Hz moves the
      # sun alone, which the planet hammer does not excite); loss factor 0.01, so ζ = 0.005.
      modes[*].frequency_hz: {value: [34.67, 44.05, 46.08, 105.74], abs_tol: 0.05}
      modes[*].damping_ratio: {value: [0.005, 0.005, 0.005, 0.005], rel_tol: 0.1}
  - id: identify-high
    kind: modal_identification
    band_hz: [130, 2000]
    max_order: 60
    frfs:
      - {channel: sun x, at: {body: sun, dir: x}, frf: {estimate: planet-test, response: sun.x / planet1.tangential}}
      - {channel: carrier y, at: {body: carrier, dir: y}, frf: {estimate: planet-test, response: carrier.y / planet1.tangential}}
      - {channel: planet radial, at: {body: planet1, dir: radial}, frf: {estimate: planet-test, response: planet1.radial / planet1.tangential}}
      - {channel: ring u, at: {body: ring, dir: u}, frf: {estimate: planet-test, response: ring.u / planet1.tangential}}
    expect:
      # 162.93 Hz (the carrier in x) and 310.82 Hz (the ring in x and y) are confined to bodies this test
      # does not excite; the two-reference carrier test below finds the first.
      modes[*].frequency_hz: {value: [162.49, 298.67, 959.70, 1237.15, 1311.08, 1778.77, 1830.47], abs_tol: 0.05}
      modes[*].damping_ratio: {value: [0.005, 0.005, 0.005, 0.005, 0.005, 0.005, 0.005], rel_tol: 0.1}
  - id: identify-carrier
    kind: modal_identification
    band_hz: [150, 175]
    max_order: 20
    frfs:
      - {channel: carrier x, reference: hammer x, at: {body: carrier, dir: x}, frf: {estimate: carrier-test, response: carrier.x / carrier.x}}
      - {channel: carrier y, reference: hammer x, at: {body: carrier, dir: y}, frf: {estimate: carrier-test, response: carrier.y / carrier.x}}
      - {channel: carrier x, reference: hammer y, at: {body: carrier, dir: x}, frf: {estimate: carrier-test, response: carrier.x / carrier.y}}
      - {channel: carrier y, reference: hammer y, at: {body: carrier, dir: y}, frf: {estimate: carrier-test, response: carrier.y / carrier.y}}
    expect:
      # Table 4-7's close pair, separated: each frequency within 0.05 Hz, each damping ratio within 10 %.
      modes[*].frequency_hz: {value: [162.49, 162.93], abs_tol: 0.05}
      modes[*].damping_ratio: {value: [0.005, 0.005], rel_tol: 0.1}
  - id: identify-central
    kind: modal_identification
    band_hz: [100, 400]
    # Up to order 24: from order 30 on a spurious pole, stable over 20 orders, settles 0.9 Hz below the
    # 298.7 Hz mode (the MAC leaves it unpaired).
    max_order: 24
    # The sun and ring see the 162.5/162.9 Hz pair as one pole that wanders 0.2 Hz from order to order:
    # clustered (the default) it would count as a mode, and so would a pole settling at 297.8 Hz; the runs
    # of poles stable in every criterion over 5 orders reject both (the carrier test separates the pair).
    selection: runs
    frfs:
      - {channel: sun y, reference: hammer sun, at: {body: sun, dir: y}, frf: {estimate: central-test, response: sun.y / sun.x}}
      - {channel: ring y, reference: hammer sun, at: {body: ring, dir: y}, frf: {estimate: central-test, response: ring.y / sun.x}}
      - {channel: sun y, reference: hammer ring, at: {body: sun, dir: y}, frf: {estimate: central-test, response: sun.y / ring.x}}
      - {channel: ring y, reference: hammer ring, at: {body: ring, dir: y}, frf: {estimate: central-test, response: ring.y / ring.x}}
    expect:
      modes[*].frequency_hz: {value: [105.74, 113.66, 298.67, 310.82], abs_tol: 0.05}
      modes[*].damping_ratio: {value: [0.005, 0.005, 0.005, 0.005], rel_tol: 0.1}
  - id: against-model
    # The identified modes of the four fits paired with the model's by shape (MAC at each fit's channels)
    # and compared as in Table 5-9.
    kind: validation
    measured_modes: {identification: [identify-low, identify-high, identify-carrier, identify-central], pairing: mac}
  - id: update
    # Model updating from the identified modes: the planet bearing stiffness fitted to the 14 identified
    # frequencies, each paired with its model mode by MAC at the starting parameters (eq. 4.19).
    kind: fit
    parameters:
      - {path: gear.planet.bearing.k, bounds: [1.0e4, 1.0e5]}
    measured_modes: {identification: [identify-low, identify-high, identify-carrier, identify-central], pairing: mac}
    expect:
      # The FRFs were computed with k = 3.82e4 N/m (Table 4-6); 1 % noise moves it by less than 1 %.
      parameters[0].value: {value: 3.82e4, rel_tol: 0.01}
