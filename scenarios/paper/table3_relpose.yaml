name: table3_relpose
description: >-
  Paper Table 3: relative pose of two catadioptric sensors stacked 10 cm apart, perfectly
  aligned, from several pairs of images of a board (closed form eqs 8-9, then joint refinement).
  Corners are exact projections through the real mirrors (the paper's rig: a = 28.1 mm,
  b = 23.4 mm, 1024 px, f = 1350 px); the estimator uses the exact unified model.
seed: 3
stages:
  - name: relpose
    type: stereo_relative_pose
    params:
      sensor: &sensor
        mirror: {a: 0.0281, b: 0.0234, rim_radius: 0.030}
        camera: {focal_px: 1350, width: 1024, height: 1024, principal_point: [511.5, 511.5]}
      baseline: 0.10
      noise_px: 0.0
      boards: &pairs
        - {cols: 9, rows: 6, square: 0.04, centre: [0.80, 0.00, -0.15]}
        - {cols: 9, rows: 6, square: 0.04, centre: [0.35, 0.65, -0.25]}
        - {cols: 9, rows: 6, square: 0.04, centre: [-0.40, 0.70, -0.05]}
        - {cols: 9, rows: 6, square: 0.04, centre: [-0.85, 0.00, -0.30]}
        - {cols: 9, rows: 6, square: 0.04, centre: [-0.35, -0.70, -0.20]}
        - {cols: 9, rows: 6, square: 0.04, centre: [0.45, -0.60, -0.10]}
  - name: relpose_noisy
    type: stereo_relative_pose
    params:
      sensor: *sensor
      baseline: 0.10
      noise_px: 0.2
      boards: *pairs
# The CI gate (omni3d run --check --baseline tests/baselines): how much worse than its stored
# baseline each metric may get.
baseline_tolerance: {relative: 0.2}
checks:
  - metric: relpose.baseline_error_pct
    max: 0.01
    why: "issue 6: baseline norm error <= 0.01 % on noise-free corners (paper: 0.05 %)"
    tolerance: {absolute: 1.0e-9}    # exact corners: the baseline is rounding noise
  - metric: relpose.rotation_error_deg
    max: 0.01
    why: "the sensors are aligned: R = I"
    tolerance: {absolute: 1.0e-9}
  - metric: relpose_noisy.baseline_error_pct
    max: 0.05
    why: "with 0.2 px corner noise, still no worse than the paper's 0.05 %"
