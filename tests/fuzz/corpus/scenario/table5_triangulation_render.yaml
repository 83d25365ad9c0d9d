name: table5_triangulation_render
description: >-
  Paper Table 5 on rendered images: the 10 cm rig (designs/paper_stereo_10cm.yaml) in a room with
  five grids of distinct sizes on three walls (scenes/room_five_grids.yaml, one static pose);
  the five grids are detected in both images (omni3d_board, several per image, named by their
  inner size), their corners matched by grid and corner index, triangulated with the DESIGN rig
  (the exact unified model of the sensors and the design 10 cm baseline: triangulation
  isolated from calibration) and scored against the true wall planes. Noise-free renders, 16-bit,
  8 x 8 samples per pixel: the figures are limited by the corners' accuracy (mean 0.033 px at
  8 x 8; 0.10 px at 2 x 2 samples, where grids 2-5 are 12-58 mm), and at 2.7-3.7 m with a 10 cm
  vertical baseline 0.03 px is already ~3-15 mm; grid 2 passes by a hair (15.523 mm). In ctest
  (e2e.table5_triangulation_render, ~20 s on one thread with the faster renderer of issue 4).
seed: 5
stages:
  - name: render
    type: render
    params:
      scene: scenes/room_five_grids.yaml
      design: designs/paper_stereo_10cm.yaml
      trajectory: scenes/trajectories/room_static.yaml
      samples_per_axis: 8
      bits: "16"
  - name: grids_images
    type: triangulation_grids_images
    params:
      render_stage: render
      sensor:
        mirror: {a: 0.0281, b: 0.0234, rim_radius: 0.030}
        camera: {focal_px: 1350, width: 1024, height: 1024, principal_point: [511.5, 511.5]}
      baseline: 0.10
      grids:   # the scene's grids, in the paper's order, named by their distinct inner sizes
        - {name: grid1, cols: 9, rows: 6, square: 0.1}
        - {name: grid2, cols: 8, rows: 5, square: 0.1}
        - {name: grid3, cols: 7, rows: 6, square: 0.1}
        - {name: grid4, cols: 9, rows: 4, square: 0.1}
        - {name: grid5, cols: 6, rows: 5, square: 0.1}
checks:
  - metric: grids_images.grids_found
    min: 5
    why: "every grid found in both images"
  - metric: grids_images.grids.grid1.plane_mean_mm
    max: 5.843
    why: "issue 6: below the paper's mean error on grid 1 (5.843 mm) on noise-free renders"
  - metric: grids_images.grids.grid2.plane_mean_mm
    max: 15.529
    why: "issue 6: below the paper's mean error on grid 2 (15.529 mm) on noise-free renders"
  - metric: grids_images.grids.grid3.plane_mean_mm
    max: 13.182
    why: "issue 6: below the paper's mean error on grid 3 (13.182 mm) on noise-free renders"
  - metric: grids_images.grids.grid4.plane_mean_mm
    max: 3.794
    why: "issue 6: below the paper's mean error on grid 4 (3.794 mm) on noise-free renders"
  - metric: grids_images.grids.grid5.plane_mean_mm
    max: 12.872
    why: "issue 6: below the paper's mean error on grid 5 (12.872 mm) on noise-free renders"
