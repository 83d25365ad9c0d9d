# A calibration checkerboard (9 x 6 inner corners, 40 mm squares) in a textured room, for the
# calibration stage (Tables 1-2): the board stays fixed, the stage generates the rig poses.
background: 0.25
lighting: {ambient: 1.0}
objects:
  - name: board
    type: board
    pose: {translation: [0, 0, 1.2]}
    inner_cols: 9
    inner_rows: 6
    square: 0.04
    margin: 0.04
  - name: floor
    type: quad
    pose: {translation: [0, 0, 0]}
    size: [8, 8]
    material: {texture: {type: noise, feature_size: 0.3, seed: 2}}
  - name: wall
    type: quad
    pose: {translation: [0, 3, 1.5], rpy_deg: [90, 0, 0]}
    size: [8, 3]
    material: {texture: {type: noise, feature_size: 0.2, seed: 3}}
