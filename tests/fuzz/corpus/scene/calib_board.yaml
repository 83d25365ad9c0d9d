# Calibration: one 9 x 6 inner-corner checkerboard (40 mm squares, 40 mm white margin) at
# the world origin, alone in front of a grey background. The rig poses that view it are
# the trajectories calib_set_a.yaml and calib_set_b.yaml (scripts/gen_sim_scenes.py).
background: 0.35
lighting: {ambient: 1.0}
objects:
  - name: board
    type: board
    inner_cols: 9
    inner_rows: 6
    square: 0.04
    margin: 0.04
