# A small room for the omni3d / POV-Ray agreement test: every kind of object and texture the
# export supports, ambient plus two directional lights (one with shadows), two boards.
background: 0.1
lighting:
  ambient: 0.45
  directional:
    - {direction: [0.4, 0.3, -1.0], intensity: 0.5, shadows: true}
    - {direction: [-1.0, 0.4, -0.3], intensity: 0.2, shadows: false}
objects:
  - name: room
    type: box
    pose: {translation: [0, 0, 0.4]}
    size: [3.0, 3.0, 2.2]
    material: {albedo: 0.9, texture: {type: noise, feature_size: 0.25, octaves: 3, seed: 5}}
  - name: board_west
    type: board
    pose: {look_from: [-0.42, -0.16, -0.22], look_at: [0.58, -0.16, -0.32], up: [0, 0, 1]}
    inner_cols: 7
    inner_rows: 5
    square: 0.045
    margin: 0.03
  - name: board_east
    type: board
    pose: {look_from: [0.40, 0.18, -0.20], look_at: [-0.60, 0.14, -0.35], up: [0, 0, 1]}
    inner_cols: 7
    inner_rows: 5
    square: 0.045
    margin: 0.03
  - name: bricks
    type: quad
    pose: {look_from: [0, 1.45, 0.0], look_at: [0, 0, 0.0], up: [0, 0, 1]}
    size: [2.0, 1.2]
    material: {texture: {type: bricks, brick_width: 0.22, brick_height: 0.07, mortar: 0.012}}
  - name: poster
    type: quad
    pose: {look_from: [0, -1.45, 0.0], look_at: [0, 0, 0.0], up: [0, 0, 1]}
    size: [1.6, 1.0]
    material: {texture: {type: poster, shape_count: 25, min_size: 0.08, max_size: 0.3, seed: 3}}
  - name: crate
    type: box
    pose: {translation: [0.6, -0.6, -0.5]}
    size: [0.3, 0.3, 0.4]
    material: {texture: {type: constant, value: 0.7}}
