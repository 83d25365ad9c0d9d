cam0: &c {camera_model: omni, intrinsics: [0.9, 274, 274, 511, 511], distortion_model: radtan, distortion_coeffs: [0, 0, 0, 0], rostopic: *c}
