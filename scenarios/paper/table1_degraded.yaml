# Paper Table 1 (section 5.1) on degraded renders (issue 12): as table1_calibration.yaml, but the
# images have a 1.5 px (sigma) defocus, read and shot noise, 8 bits and a JPEG round trip at
# quality 85, as a real camera's might. Table 1 analogue must stay <= 0.05 px.
name: table1_degraded
description: >-
  The low sensor of the paper-like rig (hyperbolic mirror a = 28.1 mm, b = 23.4 mm, 1024 x 1024
  camera at F') sees a 9 x 6 checkerboard in 20 calibration views and 10 test views, rendered with
  a Gaussian defocus of 1.5 px, read noise 0.004, shot noise, 8-bit quantisation and JPEG
  compression at quality 85. Boards are detected in the raw images, the sensor is calibrated (all 11
  parameters of the unified model), and the result is scored against the exact rendered geometry.
seed: 5
stages:
  - name: calibration
    type: calibration
    params:
      scene: scenes/calib_room.yaml
      design: designs/paper_stereo_10cm.yaml
      sensor: low
      calibration_views: 20
      test_views: 10
      poses: {distance_m: [0.45, 0.9], zs: [-0.15, 0.45], max_tilt_deg: 35}
      render:
        samples_per_axis: 3
        read_sigma: 0.004
        shot_scale: 0.002
        degradation:
          defocus: {psf: gaussian, centre_px: 1.5, edge_px: 1.5}
          quantize_bits: 8
          jpeg_quality: 85
      table1_points: 150
checks:
  - metric: calibration.detected_fraction
    min: 1.0
    why: "every view is detected (issue 5)"
  - metric: calibration.table1.mean_px
    max: 0.05
    why: "Table 1 analogue on degraded renders: mean projection error at most 0.05 px (paper 0.24 px)"
  - metric: calibration.order_mismatches
    max: 0
    why: "detected corners carry the truth's indices (board frame and order, board.h)"
  - metric: calibration.table2.mean_px
    max: 0.44
    why: "Table 2 protocol on a held-out set: no worse than the paper's real-image figure"
