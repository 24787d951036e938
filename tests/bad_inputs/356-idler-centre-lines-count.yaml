title: an idler chain with one centre line for two meshes
train:
  input: motor
  output: load
  stages:
    - id: drive
      parallel:
        module_mm: 2
        pressure_angle_deg: 20
        centre_lines_deg: [0]
        mesh: {k: 2.0e8}
        gears:
          - {name: pinion, teeth: 21, mass: 0.4, inertia: 2.0e-4, bearing: {k: 1.0e8}}
          - {name: idler, teeth: 34, mass: 0.7, inertia: 8.0e-4, bearing: {k: 1.0e8}}
          - {name: wheel, teeth: 55, mass: 1.6, inertia: 4.0e-3, bearing: {k: 1.0e8}}
  inertias:
    - {id: motor, inertia: 0.01}
    - {id: load, inertia: 0.3}
  shafts:
    - {between: [motor, drive.pinion], k: 5.0e3}
    - {between: [drive.wheel, load], k: 2.0e4}
analyses:
  - id: modes
    kind: train_modal
