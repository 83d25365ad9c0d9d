# Table 5: five grids on three walls of a room (front x = 3.5, left y = 2.5, right
# y = -1.5), 1.5 to 3.6 m from the rig at (0, 0, 0.8). 100 mm squares. The grids have distinct
# inner sizes with cols + rows odd (9x6, 8x5, 7x6, 9x4, 6x5; centres as with the former five 8x6
# grids), so the detector names each by its size and fixes its corner order (multi_board.h).
lighting:
  ambient: 0.75
  directional:
    - {direction: [0.3, 0.2, -1.0], intensity: 0.3, shadows: true}
background: 0.0
objects:
  - name: room
    type: box
    pose: {translation: [1.000000, 0.500000, 1.300000]}
    size: [5.000000, 4.000000, 2.600000]
    material: {texture: {type: noise, feature_size: 0.4, octaves: 5, mean: 0.72, contrast: 0.25, seed: 11}}
  - name: floor
    type: quad
    pose: {translation: [1.000000, 0.500000, 0.002000]}
    size: [5.000000, 4.000000]
    material: {texture: {type: bricks, brick_width: 0.3, brick_height: 0.3, mortar: 0.01, brick_value: 0.5, mortar_value: 0.3, variation: 0.1, seed: 5}}
  - name: grid1
    type: board
    pose: {translation: [-0.100000, -1.495000, 0.600000], rotation: {w: 0.707106781, x: 0.707106781, y: 0.000000000, z: 0.000000000}}
    inner_cols: 9
    inner_rows: 6
    square: 0.1
    margin: 0.06
  - name: grid2
    type: board
    pose: {translation: [3.495000, -1.050000, 0.750000], rotation: {w: 0.500000000, x: 0.500000000, y: 0.500000000, z: 0.500000000}}
    inner_cols: 8
    inner_rows: 5
    square: 0.1
    margin: 0.06
  - name: grid3
    type: board
    pose: {translation: [3.495000, 0.800000, 0.700000], rotation: {w: 0.500000000, x: 0.500000000, y: 0.500000000, z: 0.500000000}}
    inner_cols: 7
    inner_rows: 6
    square: 0.1
    margin: 0.06
  - name: grid4
    type: board
    pose: {translation: [1.300000, 2.495000, 0.700000], rotation: {w: 0.000000000, x: 0.000000000, y: 0.707106781, z: 0.707106781}}
    inner_cols: 9
    inner_rows: 4
    square: 0.1
    margin: 0.06
  - name: grid5
    type: board
    pose: {translation: [2.850000, 2.495000, 0.700000], rotation: {w: 0.000000000, x: 0.000000000, y: 0.707106781, z: 0.707106781}}
    inner_cols: 6
    inner_rows: 5
    square: 0.1
    margin: 0.06
