# Table 4: the graduated rail. Five patterns around a room; the rig moves along x
# from 0 to 600 mm in 100 mm steps (trajectories/rail_steps.yaml). 80 mm squares; distinct inner
# sizes with cols + rows odd (9x6, 8x5, 7x6, 9x4, 6x5; centres as with the former five 8x6
# patterns), so the detector names each by its size and fixes its corner order (multi_board.h).
lighting:
  ambient: 0.75
  directional:
    - {direction: [0.3, 0.2, -1.0], intensity: 0.3, shadows: true}
background: 0.0
objects:
  - name: room
    type: box
    pose: {translation: [0.800000, 0.000000, 1.300000]}
    size: [4.400000, 3.600000, 2.600000]
    material: {texture: {type: noise, feature_size: 0.4, octaves: 5, mean: 0.72, contrast: 0.25, seed: 11}}
  - name: floor
    type: quad
    pose: {translation: [0.800000, 0.000000, 0.002000]}
    size: [4.400000, 3.600000]
    material: {texture: {type: bricks, brick_width: 0.3, brick_height: 0.3, mortar: 0.01, brick_value: 0.5, mortar_value: 0.3, variation: 0.1, seed: 5}}
  - name: pattern1
    type: board
    pose: {translation: [2.995000, -0.720000, 0.600000], rotation: {w: 0.500000000, x: 0.500000000, y: 0.500000000, z: 0.500000000}}
    inner_cols: 9
    inner_rows: 6
    square: 0.08
    margin: 0.05
  - name: pattern2
    type: board
    pose: {translation: [1.280000, 1.795000, 0.590000], rotation: {w: 0.000000000, x: 0.000000000, y: 0.707106781, z: 0.707106781}}
    inner_cols: 8
    inner_rows: 5
    square: 0.08
    margin: 0.05
  - name: pattern3
    type: board
    pose: {translation: [0.040000, 1.795000, 0.600000], rotation: {w: 0.000000000, x: 0.000000000, y: 0.707106781, z: 0.707106781}}
    inner_cols: 7
    inner_rows: 6
    square: 0.08
    margin: 0.05
  - name: pattern4
    type: board
    pose: {translation: [0.280000, -1.795000, 0.630000], rotation: {w: 0.707106781, x: 0.707106781, y: 0.000000000, z: 0.000000000}}
    inner_cols: 9
    inner_rows: 4
    square: 0.08
    margin: 0.05
  - name: pattern5
    type: board
    pose: {translation: [-1.395000, 0.500000, 0.640000], rotation: {w: 0.500000000, x: 0.500000000, y: -0.500000000, z: -0.500000000}}
    inner_cols: 6
    inner_rows: 5
    square: 0.08
    margin: 0.05
