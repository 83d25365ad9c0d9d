# Rig poses for tests/stereo/stereo_unseen.sh --trajectory (issue 26 part 3): 6 random poses,
# seed 107, yaws about 60 degrees apart, as scenes/trajectories/stereo_pairs.yaml.
kind: poses
frame_rate: 1
poses:
  - {translation: [0.053, 0.038, 0.148], rpy_deg: [0, 0, 17.2]}
  - {translation: [-0.164, 0.120, 0.175], rpy_deg: [0, 0, 69.1]}
  - {translation: [-0.045, 0.050, 0.191], rpy_deg: [0, 0, 127.3]}
  - {translation: [-0.119, -0.075, 0.159], rpy_deg: [0, 0, -171.8]}
  - {translation: [-0.009, -0.087, 0.137], rpy_deg: [0, 0, -92.6]}
  - {translation: [-0.158, -0.002, 0.115], rpy_deg: [0, 0, -57.9]}
