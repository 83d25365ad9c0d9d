kind: poses
frame_rate: 1
poses: &p
  - {translation: [0, 0, 0], rotation: {w: 1, x: 0, y: 0, z: 0}, again: *p}
