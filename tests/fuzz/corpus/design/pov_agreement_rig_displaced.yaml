# The same sensor with the camera displaced and tilted off F' (a broken single viewpoint) and a
# principal point off the image centre.
sensor:
  mirror: {a: 0.0281, b: 0.0234, rim_radius: 0.030}
  camera: {fx: 337.5, fy: 330.0, width: 256, height: 240, principal_point: [131.2, 116.9]}
  placement: {offset: [0.002, -0.0015, 0.003], tilt_deg: [1.0, -0.7, 0.5]}
  camera_body_radius: 0.015
  body_radiance: 0.3
