# designs/paper_stereo_10cm.yaml at 512 x 512 (focal and principal point halved), for fast CLI tests.
sensor:
  mirror: {a: 0.0281, b: 0.0234, rim_radius: 0.030}
  camera: {focal_px: 675, width: 512, height: 512, principal_point: [255.5, 255.5]}
  camera_body_radius: 0.015
baseline: 0.10
