# Table 3's set-up with a 9 x 7 board (inner corners, 35 mm): cols + rows is even, so the pattern
# looks the same turned by 180 degrees and the detector may number it from either end in each
# image; stereo calibration resolves the order from the pairs' agreement (board_order.h). Otherwise
# as scenes/stereo_pairs_board.yaml.
background: 0.2
lighting: {ambient: 1.0}
objects:
  - name: board
    type: board
    pose: {look_from: [0.6, -0.18, 0.1], look_at: [-1, -0.18, 0.1], up: [0, 0, 1]}
    inner_cols: 9
    inner_rows: 7
    square: 0.035
    margin: 0.035
  - name: floor
    type: quad
    pose: {translation: [0, 0, -0.5]}
    size: [6, 6]
    material: {texture: {type: noise, feature_size: 0.3, seed: 2}}
