# Rig poses in front of scenes/stereo_pairs_board.yaml's board (0.6 m ahead along rig x): the
# board near the centre and toward the edges of the lenses' field, tilted.
kind: poses
frame_rate: 1
poses:
  - {translation: [0.30, -0.06, 0.10], rpy_deg: [0, 0, 0]}
  - {translation: [0.30, 0.00, 0.12], rpy_deg: [10, -15, 30]}
  - {translation: [0.25, -0.30, 0.05], rpy_deg: [-10, 10, -40]}
  - {translation: [0.35, 0.05, 0.30], rpy_deg: [20, 35, 20]}
  - {translation: [0.35, -0.20, -0.05], rpy_deg: [0, -30, -15]}
