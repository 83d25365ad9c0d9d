name: slam_robustness
description: >-
  Issue 23: how the stereo SLAM with the wheel odometry as its motion prior holds as the drive gets
  harder, one axis at a time from a base point (1 m between frames, moderate noise: read 0.01,
  shot 0.005, blur 0.6 px; no exposure change; the textured building front). The 30 m drive along
  the front (scenes/trajectories/facade_drive.yaml, its speed set by step_m) at 512 x 512
  (designs/paper_stereo_10cm_512.yaml), one sample per pixel, each point rendered by the slam stage
  itself. Axes: the distance between frames (0.5-4 m), the noise and blur (low, moderate, heavy =
  the issue's read 0.04, shot 0.02, blur 1.2 px), the distance between frames with the heavy
  noise, an exposure change between frames (consecutive frames' gains differ by 30 %, 60 %), and
  a little-texture front (scenes/plain_front.yaml). Metrics: ATE of SLAM and of the odometry,
  frames lost, relocalised. Checks: SLAM's ATE at most the odometry's everywhere; at most 0.1 m
  where the steps are at most 2 m with moderate noise. The ctest version:
  scenarios/slam/robustness_small.yaml.
seed: 23
stages:
  - name: step
    type: slam
    params: &base
      render:
        scene: scenes/building_front.yaml
        design: designs/paper_stereo_10cm_512.yaml
        trajectory: scenes/trajectories/facade_drive.yaml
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
      rpe_lengths: [2, 5, 10]
    sweep:
      key: render.step_m
      values: [0.5, 1.0, 2.0, 3.0, 4.0]
      labels: [s05, s10, s20, s30, s40]
      table: [slam.ate_rmse_m, odometry.ate_rmse_m, slam_over_odometry_ate, lost, relocalised, keyframes, frames]
  - name: noise
    type: slam
    params: *base
    sweep:
      variants:
        - {label: low, set: {render.noise.read_sigma: 0.002, render.noise.shot_scale: 0.0, render.noise.blur_sigma_px: 0.0}}
        - {label: moderate, set: {render.noise.read_sigma: 0.01}}
        - {label: heavy, set: {render.noise.read_sigma: 0.04, render.noise.shot_scale: 0.02, render.noise.blur_sigma_px: 1.2}}
      table: [slam.ate_rmse_m, odometry.ate_rmse_m, slam_over_odometry_ate, lost, relocalised, keyframes, frames]
  - name: step_heavy
    type: slam
    params: *base
    sweep:
      variants:
        - {label: s10, set: {render.step_m: 1.0, render.noise.read_sigma: 0.04, render.noise.shot_scale: 0.02, render.noise.blur_sigma_px: 1.2}}
        - {label: s20, set: {render.step_m: 2.0, render.noise.read_sigma: 0.04, render.noise.shot_scale: 0.02, render.noise.blur_sigma_px: 1.2}}
        - {label: s30, set: {render.step_m: 3.0, render.noise.read_sigma: 0.04, render.noise.shot_scale: 0.02, render.noise.blur_sigma_px: 1.2}}
        - {label: s40, set: {render.step_m: 4.0, render.noise.read_sigma: 0.04, render.noise.shot_scale: 0.02, render.noise.blur_sigma_px: 1.2}}
      table: [slam.ate_rmse_m, odometry.ate_rmse_m, slam_over_odometry_ate, lost, relocalised, keyframes, frames]
  - name: gain
    type: slam
    params: *base
    sweep:
      key: render.noise.degradation.frame_gain_change
      values: [0.0, 0.3, 0.6]
      labels: [g00, g30, g60]
      table: [slam.ate_rmse_m, odometry.ate_rmse_m, slam_over_odometry_ate, lost, relocalised, keyframes, frames]
  - name: texture
    type: slam
    params: *base
    sweep:
      variants:
        - {label: facade, set: {render.scene: scenes/building_front.yaml}}
        - {label: plain, set: {render.scene: scenes/plain_front.yaml}}
      table: [slam.ate_rmse_m, odometry.ate_rmse_m, slam_over_odometry_ate, lost, relocalised, keyframes, frames]
checks:
  - {metric: step.variants.s05.slam_over_odometry_ate, max: 1.000001, why: "issue 23: SLAM never worse than the odometry (1e-6: the rounding where vision lost every frame and the trajectory is the odometry)"}
  - {metric: step.variants.s10.slam_over_odometry_ate, max: 1.000001, why: "issue 23: SLAM never worse than the odometry (1e-6: the rounding where vision lost every frame and the trajectory is the odometry)"}
  - {metric: step.variants.s20.slam_over_odometry_ate, max: 1.000001, why: "issue 23: SLAM never worse than the odometry (1e-6: the rounding where vision lost every frame and the trajectory is the odometry)"}
  - {metric: step.variants.s30.slam_over_odometry_ate, max: 1.000001, why: "issue 23: SLAM never worse than the odometry (1e-6: the rounding where vision lost every frame and the trajectory is the odometry)"}
  - {metric: step.variants.s40.slam_over_odometry_ate, max: 1.000001, why: "issue 23: SLAM never worse than the odometry (1e-6: the rounding where vision lost every frame and the trajectory is the odometry)"}
  - {metric: noise.variants.low.slam_over_odometry_ate, max: 1.000001, why: "issue 23: SLAM never worse than the odometry (1e-6: the rounding where vision lost every frame and the trajectory is the odometry)"}
  - {metric: noise.variants.moderate.slam_over_odometry_ate, max: 1.000001, why: "issue 23: SLAM never worse than the odometry (1e-6: the rounding where vision lost every frame and the trajectory is the odometry)"}
  - {metric: noise.variants.heavy.slam_over_odometry_ate, max: 1.000001, why: "issue 23: SLAM never worse than the odometry (1e-6: the rounding where vision lost every frame and the trajectory is the odometry)"}
  - {metric: step_heavy.variants.s10.slam_over_odometry_ate, max: 1.000001, why: "issue 23: SLAM never worse than the odometry (1e-6: the rounding where vision lost every frame and the trajectory is the odometry)"}
  - {metric: step_heavy.variants.s20.slam_over_odometry_ate, max: 1.000001, why: "issue 23: SLAM never worse than the odometry (1e-6: the rounding where vision lost every frame and the trajectory is the odometry)"}
  - {metric: step_heavy.variants.s30.slam_over_odometry_ate, max: 1.000001, why: "issue 23: SLAM never worse than the odometry (1e-6: the rounding where vision lost every frame and the trajectory is the odometry)"}
  - {metric: step_heavy.variants.s40.slam_over_odometry_ate, max: 1.000001, why: "issue 23: SLAM never worse than the odometry (1e-6: the rounding where vision lost every frame and the trajectory is the odometry)"}
  - {metric: gain.variants.g00.slam_over_odometry_ate, max: 1.000001, why: "issue 23: SLAM never worse than the odometry (1e-6: the rounding where vision lost every frame and the trajectory is the odometry)"}
  - {metric: gain.variants.g30.slam_over_odometry_ate, max: 1.000001, why: "issue 23: SLAM never worse than the odometry (1e-6: the rounding where vision lost every frame and the trajectory is the odometry)"}
  - {metric: gain.variants.g60.slam_over_odometry_ate, max: 1.000001, why: "issue 23: SLAM never worse than the odometry (1e-6: the rounding where vision lost every frame and the trajectory is the odometry)"}
  - {metric: texture.variants.facade.slam_over_odometry_ate, max: 1.000001, why: "issue 23: SLAM never worse than the odometry (1e-6: the rounding where vision lost every frame and the trajectory is the odometry)"}
  - {metric: texture.variants.plain.slam_over_odometry_ate, max: 1.000001, why: "issue 23: SLAM never worse than the odometry (1e-6: the rounding where vision lost every frame and the trajectory is the odometry)"}
  - {metric: step.variants.s05.slam.ate_rmse_m, max: 0.1, why: "issue 23: ATE <= 0.1 m with steps <= 2 m and moderate noise"}
  - {metric: step.variants.s10.slam.ate_rmse_m, max: 0.1, why: "issue 23: ATE <= 0.1 m with steps <= 2 m and moderate noise"}
  - {metric: step.variants.s20.slam.ate_rmse_m, max: 0.1, why: "issue 23: ATE <= 0.1 m with steps <= 2 m and moderate noise"}
  - {metric: noise.variants.low.slam.ate_rmse_m, max: 0.1, why: "issue 23: ATE <= 0.1 m with steps <= 2 m and moderate noise"}
  - {metric: noise.variants.moderate.slam.ate_rmse_m, max: 0.1, why: "issue 23: ATE <= 0.1 m with steps <= 2 m and moderate noise"}
