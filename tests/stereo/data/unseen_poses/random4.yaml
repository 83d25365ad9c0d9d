# Rig poses for tests/stereo/stereo_unseen.sh --trajectory (issue 26 part 3): 6 random poses,
# seed 104, yaws about 60 degrees apart, as scenes/trajectories/stereo_pairs.yaml.
kind: poses
frame_rate: 1
poses:
  - {translation: [-0.010, -0.065, 0.133], rpy_deg: [0, 0, 68.8]}
  - {translation: [0.010, -0.116, 0.117], rpy_deg: [0, 0, 124.0]}
  - {translation: [-0.169, 0.037, 0.133], rpy_deg: [0, 0, -170.5]}
  - {translation: [0.024, 0.020, 0.139], rpy_deg: [0, 0, -118.0]}
  - {translation: [-0.038, 0.031, 0.141], rpy_deg: [0, 0, -67.7]}
  - {translation: [-0.061, -0.058, 0.118], rpy_deg: [0, 0, -3.4]}
