# Principal component analysis of four channels at 103 rpm (thesis section 6.5, figures 6-18 to 6-22), on
# simulated recordings with the structure the thesis found.
title: PCA of carrier and planet accelerations at 103 rpm (simulated, section 6.5)
description: >
  Four synchronised channels — carrier radial and tangential, planet x and y — at 103 rpm carrier speed
  (1.717 Hz; planet 5.6 Hz; mesh 317.65 Hz from eq. 6.1), simulated with the structure section 6.5
  reports: one source dominant at the rotation frequencies, felt mostly on the carrier; a separate mesh
  source felt mostly on the planet; a resonance near 85 Hz; independent sensor noise on every channel.
  The PCA separates them: the band table names the dominant component and the channel it relates to.
reproduces: Thesis section 6.5 (figures 6-18 to 6-22), with synthetic data
gear:
  planets: 2
  pressure_angle_deg: 20
  teeth: {sun: 95, planet: 45, ring: 185}
  carrier: {mass: 1.00, inertia_r2: 2.41, bearing: {k: 0.965e6}}
  ring:    {mass: 4.30, inertia_r2: 6.22, bearing: {k: 1.64e7}, torsion: {k: 2.54e8}}
  sun:     {mass: 2.00, inertia_r2: 1.00, bearing: {k: 1.02e6}}
  planet:  {mass: 0.432, inertia_r2: 0.23, bearing: {k: 3.82e4}}
  mesh:    {sun_planet: {k: 1.25e7}, ring_planet: {k: 1.25e7}}
recordings:
  - id: carrier-planet-103rpm
    condition: {carrier_rpm: 103, load_ohm: 100}
    simulate:
      sample_rate_hz: 1600
      duration_s: 60
      seed: 3
      sources:
        - {name: carrier rotation, kind: sine, frequency_hz: 1.716667, amplitude: 0.2}
        - {name: planet rotation, kind: sine, frequency_hz: 5.633, amplitude: 0.1}
        - {name: mesh, kind: sine, frequency_hz: 317.583333, amplitude: 0.3, am: {frequency_hz: 1.716667, depth: 0.2}}
        - {name: resonance, kind: narrowband, centre_hz: 85, bandwidth_hz: 3, amplitude: 0.05}
        - {name: noise 1, kind: noise, amplitude: 0.01}
        - {name: noise 2, kind: noise, amplitude: 0.01}
        - {name: noise 3, kind: noise, amplitude: 0.01}
        - {name: noise 4, kind: noise, amplitude: 0.01}
      mixing:
        carrier_radial:     [1.0, 0.6, 0.15, 0.5, 1, 0, 0, 0]
        carrier_tangential: [0.7, 0.4, 0.10, 0.8, 0, 1, 0, 0]
        planet_x:           [0.1, 0.2, 1.00, 0.3, 0, 0, 1, 0]
        planet_y:           [0.1, 0.2, 0.80, 0.2, 0, 0, 0, 1]
analyses:
  - id: psd
    kind: spectra
    recordings: [carrier-planet-103rpm]
    resolution_hz: 1
    max_frequency_hz: 400
  - id: sources
    expect:
      # Section 6.5: one principal component dominates each band of the simulated recording; its peaks sit at
      # the simulated sources (carrier rotation 1.72 Hz, resonance 85 Hz, mesh 317.6 Hz = 185 × 103/60) within
      # the 1 Hz resolution.
      bands[*].dominant_component: [1, 1, 1]
      bands[*].peak_hz: {value: [1.72, 85, 317.58], abs_tol: 1.0, rel_tol: 0}
    kind: pca
    recording: carrier-planet-103rpm
    channels: [carrier_radial, carrier_tangential, planet_x, planet_y]
    resolution_hz: 1
    bands: {rotation: [1, 10], natural: [80, 90], mesh: [300, 340]}
    max_frequency_hz: 400
