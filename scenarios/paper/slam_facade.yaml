name: slam_facade
description: >-
  Paper section 5.4 and Fig 18 on renders: the 30 m drive along a building front
  (scenes/building_front.yaml, scenes/trajectories/facade_drive.yaml: a frame every 0.5 m, a gentle
  S curve), the 10 cm rig at 1024 x 1024, wheel odometry with realistic noise. The stereo SLAM
  (SIFT in the mirror discs, stereo matches on the sphere, absolute pose with OpenGV, local BA over
  5 keyframes, global BA) runs with the design rig (the exact unified model of the sensors and the
  design baseline); the paper's essential-matrix initialisation runs beside it. Scored against the
  truth: drift in % of the distance travelled (the paper's measure, about 12 % on its real run),
  ATE after SE3 alignment, RPE; and the odometry the same way.
seed: 10
stages:
  - name: render
    type: render
    params:
      scene: scenes/building_front.yaml
      design: designs/paper_stereo_10cm.yaml
      trajectory: scenes/trajectories/facade_drive.yaml
      samples_per_axis: 2
      bits: "16"
      noise: {read_sigma: 0.002}
  - name: slam
    type: slam
    params:
      render_stage: render
      design:
        sensor:
          mirror: {a: 0.0281, b: 0.0234, rim_radius: 0.030}
          camera: {focal_px: 1350, width: 1024, height: 1024, principal_point: [511.5, 511.5]}
        baseline: 0.10
      compare_init: true
      rpe_lengths: [2, 5, 10]
checks:
  - metric: slam.slam.drift_final_pct
    max: 1.0
    why: "issue 10: drift <= 1 % of the distance travelled (the paper: about 12 %)"
  - metric: slam.slam.ate_rmse_m
    max: 0.1
    why: "issue 10: ATE RMSE <= 0.1 m"
  - metric: slam.odometry_over_slam_drift
    min: 5.0
    why: "issue 10: the odometry at least 5x worse than the SLAM"
  - metric: slam.lost
    max: 0
    why: "tracking never lost on the facade"
