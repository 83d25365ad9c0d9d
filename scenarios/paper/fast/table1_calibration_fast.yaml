# The CI gate's fast variant of scenarios/paper/table1_calibration.yaml: the same scene, rig,
# sensor, poses and render settings with 8 calibration and 4 test views instead of 20 and 10.
# Its Table 1 figure is not the paper reproduction (fewer views); it is held to its stored
# baseline (tests/baselines/, `omni3d run --check --baseline`) so that a worse calibration fails
# CI even while it meets the absolute thresholds. tests/e2e switches the gnomonic corner
# refinement off (--set calibration.corner_refinement=raw) and expects exactly that failure.
name: table1_calibration_fast
description: >-
  Table 1 on 8 rendered calibration views and 4 test views of the paper-like low sensor (1024 x
  1024, hyperbolic mirror a = 28.1 mm, b = 23.4 mm), boards detected automatically, all 11
  parameters calibrated without a guess, scored against the exact rendered geometry.
seed: 5
stages:
  - name: calibration
    type: calibration
    params:
      scene: scenes/calib_room.yaml
      design: designs/paper_stereo_10cm.yaml
      sensor: low
      calibration_views: 8
      test_views: 4
      poses: {distance_m: [0.45, 0.9], zs: [-0.15, 0.45], max_tilt_deg: 35}
      render: {samples_per_axis: 3, read_sigma: 0.004, blur_sigma_px: 0.4}
      table1_points: 150
      corner_refinement: gnomonic
baseline_tolerance: {relative: 0.25}
checks:
  - metric: calibration.detected_fraction
    min: 1.0
    why: "every view is detected"
  - metric: calibration.table1.mean_px
    max: 0.05
    why: "Table 1 analogue: mean projection error at most 0.05 px (paper 0.24 px)"
  - metric: calibration.detection.mean_px
    max: 0.1
    why: "detected corners close to the exact rendered corners"
  - metric: calibration.order_mismatches
    max: 0
    why: "detected corners carry the truth's indices"
  - metric: calibration.table2.mean_px
    max: 0.44
    why: "Table 2 protocol on held-out views: no worse than the paper's real-image figure"
