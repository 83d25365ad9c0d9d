# The unified model against the real mirror (paper section 2, Fig 2-3): exact at F', and what it
# costs when the camera is moved or tilted off F' and a unified model with distortion is refitted.
name: mirror_fidelity
description: >-
  Exact reflection map of a hyperbolic mirror with a 1024x1024 perspective camera against the
  unified model, over the whole mirror; then, for the camera displaced along and across the axis
  and tilted, the residual of the best unified model with distortion fitted to the exact map.
seed: 1
stages:
  - name: fidelity
    type: mirror_fidelity
    params:
      mirror: {a: 0.0281, b: 0.0234, rim_radius: 0.03}
      camera: {width: 1024, height: 1024, rim_fill: 0.95}
      grid: {radial: 40, azimuthal: 90, inner_radius_fraction: 0.1}
      distances_m: [1.0, 10.0]
      displacements_mm: [0.1, 0.5, 1, 2, 5]
      tilts_deg: [0.1, 0.5, 1]
checks:
  - metric: fidelity.nominal.nominal_model_max_px
    max: 1.0e-6
    why: "at F' the unified model with the mirror's xi and gamma is exact"
  - metric: fidelity.nominal.fit_max_px
    max: 1.0e-6
    why: "refitting from the exact model must not move away from it"
  - metric: fidelity.nominal.points
    min: 7200
    why: "the grid covers the mirror: 40 x 90 bearings at 2 distances, all seen at F'"
  - metric: fidelity.along_0p1mm.fit_rms_px
    max: 0.05
    why: "0.1 mm along the axis is a negligible loss of the single viewpoint"
  - metric: fidelity.across_5mm.nominal_model_rms_px
    min: 1.0
    why: "a 5 mm shift across the axis must show in the unrefitted model (the comparison sees it)"
