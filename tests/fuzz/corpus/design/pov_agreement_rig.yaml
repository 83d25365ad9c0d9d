# One small sensor (the paper's mirror, a 256 x 256 camera at F') for the agreement test.
sensor:
  mirror: {a: 0.0281, b: 0.0234, rim_radius: 0.030}
  camera: {focal_px: 337.5, width: 256, height: 256, principal_point: [127.5, 127.5]}
  camera_body_radius: 0.015
  body_radiance: 0.3
