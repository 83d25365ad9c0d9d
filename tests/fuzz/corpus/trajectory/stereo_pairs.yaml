# Rig poses (world_from_rig) for the Table 3 pairs: the board of scenes/stereo_pairs_board.yaml
# seen at several azimuths, distances and heights in both sensors.
kind: poses
frame_rate: 1
poses:
  - {translation: [0.00, 0.00, 0.15], rpy_deg: [0, 0, 0]}
  - {translation: [-0.10, 0.05, 0.12], rpy_deg: [0, 0, 55]}
  - {translation: [0.05, -0.05, 0.18], rpy_deg: [0, 0, 125]}
  - {translation: [-0.20, 0.00, 0.15], rpy_deg: [0, 0, 180]}
  - {translation: [0.00, 0.10, 0.14], rpy_deg: [0, 0, -120]}
  - {translation: [-0.05, -0.10, 0.16], rpy_deg: [0, 0, -60]}
