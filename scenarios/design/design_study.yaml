name: design_study
description: >-
  A design study to run before building a sensor: every combination of 2 baselines, 3 mirror
  shapes, 2 camera resolutions and 2 pixel noise levels (24 designs), with the triangulation error
  at 1, 5 and 10 m of each, and the designs that meet the target "at most 2 % error at 5 m".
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
        - variants:
            - {label: narrow1k, set: {sensor.mirror.a: 0.024, sensor.mirror.b: 0.026, sensor.camera: {focal_px: 1181, width: 1024, height: 1024, principal_point: [511.5, 511.5]}}}
            - {label: paper1k, set: {sensor.mirror.a: 0.0281, sensor.mirror.b: 0.0234, sensor.camera: {focal_px: 1350, width: 1024, height: 1024, principal_point: [511.5, 511.5]}}}
            - {label: wide1k, set: {sensor.mirror.a: 0.036, sensor.mirror.b: 0.018, sensor.camera: {focal_px: 1808, width: 1024, height: 1024, principal_point: [511.5, 511.5]}}}
            - {label: narrow2k, set: {sensor.mirror.a: 0.024, sensor.mirror.b: 0.026, sensor.camera: {focal_px: 2362, width: 2048, height: 2048, principal_point: [1023.5, 1023.5]}}}
            - {label: paper2k, set: {sensor.mirror.a: 0.0281, sensor.mirror.b: 0.0234, sensor.camera: {focal_px: 2700, width: 2048, height: 2048, principal_point: [1023.5, 1023.5]}}}
            - {label: wide2k, set: {sensor.mirror.a: 0.036, sensor.mirror.b: 0.018, sensor.camera: {focal_px: 3616, width: 2048, height: 2048, principal_point: [1023.5, 1023.5]}}}
        - key: noise_px
          values: [0.2, 0.5]
          labels: [n02, n05]
      table: [d1m.optimal_mean_pct, d5m.optimal_mean_pct, d10m.optimal_mean_pct]
      target: {metric: d5m.optimal_mean_pct, max: 2.0, name: "at most 2 % error at 5 m"}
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
