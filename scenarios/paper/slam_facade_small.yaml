name: slam_facade_small
description: >-
  The SLAM of section 5.4 at a size for ctest: the first 6 m of the building front
  (scenes/trajectories/facade_drive_short.yaml, 13 frames 0.5 m apart) at 512 x 512
  (designs/paper_stereo_10cm_512.yaml), one sample per pixel; SIFT, absolute pose (OpenGV), local
  and global BA with the design rig; scored against the truth and beside the wheel odometry.
  The full run is slam_facade.yaml.
seed: 11
stages:
  - name: render
    type: render
    params:
      scene: scenes/building_front.yaml
      design: designs/paper_stereo_10cm_512.yaml
      trajectory: scenes/trajectories/facade_drive_short.yaml
      samples_per_axis: 1
      bits: "16"
  - name: slam
    type: slam
    params:
      render_stage: render
      design:
        sensor:
          mirror: {a: 0.0281, b: 0.0234, rim_radius: 0.030}
          camera: {focal_px: 675, width: 512, height: 512, principal_point: [255.5, 255.5]}
        baseline: 0.10
      max_features: 1500
      rpe_lengths: [1, 2, 4]
checks:
  - metric: slam.slam.drift_final_pct
    max: 2.0
    why: "a 6 m run at half resolution: drift <= 2 % of the distance travelled"
  - metric: slam.slam.ate_rmse_m
    max: 0.1
    why: "issue 10: ATE RMSE <= 0.1 m"
  - metric: slam.lost
    max: 0
    why: "tracking never lost"
