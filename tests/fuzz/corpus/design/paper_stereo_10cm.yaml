# A stereo rig close to the paper's sensor (Boutteau et al. 2010, section 5): two identical
# catadioptric sensors, hyperbolic mirrors a = 28.1 mm, b = 23.4 mm (e = 36.6 mm, xi = 0.96),
# rim radius 30 mm, 1024 x 1024 cameras at F' (single viewpoint), stacked 10 cm apart.
sensor:
  mirror: {a: 0.0281, b: 0.0234, rim_radius: 0.030}
  camera: {focal_px: 1350, width: 1024, height: 1024, principal_point: [511.5, 511.5]}
  camera_body_radius: 0.015
baseline: 0.10
