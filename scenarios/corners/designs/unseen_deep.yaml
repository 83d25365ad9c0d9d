# A mirror and camera unlike the shipped rigs (issue 26): a deep hyperbola (a = 35 mm, b = 18 mm:
# xi 0.99), a small rim (24 mm) and a long lens (focal 2000 px), 1024 x 1024, the principal point
# off the image centre.
sensor:
  mirror: {a: 0.035, b: 0.018, rim_radius: 0.024}
  camera: {focal_px: 2000, width: 1024, height: 1024, principal_point: [503.0, 520.0]}
  camera_body_radius: 0.012
