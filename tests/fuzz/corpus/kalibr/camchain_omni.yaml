cam0:
  camera_model: omni
  intrinsics: [0.9662890545572131, 173.78525282351725, 173.78525282351725, 255.5, 255.5]  # xi, fu, fv, pu, pv
  distortion_model: radtan
  distortion_coeffs: [-0.01, 0.002, 0.0001, -0.0002]  # k1, k2, r1, r2
  resolution: [512, 512]
  rostopic: /cam0/image_raw
cam1:
  camera_model: omni
  intrinsics: [0.9661, 274.2, 274.2, 511.5, 511.5]
  distortion_model: radtan
  distortion_coeffs: [0, 0, 0, 0]
  T_cn_cnm1:
  - [1.0, 0.0, 0.0, 0.0]
  - [0.0, 1.0, 0.0, 0.0]
  - [0.0, 0.0, 1.0, 0.1]
  - [0.0, 0.0, 0.0, 1.0]
  resolution: [1024, 1024]
