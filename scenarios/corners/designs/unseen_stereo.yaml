# A stereo rig of a mirror and camera unlike the shipped rigs (issue 26, part 3): hyperbolic
# mirrors a = 30 mm, b = 22 mm (xi 0.98), rim 30 mm, 1024 x 1024 cameras of focal 1400 px at F',
# stacked 10 cm apart.
sensor:
  mirror: {a: 0.030, b: 0.022, rim_radius: 0.030}
  camera: {focal_px: 1400, width: 1024, height: 1024, principal_point: [511.5, 511.5]}
  camera_body_radius: 0.015
baseline: 0.10
