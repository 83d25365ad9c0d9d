# Table 3's set-up: one checkerboard (9 x 6 inner corners, 40 mm) seen by both sensors of the
# 10 cm rig from several rig poses (scenes/trajectories/stereo_pairs.yaml), giving pairs of images
# for stereo-calibrate. Cols + rows is odd, so the detected corner order is unambiguous.
background: 0.2
lighting: {ambient: 1.0}
objects:
  - name: board
    type: board
    pose: {look_from: [0.6, -0.18, 0.1], look_at: [-1, -0.18, 0.1], up: [0, 0, 1]}
    inner_cols: 9
    inner_rows: 6
    square: 0.04
    margin: 0.04
  - name: floor
    type: quad
    pose: {translation: [0, 0, -0.5]}
    size: [6, 6]
    material: {texture: {type: noise, feature_size: 0.3, seed: 2}}
