# Issue 25 part 3: the SLAM with the unified and with the physical (non-central) model on a
# rendered stereo sequence whose cameras are displaced off F' and tilted.
name: physical_slam
description: >-
  The building front (scenes/building_front.yaml) driven for 6 m (13 frames 0.5 m apart) by the
  paper's 10 cm rig at 1024 x 1024 with both cameras displaced by 0.5-3 mm and tilted by up to 1
  degree. Each sensor calibrated from 40 board views with the unified and the physical model
  (corner noise 0.02 px), the rig from six pairs with each; the SLAM (SIFT, absolute pose, local
  and global BA, no odometry) with each rig; the ATE against the low sensor's true trajectory.
seed: 25
stages:
  - name: slam
    type: physical_slam
    params:
      mirror: {a: 0.0281, b: 0.0234, rim_radius: 0.03}
      camera: {width: 1024, height: 1024, rim_fill: 0.95}
      board: {cols: 8, rows: 6, square: 0.04}
      views: 40
      noise_px: 0.02
      rim_sigma_px: 0.02
      known_mirror: true
      poses: {distance_m: [0.3, 1.2], zs: [-0.25, 0.7], max_tilt_deg: 35}
      baseline: 0.10
      pair_noise_px: 0.02
      pairs: &pairs   # physical_triangulation.yaml's
        - {cols: 9, rows: 6, square: 0.04, centre: [0.80, 0.00, -0.15]}
        - {cols: 9, rows: 6, square: 0.04, centre: [0.35, 0.65, -0.25]}
        - {cols: 9, rows: 6, square: 0.04, centre: [-0.40, 0.70, -0.05]}
        - {cols: 9, rows: 6, square: 0.04, centre: [-0.85, 0.00, -0.30]}
        - {cols: 9, rows: 6, square: 0.04, centre: [-0.35, -0.70, -0.20]}
        - {cols: 9, rows: 6, square: 0.04, centre: [0.45, -0.60, -0.10]}
      render:
        scene: scenes/building_front.yaml
        trajectory: scenes/trajectories/facade_drive_short.yaml
        samples_per_axis: 2
        bits: "16"
      max_features: 2000
      rpe_lengths: [1, 2]
      placements:
        - {name: nominal, offset_mm: [0, 0, 0], tilt_deg: [0, 0]}
        - {name: across_0p5mm, offset_mm: [0.5, 0, 0], tilt_deg: [0, 0]}
        - {name: across_2mm_along_1mm_tilt_0p5deg, offset_mm: [2, 0, 1], tilt_deg: [0.5, 0]}
        - {name: across_3mm, offset_mm: [3, 0, 0], tilt_deg: [0, 0]}
        - {name: across_3mm_tilt_1deg, offset_mm: [2, 2, 1], tilt_deg: [1, 0]}
checks:
  - metric: slam.across_3mm.unified_over_physical_ate
    min: 2.0
    why: "issue 25: where the unified model's floor dominates (3 mm across), the physical model's SLAM ATE is at least 2 times lower"
  - metric: slam.across_2mm_along_1mm_tilt_0p5deg.unified_over_physical_ate
    min: 2.0
    why: "... and at the issue's placement (2 mm across, 1 mm along, 0.5 degree)"
  - metric: slam.across_3mm_tilt_1deg.unified_over_physical_ate
    min: 2.0
    why: "... and displaced and tilted 1 degree"
  - metric: slam.nominal.unified_over_physical_ate
    min: 0.8
    max: 1.25
    why: "at F' both models describe the sensor exactly: the same ATE"
  - metric: slam.across_3mm.physical.lost
    max: 0
    why: "tracking never lost with the physical model"
