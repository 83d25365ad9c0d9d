camera:
  xi: 0.9661
  gamma_u: 274.2
  gamma_v: -274.2
  u0: 511.5
  v0: 511.5
  skew: 0
  k: [0.001, -0.0002, 0.0001, 0.00005, 0]
image_width: 1024
image_height: 1024
rms_px: 0.12
std: {xi: 0.001, gamma_u: 0.2, gamma_v: 0.2, u0: 0.1, v0: 0.1, skew: 0, k: [0, 0, 0, 0, .nan]}
images_used:
  - {image: a.png, rms_px: 0.1}
images_rejected:
  - {image: b.png, reason: "no board"}
