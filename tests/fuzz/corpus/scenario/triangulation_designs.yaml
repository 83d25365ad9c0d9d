name: triangulation_designs
description: >-
  Sensor design before building it: the triangulation error of the vertical stereo rig as a
  function of distance, for several baselines, camera resolutions and mirror shapes. Each sweep
  varies one design choice of the paper's sensor (10 cm baseline, mirror a = 28.1 mm,
  b = 23.4 mm, rim 30 mm, 1024 x 1024 camera) and keeps the rest. Pixels: exact projections
  through the real mirrors plus 0.2 px Gaussian noise per axis; the exact unified model and
  relative pose (triangulation isolated); points 10 deg below the horizon, 16 azimuths x 60 draws,
  the same draws for every variant of a sweep. The mirror variants change the focal length so that the rim
  still images at about 492 px from the centre: a flatter mirror (narrow field, rim ray 2 deg
  above the horizon) and a steeper one (wide field, rim ray 45 deg above; paper: 17 deg).
seed: 11
stages:
  - name: baseline
    type: triangulation_distance
    params: &design
      sensor:
        mirror: {a: 0.0281, b: 0.0234, rim_radius: 0.030}
        camera: {focal_px: 1350, width: 1024, height: 1024, principal_point: [511.5, 511.5]}
      baseline: 0.10
      noise_px: 0.2
      distances: [0.5, 1, 2, 5, 10]
      azimuths: 16
      elevation_deg: -10
      trials: 60
    sweep:
      key: baseline
      values: [0.05, 0.10, 0.20, 0.40]
      labels: [b5cm, b10cm, b20cm, b40cm]
      table: [d1m.optimal_mean_pct, d2m.optimal_mean_pct, d5m.optimal_mean_pct, d10m.optimal_mean_pct]
  - name: resolution
    type: triangulation_distance
    params: *design
    sweep:
      key: sensor.camera
      values:
        - {focal_px: 675, width: 512, height: 512, principal_point: [255.5, 255.5]}
        - {focal_px: 1350, width: 1024, height: 1024, principal_point: [511.5, 511.5]}
        - {focal_px: 2700, width: 2048, height: 2048, principal_point: [1023.5, 1023.5]}
      labels: [px512, px1024, px2048]
      table: [d1m.optimal_mean_pct, d2m.optimal_mean_pct, d5m.optimal_mean_pct, d10m.optimal_mean_pct]
  - name: mirror
    type: triangulation_distance
    params: *design
    sweep:
      variants:
        - {label: narrow, set: {sensor.mirror.a: 0.024, sensor.mirror.b: 0.026, sensor.camera.focal_px: 1181}}
        - {label: paper, set: {sensor.mirror.a: 0.0281, sensor.mirror.b: 0.0234, sensor.camera.focal_px: 1350}}
        - {label: wide, set: {sensor.mirror.a: 0.036, sensor.mirror.b: 0.018, sensor.camera.focal_px: 1808}}
      table: [d1m.optimal_mean_pct, d2m.optimal_mean_pct, d5m.optimal_mean_pct, d10m.optimal_mean_pct]
checks:
  - metric: baseline.variants.b10cm.d1m.optimal_mean_pct
    max: 1.0
    why: "the paper's design: about 1 % at 1 m"
  - metric: baseline.variants.b10cm.d10m.optimal_mean_pct
    max: 10.0
    why: "the paper's design: about 10 % at 10 m"
  - metric: baseline.variants.b40cm.d10m.optimal_mean_pct
    max: 5.0
    why: "a 4x longer baseline must cut the error at 10 m well below the 10 cm rig's"
