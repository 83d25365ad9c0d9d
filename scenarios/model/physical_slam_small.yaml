# The ctest size of physical_slam.yaml: one placement (2 mm, 2 mm across, 1 mm along, tilted
# 1 degree), 512 x 512, one sample per pixel, 24 calibration views. At 512 x 512 the features'
# noise hides a smaller displacement and the comparison at F' (the ATE of both models scatters
# by a factor 1.6 there): those checks are physical_slam.yaml's, at 1024 x 1024.
name: physical_slam_small
description: >-
  The building front driven for 6 m (13 frames 0.5 m apart) by the paper's 10 cm rig at 512 x 512
  with both cameras displaced 2 mm and 2 mm across and 1 mm along the axis and tilted 1 degree.
  Each sensor calibrated from 24 board views with the unified and the physical model (corner
  noise 0.02 px), the rig from six pairs with each; the SLAM with each rig; the ATE against the
  low sensor's true trajectory.
seed: 25
stages:
  - name: slam
    type: physical_slam
    params:
      mirror: {a: 0.0281, b: 0.0234, rim_radius: 0.03}
      camera: {width: 512, height: 512, rim_fill: 0.95}
      board: {cols: 8, rows: 6, square: 0.04}
      views: 24
      noise_px: 0.02
      rim_sigma_px: 0.02
      known_mirror: true
      poses: {distance_m: [0.3, 1.2], zs: [-0.25, 0.7], max_tilt_deg: 35}
      baseline: 0.10
      pair_noise_px: 0.02
      pairs:
        - {cols: 9, rows: 6, square: 0.04, centre: [0.80, 0.00, -0.15]}
        - {cols: 9, rows: 6, square: 0.04, centre: [0.35, 0.65, -0.25]}
        - {cols: 9, rows: 6, square: 0.04, centre: [-0.40, 0.70, -0.05]}
        - {cols: 9, rows: 6, square: 0.04, centre: [-0.85, 0.00, -0.30]}
        - {cols: 9, rows: 6, square: 0.04, centre: [-0.35, -0.70, -0.20]}
        - {cols: 9, rows: 6, square: 0.04, centre: [0.45, -0.60, -0.10]}
      render:
        scene: scenes/building_front.yaml
        trajectory: scenes/trajectories/facade_drive_short.yaml
        samples_per_axis: 1
        bits: "16"
      max_features: 1500
      rpe_lengths: [1, 2]
      placements:
        - {name: across_3mm_tilt_1deg, offset_mm: [2, 2, 1], tilt_deg: [1, 0]}
checks:
  - metric: slam.across_3mm_tilt_1deg.unified_over_physical_ate
    min: 2.0
    why: "issue 25: where the unified model's floor dominates (displaced and tilted 1 degree), the physical model's SLAM ATE is at least 2 times lower"
  - metric: slam.across_3mm_tilt_1deg.physical.ate_rmse_m
    max: 0.01
    why: "with the physical model the displaced, tilted cameras map as well as at F' (8.6 mm with the unified model at 512 x 512)"
  - metric: slam.across_3mm_tilt_1deg.physical.lost
    max: 0
    why: "tracking never lost with the physical model"
