# The spinning test of thesis chapter 6 (Tables 6-1 to 6-3): six loads with the measured carrier speeds,
# as simulated recordings (the thesis does not publish its data): carrier rotation, mesh frequency
# Z_ring·f_c with carrier-rate sidebands whose level grows with load, narrow-band response near the
# measured natural frequencies around 85 Hz, and noise; spectra compared across loads.
title: Spinning test, six loads (simulated recordings, Tables 6-1 to 6-3)
description: >
  Simulated carrier, sun and planet accelerations at the six load resistances of Table 6-1 (0 to 100 Ω)
  and the carrier speeds measured there. The signals are synthetic stand-ins for the thesis's
  measurements, built so that the spectra show what chapter 6 discusses: the mesh frequency from eq. 6.1
  with Z_ring = 185 (the thesis's printed mesh frequencies differ from eq. 6.1 by up to 2.6 %), carrier-rate
  sidebands, rotation lines, and a resonance near 85 Hz.
reproduces: Thesis Tables 6-1 to 6-3, figures 6-5 to 6-15 (with synthetic data)
gear:
  planets: 2
  pressure_angle_deg: 20
  teeth: {sun: 95, planet: 45, ring: 185}
  module_mm: 1.5
  carrier: {mass: 1.00, inertia_r2: 2.41, bearing: {k: 0.965e6}}
  ring:    {mass: 4.30, inertia_r2: 6.22, bearing: {k: 1.64e7}, torsion: {k: 2.54e8}}
  sun:     {mass: 2.00, inertia_r2: 1.00, bearing: {k: 1.02e6}}
  planet:  {mass: 0.432, inertia_r2: 0.23, bearing: {k: 3.82e4}}
  mesh:    {sun_planet: {k: 1.25e7}, ring_planet: {k: 1.25e7}}
recordings:
  - id: load-0-ohm
    condition: {carrier_rpm: 117, load_ohm: 0, sun_rpm: 332, planet_rpm: 352}
    simulate:
      sample_rate_hz: 1600
      duration_s: 20
      seed: 11
      sources:
        - {name: carrier rotation, kind: sine, frequency_hz: 1.950000, amplitude: 0.05}
        - {name: sun rotation, kind: sine, frequency_hz: 5.533333, amplitude: 0.03}
        - {name: planet rotation, kind: sine, frequency_hz: 5.866667, amplitude: 0.03}
        - {name: mesh, kind: sine, frequency_hz: 360.750000, amplitude: 0.2, am: {frequency_hz: 1.950000, depth: 0.3}}
        - {name: resonance, kind: narrowband, centre_hz: 85, bandwidth_hz: 3, amplitude: 0.02}
        - {name: noise, kind: noise, amplitude: 0.01}
      mixing:
        carrier_radial:     [1.0, 0.1, 0.1, 0.6, 0.8, 1.0]
        carrier_tangential: [0.8, 0.1, 0.1, 0.9, 0.5, 1.0]
        sun_radial:         [0.1, 1.0, 0.1, 0.7, 0.6, 1.0]
        sun_tangential:     [0.1, 0.8, 0.1, 1.0, 0.4, 1.0]
        planet_x:           [0.1, 0.1, 1.0, 0.8, 0.3, 1.0]
        planet_y:           [0.1, 0.1, 0.9, 0.9, 0.3, 1.0]
  - id: load-10-ohm
    condition: {carrier_rpm: 89, load_ohm: 10, sun_rpm: 261, planet_rpm: 267}
    simulate:
      sample_rate_hz: 1600
      duration_s: 20
      seed: 12
      sources:
        - {name: carrier rotation, kind: sine, frequency_hz: 1.483333, amplitude: 0.05}
        - {name: sun rotation, kind: sine, frequency_hz: 4.350000, amplitude: 0.03}
        - {name: planet rotation, kind: sine, frequency_hz: 4.450000, amplitude: 0.03}
        - {name: mesh, kind: sine, frequency_hz: 274.416667, amplitude: 0.28, am: {frequency_hz: 1.483333, depth: 0.3}}
        - {name: resonance, kind: narrowband, centre_hz: 85, bandwidth_hz: 3, amplitude: 0.02}
        - {name: noise, kind: noise, amplitude: 0.01}
      mixing:
        carrier_radial:     [1.0, 0.1, 0.1, 0.6, 0.8, 1.0]
        carrier_tangential: [0.8, 0.1, 0.1, 0.9, 0.5, 1.0]
        sun_radial:         [0.1, 1.0, 0.1, 0.7, 0.6, 1.0]
        sun_tangential:     [0.1, 0.8, 0.1, 1.0, 0.4, 1.0]
        planet_x:           [0.1, 0.1, 1.0, 0.8, 0.3, 1.0]
        planet_y:           [0.1, 0.1, 0.9, 0.9, 0.3, 1.0]
  - id: load-23_5-ohm
    condition: {carrier_rpm: 91, load_ohm: 23.5, sun_rpm: 267, planet_rpm: 292}
    simulate:
      sample_rate_hz: 1600
      duration_s: 20
      seed: 13
      sources:
        - {name: carrier rotation, kind: sine, frequency_hz: 1.516667, amplitude: 0.05}
        - {name: sun rotation, kind: sine, frequency_hz: 4.450000, amplitude: 0.03}
        - {name: planet rotation, kind: sine, frequency_hz: 4.866667, amplitude: 0.03}
        - {name: mesh, kind: sine, frequency_hz: 280.583333, amplitude: 0.388, am: {frequency_hz: 1.516667, depth: 0.3}}
        - {name: resonance, kind: narrowband, centre_hz: 85, bandwidth_hz: 3, amplitude: 0.02}
        - {name: noise, kind: noise, amplitude: 0.01}
      mixing:
        carrier_radial:     [1.0, 0.1, 0.1, 0.6, 0.8, 1.0]
        carrier_tangential: [0.8, 0.1, 0.1, 0.9, 0.5, 1.0]
        sun_radial:         [0.1, 1.0, 0.1, 0.7, 0.6, 1.0]
        sun_tangential:     [0.1, 0.8, 0.1, 1.0, 0.4, 1.0]
        planet_x:           [0.1, 0.1, 1.0, 0.8, 0.3, 1.0]
        planet_y:           [0.1, 0.1, 0.9, 0.9, 0.3, 1.0]
  - id: load-33-ohm
    condition: {carrier_rpm: 98, load_ohm: 33, sun_rpm: 291, planet_rpm: 298}
    simulate:
      sample_rate_hz: 1600
      duration_s: 20
      seed: 14
      sources:
        - {name: carrier rotation, kind: sine, frequency_hz: 1.633333, amplitude: 0.05}
        - {name: sun rotation, kind: sine, frequency_hz: 4.850000, amplitude: 0.03}
        - {name: planet rotation, kind: sine, frequency_hz: 4.966667, amplitude: 0.03}
        - {name: mesh, kind: sine, frequency_hz: 302.166667, amplitude: 0.464, am: {frequency_hz: 1.633333, depth: 0.3}}
        - {name: resonance, kind: narrowband, centre_hz: 85, bandwidth_hz: 3, amplitude: 0.02}
        - {name: noise, kind: noise, amplitude: 0.01}
      mixing:
        carrier_radial:     [1.0, 0.1, 0.1, 0.6, 0.8, 1.0]
        carrier_tangential: [0.8, 0.1, 0.1, 0.9, 0.5, 1.0]
        sun_radial:         [0.1, 1.0, 0.1, 0.7, 0.6, 1.0]
        sun_tangential:     [0.1, 0.8, 0.1, 1.0, 0.4, 1.0]
        planet_x:           [0.1, 0.1, 1.0, 0.8, 0.3, 1.0]
        planet_y:           [0.1, 0.1, 0.9, 0.9, 0.3, 1.0]
  - id: load-47-ohm
    condition: {carrier_rpm: 108, load_ohm: 47, sun_rpm: 296, planet_rpm: 338}
    simulate:
      sample_rate_hz: 1600
      duration_s: 20
      seed: 15
      sources:
        - {name: carrier rotation, kind: sine, frequency_hz: 1.800000, amplitude: 0.05}
        - {name: sun rotation, kind: sine, frequency_hz: 4.933333, amplitude: 0.03}
        - {name: planet rotation, kind: sine, frequency_hz: 5.633333, amplitude: 0.03}
        - {name: mesh, kind: sine, frequency_hz: 333.000000, amplitude: 0.576, am: {frequency_hz: 1.800000, depth: 0.3}}
        - {name: resonance, kind: narrowband, centre_hz: 85, bandwidth_hz: 3, amplitude: 0.02}
        - {name: noise, kind: noise, amplitude: 0.01}
      mixing:
        carrier_radial:     [1.0, 0.1, 0.1, 0.6, 0.8, 1.0]
        carrier_tangential: [0.8, 0.1, 0.1, 0.9, 0.5, 1.0]
        sun_radial:         [0.1, 1.0, 0.1, 0.7, 0.6, 1.0]
        sun_tangential:     [0.1, 0.8, 0.1, 1.0, 0.4, 1.0]
        planet_x:           [0.1, 0.1, 1.0, 0.8, 0.3, 1.0]
        planet_y:           [0.1, 0.1, 0.9, 0.9, 0.3, 1.0]
  - id: load-100-ohm
    condition: {carrier_rpm: 116, load_ohm: 100, sun_rpm: 343, planet_rpm: 359}
    simulate:
      sample_rate_hz: 1600
      duration_s: 20
      seed: 16
      sources:
        - {name: carrier rotation, kind: sine, frequency_hz: 1.933333, amplitude: 0.05}
        - {name: sun rotation, kind: sine, frequency_hz: 5.716667, amplitude: 0.03}
        - {name: planet rotation, kind: sine, frequency_hz: 5.983333, amplitude: 0.03}
        - {name: mesh, kind: sine, frequency_hz: 357.666667, amplitude: 1.0, am: {frequency_hz: 1.933333, depth: 0.3}}
        - {name: resonance, kind: narrowband, centre_hz: 85, bandwidth_hz: 3, amplitude: 0.02}
        - {name: noise, kind: noise, amplitude: 0.01}
      mixing:
        carrier_radial:     [1.0, 0.1, 0.1, 0.6, 0.8, 1.0]
        carrier_tangential: [0.8, 0.1, 0.1, 0.9, 0.5, 1.0]
        sun_radial:         [0.1, 1.0, 0.1, 0.7, 0.6, 1.0]
        sun_tangential:     [0.1, 0.8, 0.1, 1.0, 0.4, 1.0]
        planet_x:           [0.1, 0.1, 1.0, 0.8, 0.3, 1.0]
        planet_y:           [0.1, 0.1, 0.9, 0.9, 0.3, 1.0]
analyses:
  - id: spectra
    expect:
      # Eq. 6.1: the mesh peak of every recording sits at Z_ring × carrier speed (the measured speeds of Table
      # 6-1), within the 1 Hz resolution.
      recordings[*].mesh_peak.carrier_radial.frequency_hz: [360.75, 274.42, 280.58, 302.17, 333.0, 357.67]
      abs_tol: 1.0
      rel_tol: 0
    kind: spectra
    recordings: [load-0-ohm, load-10-ohm, load-23_5-ohm, load-33-ohm, load-47-ohm, load-100-ohm]
    resolution_hz: 1
    max_frequency_hz: 450
