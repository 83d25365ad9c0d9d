# One sensor of designs/paper_stereo_10cm.yaml alone (paper Table 4: one sensor moves along the
# rail): hyperbolic mirror a = 28.1 mm, b = 23.4 mm, rim radius 30 mm, 1024 x 1024 camera at F'.
sensor:
  mirror: {a: 0.0281, b: 0.0234, rim_radius: 0.030}
  camera: {focal_px: 1350, width: 1024, height: 1024, principal_point: [511.5, 511.5]}
  camera_body_radius: 0.015
