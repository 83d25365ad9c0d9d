name: table4_rail
description: >-
  Paper Table 4: one sensor moves along a rail in 100 mm steps up to 600 mm in a room with five
  boards; each position's displacement from the first comes from the board poses (stereo
  calibration of the first and the current position). Stage rail_images: on rendered images
  (scenes/rail_five_patterns.yaml along scenes/trajectories/rail_steps.yaml, one sensor,
  noise-free, 3 x 3 samples per pixel, 16-bit), the five boards (distinct sizes) detected in
  each image. Stages rail and rail_noisy: corners as exact projections through the real mirror
  (+ noise), boards placed by the stage itself (no rendering). The estimator uses the exact
  unified model of the design everywhere (calibration isolated).
seed: 4
stages:
  - name: render
    type: render
    params:
      scene: scenes/rail_five_patterns.yaml
      design: designs/paper_mono.yaml
      trajectory: scenes/trajectories/rail_steps.yaml
      samples_per_axis: 3
      bits: "16"
  - name: rail_images
    type: rail_displacement_images
    params:
      render_stage: render
      boards:   # the scene's boards, named by their distinct inner sizes
        - {name: pattern1, cols: 9, rows: 6, square: 0.08}
        - {name: pattern2, cols: 8, rows: 5, square: 0.08}
        - {name: pattern3, cols: 7, rows: 6, square: 0.08}
        - {name: pattern4, cols: 9, rows: 4, square: 0.08}
        - {name: pattern5, cols: 6, rows: 5, square: 0.08}
      sensor: &sensor
        mirror: {a: 0.0281, b: 0.0234, rim_radius: 0.030}
        camera: {focal_px: 1350, width: 1024, height: 1024, principal_point: [511.5, 511.5]}
  - name: rail
    type: rail_displacement
    params:
      sensor: *sensor
      height: 0.0
      direction: [1, 0, 0]
      steps: [0.1, 0.2, 0.3, 0.4, 0.5, 0.6]
      noise_px: 0.0
      boards: &room
        - {cols: 9, rows: 6, square: 0.08, centre: [2.2, 0.6, -0.40], facing: [0, 0.6, -0.40]}
        - {cols: 9, rows: 6, square: 0.08, centre: [2.2, -0.9, -0.30], facing: [0, -0.9, -0.30]}
        - {cols: 9, rows: 6, square: 0.08, centre: [0.3, 1.8, -0.35], facing: [0.3, 0, -0.35]}
        - {cols: 9, rows: 6, square: 0.08, centre: [0.6, -1.8, -0.45], facing: [0.6, 0, -0.45]}
        - {cols: 9, rows: 6, square: 0.08, centre: [-1.6, 0.2, -0.30], facing: [0, 0.2, -0.30]}
  - name: rail_noisy
    type: rail_displacement
    params:
      sensor: *sensor
      height: 0.0
      direction: [1, 0, 0]
      steps: [0.1, 0.2, 0.3, 0.4, 0.5, 0.6]
      noise_px: 0.2
      boards: *room
checks:
  - metric: rail_images.max_error_pct
    max: 0.1
    why: "issue 6: rail displacements within 0.1 % on noise-free renders"
  - metric: rail_images.boards_detected
    min: 35
    why: "all five boards found at each of the seven positions"
  - metric: rail.max_error_pct
    max: 0.1
    why: "issue 6: rail displacements within 0.1 % on noise-free corners"
  - metric: rail_noisy.max_error_pct
    max: 0.9
    why: "with 0.2 px corner noise, within the paper's 0.9 % (real images)"
