# Rig poses for tests/stereo/stereo_unseen.sh --trajectory (issue 26 part 3): 6 random poses,
# seed 103, yaws about 60 degrees apart, as scenes/trajectories/stereo_pairs.yaml.
kind: poses
frame_rate: 1
poses:
  - {translation: [-0.013, 0.056, 0.121], rpy_deg: [0, 0, 57.4]}
  - {translation: [-0.043, -0.091, 0.138], rpy_deg: [0, 0, 106.1]}
  - {translation: [0.027, -0.092, 0.108], rpy_deg: [0, 0, -169.6]}
  - {translation: [0.015, -0.114, 0.123], rpy_deg: [0, 0, -129.6]}
  - {translation: [-0.167, 0.006, 0.118], rpy_deg: [0, 0, -73.0]}
  - {translation: [-0.009, 0.054, 0.142], rpy_deg: [0, 0, -4.0]}
