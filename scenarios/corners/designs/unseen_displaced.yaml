# A mirror and camera unlike the shipped rigs (issue 26), the camera slightly off the mirror's
# second focus (0.4 mm sideways, 1 mm along the axis, tilted 0.3 deg: no single viewpoint):
# a = 25 mm, b = 27 mm (xi 0.93), rim 32 mm, focal 1150 px, 1024 x 1024.
sensor:
  mirror: {a: 0.025, b: 0.027, rim_radius: 0.032}
  camera: {focal_px: 1150, width: 1024, height: 1024, principal_point: [511.5, 511.5]}
  placement: {offset: [0.0004, 0.0, 0.001], tilt_deg: [0.3, 0.0, 0.0]}
  camera_body_radius: 0.015
