# Forced response of the test rig to transmission error at the mesh frequency (thesis section 5.3,
# figures 5-15 and 5-16): Table 4-6 model, rotating frame, 100 rpm, E = 1.05e-3 mm.
title: Test rig response to transmission error at 100 rpm (section 5.3)
description: >
  The two-planet test rig (Table 4-6 parameters with 1 % damping) excited by a transmission error of
  1.05×10⁻³ mm (section 5.3; section 7.5 uses 1.05×10⁻³ m) at the sun–planet and ring–planet meshes of
  planet 1 (equal in-phase errors on both planets would cancel in x and y by symmetry), at the mesh frequency of 308.3 Hz (100 rpm carrier, 185 ring teeth). Steady state in
  the frequency domain, and the response from rest in the time domain with its acceleration PSDs.
reproduces: Thesis figures 5-15 and 5-16
gear:
  planets: 2
  pressure_angle_deg: 20
  teeth: {sun: 95, planet: 45, ring: 185}
  module_mm: 1.5
  carrier: {mass: 1.00, inertia_r2: 2.41, bearing: {k: 0.965e6, c: 19.65}}
  ring:    {mass: 4.30, inertia_r2: 6.22, bearing: {k: 1.64e7, c: 53.22}, torsion: {k: 2.54e8, c: 661}}
  sun:     {mass: 2.00, inertia_r2: 1.00, bearing: {k: 1.02e6, c: 28.57}}
  # Planet mass 0.432 kg (printed 0.43), see test-rig.yaml.
  planet:  {mass: 0.432, inertia_r2: 0.23, bearing: {k: 3.82e4, c: 2.56}}
  mesh:    {sun_planet: {k: 1.25e7}, ring_planet: {k: 1.25e7}}
analyses:
  - id: te-response
    expect:
      # Section 5.3: mesh frequency at 100 rpm (Z_ring × carrier speed); the time-domain response agrees with
      # the exact steady state.
      mesh_frequency_hz: {value: 308.3, abs_tol: 0.05}
    kind: forced_response
    frame: rotating
    speed_rpm: 100
    transmission_error:
      amplitude_m: 1.05e-6
      meshes: [sun_planet, ring_planet]
      planets: [1]
    responses:
      - {body: carrier, dir: x}
      - {body: carrier, dir: y}
      - {body: sun, dir: x}
      - {body: sun, dir: y}
    time_domain:
      duration_s: 4
      sample_rate_hz: 3200
      psd_resolution_hz: 2
      write_recording: true
