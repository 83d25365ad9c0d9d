name: slam_chain
description: >-
  The whole chain on renders, nothing from truth: each sensor of the 10 cm rig is calibrated from
  rendered board views (automatic detection, no initial guess; the calibration stage), the relative
  pose is stereo-calibrated from six rendered board pairs with those intrinsics, and the SLAM runs
  on the 30 m building front (slam_facade's drive) with that estimated stereo calibration. Truth
  is read by the scoring only. The figure a user of a real sensor would get.
seed: 12
stages:
  - name: calib_low
    type: calibration
    params:
      scene: scenes/calib_room.yaml
      design: designs/paper_stereo_10cm.yaml
      sensor: low
      calibration_views: 16
      test_views: 4
      poses: {distance_m: [0.45, 0.9], zs: [-0.15, 0.45], max_tilt_deg: 35}
      render: {samples_per_axis: 3, read_sigma: 0.004, blur_sigma_px: 0.4}
  - name: calib_high
    type: calibration
    params:
      scene: scenes/calib_room.yaml
      design: designs/paper_stereo_10cm.yaml
      sensor: high
      calibration_views: 16
      test_views: 4
      poses: {distance_m: [0.45, 0.9], zs: [-0.15, 0.45], max_tilt_deg: 35}
      render: {samples_per_axis: 3, read_sigma: 0.004, blur_sigma_px: 0.4}
  - name: pairs
    type: render
    params:
      scene: scenes/stereo_pairs_board.yaml
      design: designs/paper_stereo_10cm.yaml
      trajectory: scenes/trajectories/stereo_pairs.yaml
      samples_per_axis: 3
      bits: "16"
  - name: stereo
    type: stereo_relative_pose_images
    params:
      render_stage: pairs
      board: {cols: 9, rows: 6, square: 0.04}
      sensor:   # the design: only the starting point of detection; the files below are used
        mirror: {a: 0.0281, b: 0.0234, rim_radius: 0.030}
        camera: {focal_px: 1350, width: 1024, height: 1024, principal_point: [511.5, 511.5]}
      calib_low: calib_low/calib.yaml
      calib_high: calib_high/calib.yaml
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
      stereo_calib: stereo/stereo_calib.yaml
      rpe_lengths: [2, 5, 10]
checks:
  - metric: slam.slam.drift_final_pct
    max: 1.0
    why: "issue 10: whole chain, drift <= 1 % of the distance travelled (the paper: about 12 %)"
  - metric: slam.slam.ate_rmse_m
    max: 0.1
    why: "issue 10: whole chain, ATE RMSE <= 0.1 m"
  - metric: slam.odometry_over_slam_drift
    min: 5.0
    why: "issue 10: the odometry at least 5x worse"
