low: &cam {xi: 0.9661, gamma_u: 274.2, gamma_v: -274.2, u0: 511.5, v0: 511.5}
high: *cam
high_from_low: {rotation: {w: 1, x: 0, y: 0, z: 0}, translation_m: [0, 0, -0.1]}
quality: &q {rms_px: 1, self: *q}
