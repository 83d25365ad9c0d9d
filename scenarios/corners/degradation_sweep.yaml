# Corner refinement against truth over realistic degradations (issue 12): cv::cornerSubPix in
# the raw image, the gnomonic point-symmetry refinement, the detector's default (the gnomonic grid
# since issue 26) and the former default (per board the smoother grid, corner_refine.h); the
# mirror_* stages: clean renders of mirrors and cameras unlike ours (scenarios/corners/designs/), at
# 8 x 8 samples per pixel: at 3 x 3 the render's own pixel coverage is off by about 0.02 px per
# corner (stage render_samples: mirror_wide t00 at 3 to 8 samples per axis), the size of the
# 0.02 px goal itself.
# Each other stage sweeps one factor from the base (Gaussian defocus 1 px, read noise 0.004, shot
# noise, 8 bits, boards 0.6 m away facing the sensor), one image of six 9 x 6 boards per point.
name: corner_degradation_sweep
description: >-
  Corner error vs the exact corner pixels on renders of the paper-like sensor (1024 x 1024, 3 x 3
  samples) with one degradation varied at a time: defocus blur sigma 0.5-3 px, read noise,
  JPEG quality 50-95, board distance 0.4-1.5 m, board tilt 0-65 deg, and a last sweep of
  combined degradations (defocus growing toward the rim, vignetting, gamma, JPEG), chromatic
  aberration (lateral and axial colour of a colour camera read as grey). Starts: the
  truth displaced by 0.7 px. Then three mirrors and cameras unlike the paper's (other a, b, rim,
  focal length, a displaced camera), clean renders (8 x 8 samples) of an 8 x 6 board at tilts
  0-60 deg, near the rim and at 1 m. The chosen refinement must be no worse than cornerSubPix's, in mean and 95th
  percentile, at every point; on the mirrors no board's mean error above 0.02 px or 2 x the
  median board's.
seed: 3
stages:
  - name: blur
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
          chromatic: {lateral_px: 0.0, axial_px: 0.0}
          quantize_bits: 8
          jpeg_quality: 0
          vignetting: 0.0
          gamma: 1.0
    sweep:
      variants:
        - {label: s05, set: {render.degradation.defocus.centre_px: 0.5, render.degradation.defocus.edge_px: 0.5}}
        - {label: s10, set: {render.degradation.defocus.centre_px: 1.0, render.degradation.defocus.edge_px: 1.0}}
        - {label: s15, set: {render.degradation.defocus.centre_px: 1.5, render.degradation.defocus.edge_px: 1.5}}
        - {label: s20, set: {render.degradation.defocus.centre_px: 2.0, render.degradation.defocus.edge_px: 2.0}}
        - {label: s30, set: {render.degradation.defocus.centre_px: 3.0, render.degradation.defocus.edge_px: 3.0}}
      table: [subpix.mean_px, gnomonic.mean_px, chosen.mean_px, subpix.p95_px, gnomonic.p95_px, chosen.p95_px, chosen_gnomonic_boards]
  - name: noise
    type: corner_accuracy
    params: *base
    sweep:
      key: render.read_sigma
      values: [0.002, 0.005, 0.01, 0.02]
      labels: [n002, n005, n010, n020]
      table: [subpix.mean_px, gnomonic.mean_px, chosen.mean_px, subpix.p95_px, gnomonic.p95_px, chosen.p95_px, chosen_gnomonic_boards]
  - name: jpeg
    type: corner_accuracy
    params: *base
    sweep:
      key: render.degradation.jpeg_quality
      values: [50, 65, 80, 95]
      labels: [q50, q65, q80, q95]
      table: [subpix.mean_px, gnomonic.mean_px, chosen.mean_px, subpix.p95_px, gnomonic.p95_px, chosen.p95_px, chosen_gnomonic_boards]
  - name: distance
    type: corner_accuracy
    params: *base
    sweep:
      key: distance_m
      values: [0.4, 0.6, 1.0, 1.5]
      labels: [d04, d06, d10, d15]
      table: [subpix.mean_px, gnomonic.mean_px, chosen.mean_px, subpix.p95_px, gnomonic.p95_px, chosen.p95_px, chosen_gnomonic_boards]
  - name: tilt
    type: corner_accuracy
    params: *base
    sweep:
      key: tilt_deg
      values: [0, 30, 50, 65]
      labels: [t00, t30, t50, t65]
      table: [subpix.mean_px, gnomonic.mean_px, chosen.mean_px, subpix.p95_px, gnomonic.p95_px, chosen.p95_px, chosen_gnomonic_boards]
  - name: combined
    type: corner_accuracy
    params: *base
    sweep:
      variants:
        - {label: radial_defocus, set: {render.degradation.defocus.centre_px: 0.8, render.degradation.defocus.edge_px: 2.5}}
        - {label: disc_defocus, set: {render.degradation.defocus.psf: disc, render.degradation.defocus.centre_px: 2.0, render.degradation.defocus.edge_px: 2.0}}
        - {label: vignetting_gamma, set: {render.degradation.vignetting: 0.5, render.degradation.gamma: 2.2}}
        - {label: table1_degraded, set: {render.degradation.defocus.centre_px: 1.5, render.degradation.defocus.edge_px: 1.5, render.degradation.jpeg_quality: 85}}
        - {label: webcam, set: {render.degradation.defocus.centre_px: 1.2, render.degradation.defocus.edge_px: 2.0, render.degradation.vignetting: 0.4, render.degradation.gamma: 2.2, render.read_sigma: 0.01, render.degradation.jpeg_quality: 70}}
      table: [subpix.mean_px, gnomonic.mean_px, chosen.mean_px, subpix.p95_px, gnomonic.p95_px, chosen.p95_px, chosen_gnomonic_boards]
  # Issue 26, part 4: chromatic aberration of a colour camera read as grey (sim/README.md): lateral
  # colour (red out and blue in by lateral_px at rho = 1) and axial colour (red's and blue's
  # defocus axial_px larger than green's), on the base's 1 px defocus and noise.
  - name: chromatic
    type: corner_accuracy
    params: *base
    sweep:
      variants:
        - {label: lat05, set: {render.degradation.chromatic.lateral_px: 0.5}}
        - {label: lat10, set: {render.degradation.chromatic.lateral_px: 1.0}}
        - {label: lat20, set: {render.degradation.chromatic.lateral_px: 2.0}}
        - {label: ax05, set: {render.degradation.chromatic.axial_px: 0.5}}
        - {label: ax10, set: {render.degradation.chromatic.axial_px: 1.0}}
        - {label: lat10_ax05, set: {render.degradation.chromatic.lateral_px: 1.0, render.degradation.chromatic.axial_px: 0.5}}
      table: [subpix.mean_px, gnomonic.mean_px, chosen.mean_px, subpix.p95_px, gnomonic.p95_px, chosen.p95_px, chosen_gnomonic_boards]
  # Issue 26: flatter mirror (a 20 mm, b 30 mm), wide rim, focal 800 px. Clean renders (8 x 8 samples, no blur, no noise, float pixels) of an
  # 8 x 6 board at several tilts, distances and near the rim.
  - name: mirror_wide
    type: corner_accuracy
    params:
      design: scenarios/corners/designs/unseen_wide.yaml
      sensor: low
      board: {cols: 8, rows: 6, square: 0.04}
      boards: 6
      distance_m: 0.6
      elevations_deg: [-30, -45]
      tilt_deg: 0
      start_offset_px: 0.7
      render:
        samples_per_axis: 8
        read_sigma: 0.0
        shot_scale: 0.0
        degradation: {quantize_bits: 0}
    sweep:
      variants:
        - {label: t00, set: {tilt_deg: 0}}
        - {label: t40, set: {tilt_deg: 40}}
        - {label: t60, set: {tilt_deg: 60}}
        - {label: rim, set: {elevations_deg: [-24]}}
        - {label: rim_t40, set: {elevations_deg: [-24], tilt_deg: 40}}
        - {label: d10, set: {distance_m: 1.0}}
      table: [boards, subpix.mean_px, gnomonic.mean_px, chosen.mean_px, smoother.mean_px, boards_mean.chosen.max_px, boards_mean.chosen.median_px, boards_mean.chosen.max_over_median, boards_mean.subpix.max_px, smoother_gnomonic_boards]
  # Issue 26: deep mirror (a 35 mm, b 18 mm), small rim, focal 2000 px, principal point off centre. Clean renders (8 x 8 samples, no blur, no noise, float pixels) of an
  # 8 x 6 board at several tilts, distances and near the rim.
  - name: mirror_deep
    type: corner_accuracy
    params:
      design: scenarios/corners/designs/unseen_deep.yaml
      sensor: low
      board: {cols: 8, rows: 6, square: 0.04}
      boards: 6
      distance_m: 0.6
      elevations_deg: [0, 15]
      tilt_deg: 0
      start_offset_px: 0.7
      render:
        samples_per_axis: 8
        read_sigma: 0.0
        shot_scale: 0.0
        degradation: {quantize_bits: 0}
    sweep:
      variants:
        - {label: t00, set: {tilt_deg: 0}}
        - {label: t40, set: {tilt_deg: 40}}
        - {label: t60, set: {tilt_deg: 60}}
        - {label: rim, set: {elevations_deg: [22]}}
        - {label: rim_t40, set: {elevations_deg: [22], tilt_deg: 40}}
        - {label: d10, set: {distance_m: 1.0}}
      table: [boards, subpix.mean_px, gnomonic.mean_px, chosen.mean_px, smoother.mean_px, boards_mean.chosen.max_px, boards_mean.chosen.median_px, boards_mean.chosen.max_over_median, boards_mean.subpix.max_px, smoother_gnomonic_boards]
  # Issue 26: a 25 mm, b 27 mm, focal 1150 px, camera 0.4 mm / 1 mm off the focus and tilted 0.3 deg. Clean renders (8 x 8 samples, no blur, no noise, float pixels) of an
  # 8 x 6 board at several tilts, distances and near the rim.
  - name: mirror_displaced
    type: corner_accuracy
    params:
      design: scenarios/corners/designs/unseen_displaced.yaml
      sensor: low
      board: {cols: 8, rows: 6, square: 0.04}
      boards: 6
      distance_m: 0.6
      elevations_deg: [-20, -5]
      tilt_deg: 0
      start_offset_px: 0.7
      render:
        samples_per_axis: 8
        read_sigma: 0.0
        shot_scale: 0.0
        degradation: {quantize_bits: 0}
    sweep:
      variants:
        - {label: t00, set: {tilt_deg: 0}}
        - {label: t40, set: {tilt_deg: 40}}
        - {label: t60, set: {tilt_deg: 60}}
        - {label: rim, set: {elevations_deg: [-12]}}
        - {label: rim_t40, set: {elevations_deg: [-12], tilt_deg: 40}}
        - {label: d10, set: {distance_m: 1.0}}
      table: [boards, subpix.mean_px, gnomonic.mean_px, chosen.mean_px, smoother.mean_px, boards_mean.chosen.max_px, boards_mean.chosen.median_px, boards_mean.chosen.max_over_median, boards_mean.subpix.max_px, smoother_gnomonic_boards]
  # Issue 26, part 4: the displaced camera of mirror_displaced with the degradations of real
  # optics (defocus growing toward the rim, vignetting, gamma, sensor noise, JPEG, 8 bits).
  - name: displaced_degraded
    type: corner_accuracy
    params:
      design: scenarios/corners/designs/unseen_displaced.yaml
      sensor: low
      board: {cols: 8, rows: 6, square: 0.04}
      boards: 6
      distance_m: 0.6
      elevations_deg: [-12]
      tilt_deg: 0
      start_offset_px: 0.7
      render:
        samples_per_axis: 3
        read_sigma: 0.004
        shot_scale: 0.002
        degradation:
          defocus: {psf: gaussian, centre_px: 0.8, edge_px: 2.5}
          quantize_bits: 8
          jpeg_quality: 0
          vignetting: 0.0
          gamma: 1.0
    sweep:
      variants:
        - {label: radial_defocus, set: {tilt_deg: 0}}
        - {label: vignetting_gamma, set: {render.degradation.vignetting: 0.5, render.degradation.gamma: 2.2}}
        - {label: jpeg70_noise, set: {render.read_sigma: 0.01, render.degradation.jpeg_quality: 70}}
        - {label: webcam_t40, set: {tilt_deg: 40, render.degradation.vignetting: 0.4, render.degradation.gamma: 2.2, render.read_sigma: 0.01, render.degradation.jpeg_quality: 70}}
      table: [boards, subpix.mean_px, gnomonic.mean_px, chosen.mean_px, smoother.mean_px, subpix.p95_px, chosen.p95_px, boards_mean.chosen.max_over_median]
  # Issue 26: the render's own error. mirror_wide t00 at 3, 4, 5, 6 and 8 samples per axis (pixel
  # coverage from multi-jittered samples): the same refinement's error against the exact corners
  # falls with the samples, to the refinement's own below 0.01 px. No checks: a measure of the
  # render.
  - name: render_samples
    type: corner_accuracy
    params:
      design: scenarios/corners/designs/unseen_wide.yaml
      sensor: low
      board: {cols: 8, rows: 6, square: 0.04}
      boards: 6
      distance_m: 0.6
      elevations_deg: [-30, -45]
      tilt_deg: 0
      start_offset_px: 0.7
      render:
        samples_per_axis: 3
        read_sigma: 0.0
        shot_scale: 0.0
        degradation: {quantize_bits: 0}
    sweep:
      key: render.samples_per_axis
      values: [3, 4, 5, 6, 8]
      labels: [s3, s4, s5, s6, s8]
      table: [subpix.mean_px, chosen.mean_px, chosen.p95_px, boards_mean.chosen.max_px]
checks:
  - metric: chromatic.variants.lat05.chosen_minus_subpix.mean_px
    max: 0.0
    why: "chosen corners no worse than cornerSubPix (mean)"
  - metric: chromatic.variants.lat05.chosen_minus_subpix.p95_px
    max: 0.0
    why: "chosen corners no worse than cornerSubPix (p95)"
  - metric: chromatic.variants.lat10.chosen_minus_subpix.mean_px
    max: 0.0
    why: "chosen corners no worse than cornerSubPix (mean)"
  - metric: chromatic.variants.lat10.chosen_minus_subpix.p95_px
    max: 0.0
    why: "chosen corners no worse than cornerSubPix (p95)"
  - metric: chromatic.variants.lat20.chosen_minus_subpix.mean_px
    max: 0.0
    why: "chosen corners no worse than cornerSubPix (mean)"
  - metric: chromatic.variants.lat20.chosen_minus_subpix.p95_px
    max: 0.0
    why: "chosen corners no worse than cornerSubPix (p95)"
  - metric: chromatic.variants.ax05.chosen_minus_subpix.mean_px
    max: 0.0
    why: "chosen corners no worse than cornerSubPix (mean)"
  - metric: chromatic.variants.ax05.chosen_minus_subpix.p95_px
    max: 0.0
    why: "chosen corners no worse than cornerSubPix (p95)"
  - metric: chromatic.variants.ax10.chosen_minus_subpix.mean_px
    max: 0.0
    why: "chosen corners no worse than cornerSubPix (mean)"
  - metric: chromatic.variants.ax10.chosen_minus_subpix.p95_px
    max: 0.0
    why: "chosen corners no worse than cornerSubPix (p95)"
  - metric: chromatic.variants.lat10_ax05.chosen_minus_subpix.mean_px
    max: 0.0
    why: "chosen corners no worse than cornerSubPix (mean)"
  - metric: chromatic.variants.lat10_ax05.chosen_minus_subpix.p95_px
    max: 0.0
    why: "chosen corners no worse than cornerSubPix (p95)"
  - metric: blur.variants.s05.chosen_minus_subpix.mean_px
    max: 0.0
    why: "chosen corners no worse than cornerSubPix (mean)"
  - metric: blur.variants.s05.chosen_minus_subpix.p95_px
    max: 0.0
    why: "chosen corners no worse than cornerSubPix (p95)"
  - metric: blur.variants.s10.chosen_minus_subpix.mean_px
    max: 0.0
    why: "chosen corners no worse than cornerSubPix (mean)"
  - metric: blur.variants.s10.chosen_minus_subpix.p95_px
    max: 0.0
    why: "chosen corners no worse than cornerSubPix (p95)"
  - metric: blur.variants.s15.chosen_minus_subpix.mean_px
    max: 0.0
    why: "chosen corners no worse than cornerSubPix (mean)"
  - metric: blur.variants.s15.chosen_minus_subpix.p95_px
    max: 0.0
    why: "chosen corners no worse than cornerSubPix (p95)"
  - metric: blur.variants.s20.chosen_minus_subpix.mean_px
    max: 0.0
    why: "chosen corners no worse than cornerSubPix (mean)"
  - metric: blur.variants.s20.chosen_minus_subpix.p95_px
    max: 0.0
    why: "chosen corners no worse than cornerSubPix (p95)"
  - metric: blur.variants.s30.chosen_minus_subpix.mean_px
    max: 0.0
    why: "chosen corners no worse than cornerSubPix (mean)"
  - metric: blur.variants.s30.chosen_minus_subpix.p95_px
    max: 0.0
    why: "chosen corners no worse than cornerSubPix (p95)"
  - metric: noise.variants.n002.chosen_minus_subpix.mean_px
    max: 0.0
    why: "chosen corners no worse than cornerSubPix (mean)"
  - metric: noise.variants.n002.chosen_minus_subpix.p95_px
    max: 0.0
    why: "chosen corners no worse than cornerSubPix (p95)"
  - metric: noise.variants.n005.chosen_minus_subpix.mean_px
    max: 0.0
    why: "chosen corners no worse than cornerSubPix (mean)"
  - metric: noise.variants.n005.chosen_minus_subpix.p95_px
    max: 0.0
    why: "chosen corners no worse than cornerSubPix (p95)"
  - metric: noise.variants.n010.chosen_minus_subpix.mean_px
    max: 0.0
    why: "chosen corners no worse than cornerSubPix (mean)"
  - metric: noise.variants.n010.chosen_minus_subpix.p95_px
    max: 0.0
    why: "chosen corners no worse than cornerSubPix (p95)"
  - metric: noise.variants.n020.chosen_minus_subpix.mean_px
    max: 0.0
    why: "chosen corners no worse than cornerSubPix (mean)"
  - metric: noise.variants.n020.chosen_minus_subpix.p95_px
    max: 0.0
    why: "chosen corners no worse than cornerSubPix (p95)"
  - metric: jpeg.variants.q50.chosen_minus_subpix.mean_px
    max: 0.0
    why: "chosen corners no worse than cornerSubPix (mean)"
  - metric: jpeg.variants.q50.chosen_minus_subpix.p95_px
    max: 0.0
    why: "chosen corners no worse than cornerSubPix (p95)"
  - metric: jpeg.variants.q65.chosen_minus_subpix.mean_px
    max: 0.0
    why: "chosen corners no worse than cornerSubPix (mean)"
  - metric: jpeg.variants.q65.chosen_minus_subpix.p95_px
    max: 0.0
    why: "chosen corners no worse than cornerSubPix (p95)"
  - metric: jpeg.variants.q80.chosen_minus_subpix.mean_px
    max: 0.0
    why: "chosen corners no worse than cornerSubPix (mean)"
  - metric: jpeg.variants.q80.chosen_minus_subpix.p95_px
    max: 0.0
    why: "chosen corners no worse than cornerSubPix (p95)"
  - metric: jpeg.variants.q95.chosen_minus_subpix.mean_px
    max: 0.0
    why: "chosen corners no worse than cornerSubPix (mean)"
  - metric: jpeg.variants.q95.chosen_minus_subpix.p95_px
    max: 0.0
    why: "chosen corners no worse than cornerSubPix (p95)"
  - metric: distance.variants.d04.chosen_minus_subpix.mean_px
    max: 0.0
    why: "chosen corners no worse than cornerSubPix (mean)"
  - metric: distance.variants.d04.chosen_minus_subpix.p95_px
    max: 0.0
    why: "chosen corners no worse than cornerSubPix (p95)"
  - metric: distance.variants.d06.chosen_minus_subpix.mean_px
    max: 0.0
    why: "chosen corners no worse than cornerSubPix (mean)"
  - metric: distance.variants.d06.chosen_minus_subpix.p95_px
    max: 0.0
    why: "chosen corners no worse than cornerSubPix (p95)"
  - metric: distance.variants.d10.chosen_minus_subpix.mean_px
    max: 0.0
    why: "chosen corners no worse than cornerSubPix (mean)"
  - metric: distance.variants.d10.chosen_minus_subpix.p95_px
    max: 0.0
    why: "chosen corners no worse than cornerSubPix (p95)"
  - metric: distance.variants.d15.chosen_minus_subpix.mean_px
    max: 0.0
    why: "chosen corners no worse than cornerSubPix (mean)"
  - metric: distance.variants.d15.chosen_minus_subpix.p95_px
    max: 0.0
    why: "chosen corners no worse than cornerSubPix (p95)"
  - metric: tilt.variants.t00.chosen_minus_subpix.mean_px
    max: 0.0
    why: "chosen corners no worse than cornerSubPix (mean)"
  - metric: tilt.variants.t00.chosen_minus_subpix.p95_px
    max: 0.0
    why: "chosen corners no worse than cornerSubPix (p95)"
  - metric: tilt.variants.t30.chosen_minus_subpix.mean_px
    max: 0.0
    why: "chosen corners no worse than cornerSubPix (mean)"
  - metric: tilt.variants.t30.chosen_minus_subpix.p95_px
    max: 0.0
    why: "chosen corners no worse than cornerSubPix (p95)"
  - metric: tilt.variants.t50.chosen_minus_subpix.mean_px
    max: 0.0
    why: "chosen corners no worse than cornerSubPix (mean)"
  - metric: tilt.variants.t50.chosen_minus_subpix.p95_px
    max: 0.0
    why: "chosen corners no worse than cornerSubPix (p95)"
  - metric: tilt.variants.t65.chosen_minus_subpix.mean_px
    max: 0.0
    why: "chosen corners no worse than cornerSubPix (mean)"
  - metric: tilt.variants.t65.chosen_minus_subpix.p95_px
    max: 0.0
    why: "chosen corners no worse than cornerSubPix (p95)"
  - metric: combined.variants.radial_defocus.chosen_minus_subpix.mean_px
    max: 0.0
    why: "chosen corners no worse than cornerSubPix (mean)"
  - metric: combined.variants.radial_defocus.chosen_minus_subpix.p95_px
    max: 0.0
    why: "chosen corners no worse than cornerSubPix (p95)"
  - metric: combined.variants.disc_defocus.chosen_minus_subpix.mean_px
    max: 0.0
    why: "chosen corners no worse than cornerSubPix (mean)"
  - metric: combined.variants.disc_defocus.chosen_minus_subpix.p95_px
    max: 0.0
    why: "chosen corners no worse than cornerSubPix (p95)"
  - metric: combined.variants.vignetting_gamma.chosen_minus_subpix.mean_px
    max: 0.0
    why: "chosen corners no worse than cornerSubPix (mean)"
  - metric: combined.variants.vignetting_gamma.chosen_minus_subpix.p95_px
    max: 0.0
    why: "chosen corners no worse than cornerSubPix (p95)"
  - metric: combined.variants.table1_degraded.chosen_minus_subpix.mean_px
    max: 0.0
    why: "chosen corners no worse than cornerSubPix (mean)"
  - metric: combined.variants.table1_degraded.chosen_minus_subpix.p95_px
    max: 0.0
    why: "chosen corners no worse than cornerSubPix (p95)"
  - metric: combined.variants.webcam.chosen_minus_subpix.mean_px
    max: 0.0
    why: "chosen corners no worse than cornerSubPix (mean)"
  - metric: combined.variants.webcam.chosen_minus_subpix.p95_px
    max: 0.0
    why: "chosen corners no worse than cornerSubPix (p95)"
  - metric: mirror_wide.variants.t00.chosen_minus_subpix.mean_px
    max: 0.0
    why: "issue 26: on a mirror unlike ours, chosen corners no worse than cornerSubPix (mean)"
  - metric: mirror_wide.variants.t00.chosen_minus_subpix.p95_px
    max: 0.0
    why: "issue 26: on a mirror unlike ours, chosen corners no worse than cornerSubPix (p95)"
  - metric: mirror_wide.variants.t00.boards_mean.chosen.max_over_median
    max: 2.0
    why: "issue 26: no board's mean error above 2 x the set's median"
  - metric: mirror_wide.variants.t00.boards_mean.chosen.max_px
    max: 0.02
    why: "issue 26: on clean renders every board's mean corner error <= 0.02 px"
  - metric: mirror_wide.variants.t40.chosen_minus_subpix.mean_px
    max: 0.0
    why: "issue 26: on a mirror unlike ours, chosen corners no worse than cornerSubPix (mean)"
  - metric: mirror_wide.variants.t40.chosen_minus_subpix.p95_px
    max: 0.0
    why: "issue 26: on a mirror unlike ours, chosen corners no worse than cornerSubPix (p95)"
  - metric: mirror_wide.variants.t40.boards_mean.chosen.max_over_median
    max: 2.0
    why: "issue 26: no board's mean error above 2 x the set's median"
  - metric: mirror_wide.variants.t40.boards_mean.chosen.max_px
    max: 0.02
    why: "issue 26: on clean renders every board's mean corner error <= 0.02 px"
  - metric: mirror_wide.variants.t60.chosen_minus_subpix.mean_px
    max: 0.0
    why: "issue 26: on a mirror unlike ours, chosen corners no worse than cornerSubPix (mean)"
  - metric: mirror_wide.variants.t60.chosen_minus_subpix.p95_px
    max: 0.0
    why: "issue 26: on a mirror unlike ours, chosen corners no worse than cornerSubPix (p95)"
  - metric: mirror_wide.variants.t60.boards_mean.chosen.max_over_median
    max: 2.0
    why: "issue 26: no board's mean error above 2 x the set's median"
  - metric: mirror_wide.variants.t60.boards_mean.chosen.max_px
    max: 0.02
    why: "issue 26: on clean renders every board's mean corner error <= 0.02 px"
  - metric: mirror_wide.variants.rim.chosen_minus_subpix.mean_px
    max: 0.0
    why: "issue 26: on a mirror unlike ours, chosen corners no worse than cornerSubPix (mean)"
  - metric: mirror_wide.variants.rim.chosen_minus_subpix.p95_px
    max: 0.0
    why: "issue 26: on a mirror unlike ours, chosen corners no worse than cornerSubPix (p95)"
  - metric: mirror_wide.variants.rim.boards_mean.chosen.max_over_median
    max: 2.0
    why: "issue 26: no board's mean error above 2 x the set's median"
  - metric: mirror_wide.variants.rim.boards_mean.chosen.max_px
    max: 0.02
    why: "issue 26: on clean renders every board's mean corner error <= 0.02 px"
  - metric: mirror_wide.variants.rim_t40.chosen_minus_subpix.mean_px
    max: 0.0
    why: "issue 26: on a mirror unlike ours, chosen corners no worse than cornerSubPix (mean)"
  - metric: mirror_wide.variants.rim_t40.chosen_minus_subpix.p95_px
    max: 0.0
    why: "issue 26: on a mirror unlike ours, chosen corners no worse than cornerSubPix (p95)"
  - metric: mirror_wide.variants.rim_t40.boards_mean.chosen.max_over_median
    max: 2.0
    why: "issue 26: no board's mean error above 2 x the set's median"
  - metric: mirror_wide.variants.rim_t40.boards_mean.chosen.max_px
    max: 0.02
    why: "issue 26: on clean renders every board's mean corner error <= 0.02 px"
  - metric: mirror_wide.variants.d10.chosen_minus_subpix.mean_px
    max: 0.0
    why: "issue 26: on a mirror unlike ours, chosen corners no worse than cornerSubPix (mean)"
  - metric: mirror_wide.variants.d10.chosen_minus_subpix.p95_px
    max: 0.0
    why: "issue 26: on a mirror unlike ours, chosen corners no worse than cornerSubPix (p95)"
  - metric: mirror_wide.variants.d10.boards_mean.chosen.max_over_median
    max: 2.0
    why: "issue 26: no board's mean error above 2 x the set's median"
  - metric: mirror_wide.variants.d10.boards_mean.chosen.max_px
    max: 0.02
    why: "issue 26: on clean renders every board's mean corner error <= 0.02 px"
  - metric: mirror_deep.variants.t00.chosen_minus_subpix.mean_px
    max: 0.0
    why: "issue 26: on a mirror unlike ours, chosen corners no worse than cornerSubPix (mean)"
  - metric: mirror_deep.variants.t00.chosen_minus_subpix.p95_px
    max: 0.0
    why: "issue 26: on a mirror unlike ours, chosen corners no worse than cornerSubPix (p95)"
  - metric: mirror_deep.variants.t00.boards_mean.chosen.max_over_median
    max: 2.0
    why: "issue 26: no board's mean error above 2 x the set's median"
  - metric: mirror_deep.variants.t00.boards_mean.chosen.max_px
    max: 0.02
    why: "issue 26: on clean renders every board's mean corner error <= 0.02 px"
  - metric: mirror_deep.variants.t40.chosen_minus_subpix.mean_px
    max: 0.0
    why: "issue 26: on a mirror unlike ours, chosen corners no worse than cornerSubPix (mean)"
  - metric: mirror_deep.variants.t40.chosen_minus_subpix.p95_px
    max: 0.0
    why: "issue 26: on a mirror unlike ours, chosen corners no worse than cornerSubPix (p95)"
  - metric: mirror_deep.variants.t40.boards_mean.chosen.max_over_median
    max: 2.0
    why: "issue 26: no board's mean error above 2 x the set's median"
  - metric: mirror_deep.variants.t40.boards_mean.chosen.max_px
    max: 0.02
    why: "issue 26: on clean renders every board's mean corner error <= 0.02 px"
  - metric: mirror_deep.variants.t60.chosen_minus_subpix.mean_px
    max: 0.0
    why: "issue 26: on a mirror unlike ours, chosen corners no worse than cornerSubPix (mean)"
  - metric: mirror_deep.variants.t60.chosen_minus_subpix.p95_px
    max: 0.0
    why: "issue 26: on a mirror unlike ours, chosen corners no worse than cornerSubPix (p95)"
  - metric: mirror_deep.variants.t60.boards_mean.chosen.max_over_median
    max: 2.0
    why: "issue 26: no board's mean error above 2 x the set's median"
  - metric: mirror_deep.variants.t60.boards_mean.chosen.max_px
    max: 0.02
    why: "issue 26: on clean renders every board's mean corner error <= 0.02 px"
  - metric: mirror_deep.variants.rim.chosen_minus_subpix.mean_px
    max: 0.0
    why: "issue 26: on a mirror unlike ours, chosen corners no worse than cornerSubPix (mean)"
  - metric: mirror_deep.variants.rim.chosen_minus_subpix.p95_px
    max: 0.0
    why: "issue 26: on a mirror unlike ours, chosen corners no worse than cornerSubPix (p95)"
  - metric: mirror_deep.variants.rim.boards_mean.chosen.max_over_median
    max: 2.0
    why: "issue 26: no board's mean error above 2 x the set's median"
  - metric: mirror_deep.variants.rim.boards_mean.chosen.max_px
    max: 0.02
    why: "issue 26: on clean renders every board's mean corner error <= 0.02 px"
  - metric: mirror_deep.variants.rim_t40.chosen_minus_subpix.mean_px
    max: 0.0
    why: "issue 26: on a mirror unlike ours, chosen corners no worse than cornerSubPix (mean)"
  - metric: mirror_deep.variants.rim_t40.chosen_minus_subpix.p95_px
    max: 0.0
    why: "issue 26: on a mirror unlike ours, chosen corners no worse than cornerSubPix (p95)"
  - metric: mirror_deep.variants.rim_t40.boards_mean.chosen.max_over_median
    max: 2.0
    why: "issue 26: no board's mean error above 2 x the set's median"
  - metric: mirror_deep.variants.rim_t40.boards_mean.chosen.max_px
    max: 0.02
    why: "issue 26: on clean renders every board's mean corner error <= 0.02 px"
  - metric: mirror_deep.variants.d10.chosen_minus_subpix.mean_px
    max: 0.0
    why: "issue 26: on a mirror unlike ours, chosen corners no worse than cornerSubPix (mean)"
  - metric: mirror_deep.variants.d10.chosen_minus_subpix.p95_px
    max: 0.0
    why: "issue 26: on a mirror unlike ours, chosen corners no worse than cornerSubPix (p95)"
  - metric: mirror_deep.variants.d10.boards_mean.chosen.max_over_median
    max: 2.0
    why: "issue 26: no board's mean error above 2 x the set's median"
  - metric: mirror_deep.variants.d10.boards_mean.chosen.max_px
    max: 0.02
    why: "issue 26: on clean renders every board's mean corner error <= 0.02 px"
  - metric: mirror_displaced.variants.t00.chosen_minus_subpix.mean_px
    max: 0.0
    why: "issue 26: on a mirror unlike ours, chosen corners no worse than cornerSubPix (mean)"
  - metric: mirror_displaced.variants.t00.chosen_minus_subpix.p95_px
    max: 0.0
    why: "issue 26: on a mirror unlike ours, chosen corners no worse than cornerSubPix (p95)"
  - metric: mirror_displaced.variants.t00.boards_mean.chosen.max_over_median
    max: 2.0
    why: "issue 26: no board's mean error above 2 x the set's median"
  - metric: mirror_displaced.variants.t00.boards_mean.chosen.max_px
    max: 0.02
    why: "issue 26: on clean renders every board's mean corner error <= 0.02 px"
  - metric: mirror_displaced.variants.t40.chosen_minus_subpix.mean_px
    max: 0.0
    why: "issue 26: on a mirror unlike ours, chosen corners no worse than cornerSubPix (mean)"
  - metric: mirror_displaced.variants.t40.chosen_minus_subpix.p95_px
    max: 0.0
    why: "issue 26: on a mirror unlike ours, chosen corners no worse than cornerSubPix (p95)"
  - metric: mirror_displaced.variants.t40.boards_mean.chosen.max_over_median
    max: 2.0
    why: "issue 26: no board's mean error above 2 x the set's median"
  - metric: mirror_displaced.variants.t40.boards_mean.chosen.max_px
    max: 0.02
    why: "issue 26: on clean renders every board's mean corner error <= 0.02 px"
  - metric: mirror_displaced.variants.t60.chosen_minus_subpix.mean_px
    max: 0.0
    why: "issue 26: on a mirror unlike ours, chosen corners no worse than cornerSubPix (mean)"
  - metric: mirror_displaced.variants.t60.chosen_minus_subpix.p95_px
    max: 0.0
    why: "issue 26: on a mirror unlike ours, chosen corners no worse than cornerSubPix (p95)"
  - metric: mirror_displaced.variants.t60.boards_mean.chosen.max_over_median
    max: 2.0
    why: "issue 26: no board's mean error above 2 x the set's median"
  - metric: mirror_displaced.variants.t60.boards_mean.chosen.max_px
    max: 0.02
    why: "issue 26: on clean renders every board's mean corner error <= 0.02 px"
  - metric: mirror_displaced.variants.rim.chosen_minus_subpix.mean_px
    max: 0.0
    why: "issue 26: on a mirror unlike ours, chosen corners no worse than cornerSubPix (mean)"
  - metric: mirror_displaced.variants.rim.chosen_minus_subpix.p95_px
    max: 0.0
    why: "issue 26: on a mirror unlike ours, chosen corners no worse than cornerSubPix (p95)"
  - metric: mirror_displaced.variants.rim.boards_mean.chosen.max_over_median
    max: 2.0
    why: "issue 26: no board's mean error above 2 x the set's median"
  - metric: mirror_displaced.variants.rim.boards_mean.chosen.max_px
    max: 0.02
    why: "issue 26: on clean renders every board's mean corner error <= 0.02 px"
  - metric: mirror_displaced.variants.rim_t40.chosen_minus_subpix.mean_px
    max: 0.0
    why: "issue 26: on a mirror unlike ours, chosen corners no worse than cornerSubPix (mean)"
  - metric: mirror_displaced.variants.rim_t40.chosen_minus_subpix.p95_px
    max: 0.0
    why: "issue 26: on a mirror unlike ours, chosen corners no worse than cornerSubPix (p95)"
  - metric: mirror_displaced.variants.rim_t40.boards_mean.chosen.max_over_median
    max: 2.0
    why: "issue 26: no board's mean error above 2 x the set's median"
  - metric: mirror_displaced.variants.rim_t40.boards_mean.chosen.max_px
    max: 0.02
    why: "issue 26: on clean renders every board's mean corner error <= 0.02 px"
  - metric: mirror_displaced.variants.d10.chosen_minus_subpix.mean_px
    max: 0.0
    why: "issue 26: on a mirror unlike ours, chosen corners no worse than cornerSubPix (mean)"
  - metric: mirror_displaced.variants.d10.chosen_minus_subpix.p95_px
    max: 0.0
    why: "issue 26: on a mirror unlike ours, chosen corners no worse than cornerSubPix (p95)"
  - metric: mirror_displaced.variants.d10.boards_mean.chosen.max_over_median
    max: 2.0
    why: "issue 26: no board's mean error above 2 x the set's median"
  - metric: mirror_displaced.variants.d10.boards_mean.chosen.max_px
    max: 0.02
    why: "issue 26: on clean renders every board's mean corner error <= 0.02 px"
  - metric: displaced_degraded.variants.radial_defocus.chosen_minus_subpix.mean_px
    max: 0.0
    why: "issue 26: with a displaced camera and real optics' degradations, chosen corners no worse than cornerSubPix"
  - metric: displaced_degraded.variants.radial_defocus.chosen_minus_subpix.p95_px
    max: 0.0
    why: "issue 26: with a displaced camera and real optics' degradations, chosen corners no worse than cornerSubPix"
  - metric: displaced_degraded.variants.vignetting_gamma.chosen_minus_subpix.mean_px
    max: 0.0
    why: "issue 26: with a displaced camera and real optics' degradations, chosen corners no worse than cornerSubPix"
  - metric: displaced_degraded.variants.vignetting_gamma.chosen_minus_subpix.p95_px
    max: 0.0
    why: "issue 26: with a displaced camera and real optics' degradations, chosen corners no worse than cornerSubPix"
  - metric: displaced_degraded.variants.jpeg70_noise.chosen_minus_subpix.mean_px
    max: 0.0
    why: "issue 26: with a displaced camera and real optics' degradations, chosen corners no worse than cornerSubPix"
  - metric: displaced_degraded.variants.jpeg70_noise.chosen_minus_subpix.p95_px
    max: 0.0
    why: "issue 26: with a displaced camera and real optics' degradations, chosen corners no worse than cornerSubPix"
  - metric: displaced_degraded.variants.webcam_t40.chosen_minus_subpix.mean_px
    max: 0.0
    why: "issue 26: with a displaced camera and real optics' degradations, chosen corners no worse than cornerSubPix"
  - metric: displaced_degraded.variants.webcam_t40.chosen_minus_subpix.p95_px
    max: 0.0
    why: "issue 26: with a displaced camera and real optics' degradations, chosen corners no worse than cornerSubPix"
