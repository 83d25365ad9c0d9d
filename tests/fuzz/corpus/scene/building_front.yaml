# Section 5.4: a 30 m building front with man-made (bricks, windows, posters, doors) and
# natural (hedges, trees, lawn) texture. The robot drives along it
# (trajectories/facade_drive.yaml), the facade 4 m to its left.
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
    material: {texture: {type: noise, feature_size: 0.5, octaves: 6, mean: 0.4, contrast: 0.5, seed: 21}}
  - name: facade
    type: quad
    pose: {translation: [15, 4.0, 4.0], rpy_deg: [90, 0, 0]}
    size: [32, 8]
    material: {texture: {type: bricks, brick_width: 0.24, brick_height: 0.075, mortar: 0.012, brick_value: 0.5, mortar_value: 0.82, variation: 0.18, seed: 3}}
  - name: window_0_0
    type: quad
    pose: {translation: [1.00, 3.98, 1.60], rpy_deg: [90, 0, 0]}
    size: [1.2, 1.5]
    material: {texture: {type: poster, shape_count: 12, min_size: 0.1, max_size: 0.5, background: 0.15, seed: 100}}
  - name: window_0_1
    type: quad
    pose: {translation: [1.00, 3.98, 4.60], rpy_deg: [90, 0, 0]}
    size: [1.2, 1.5]
    material: {texture: {type: poster, shape_count: 12, min_size: 0.1, max_size: 0.5, background: 0.15, seed: 101}}
  - name: window_1_0
    type: quad
    pose: {translation: [3.50, 3.98, 1.60], rpy_deg: [90, 0, 0]}
    size: [1.2, 1.5]
    material: {texture: {type: poster, shape_count: 12, min_size: 0.1, max_size: 0.5, background: 0.15, seed: 102}}
  - name: window_1_1
    type: quad
    pose: {translation: [3.50, 3.98, 4.60], rpy_deg: [90, 0, 0]}
    size: [1.2, 1.5]
    material: {texture: {type: poster, shape_count: 12, min_size: 0.1, max_size: 0.5, background: 0.15, seed: 103}}
  - name: window_2_0
    type: quad
    pose: {translation: [6.00, 3.98, 1.60], rpy_deg: [90, 0, 0]}
    size: [1.2, 1.5]
    material: {texture: {type: poster, shape_count: 12, min_size: 0.1, max_size: 0.5, background: 0.15, seed: 104}}
  - name: window_2_1
    type: quad
    pose: {translation: [6.00, 3.98, 4.60], rpy_deg: [90, 0, 0]}
    size: [1.2, 1.5]
    material: {texture: {type: poster, shape_count: 12, min_size: 0.1, max_size: 0.5, background: 0.15, seed: 105}}
  - name: window_3_0
    type: quad
    pose: {translation: [8.50, 3.98, 1.60], rpy_deg: [90, 0, 0]}
    size: [1.2, 1.5]
    material: {texture: {type: poster, shape_count: 12, min_size: 0.1, max_size: 0.5, background: 0.15, seed: 106}}
  - name: window_3_1
    type: quad
    pose: {translation: [8.50, 3.98, 4.60], rpy_deg: [90, 0, 0]}
    size: [1.2, 1.5]
    material: {texture: {type: poster, shape_count: 12, min_size: 0.1, max_size: 0.5, background: 0.15, seed: 107}}
  - name: window_4_0
    type: quad
    pose: {translation: [11.00, 3.98, 1.60], rpy_deg: [90, 0, 0]}
    size: [1.2, 1.5]
    material: {texture: {type: poster, shape_count: 12, min_size: 0.1, max_size: 0.5, background: 0.15, seed: 108}}
  - name: window_4_1
    type: quad
    pose: {translation: [11.00, 3.98, 4.60], rpy_deg: [90, 0, 0]}
    size: [1.2, 1.5]
    material: {texture: {type: poster, shape_count: 12, min_size: 0.1, max_size: 0.5, background: 0.15, seed: 109}}
  - name: window_5_0
    type: quad
    pose: {translation: [13.50, 3.98, 1.60], rpy_deg: [90, 0, 0]}
    size: [1.2, 1.5]
    material: {texture: {type: poster, shape_count: 12, min_size: 0.1, max_size: 0.5, background: 0.15, seed: 110}}
  - name: window_5_1
    type: quad
    pose: {translation: [13.50, 3.98, 4.60], rpy_deg: [90, 0, 0]}
    size: [1.2, 1.5]
    material: {texture: {type: poster, shape_count: 12, min_size: 0.1, max_size: 0.5, background: 0.15, seed: 111}}
  - name: window_6_0
    type: quad
    pose: {translation: [16.00, 3.98, 1.60], rpy_deg: [90, 0, 0]}
    size: [1.2, 1.5]
    material: {texture: {type: poster, shape_count: 12, min_size: 0.1, max_size: 0.5, background: 0.15, seed: 112}}
  - name: window_6_1
    type: quad
    pose: {translation: [16.00, 3.98, 4.60], rpy_deg: [90, 0, 0]}
    size: [1.2, 1.5]
    material: {texture: {type: poster, shape_count: 12, min_size: 0.1, max_size: 0.5, background: 0.15, seed: 113}}
  - name: window_7_0
    type: quad
    pose: {translation: [18.50, 3.98, 1.60], rpy_deg: [90, 0, 0]}
    size: [1.2, 1.5]
    material: {texture: {type: poster, shape_count: 12, min_size: 0.1, max_size: 0.5, background: 0.15, seed: 114}}
  - name: window_7_1
    type: quad
    pose: {translation: [18.50, 3.98, 4.60], rpy_deg: [90, 0, 0]}
    size: [1.2, 1.5]
    material: {texture: {type: poster, shape_count: 12, min_size: 0.1, max_size: 0.5, background: 0.15, seed: 115}}
  - name: window_8_0
    type: quad
    pose: {translation: [21.00, 3.98, 1.60], rpy_deg: [90, 0, 0]}
    size: [1.2, 1.5]
    material: {texture: {type: poster, shape_count: 12, min_size: 0.1, max_size: 0.5, background: 0.15, seed: 116}}
  - name: window_8_1
    type: quad
    pose: {translation: [21.00, 3.98, 4.60], rpy_deg: [90, 0, 0]}
    size: [1.2, 1.5]
    material: {texture: {type: poster, shape_count: 12, min_size: 0.1, max_size: 0.5, background: 0.15, seed: 117}}
  - name: window_9_0
    type: quad
    pose: {translation: [23.50, 3.98, 1.60], rpy_deg: [90, 0, 0]}
    size: [1.2, 1.5]
    material: {texture: {type: poster, shape_count: 12, min_size: 0.1, max_size: 0.5, background: 0.15, seed: 118}}
  - name: window_9_1
    type: quad
    pose: {translation: [23.50, 3.98, 4.60], rpy_deg: [90, 0, 0]}
    size: [1.2, 1.5]
    material: {texture: {type: poster, shape_count: 12, min_size: 0.1, max_size: 0.5, background: 0.15, seed: 119}}
  - name: window_10_0
    type: quad
    pose: {translation: [26.00, 3.98, 1.60], rpy_deg: [90, 0, 0]}
    size: [1.2, 1.5]
    material: {texture: {type: poster, shape_count: 12, min_size: 0.1, max_size: 0.5, background: 0.15, seed: 120}}
  - name: window_10_1
    type: quad
    pose: {translation: [26.00, 3.98, 4.60], rpy_deg: [90, 0, 0]}
    size: [1.2, 1.5]
    material: {texture: {type: poster, shape_count: 12, min_size: 0.1, max_size: 0.5, background: 0.15, seed: 121}}
  - name: window_11_0
    type: quad
    pose: {translation: [28.50, 3.98, 1.60], rpy_deg: [90, 0, 0]}
    size: [1.2, 1.5]
    material: {texture: {type: poster, shape_count: 12, min_size: 0.1, max_size: 0.5, background: 0.15, seed: 122}}
  - name: window_11_1
    type: quad
    pose: {translation: [28.50, 3.98, 4.60], rpy_deg: [90, 0, 0]}
    size: [1.2, 1.5]
    material: {texture: {type: poster, shape_count: 12, min_size: 0.1, max_size: 0.5, background: 0.15, seed: 123}}
  - name: poster_0
    type: quad
    pose: {translation: [2.20, 3.97, 1.3], rpy_deg: [90, 0, 0]}
    size: [0.9, 1.2]
    material: {texture: {type: poster, shape_count: 30, min_size: 0.05, max_size: 0.35, background: 0.9, seed: 200}}
  - name: poster_1
    type: quad
    pose: {translation: [9.70, 3.97, 1.3], rpy_deg: [90, 0, 0]}
    size: [0.9, 1.2]
    material: {texture: {type: poster, shape_count: 30, min_size: 0.05, max_size: 0.35, background: 0.9, seed: 201}}
  - name: poster_2
    type: quad
    pose: {translation: [17.20, 3.97, 1.3], rpy_deg: [90, 0, 0]}
    size: [0.9, 1.2]
    material: {texture: {type: poster, shape_count: 30, min_size: 0.05, max_size: 0.35, background: 0.9, seed: 202}}
  - name: poster_3
    type: quad
    pose: {translation: [24.70, 3.97, 1.3], rpy_deg: [90, 0, 0]}
    size: [0.9, 1.2]
    material: {texture: {type: poster, shape_count: 30, min_size: 0.05, max_size: 0.35, background: 0.9, seed: 203}}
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
