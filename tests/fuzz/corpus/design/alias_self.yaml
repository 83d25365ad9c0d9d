sensor: &s
  mirror: {a: 0.0281, b: 0.0234, rim_radius: 0.030}
  camera: {focal_px: 1350, width: 1024, height: 1024, principal_point: [511.5, 511.5]}
  self: *s
