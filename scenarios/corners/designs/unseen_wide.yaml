# A mirror and camera unlike the shipped rigs (issue 26): a flatter hyperbola (a = 20 mm,
# b = 30 mm: xi 0.85), a wider rim (36 mm) and a shorter lens (focal 800 px), 1024 x 1024.
sensor:
  mirror: {a: 0.020, b: 0.030, rim_radius: 0.036}
  camera: {focal_px: 800, width: 1024, height: 1024, principal_point: [511.5, 511.5]}
  camera_body_radius: 0.015
