# omni3d stereo rig: x_in_high = high_from_low * x_in_low (metres, radians, pixels)
low:
  xi: 0.9662890545572131
  gamma_u: 173.78525282351725
  gamma_v: -173.78525282351725
  u0: 255.5
  v0: 255.5
  skew: 0
  k: [0, 0, 0, 0, 0]
high:
  xi: 0.9661
  gamma_u: 174.1
  gamma_v: -174.0
  u0: 255.0
  v0: 256.0
  skew: 0.0001
  k: [0.001, -0.0002, 0.0001, 0.00005, 0]
high_from_low:
  rotation: {w: 1, x: 0, y: 0, z: 0}
  rotation_matrix:
    - [1, 0, 0]
    - [0, 1, 0]
    - [0, 0, 1]
  translation_m: [0, 0, -0.1]
baseline_m: 0.1
quality: {rms_px: 0.1, rms_px_low: 0.1, rms_px_high: 0.1, corners_per_image: 54, views: 3, closed_form_rms_m: 0.001}
std_dev:
  available: true
  translation_m: [0.0001, 0.0001, 0.0002]
  rotation_rad: [0.0001, 0.0001, 0.0001]
  baseline_m: 0.0002
  low: {xi: 0.001, gamma_u: 0.1, gamma_v: 0.1, u0: 0.1, v0: 0.1, skew: 0, k1: 0, k2: 0, k3: 0, k4: 0, k5: 0}
  high: {xi: 0.001, gamma_u: 0.1, gamma_v: 0.1, u0: 0.1, v0: 0.1, skew: 0, k1: 0, k2: 0, k3: 0, k4: 0, k5: 0}
