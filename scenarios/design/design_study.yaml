name: design_study
description: >-
  A design study to run before building a sensor: every combination of 2 baselines, 3 mirror
  shapes, 2 camera resolutions and 2 pixel noise levels (24 designs), with the triangulation error
  at 1, 5 and 10 m of each, and the designs that meet the target "at most 2 % error at 5 m";
  and the Table 1 calibration error of each sensor (mirror x resolution x noise: the baseline does
  not change one sensor's calibration), 10 board views per design; then the answer to the target
  "at most 2 % error at 5 m at every azimuth and at most 0.05 px calibration error": the designs
  that meet it and the Pareto front of baseline x mirror x resolution against its two figures.
  Pixels: exact projections through the real mirrors plus Gaussian noise per axis; the exact
  unified model and relative pose (triangulation isolated); points 10 deg below the horizon, 16
  azimuths x 40 draws, the same draws for every design. The mirror shapes are those of
  triangulation_designs.yaml (the focal length keeps the rim at about 492 px from the centre of a
  1024 px image, 984 px of a 2048 px one).
seed: 11
stages:
  - name: designs
    type: triangulation_distance
    params:
      sensor:
        mirror: {a: 0.0281, b: 0.0234, rim_radius: 0.030}
        camera: {focal_px: 1350, width: 1024, height: 1024, principal_point: [511.5, 511.5]}
      baseline: 0.10
      noise_px: 0.2
      distances: [1, 5, 10]
      azimuths: 16
      elevation_deg: -10
      trials: 40
    sweep:
      product:
        - key: baseline
          values: [0.10, 0.20]
          labels: [b10cm, b20cm]
        - &sensors
          variants: &sensor_list
            - {label: narrow1k, set: {sensor.mirror.a: 0.024, sensor.mirror.b: 0.026, sensor.camera: {focal_px: 1181, width: 1024, height: 1024, principal_point: [511.5, 511.5]}}}
            - {label: paper1k, set: {sensor.mirror.a: 0.0281, sensor.mirror.b: 0.0234, sensor.camera: {focal_px: 1350, width: 1024, height: 1024, principal_point: [511.5, 511.5]}}}
            - {label: wide1k, set: {sensor.mirror.a: 0.036, sensor.mirror.b: 0.018, sensor.camera: {focal_px: 1808, width: 1024, height: 1024, principal_point: [511.5, 511.5]}}}
            - {label: narrow2k, set: {sensor.mirror.a: 0.024, sensor.mirror.b: 0.026, sensor.camera: {focal_px: 2362, width: 2048, height: 2048, principal_point: [1023.5, 1023.5]}}}
            - {label: paper2k, set: {sensor.mirror.a: 0.0281, sensor.mirror.b: 0.0234, sensor.camera: {focal_px: 2700, width: 2048, height: 2048, principal_point: [1023.5, 1023.5]}}}
            - {label: wide2k, set: {sensor.mirror.a: 0.036, sensor.mirror.b: 0.018, sensor.camera: {focal_px: 3616, width: 2048, height: 2048, principal_point: [1023.5, 1023.5]}}}
        - &noise
          key: noise_px
          values: [0.2, 0.5]
          labels: [n02, n05]
      table: [d1m.optimal_mean_pct, d5m.optimal_mean_pct, d10m.optimal_mean_pct]
      target: {metric: d5m.optimal_mean_pct, max: 2.0, name: "at most 2 % error at 5 m"}
  - name: calibration
    type: calibration_projections
    params:
      sensor:
        mirror: {a: 0.0281, b: 0.0234, rim_radius: 0.030}
        camera: {focal_px: 1350, width: 1024, height: 1024, principal_point: [511.5, 511.5]}
      noise_px: 0.2
      board: {cols: 9, rows: 6, square: 0.04}
      calibration_views: 10
      poses: {distance_m: [0.45, 0.9], zs: [-0.15, 0.45], max_tilt_deg: 35}
      table1_points: 150
    sweep:
      product: [*sensors, *noise]
      table: [table1.mean_px, table1.std_px, rms_px]
  # Issue 25 part 4: the tolerances of each sensor's camera placement for a target projection
  # error: how far from F' (across, along the axis) and how much tilted the camera may be before
  # the unified model's floor exceeds the target, the model in the true sensor frame
  # (mirror_fidelity's floor). With the model's frame fitted too (what a calibration reaches):
  # scenarios/design/design_tolerances.yaml.
  - name: tolerances
    type: design_tolerances
    params:
      sensor:
        mirror: {a: 0.0281, b: 0.0234, rim_radius: 0.030}
        camera: {focal_px: 1350, width: 1024, height: 1024, principal_point: [511.5, 511.5]}
      grid: {radial: 8, azimuthal: 16, inner_radius_fraction: 0.1}
      distances_m: [1, 10]
      targets_px: [0.05, 0.25]
      max_offset_mm: 10
      max_tilt_deg: 5
      frames: [fixed]
      steps: 7
    sweep:
      variants: *sensor_list
      table: [t0p05px.frame_fixed.across_mm, t0p05px.frame_fixed.along_mm, t0p05px.frame_fixed.tilt_deg, t0p25px.frame_fixed.across_mm, t0p25px.frame_fixed.along_mm, t0p25px.frame_fixed.tilt_deg]
  # The answer to a target of two figures: the designs that meet both, and the Pareto front of
  # baseline x mirror x resolution (smaller baseline and image width are better) against them,
  # per noise level. It reads the two sweeps' results only (a Slurm merge computes it too).
  - name: answer
    type: design_answer
    params:
      designs: designs
      figures:
        - {name: "triangulation error at 5 m, worst azimuth (%)", stage: designs, metric: d5m.optimal_worst_azimuth_pct, max: 2.0}
        - {name: "calibration error (px)", stage: calibration, metric: table1.mean_px, max: 0.05}
      parameters:
        - {name: "baseline (m)", key: baseline, minimise: true}
        - {name: "mirror a (m)", key: sensor.mirror.a}
        - {name: "mirror b (m)", key: sensor.mirror.b}
        - {name: "image width (px)", key: sensor.camera.width, minimise: true}
      conditions: [n02, n05]
checks:
  - metric: designs.meeting_target
    min: 1
    why: "some design meets the target"
  - metric: designs.target_met.b10cm_paper1k_n02
    max: 0
    why: "the paper's design (3.9 % at 5 m) does not"
  - metric: designs.variants.b20cm_paper2k_n02.d5m.optimal_mean_pct
    max: 1.5
    why: "twice the baseline and twice the resolution quarter the error"
  - metric: calibration.variants.paper1k_n05.table1.mean_px
    max: 0.24
    why: "Table 1: the paper's sensor at 0.5 px noise calibrates below the paper's 0.24 px"
  - metric: tolerances.variants.paper1k.t0p05px.frame_fixed.across_mm
    min: 0.025
    max: 0.045
    why: "issue 25: mirror_fidelity's refit floor grows by 0.146 px per 0.1 mm across: 0.05 px allows about 0.034 mm"
  - metric: tolerances.variants.paper2k.t0p05px.frame_fixed.across_mm
    max: 0.025
    why: "twice the pixels per radian, half the tolerance in millimetres"
  - metric: tolerances.variants.paper1k.t0p25px.frame_fixed.tilt_deg
    min: 0.6
    max: 1.2
    why: "mirror_fidelity: a 0.5 degree tilt costs 0.14 px, 1 degree 0.28 px"
  - metric: tolerances.variants.paper1k.t0p05px.frame_fixed.along_mm
    min: 1.0
    why: "along the axis the central model absorbs millimetres (mirror_fidelity: 0.025 px at 2 mm)"
