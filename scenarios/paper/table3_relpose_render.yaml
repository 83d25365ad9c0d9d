name: table3_relpose_render
description: >-
  Paper Table 3 on rendered images: the 10 cm rig (designs/paper_stereo_10cm.yaml) sees one board
  from six rig poses; the board is detected in both images of each pair, then the relative pose
  comes from the closed form (eqs 8-9) and the joint refinement. The estimator uses the exact
  unified model of the sensors' design (calibration isolated); noise-free renders, 3 x 3 samples
  per pixel, 16-bit.
seed: 6
stages:
  - name: render
    type: render
    params:
      scene: scenes/stereo_pairs_board.yaml
      design: designs/paper_stereo_10cm.yaml
      trajectory: scenes/trajectories/stereo_pairs.yaml
      samples_per_axis: 3
      bits: "16"
  - name: relpose_images
    type: stereo_relative_pose_images
    params:
      render_stage: render
      board: {cols: 9, rows: 6, square: 0.04}
      sensor:
        mirror: {a: 0.0281, b: 0.0234, rim_radius: 0.030}
        camera: {focal_px: 1350, width: 1024, height: 1024, principal_point: [511.5, 511.5]}
# The CI gate (omni3d run --check --baseline tests/baselines): how much worse than its stored
# baseline each metric may get.
baseline_tolerance: {relative: 0.2}
checks:
  - metric: relpose_images.baseline_error_pct
    max: 0.01
    why: "issue 6: baseline norm error <= 0.01 % on noise-free renders (paper: 0.05 %)"
  - metric: relpose_images.rotation_error_deg
    max: 0.01
    why: "the sensors are aligned: R = I"
