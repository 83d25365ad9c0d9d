# Rig poses for tests/stereo/stereo_unseen.sh --trajectory (issue 26 part 3): 6 random poses,
# seed 106, yaws about 60 degrees apart, as scenes/trajectories/stereo_pairs.yaml.
kind: poses
frame_rate: 1
poses:
  - {translation: [-0.196, 0.106, 0.182], rpy_deg: [0, 0, 54.7]}
  - {translation: [0.010, 0.073, 0.119], rpy_deg: [0, 0, 89.3]}
  - {translation: [-0.105, -0.012, 0.165], rpy_deg: [0, 0, 176.8]}
  - {translation: [-0.006, -0.053, 0.148], rpy_deg: [0, 0, -131.7]}
  - {translation: [-0.129, -0.002, 0.107], rpy_deg: [0, 0, -88.2]}
  - {translation: [0.012, -0.077, 0.143], rpy_deg: [0, 0, -21.9]}
