# Issue 23: the building front of scenes/building_front.yaml with little texture: a nearly
# uniform ground (contrast 0.08) and wall (bricks of one shade, mortar close to it), no windows or
# posters; the hedges and trees kept. For the SLAM robustness sweep (scenarios/slam/).
lighting:
  ambient: 0.7
  directional:
    - {direction: [0.4, -0.5, -0.75], intensity: 0.45, shadows: true}
background: 0.85
objects:
  - name: ground
    type: quad
    pose: {translation: [15, 0, 0]}
    size: [60, 40]
    material: {texture: {type: noise, feature_size: 0.5, octaves: 6, mean: 0.4, contrast: 0.08, seed: 21}}
  - name: facade
    type: quad
    pose: {translation: [15, 4.0, 4.0], rpy_deg: [90, 0, 0]}
    size: [32, 8]
    material: {texture: {type: bricks, brick_width: 0.24, brick_height: 0.075, mortar: 0.012, brick_value: 0.5, mortar_value: 0.56, variation: 0.03, seed: 3}}
  - name: hedge_0
    type: box
    pose: {translation: [1.72, -3.5, 0.5]}
    size: [2.23, 0.8, 1.0]
    material: {texture: {type: noise, feature_size: 0.08, octaves: 5, mean: 0.35, contrast: 0.6, seed: 300}}
  - name: hedge_1
    type: box
    pose: {translation: [7.24, -3.5, 0.5]}
    size: [2.11, 0.8, 1.0]
    material: {texture: {type: noise, feature_size: 0.08, octaves: 5, mean: 0.35, contrast: 0.6, seed: 301}}
  - name: hedge_2
    type: box
    pose: {translation: [12.06, -3.5, 0.5]}
    size: [2.55, 0.8, 1.0]
    material: {texture: {type: noise, feature_size: 0.08, octaves: 5, mean: 0.35, contrast: 0.6, seed: 302}}
  - name: hedge_3
    type: box
    pose: {translation: [16.29, -3.5, 0.5]}
    size: [2.76, 0.8, 1.0]
    material: {texture: {type: noise, feature_size: 0.08, octaves: 5, mean: 0.35, contrast: 0.6, seed: 303}}
  - name: hedge_4
    type: box
    pose: {translation: [21.26, -3.5, 0.5]}
    size: [2.65, 0.8, 1.0]
    material: {texture: {type: noise, feature_size: 0.08, octaves: 5, mean: 0.35, contrast: 0.6, seed: 304}}
  - name: hedge_5
    type: box
    pose: {translation: [26.31, -3.5, 0.5]}
    size: [2.14, 0.8, 1.0]
    material: {texture: {type: noise, feature_size: 0.08, octaves: 5, mean: 0.35, contrast: 0.6, seed: 305}}
  - name: trunk_0
    type: box
    pose: {translation: [4.35, -5.5, 1.5]}
    size: [0.3, 0.3, 3.0]
    material: {texture: {type: noise, feature_size: 0.05, octaves: 4, mean: 0.3, contrast: 0.5, seed: 400}}
  - name: crown_0
    type: box
    pose: {translation: [4.35, -5.5, 3.8], rpy_deg: [0, 0, 74.4]}
    size: [2.2, 2.2, 1.8]
    material: {texture: {type: noise, feature_size: 0.12, octaves: 6, mean: 0.4, contrast: 0.7, seed: 500}}
  - name: trunk_1
    type: box
    pose: {translation: [9.75, -5.5, 1.5]}
    size: [0.3, 0.3, 3.0]
    material: {texture: {type: noise, feature_size: 0.05, octaves: 4, mean: 0.3, contrast: 0.5, seed: 401}}
  - name: crown_1
    type: box
    pose: {translation: [9.75, -5.5, 3.8], rpy_deg: [0, 0, 20.1]}
    size: [2.2, 2.2, 1.8]
    material: {texture: {type: noise, feature_size: 0.12, octaves: 6, mean: 0.4, contrast: 0.7, seed: 501}}
  - name: trunk_2
    type: box
    pose: {translation: [16.75, -5.5, 1.5]}
    size: [0.3, 0.3, 3.0]
    material: {texture: {type: noise, feature_size: 0.05, octaves: 4, mean: 0.3, contrast: 0.5, seed: 402}}
  - name: crown_2
    type: box
    pose: {translation: [16.75, -5.5, 3.8], rpy_deg: [0, 0, 85.3]}
    size: [2.2, 2.2, 1.8]
    material: {texture: {type: noise, feature_size: 0.12, octaves: 6, mean: 0.4, contrast: 0.7, seed: 502}}
  - name: trunk_3
    type: box
    pose: {translation: [22.65, -5.5, 1.5]}
    size: [0.3, 0.3, 3.0]
    material: {texture: {type: noise, feature_size: 0.05, octaves: 4, mean: 0.3, contrast: 0.5, seed: 403}}
  - name: crown_3
    type: box
    pose: {translation: [22.65, -5.5, 3.8], rpy_deg: [0, 0, 35.7]}
    size: [2.2, 2.2, 1.8]
    material: {texture: {type: noise, feature_size: 0.12, octaves: 6, mean: 0.4, contrast: 0.7, seed: 503}}
  - name: trunk_4
    type: box
    pose: {translation: [29.45, -5.5, 1.5]}
    size: [0.3, 0.3, 3.0]
    material: {texture: {type: noise, feature_size: 0.05, octaves: 4, mean: 0.3, contrast: 0.5, seed: 404}}
  - name: crown_4
    type: box
    pose: {translation: [29.45, -5.5, 3.8], rpy_deg: [0, 0, 4.2]}
    size: [2.2, 2.2, 1.8]
    material: {texture: {type: noise, feature_size: 0.12, octaves: 6, mean: 0.4, contrast: 0.7, seed: 504}}
