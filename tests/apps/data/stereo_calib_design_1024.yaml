# The exact unified models and high_from_low of designs/paper_stereo_10cm.yaml (truth.json of a
# render with it): the calibration a perfect stereo-calibrate would give (docs/slam.md).
low:
  xi: 0.9662890545572131
  gamma_u: 347.5705056470345
  gamma_v: -347.5705056470345
  u0: 511.5
  v0: 511.5
  skew: 0
  k: [0, 0, 0, 0, 0]
high:
  xi: 0.9662890545572131
  gamma_u: 347.5705056470345
  gamma_v: -347.5705056470345
  u0: 511.5
  v0: 511.5
  skew: 0
  k: [0, 0, 0, 0, 0]
high_from_low:
  rotation: {w: 1, x: 0, y: 0, z: 0}
  rotation_matrix:
    - [1, 0, 0]
    - [0, 1, 0]
    - [0, 0, 1]
  translation_m: [0, 0, 0.1]
baseline_m: 0.1
