# The ctest form of degradation_sweep.yaml: three of its hardest points in one stage.
# Corner refinement against truth over realistic degradations (issue 12): cv::cornerSubPix in
# the raw image, the gnomonic point-symmetry refinement, and the detector's choice between them
# (per board the smoother grid, corner_refine.h). Each stage sweeps one factor from the base
# (Gaussian defocus 1 px, read noise 0.004, shot noise, 8 bits, boards 0.6 m away facing the
# sensor), one image of six 9 x 6 boards per point.
name: corner_sweep_small
description: >-
  Corner error vs the exact corner pixels on renders of the paper-like sensor (1024 x 1024, 3 x 3
  samples) with one degradation varied at a time: defocus blur sigma 0.5-3 px, read noise,
  JPEG quality 50-95, board distance 0.4-1.5 m, board tilt 0-65 deg, and a last sweep of
  combined degradations (defocus growing toward the rim, vignetting, gamma, JPEG). Starts: the
  truth displaced by 0.7 px. The chosen refinement must be no worse than cornerSubPix's, in
  mean and 95th percentile, at every point.
seed: 3
stages:
  - name: hard
    type: corner_accuracy
    params: &base
      design: designs/paper_stereo_10cm.yaml
      sensor: low
      board: {cols: 9, rows: 6, square: 0.04}
      boards: 6
      distance_m: 0.6
      elevations_deg: [-25, 5]
      tilt_deg: 0
      start_offset_px: 0.7
      render:
        samples_per_axis: 3
        read_sigma: 0.004
        shot_scale: 0.002
        degradation:
          defocus: {psf: gaussian, centre_px: 1.0, edge_px: 1.0}
          quantize_bits: 8
          jpeg_quality: 0
          vignetting: 0.0
          gamma: 1.0
    sweep:
      variants:
        - {label: blur3, set: {render.degradation.defocus.centre_px: 3.0, render.degradation.defocus.edge_px: 3.0}}
        - {label: jpeg50, set: {render.degradation.jpeg_quality: 50}}
        - {label: webcam, set: {render.degradation.defocus.centre_px: 1.2, render.degradation.defocus.edge_px: 2.0, render.degradation.vignetting: 0.4, render.degradation.gamma: 2.2, render.read_sigma: 0.01, render.degradation.jpeg_quality: 70}}
      table: [subpix.mean_px, gnomonic.mean_px, chosen.mean_px, subpix.p95_px, gnomonic.p95_px, chosen.p95_px, chosen_gnomonic_boards]
  # Issue 26: the hardest clean point of degradation_sweep.yaml's mirrors unlike ours: the deep
  # mirror (scenarios/corners/designs/unseen_deep.yaml), boards tilted 60 deg, 8 x 8 samples (at 3 x 3
  # the render's own coverage error is about 0.02 px per corner).
  - name: mirror
    type: corner_accuracy
    params:
      design: scenarios/corners/designs/unseen_deep.yaml
      sensor: low
      board: {cols: 8, rows: 6, square: 0.04}
      boards: 6
      distance_m: 0.6
      elevations_deg: [0, 15]
      tilt_deg: 60
      start_offset_px: 0.7
      render:
        samples_per_axis: 8
        read_sigma: 0.0
        shot_scale: 0.0
        degradation: {quantize_bits: 0}
checks:
  - metric: hard.variants.blur3.chosen_minus_subpix.mean_px
    max: 0.0
    why: "chosen corners no worse than cornerSubPix (mean)"
  - metric: hard.variants.blur3.chosen_minus_subpix.p95_px
    max: 0.0
    why: "chosen corners no worse than cornerSubPix (p95)"
  - metric: hard.variants.jpeg50.chosen_minus_subpix.mean_px
    max: 0.0
    why: "chosen corners no worse than cornerSubPix (mean)"
  - metric: hard.variants.jpeg50.chosen_minus_subpix.p95_px
    max: 0.0
    why: "chosen corners no worse than cornerSubPix (p95)"
  - metric: hard.variants.webcam.chosen_minus_subpix.mean_px
    max: 0.0
    why: "chosen corners no worse than cornerSubPix (mean)"
  - metric: hard.variants.webcam.chosen_minus_subpix.p95_px
    max: 0.0
    why: "chosen corners no worse than cornerSubPix (p95)"
  - metric: mirror.chosen_minus_subpix.mean_px
    max: 0.0
    why: "issue 26: on a mirror unlike ours, chosen corners no worse than cornerSubPix (mean)"
  - metric: mirror.chosen_minus_subpix.p95_px
    max: 0.0
    why: "issue 26: on a mirror unlike ours, chosen corners no worse than cornerSubPix (p95)"
  - metric: mirror.boards_mean.chosen.max_over_median
    max: 2.0
    why: "issue 26: no board's mean error above 2 x the set's median"
  - metric: mirror.boards_mean.chosen.max_px
    max: 0.02
    why: "issue 26: on clean renders every board's mean corner error <= 0.02 px"
