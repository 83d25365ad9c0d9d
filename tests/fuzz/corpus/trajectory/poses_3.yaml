# The first three rig poses of scenes/trajectories/stereo_pairs.yaml.
kind: poses
frame_rate: 1
poses:
  - {translation: [0.00, 0.00, 0.15], rpy_deg: [0, 0, 0]}
  - {translation: [-0.10, 0.05, 0.12], rpy_deg: [0, 0, 55]}
  - {translation: [0.05, -0.05, 0.18], rpy_deg: [0, 0, 125]}
