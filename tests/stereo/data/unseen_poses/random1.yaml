# Rig poses for tests/stereo/stereo_unseen.sh --trajectory (issue 26 part 3): 6 random poses,
# seed 101, yaws about 60 degrees apart, as scenes/trajectories/stereo_pairs.yaml.
kind: poses
frame_rate: 1
poses:
  - {translation: [0.051, 0.102, 0.147], rpy_deg: [0, 0, 25.7]}
  - {translation: [-0.144, -0.067, 0.129], rpy_deg: [0, 0, 99.8]}
  - {translation: [-0.145, 0.113, 0.107], rpy_deg: [0, 0, 160.6]}
  - {translation: [-0.177, 0.065, 0.137], rpy_deg: [0, 0, -154.3]}
  - {translation: [-0.115, 0.033, 0.140], rpy_deg: [0, 0, -86.0]}
  - {translation: [-0.088, -0.047, 0.111], rpy_deg: [0, 0, -33.9]}
