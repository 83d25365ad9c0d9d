# Rig poses for tests/stereo/stereo_unseen.sh --trajectory (issue 26 part 3): 6 random poses,
# seed 102, yaws about 60 degrees apart, as scenes/trajectories/stereo_pairs.yaml.
kind: poses
frame_rate: 1
poses:
  - {translation: [-0.156, 0.051, 0.161], rpy_deg: [0, 0, 12.4]}
  - {translation: [-0.039, 0.016, 0.104], rpy_deg: [0, 0, 65.4]}
  - {translation: [-0.039, 0.005, 0.188], rpy_deg: [0, 0, 129.8]}
  - {translation: [-0.102, -0.066, 0.113], rpy_deg: [0, 0, -164.1]}
  - {translation: [-0.021, 0.026, 0.144], rpy_deg: [0, 0, -101.8]}
  - {translation: [-0.142, 0.007, 0.115], rpy_deg: [0, 0, -51.1]}
