name: table4_rail
description: >-
  Paper Table 4: one sensor moves along a rail in 100 mm steps up to 600 mm in a room with five
  boards; each position's displacement from the first comes from the board poses (stereo
  calibration of the first and the current position). Corners: exact projections through the
  real mirror; the estimator uses the exact unified model.
seed: 4
stages:
  - name: rail
    type: rail_displacement
    params:
      sensor: &sensor
        mirror: {a: 0.0281, b: 0.0234, rim_radius: 0.030}
        camera: {focal_px: 1350, width: 1024, height: 1024, principal_point: [511.5, 511.5]}
      height: 0.0
      direction: [1, 0, 0]
      steps: [0.1, 0.2, 0.3, 0.4, 0.5, 0.6]
      noise_px: 0.0
      boards: &room
        - {cols: 9, rows: 6, square: 0.08, centre: [2.2, 0.6, -0.40], facing: [0, 0.6, -0.40]}
        - {cols: 9, rows: 6, square: 0.08, centre: [2.2, -0.9, -0.30], facing: [0, -0.9, -0.30]}
        - {cols: 9, rows: 6, square: 0.08, centre: [0.3, 1.8, -0.35], facing: [0.3, 0, -0.35]}
        - {cols: 9, rows: 6, square: 0.08, centre: [0.6, -1.8, -0.45], facing: [0.6, 0, -0.45]}
        - {cols: 9, rows: 6, square: 0.08, centre: [-1.6, 0.2, -0.30], facing: [0, 0.2, -0.30]}
  - name: rail_noisy
    type: rail_displacement
    params:
      sensor: *sensor
      height: 0.0
      direction: [1, 0, 0]
      steps: [0.1, 0.2, 0.3, 0.4, 0.5, 0.6]
      noise_px: 0.2
      boards: *room
checks:
  - metric: rail.max_error_pct
    max: 0.1
    why: "issue 6: rail displacements within 0.1 % on noise-free corners"
  - metric: rail_noisy.max_error_pct
    max: 0.9
    why: "with 0.2 px corner noise, within the paper's 0.9 % (real images)"
