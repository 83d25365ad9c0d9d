name: slam_robustness_small
description: >-
  The SLAM robustness sweep of issue 23 (scenarios/slam/robustness.yaml) at a size for ctest: the
  first 6 m of the building front (scenes/trajectories/facade_drive_short.yaml) at 512 x 512, one
  sample per pixel, each point rendered by the slam stage itself. The points: 1 m steps with
  moderate noise and blur; 3 m steps with the heavy noise and blur of the issue (read 0.04, shot
  0.02, blur 1.2 px), where vision loses most frames; an exposure change of 60 % between frames;
  the little-texture front (scenes/plain_front.yaml). The wheel odometry of the render is the
  motion prior. Checks: SLAM's ATE at most the odometry's at every point, and at most 0.1 m with
  1 m steps and moderate noise.
seed: 23
stages:
  - name: sweep
    type: slam
    params:
      render:
        scene: scenes/building_front.yaml
        design: designs/paper_stereo_10cm_512.yaml
        trajectory: scenes/trajectories/facade_drive_short.yaml
        samples_per_axis: 1
        bits: "16"
        step_m: 1.0
        noise: {read_sigma: 0.01, shot_scale: 0.005, blur_sigma_px: 0.6, degradation: {frame_gain_change: 0.0}}
      design:
        sensor:
          mirror: {a: 0.0281, b: 0.0234, rim_radius: 0.030}
          camera: {focal_px: 675, width: 512, height: 512, principal_point: [255.5, 255.5]}
        baseline: 0.10
      max_features: 1500
      rpe_lengths: [1, 2]
    sweep:
      variants:
        - {label: step1_moderate, set: {render.step_m: 1.0}}
        - {label: step3_heavy, set: {render.step_m: 3.0, render.noise.read_sigma: 0.04, render.noise.shot_scale: 0.02, render.noise.blur_sigma_px: 1.2}}
        - {label: gain60, set: {render.noise.degradation.frame_gain_change: 0.6}}
        - {label: plain, set: {render.scene: scenes/plain_front.yaml}}
      table: [slam.ate_rmse_m, odometry.ate_rmse_m, slam_over_odometry_ate, lost, relocalised, keyframes]
checks:
  - {metric: sweep.variants.step1_moderate.slam_over_odometry_ate, max: 1.000001, why: "issue 23: SLAM never worse than the odometry (1e-6: the rounding where vision lost every frame and the trajectory is the odometry)"}
  - {metric: sweep.variants.step3_heavy.slam_over_odometry_ate, max: 1.000001, why: "issue 23: SLAM never worse than the odometry (1e-6: the rounding where vision lost every frame and the trajectory is the odometry)"}
  - {metric: sweep.variants.gain60.slam_over_odometry_ate, max: 1.000001, why: "issue 23: SLAM never worse than the odometry (1e-6: the rounding where vision lost every frame and the trajectory is the odometry)"}
  - {metric: sweep.variants.plain.slam_over_odometry_ate, max: 1.000001, why: "issue 23: SLAM never worse than the odometry (1e-6: the rounding where vision lost every frame and the trajectory is the odometry)"}
  - {metric: sweep.variants.step1_moderate.slam.ate_rmse_m, max: 0.1, why: "issue 23: ATE <= 0.1 m with steps <= 2 m and moderate noise"}
