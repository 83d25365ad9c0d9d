name: table3_relpose_render_8x6
description: >-
  Paper Table 3 on rendered images: the 10 cm rig (designs/paper_stereo_10cm.yaml) sees one 8 x 6 board
  from six rig poses; the board is detected in both images of each pair, then the relative pose
  comes from the closed form (eqs 8-9) and the joint refinement. The estimator uses the exact
  unified model of the sensors' design (calibration isolated); noise-free renders, 3 x 3 samples
  per pixel, 16-bit. The board has cols + rows even (issue 12): the corner order of each pair
  is decided by the pairs' agreement, not by the board's colours.
seed: 6
stages:
  - name: render
    type: render
    params:
      scene: scenes/stereo_pairs_board_8x6.yaml
      design: designs/paper_stereo_10cm.yaml
      trajectory: scenes/trajectories/stereo_pairs.yaml
      samples_per_axis: 3
      bits: "16"
  - name: relpose_images
    type: stereo_relative_pose_images
    params:
      render_stage: render
      board: {cols: 8, rows: 6, square: 0.04}
      sensor:
        mirror: {a: 0.0281, b: 0.0234, rim_radius: 0.030}
        camera: {focal_px: 1350, width: 1024, height: 1024, principal_point: [511.5, 511.5]}
checks:
  - metric: relpose_images.baseline_error_pct
    max: 0.01
    why: "issue 12: with an 8 x 6 board as with odd boards, baseline error <= 0.01 % (paper: 0.05 %)"
  - metric: relpose_images.rotation_error_deg
    max: 0.01
    why: "the sensors are aligned: R = I"
