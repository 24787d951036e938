# yaml-language-server: $schema=gearlab.schema.json
# A gearlab spec: the gear, then the analyses to run. `gearlab run __FILE__` writes the report.
# Numbers are plain SI values (kg, N/m, N·s/m, rpm, Hz). `gearlab new` wrote gearlab.schema.json beside
# this file (where none was there), which gives editors completion and inline errors for every key; after
# an upgrade, `gearlab schema > gearlab.schema.json` refreshes it.
title: __TITLE__
description: >
  What this study is about, shown under the title of the report.
# reproduces: Thesis Table 4-7          # what the spec reproduces, shown in the report and the gallery

gear:
  planets: 3                            # equally spaced; or a list of angles in degrees, e.g. [0, 120, 240]
  pressure_angle_deg: 20                # or {sun: 20, ring: 20}
  # teeth: {sun: 95, planet: 45, ring: 185}   # for kinematics, mesh frequencies and excitation lines
  # module_mm: 1.5
  # Each body: mass (kg), inertia_r2 = I/r² (kg), bearing stiffness k (N/m; or kx/ky when anisotropic),
  # damping as c (N·s/m), damping_ratio or loss_factor; torsion for the rotational spring of a member.
  carrier: {mass: 5.43, inertia_r2: 6.29, bearing: {k: 1.0e8, damping_ratio: 0.01}}
  ring:    {mass: 2.35, inertia_r2: 3.00, bearing: {k: 1.0e8, damping_ratio: 0.01}, torsion: {k: 1.0e9}}
  sun:     {mass: 0.40, inertia_r2: 0.39, bearing: {k: 1.0e8, damping_ratio: 0.01}}
  planet:  {mass: 0.66, inertia_r2: 0.61, bearing: {k: 1.0e8, damping_ratio: 0.01}}
  # Meshes: stiffness k (N/m) and damping along the line of action, as c (N·s/m) or as damping_ratio on the
  # mesh's equivalent mass (0.01 to 0.1 is usual).
  mesh:    {sun_planet: {k: 5.0e8, damping_ratio: 0.05}, ring_planet: {k: 5.0e8, damping_ratio: 0.05}}
  # In the rotating frame the pins' centrifugal preload is included (centrifugal_preload: true, the
  # default); `false` is the thesis's model, whose rigid-body mode diverges at every speed.

analyses:
  # Natural frequencies, mode types and shapes. `expect` checks results on every run: a failing value
  # makes `gearlab run` exit with code 4 (use --no-fail to report only).
  - id: modes
    kind: modal
    frame: fixed
    expect:
      modes[0].frequency_hz: 0              # the rigid-body rotation
      modes[1].type: translational
  # Frequencies against carrier speed in the rotating frame (Campbell diagram).
  - id: campbell
    kind: campbell
    speeds_rpm: {from: 0, to: 6000, points: 61}
  # Stability over speed: the poles in the complex plane, and the first speed where one grows.
  - id: poles
    kind: pole_map
    speeds_rpm: [0, 1000, 2000, 4000]
  # Repeat an analysis for several values of one parameter:
  # - id: planets
  #   kind: modal
  #   over: {path: gear.planets, values: [3, 4, 5, 6]}
