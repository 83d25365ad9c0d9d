# omni3d's Embree renderer against POV-Ray 3.7 (issue 4): the same room (boards, bricks, poster,
# noise walls, a crate; ambient plus two directional lights, one with shadows) seen by the
# paper's sensor at 1024 x 1024 with 4 x 4 rays per pixel in both renderers.
name: pov_agreement
description: >-
  The scene is exported to POV-Ray (mirror quadric, exact board polygons, image maps of the
  procedural textures at 2 mm) and rendered by both renderers at matched anti-aliasing; PSNR
  inside the mirror disc and the board corners refined with cv::cornerSubPix in both images.
seed: 1
stages:
  - name: agreement
    type: compare_renderers
    params:
      scene: tests/sim/data/pov_agreement_scene.yaml
      design: designs/paper_stereo_10cm.yaml
      sensors: [low]
      samples_per_axis: 4
      povray_threads: 2
      texels_per_metre: 500
checks:
  - metric: agreement.low.psnr_db
    min: 30
    why: "the two renderers see the same scene (issue 4: PSNR >= 30 dB in the disc)"
  - metric: agreement.low.corner_rms_px
    max: 0.05
    why: "board corners measured in the two renders agree (issue 4: <= 0.05 px rms)"
  - metric: agreement.low.corners
    min: 60
    why: "both boards' 70 inner corners are visible and refined in both images"
