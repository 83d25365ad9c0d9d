camera: &c {xi: 0.9661, gamma_u: 274.2, gamma_v: -274.2, u0: 511.5, v0: 511.5, me: *c}
