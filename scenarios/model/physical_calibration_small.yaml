# The ctest size of physical_calibration.yaml (24 views, three placements, a coarser grid; its
# header says why each stage samples as it does).
# Issue 25: calibrate the real (non-central) mirror and camera. For a camera displaced off F' and
# tilted, board corners projected through the exact reflection, calibrated with the unified
# model and with the physical one; both scored against the exact reflection over the whole mirror
# at 1 and 10 m (beside mirror_fidelity's refit floor), the physical one also by its recovered
# placement.
name: physical_calibration_small
description: >-
  The physical model of the mirror and camera against the unified model, for a camera displaced
  by 0.5-3 mm and tilted by up to 1 degree: projection error against the exact reflection at 1 and
  10 m over the whole mirror, the recovered camera placement, and the information criterion's
  verdict.
seed: 25
stages:
  - name: physical
    type: physical_calibration
    params:
      mirror: {a: 0.0281, b: 0.0234, rim_radius: 0.03}
      camera: {width: 1024, height: 1024, rim_fill: 0.95}
      board: {cols: 8, rows: 6, square: 0.04}
      views: 24
      noise_px: 0.1
      rim_sigma_px: 0.1
      known_mirror: true
      poses: {distance_m: [0.3, 1.2], zs: [-0.25, 0.7], max_tilt_deg: 35}
      grid: {radial: 10, azimuthal: 24, inner_radius_fraction: 0.1}
      distances_m: [1.0, 10.0]
      placements:
        - {name: nominal, offset_mm: [0, 0, 0], tilt_deg: [0, 0]}
        - {name: across_2mm_along_1mm_tilt_0p5deg, offset_mm: [2, 0, 1], tilt_deg: [0.5, 0]}
        - {name: across_3mm, offset_mm: [3, 0, 0], tilt_deg: [0, 0]}
  - name: corner_accuracy
    type: physical_calibration
    params:
      mirror: {a: 0.0281, b: 0.0234, rim_radius: 0.03}
      camera: {width: 1024, height: 1024, rim_fill: 0.95}
      board: {cols: 8, rows: 6, square: 0.04}
      views: 24
      noise_px: 0.02
      rim_sigma_px: 0.02
      known_mirror: true
      poses: {distance_m: [0.15, 0.4], zs: [-0.25, 0.7], max_tilt_deg: 35}
      grid: {radial: 10, azimuthal: 24, inner_radius_fraction: 0.1}
      distances_m: [1.0, 10.0]
      placements:
        - {name: nominal, offset_mm: [0, 0, 0], tilt_deg: [0, 0]}
        - {name: across_2mm_along_1mm_tilt_0p5deg, offset_mm: [2, 0, 1], tilt_deg: [0.5, 0]}
        - {name: across_3mm, offset_mm: [3, 0, 0], tilt_deg: [0, 0]}
  - name: mirror_free
    type: physical_calibration
    params:
      mirror: {a: 0.0281, b: 0.0234, rim_radius: 0.03}
      camera: {width: 1024, height: 1024, rim_fill: 0.95}
      board: {cols: 8, rows: 6, square: 0.04}
      views: 24
      noise_px: 0.02
      rim_sigma_px: 0.02
      known_mirror: false
      poses: {distance_m: [0.15, 0.4], zs: [-0.25, 0.7], max_tilt_deg: 35}
      grid: {radial: 10, azimuthal: 24, inner_radius_fraction: 0.1}
      distances_m: [1.0, 10.0]
      placements:
        - {name: nominal, offset_mm: [0, 0, 0], tilt_deg: [0, 0]}
        - {name: across_3mm, offset_mm: [3, 0, 0], tilt_deg: [0, 0]}
checks:
  - metric: physical.nominal.unified.grid.over_floor
    max: 1.0000001
    why: "the floor is the unified model at F' on the same boards: the nominal placement is it"
  - metric: physical.across_3mm.unified.grid.over_floor
    min: 2.0
    why: "3 mm across the axis costs the unified model more than twice the noise floor"
  - metric: physical.across_3mm.physical.grid.over_floor
    max: 1.25
    why: "the physical model stays within 25 % of the noise floor where the unified one does not"
  - metric: physical.across_2mm_along_1mm_tilt_0p5deg.physical.grid.over_floor
    max: 1.25
    why: "... and for issue 25's example placement"
  - metric: physical.nominal.physical.grid.over_floor
    max: 1.25
    why: "at F' the physical model is the unified one with a few more parameters"
  - metric: physical.across_3mm.delta_bic
    min: 10
    why: "the information criterion must see 3 mm across the axis (strong evidence)"
  - metric: physical.nominal.delta_bic
    max: 10
    why: "at F' the data must not claim to support the non-central model"
  - metric: physical.across_3mm.physical.offset_error_sigmas
    max: 3
    why: "the recovered camera centre lies within 3 of its reported std devs of the truth"
  - metric: physical.across_3mm.physical.tilt_error_sigmas
    max: 3
    why: "the recovered tilt lies within 3 of its reported std devs of the truth"
  - metric: corner_accuracy.nominal.physical.grid.rms_px
    max: 0.05
    why: "issue 25: the physical model's projection error at 1-10 m over the whole mirror at most 0.05 px"
  - metric: corner_accuracy.nominal.physical.offset_error_mm
    max: 0.1
    why: "issue 25: the camera's position relative to the mirror within 0.1 mm"
  - metric: corner_accuracy.nominal.physical.tilt_error_deg
    max: 0.05
    why: "issue 25: the camera's orientation relative to the mirror within 0.05 degree"
  - metric: mirror_free.nominal.physical.grid.rms_px
    max: 0.05
    why: "the projection goal needs no drawing: it holds in rms with a and b estimated"
  - metric: corner_accuracy.across_2mm_along_1mm_tilt_0p5deg.physical.grid.rms_px
    max: 0.05
    why: "issue 25: the physical model's projection error at 1-10 m over the whole mirror at most 0.05 px"
  - metric: corner_accuracy.across_2mm_along_1mm_tilt_0p5deg.physical.offset_error_mm
    max: 0.1
    why: "issue 25: the camera's position relative to the mirror within 0.1 mm"
  - metric: corner_accuracy.across_2mm_along_1mm_tilt_0p5deg.physical.tilt_error_deg
    max: 0.05
    why: "issue 25: the camera's orientation relative to the mirror within 0.05 degree"
  - metric: corner_accuracy.across_3mm.physical.grid.rms_px
    max: 0.05
    why: "issue 25: the physical model's projection error at 1-10 m over the whole mirror at most 0.05 px"
  - metric: corner_accuracy.across_3mm.physical.offset_error_mm
    max: 0.1
    why: "issue 25: the camera's position relative to the mirror within 0.1 mm"
  - metric: corner_accuracy.across_3mm.physical.tilt_error_deg
    max: 0.05
    why: "issue 25: the camera's orientation relative to the mirror within 0.05 degree"
  - metric: mirror_free.across_3mm.physical.grid.rms_px
    max: 0.05
    why: "the projection goal needs no drawing: it holds in rms with a and b estimated"
  - metric: mirror_free.across_3mm.physical.a_error_sigmas
    max: 3
    why: "off F' the reported std of a is honest: the error lies within 3 of it"
  - metric: mirror_free.nominal.physical.a_std_pct
    min: 10
    why: "at F' the corners and the border circle do not tell the mirror's scale, and the std says so"
