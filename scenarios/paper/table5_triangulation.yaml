name: table5_triangulation
description: >-
  Paper Table 5 and section 5.3: corners of five grids on three walls, seen by both sensors of
  the 10 cm rig, triangulated and scored against the true wall planes; and the relative error
  as a function of distance (0.5 to 10 m). Pixels: exact projections through the real mirrors
  plus the stated Gaussian noise (none in the checked stages: the paper's figures are to be
  met on noise-free data; the noisy stages show the sensitivity and are not checked against the
  paper). Each grid stage uses the rig estimated by the relpose stage of the same noise.
seed: 5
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
  - name: grids
    type: triangulation_grids
    params:
      sensor: *sensor
      baseline: 0.10
      noise_px: 0.0
      stereo_calib_from_stage: relpose
      grids: &walls   # front wall x = 1.8, left wall y = 1.4, right wall y = -1.4
        - {name: grid1, cols: 9, rows: 6, square: 0.06, centre: [1.8, 0.5, -0.20], facing: [0, 0.5, -0.20]}
        - {name: grid2, cols: 9, rows: 6, square: 0.06, centre: [1.8, -0.7, -0.25], facing: [0, -0.7, -0.25]}
        - {name: grid3, cols: 9, rows: 6, square: 0.06, centre: [0.6, 1.4, -0.20], facing: [0.6, 0, -0.20]}
        - {name: grid4, cols: 9, rows: 6, square: 0.06, centre: [-0.5, 1.4, -0.30], facing: [-0.5, 0, -0.30]}
        - {name: grid5, cols: 9, rows: 6, square: 0.06, centre: [0.4, -1.4, -0.20], facing: [0.4, 0, -0.20]}
  - name: relpose_noisy
    type: stereo_relative_pose
    params:
      sensor: *sensor
      baseline: 0.10
      noise_px: 0.2
      boards: *pairs
  - name: grids_noisy
    type: triangulation_grids
    params:
      sensor: *sensor
      baseline: 0.10
      noise_px: 0.2
      stereo_calib_from_stage: relpose_noisy
      grids: *walls
  - name: distance
    type: triangulation_distance
    params:
      sensor: *sensor
      baseline: 0.10
      noise_px: 0.2
      distances: [0.5, 1, 2, 3, 5, 7.5, 10]
      azimuths: 16
      elevation_deg: -10
      trials: 20
# The CI gate (omni3d run --check --baseline tests/baselines): how much worse than its stored
# baseline each metric may get.
baseline_tolerance: {relative: 0.2}
checks:
  - metric: grids.grids.grid1.plane_mean_mm
    max: 5.843
    why: "issue 6: below the paper's mean error on grid 1 (5.843 mm)"
  - metric: grids.grids.grid2.plane_mean_mm
    max: 15.529
    why: "issue 6: below the paper's mean error on grid 2 (15.529 mm)"
  - metric: grids.grids.grid3.plane_mean_mm
    max: 13.182
    why: "issue 6: below the paper's mean error on grid 3 (13.182 mm)"
  - metric: grids.grids.grid4.plane_mean_mm
    max: 3.794
    why: "issue 6: below the paper's mean error on grid 4 (3.794 mm)"
  - metric: grids.grids.grid5.plane_mean_mm
    max: 12.872
    why: "issue 6: below the paper's mean error on grid 5 (12.872 mm)"
  - metric: distance.d1m.optimal_mean_pct
    max: 1.0
    why: "paper: about 1 % at 1 m"
  - metric: distance.d10m.optimal_mean_pct
    max: 10.0
    why: "paper: about 10 % at 10 m"
