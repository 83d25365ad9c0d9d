name: slam_loop
description: >-
  Issue 10's loop: the stereo SLAM of slam_facade on a drive that closes a loop in front of the
  building (scenes/trajectories/facade_loop.yaml: an 8 m x 3 m ellipse, about 20 m, driven 1.1
  times), the 10 cm rig at 1024 x 1024, with loop closure (descriptor voting, geometric check by
  absolute pose, pose graph, global BA). Drift and ATE before loop closure (the same SLAM run
  again without it: the trajectory that no closure corrected) and after.
seed: 13
stages:
  - name: render
    type: render
    params:
      scene: scenes/building_front.yaml
      design: designs/paper_stereo_10cm.yaml
      trajectory: scenes/trajectories/facade_loop.yaml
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
      loop_closure: true
      rpe_lengths: [2, 5, 10]
checks:
  - metric: slam.loop_closures
    min: 1
    why: "issue 10: the loop is closed"
  - metric: slam.loop.after_ate_rmse_pct_of_path
    max: 0.5
    why: "issue 10: after loop closure, ATE RMSE <= 0.5 % of the path length"
  - metric: slam.lost
    max: 0
    why: "tracking never lost on the loop"
