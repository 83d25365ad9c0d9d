# The fast form of scenarios/design/design_study.yaml for ctest's Slurm test
# (tests/e2e/slurm_sweep_test.sh): the same stages on 4 + 2 designs and fewer draws, seconds in all.
name: design_study_fast
description: >-
  The design study's two sweeps on 2 baselines x 2 mirrors (triangulation at 1, 5 and 10 m, 8
  azimuths x 5 draws) and the same 2 sensors' Table 1 calibration (4 board views).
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
      azimuths: 8
      elevation_deg: -10
      trials: 5
    sweep:
      product:
        - key: baseline
          values: [0.10, 0.20]
          labels: [b10cm, b20cm]
        - variants: &sensors
            - {label: paper1k, set: {sensor.mirror.a: 0.0281, sensor.mirror.b: 0.0234, sensor.camera: {focal_px: 1350, width: 1024, height: 1024, principal_point: [511.5, 511.5]}}}
            - {label: wide1k, set: {sensor.mirror.a: 0.036, sensor.mirror.b: 0.018, sensor.camera: {focal_px: 1808, width: 1024, height: 1024, principal_point: [511.5, 511.5]}}}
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
      calibration_views: 4
      table1_points: 100
    sweep:
      variants: *sensors
      table: [table1.mean_px, table1.std_px, rms_px]
  - name: answer
    type: design_answer
    params:
      designs: designs
      figures:
        - {name: "triangulation error at 5 m, worst azimuth (%)", stage: designs, metric: d5m.optimal_worst_azimuth_pct, max: 2.0}
        - {name: "calibration error (px)", stage: calibration, metric: table1.mean_px, max: 0.05}
      parameters:
        - {name: "baseline (m)", key: baseline, minimise: true}
        - {name: "image width (px)", key: sensor.camera.width, minimise: true}
