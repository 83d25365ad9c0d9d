# Issue 25: calibrate the real (non-central) mirror and camera. For a camera displaced off F' and
# tilted, board corners projected through the exact reflection, calibrated with the unified
# model and with the physical one; both scored against the exact reflection over the whole mirror
# at 1 and 10 m (beside mirror_fidelity's refit floor), the physical one also by its recovered
# placement.
name: physical_calibration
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
      views: 40
      noise_px: 0.1
      rim_sigma_px: 0.1
      known_mirror: true
      poses: {distance_m: [0.3, 1.2], zs: [-0.25, 0.7], max_tilt_deg: 35}
      grid: {radial: 20, azimuthal: 36, inner_radius_fraction: 0.1}
      distances_m: [1.0, 10.0]
      placements:
        - {name: nominal, offset_mm: [0, 0, 0], tilt_deg: [0, 0]}
        - {name: across_0p5mm, offset_mm: [0.5, 0, 0], tilt_deg: [0, 0]}
        - {name: along_1mm, offset_mm: [0, 0, 1], tilt_deg: [0, 0]}
        - {name: across_2mm_along_1mm_tilt_0p5deg, offset_mm: [2, 0, 1], tilt_deg: [0.5, 0]}
        - {name: across_3mm, offset_mm: [3, 0, 0], tilt_deg: [0, 0]}
        - {name: tilt_1deg, offset_mm: [0, 0, 0], tilt_deg: [0.7, 0.7]}
        - {name: across_3mm_tilt_1deg, offset_mm: [2, 2, 1], tilt_deg: [1, 0]}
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
  - metric: physical.across_3mm_tilt_1deg.physical.grid.over_floor
    max: 1.25
    why: "... also displaced and tilted 1 degree"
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
