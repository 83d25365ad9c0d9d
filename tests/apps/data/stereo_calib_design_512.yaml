# The exact unified models and high_from_low of designs/paper_stereo_10cm_512.yaml (truth.json of a
# render with it): the calibration a perfect stereo-calibrate would give.
low:
  xi: 0.9662890545572131
  gamma_u: 173.78525282351725
  gamma_v: -173.78525282351725
  u0: 255.5
  v0: 255.5
  skew: 0
  k: [0, 0, 0, 0, 0]
high:
  xi: 0.9662890545572131
  gamma_u: 173.78525282351725
  gamma_v: -173.78525282351725
  u0: 255.5
  v0: 255.5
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
