name: table5_grids_detection
description: >-
  The CI run of scenarios/paper/table5_triangulation_render.yaml's pipeline (same scene, rig and
  stages) at 2 x 2 samples per pixel so that it stays fast: every grid must be detected in both
  images with its corners close to the exact pixels. Its plane errors are NOT the Table 5 figure
  (too few samples per pixel: 2-58 mm); only the nearest grid is held to the paper's value.
seed: 5
stages:
  - name: render
    type: render
    params:
      scene: scenes/room_five_grids.yaml
      design: designs/paper_stereo_10cm.yaml
      trajectory: scenes/trajectories/room_static.yaml
      samples_per_axis: 2
      bits: "16"
  - name: grids_images
    type: triangulation_grids_images
    params:
      render_stage: render
      sensor:
        mirror: {a: 0.0281, b: 0.0234, rim_radius: 0.030}
        camera: {focal_px: 1350, width: 1024, height: 1024, principal_point: [511.5, 511.5]}
      baseline: 0.10
      grids:
        - {name: grid1, cols: 9, rows: 6, square: 0.1}
        - {name: grid2, cols: 8, rows: 5, square: 0.1}
        - {name: grid3, cols: 7, rows: 6, square: 0.1}
        - {name: grid4, cols: 9, rows: 4, square: 0.1}
        - {name: grid5, cols: 6, rows: 5, square: 0.1}
checks:
  - metric: grids_images.grids_found
    min: 5
    why: "every grid found in both images, named by its size"
  - metric: grids_images.corner_error_max_px
    max: 0.5
    why: "right identity and order: a wrong one puts corners pixels away"
  - metric: grids_images.grids.grid1.plane_mean_mm
    max: 5.843
    why: "the nearest grid (1.6 m) meets the paper's grid 1 value even at 2 x 2 samples"
