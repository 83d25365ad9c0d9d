# Issue 25 part 3: Table 5's triangulation (the 10 cm rig, five grids on three walls) with both
# sensors' cameras displaced off F' and tilted, calibrated (mono and rig) and triangulated with the
# unified model and with the physical (non-central) one.
name: physical_triangulation
description: >-
  Table 5's geometry with a non-central sensor: each sensor calibrated from 40 board views with
  the unified and the physical model, the rig's relative pose from six pairs with each, and the
  five grids' corners (exact pixels) triangulated with each; the 3-D error against the true
  corners, for cameras displaced by 0.5-3 mm and tilted by up to 1 degree. Corner noise 0.02 px,
  the accuracy of omni3d's corners on clean renders (scenarios/corners/degradation_sweep.yaml); at
  0.1 px the mono calibrations' noise hides the unified model's floor except at 3 mm
  (--set triangulation.noise_px=0.1 etc.).
seed: 25
stages:
  - name: triangulation
    type: physical_triangulation
    params:
      mirror: {a: 0.0281, b: 0.0234, rim_radius: 0.03}
      camera: {width: 1024, height: 1024, rim_fill: 0.95}
      board: {cols: 8, rows: 6, square: 0.04}
      views: 40
      noise_px: 0.02
      rim_sigma_px: 0.02
      known_mirror: true
      poses: {distance_m: [0.3, 1.2], zs: [-0.25, 0.7], max_tilt_deg: 35}
      baseline: 0.10
      pair_noise_px: 0.02
      grid_noise_px: 0.0
      pairs: &pairs
        - {cols: 9, rows: 6, square: 0.04, centre: [0.80, 0.00, -0.15]}
        - {cols: 9, rows: 6, square: 0.04, centre: [0.35, 0.65, -0.25]}
        - {cols: 9, rows: 6, square: 0.04, centre: [-0.40, 0.70, -0.05]}
        - {cols: 9, rows: 6, square: 0.04, centre: [-0.85, 0.00, -0.30]}
        - {cols: 9, rows: 6, square: 0.04, centre: [-0.35, -0.70, -0.20]}
        - {cols: 9, rows: 6, square: 0.04, centre: [0.45, -0.60, -0.10]}
      grids: &walls   # scenarios/paper/table5_triangulation.yaml's walls
        - {name: grid1, cols: 9, rows: 6, square: 0.06, centre: [1.8, 0.5, -0.20], facing: [0, 0.5, -0.20]}
        - {name: grid2, cols: 9, rows: 6, square: 0.06, centre: [1.8, -0.7, -0.25], facing: [0, -0.7, -0.25]}
        - {name: grid3, cols: 9, rows: 6, square: 0.06, centre: [0.6, 1.4, -0.20], facing: [0.6, 0, -0.20]}
        - {name: grid4, cols: 9, rows: 6, square: 0.06, centre: [-0.5, 1.4, -0.30], facing: [-0.5, 0, -0.30]}
        - {name: grid5, cols: 9, rows: 6, square: 0.06, centre: [0.4, -1.4, -0.20], facing: [0.4, 0, -0.20]}
      placements:
        - {name: nominal, offset_mm: [0, 0, 0], tilt_deg: [0, 0]}
        - {name: across_0p5mm, offset_mm: [0.5, 0, 0], tilt_deg: [0, 0]}
        - {name: along_1mm, offset_mm: [0, 0, 1], tilt_deg: [0, 0]}
        - {name: across_2mm_along_1mm_tilt_0p5deg, offset_mm: [2, 0, 1], tilt_deg: [0.5, 0]}
        - {name: across_3mm, offset_mm: [3, 0, 0], tilt_deg: [0, 0]}
        - {name: tilt_1deg, offset_mm: [0, 0, 0], tilt_deg: [0.7, 0.7]}
        - {name: across_3mm_tilt_1deg, offset_mm: [2, 2, 1], tilt_deg: [1, 0]}
checks:
  - metric: triangulation.across_3mm.unified_over_physical
    min: 2.0
    why: "issue 25: where the unified model's floor dominates (3 mm across), the physical model triangulates at least 2 times better"
  - metric: triangulation.across_2mm_along_1mm_tilt_0p5deg.unified_over_physical
    min: 2.0
    why: "... and at the issue's placement (2 mm across, 1 mm along, 0.5 degree)"
  - metric: triangulation.across_3mm_tilt_1deg.unified_over_physical
    min: 2.0
    why: "... and displaced and tilted 1 degree"
  - metric: triangulation.nominal.unified_over_physical
    min: 0.8
    max: 1.6
    why: "at F' both models describe the sensor exactly: the errors are the calibrations' noise (the physical fit also sees the rim: 1.3 here)"
  - metric: triangulation.across_3mm.physical.point_mean_mm
    max: 1.0
    why: "with the physical model a displaced camera triangulates the walls as well as one at F' (0.75 mm)"
  - metric: triangulation.across_3mm.physical.failed
    max: 0
    why: "every corner triangulates"
  - metric: triangulation.across_3mm.physical.epipolar_miss_px
    max: 0.05
    why: "the true matches lie on the physical model's (non-central) epipolar curves to the calibrations' noise"
  - metric: triangulation.across_3mm.unified.epipolar_miss_px
    min: 0.1
    why: "... and off the unified model's central curves by its floor"
