# Issue 25 part 4, by hand (about 15 s of CPU): design_study.yaml's tolerances of the camera's
# placement for each of its six sensors, with the unified model in the true sensor frame
# (mirror_fidelity's floor) and with its frame fitted too (the floor a calibration reaches: its
# board poses move the viewpoint with a camera moved across the axis), three targets.
name: design_tolerances
description: >-
  How far from the mirror's second focus (across and along the axis) and how much tilted the
  camera of each design may be before the unified model's floor exceeds 0.05, 0.1 or 0.25 px rms
  over the whole mirror at 1 and 10 m, the model's frame fixed and free.
seed: 11
stages:
  - name: tolerances
    type: design_tolerances
    params:
      sensor:
        mirror: {a: 0.0281, b: 0.0234, rim_radius: 0.030}
        camera: {focal_px: 1350, width: 1024, height: 1024, principal_point: [511.5, 511.5]}
      grid: {radial: 8, azimuthal: 16, inner_radius_fraction: 0.1}
      distances_m: [1, 10]
      targets_px: [0.05, 0.1, 0.25]
      max_offset_mm: 10
      max_tilt_deg: 5
      frames: [fixed, free]
      steps: 10
    sweep:
      variants:
        - {label: narrow1k, set: {sensor.mirror.a: 0.024, sensor.mirror.b: 0.026, sensor.camera: {focal_px: 1181, width: 1024, height: 1024, principal_point: [511.5, 511.5]}}}
        - {label: paper1k, set: {sensor.mirror.a: 0.0281, sensor.mirror.b: 0.0234, sensor.camera: {focal_px: 1350, width: 1024, height: 1024, principal_point: [511.5, 511.5]}}}
        - {label: wide1k, set: {sensor.mirror.a: 0.036, sensor.mirror.b: 0.018, sensor.camera: {focal_px: 1808, width: 1024, height: 1024, principal_point: [511.5, 511.5]}}}
        - {label: narrow2k, set: {sensor.mirror.a: 0.024, sensor.mirror.b: 0.026, sensor.camera: {focal_px: 2362, width: 2048, height: 2048, principal_point: [1023.5, 1023.5]}}}
        - {label: paper2k, set: {sensor.mirror.a: 0.0281, sensor.mirror.b: 0.0234, sensor.camera: {focal_px: 2700, width: 2048, height: 2048, principal_point: [1023.5, 1023.5]}}}
        - {label: wide2k, set: {sensor.mirror.a: 0.036, sensor.mirror.b: 0.018, sensor.camera: {focal_px: 3616, width: 2048, height: 2048, principal_point: [1023.5, 1023.5]}}}
      table: [t0p05px.frame_fixed.across_mm, t0p05px.frame_free.across_mm, t0p1px.frame_fixed.across_mm, t0p1px.frame_free.across_mm, t0p1px.frame_fixed.tilt_deg, t0p25px.frame_fixed.across_mm, t0p25px.frame_free.across_mm, t0p25px.frame_fixed.tilt_deg]
checks:
  - metric: tolerances.variants.paper1k.t0p05px.frame_free.across_mm
    min: 0.3
    why: "a calibration moves the unified model's viewpoint with the camera: physical_calibration's 0.5 mm across stayed near the noise floor"
  - metric: tolerances.variants.paper1k.t0p05px.frame_fixed.across_mm
    max: 0.045
    why: "in the true sensor frame the floor is mirror_fidelity's (0.146 px at 0.1 mm)"
