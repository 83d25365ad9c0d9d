# Issue 25: calibrate the real (non-central) mirror and camera. For a camera displaced off F' and
# tilted, board corners projected through the exact reflection, calibrated with the unified
# model and with the physical one; both scored against the exact reflection over the whole mirror
# at 1 and 10 m (beside mirror_fidelity's refit floor), the physical one also by its recovered
# placement.
#
# Three stages on the same seven placements:
#   physical:         0.1 px of corner noise, boards at 0.3-1.2 m, a and b from the drawing: the
#                     unified model against the physical one in units of the noise floor.
#   corner_accuracy:  issue 25's goals at our renders' corner accuracy (0.02 px, the border
#                     circle to 0.02 px), a and b from the drawing: the projection error over the
#                     whole mirror at 1-10 m at most 0.05 px rms, the camera's pose within 0.1 mm
#                     and 0.05 degree.
#                     The boards are at 0.15-0.4 m. The score is an extrapolation: points at 1 and
#                     10 m over the whole mirror, from corners that cover only part of it. Boards
#                     at 0.3-1.2 m (the first stage's) fill a small patch of the image each: with
#                     them this stage's floor (the unified model at F' on the same boards) was
#                     0.039-0.040 px, the physical model 0.035-0.046 px rms and 0.10-0.14 px at
#                     worst (0.062-0.072 px rms with a and b free). Boards at 0.15-0.4 m span the
#                     mirror's radius: floor 0.010-0.029 px, the physical model 0.88-1.01 times
#                     it (at most 0.028 px rms). Its largest error over the grid (0.02-0.06 px) is a
#                     tail of 1,440 points that moves with the draw of the 40 poses, so it is
#                     reported, not checked.
#   mirror_free:      the same with a and b estimated too. The reported std of a is the inverse
#                     Fisher information (scaled by the residual variance), and it says that the
#                     corners and the border circle cannot give a, b to 0.1 %:
#                     - at F' the sensor is central. Scaling a, b and the camera's distance
#                       about F leaves every pixel of every point unchanged, at any distance and
#                       for any board size (ctest PhysicalCamera.AtTheSecondFocusTheMirrorsScale
#                       MovesOnlyTheRimsImage). Only the border circle (the rim, of known radius, seen
#                       directly) ties the scale to the camera's height above the rim; that height
#                       against F' is a move of the camera along the axis, which the image shows
#                       almost only as a change of the mirror's profile. std(a) is 245 % at F',
#                       82 % 1 mm along the axis, 11 % tilted by 1 degree;
#                     - across the axis the caustic's parallax on the near boards adds
#                       information: std(a) 0.5-2.5 % at 0.5-3 mm across;
#                     - other samplings do no better: boards at 0.3-1.2 m (std(a) 1.6-6.2 %
#                       displaced, 54 % at F'), at 0.1-2 m (2.5 % at the issue's placement), at
#                       0.15-0.4 m looking down or up (0.7-0.9 % there);
#                     - std scales as noise / sqrt(views), so 0.1 % at the issue's placement
#                       (0.77 % here) needs about 60 times the information: 0.0026 px corners,
#                       or 2,400 views.
#                     So a and b come from the mirror's drawing (held in the first two stages).
#                     This stage checks that the reported std is honest (the error within 3 std
#                     where the camera is displaced across), that at F' it says a is
#                     undetermined, and that the projection goal holds in rms with a and b free.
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
  - name: corner_accuracy
    type: physical_calibration
    params:
      mirror: {a: 0.0281, b: 0.0234, rim_radius: 0.03}
      camera: {width: 1024, height: 1024, rim_fill: 0.95}
      board: {cols: 8, rows: 6, square: 0.04}
      views: 40
      noise_px: 0.02
      rim_sigma_px: 0.02
      known_mirror: true
      poses: {distance_m: [0.15, 0.4], zs: [-0.25, 0.7], max_tilt_deg: 35}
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
  - name: mirror_free
    type: physical_calibration
    params:
      mirror: {a: 0.0281, b: 0.0234, rim_radius: 0.03}
      camera: {width: 1024, height: 1024, rim_fill: 0.95}
      board: {cols: 8, rows: 6, square: 0.04}
      views: 40
      noise_px: 0.02
      rim_sigma_px: 0.02
      known_mirror: false
      poses: {distance_m: [0.15, 0.4], zs: [-0.25, 0.7], max_tilt_deg: 35}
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
  - metric: corner_accuracy.nominal.physical.grid.rms_px
    max: 0.05
    why: "issue 25: the physical model's projection error at 1-10 m over the whole mirror at most 0.05 px"
  - metric: corner_accuracy.nominal.physical.offset_error_mm
    max: 0.1
    why: "issue 25: the camera's position relative to the mirror within 0.1 mm"
  - metric: corner_accuracy.nominal.physical.tilt_error_deg
    max: 0.05
    why: "issue 25: the camera's orientation relative to the mirror within 0.05 degree"
  - metric: corner_accuracy.across_0p5mm.physical.grid.rms_px
    max: 0.05
    why: "issue 25: the physical model's projection error at 1-10 m over the whole mirror at most 0.05 px"
  - metric: corner_accuracy.across_0p5mm.physical.offset_error_mm
    max: 0.1
    why: "issue 25: the camera's position relative to the mirror within 0.1 mm"
  - metric: corner_accuracy.across_0p5mm.physical.tilt_error_deg
    max: 0.05
    why: "issue 25: the camera's orientation relative to the mirror within 0.05 degree"
  - metric: corner_accuracy.along_1mm.physical.grid.rms_px
    max: 0.05
    why: "issue 25: the physical model's projection error at 1-10 m over the whole mirror at most 0.05 px"
  - metric: corner_accuracy.along_1mm.physical.offset_error_mm
    max: 0.1
    why: "issue 25: the camera's position relative to the mirror within 0.1 mm"
  - metric: corner_accuracy.along_1mm.physical.tilt_error_deg
    max: 0.05
    why: "issue 25: the camera's orientation relative to the mirror within 0.05 degree"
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
  - metric: corner_accuracy.tilt_1deg.physical.grid.rms_px
    max: 0.05
    why: "issue 25: the physical model's projection error at 1-10 m over the whole mirror at most 0.05 px"
  - metric: corner_accuracy.tilt_1deg.physical.offset_error_mm
    max: 0.1
    why: "issue 25: the camera's position relative to the mirror within 0.1 mm"
  - metric: corner_accuracy.tilt_1deg.physical.tilt_error_deg
    max: 0.05
    why: "issue 25: the camera's orientation relative to the mirror within 0.05 degree"
  - metric: corner_accuracy.across_3mm_tilt_1deg.physical.grid.rms_px
    max: 0.05
    why: "issue 25: the physical model's projection error at 1-10 m over the whole mirror at most 0.05 px"
  - metric: corner_accuracy.across_3mm_tilt_1deg.physical.offset_error_mm
    max: 0.1
    why: "issue 25: the camera's position relative to the mirror within 0.1 mm"
  - metric: corner_accuracy.across_3mm_tilt_1deg.physical.tilt_error_deg
    max: 0.05
    why: "issue 25: the camera's orientation relative to the mirror within 0.05 degree"
  - metric: corner_accuracy.across_3mm.unified.grid.over_floor
    min: 2.0
    why: "at the renders' corner accuracy 3 mm across still costs the unified model over twice the floor"
  - metric: mirror_free.nominal.physical.grid.rms_px
    max: 0.05
    why: "the projection goal needs no drawing: it holds in rms with a and b estimated"
  - metric: mirror_free.across_0p5mm.physical.grid.rms_px
    max: 0.05
    why: "the projection goal needs no drawing: it holds in rms with a and b estimated"
  - metric: mirror_free.along_1mm.physical.grid.rms_px
    max: 0.05
    why: "the projection goal needs no drawing: it holds in rms with a and b estimated"
  - metric: mirror_free.across_2mm_along_1mm_tilt_0p5deg.physical.grid.rms_px
    max: 0.05
    why: "the projection goal needs no drawing: it holds in rms with a and b estimated"
  - metric: mirror_free.across_3mm.physical.grid.rms_px
    max: 0.05
    why: "the projection goal needs no drawing: it holds in rms with a and b estimated"
  - metric: mirror_free.tilt_1deg.physical.grid.rms_px
    max: 0.05
    why: "the projection goal needs no drawing: it holds in rms with a and b estimated"
  - metric: mirror_free.across_3mm_tilt_1deg.physical.grid.rms_px
    max: 0.05
    why: "the projection goal needs no drawing: it holds in rms with a and b estimated"
  - metric: mirror_free.across_0p5mm.physical.a_error_sigmas
    max: 3
    why: "off F' the reported std of a is honest: the error lies within 3 of it"
  - metric: mirror_free.across_2mm_along_1mm_tilt_0p5deg.physical.a_error_sigmas
    max: 3
    why: "off F' the reported std of a is honest: the error lies within 3 of it"
  - metric: mirror_free.across_3mm.physical.a_error_sigmas
    max: 3
    why: "off F' the reported std of a is honest: the error lies within 3 of it"
  - metric: mirror_free.across_3mm_tilt_1deg.physical.a_error_sigmas
    max: 3
    why: "off F' the reported std of a is honest: the error lies within 3 of it"
  - metric: mirror_free.nominal.physical.a_std_pct
    min: 10
    why: "at F' the corners and the border circle do not tell the mirror's scale, and the std says so"
