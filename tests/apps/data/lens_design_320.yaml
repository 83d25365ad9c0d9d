# Two wide-angle cameras without a mirror, side by side 12 cm apart (issue 26 part 5; the CLI test
# cli_wide_angle_tests): the unified lens law (xi 1.1, no distortion), a 190-degree field, 320 x 320.
sensor:
  lens: {law: unified, xi: 1.1, fov_deg: 190}
  camera: {focal_px: 160, width: 320, height: 320}
baseline: 0.12
