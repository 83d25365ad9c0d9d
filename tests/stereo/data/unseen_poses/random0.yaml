# Rig poses for tests/stereo/stereo_unseen.sh --trajectory (issue 26 part 3): 6 random poses,
# seed 100, yaws about 60 degrees apart, as scenes/trajectories/stereo_pairs.yaml.
kind: poses
frame_rate: 1
poses:
  - {translation: [0.000, 0.049, 0.173], rpy_deg: [0, 0, 7.4]}
  - {translation: [0.008, 0.008, 0.108], rpy_deg: [0, 0, 66.7]}
  - {translation: [-0.188, 0.104, 0.195], rpy_deg: [0, 0, 127.4]}
  - {translation: [-0.120, 0.064, 0.120], rpy_deg: [0, 0, -176.2]}
  - {translation: [-0.151, -0.037, 0.163], rpy_deg: [0, 0, -120.9]}
  - {translation: [-0.145, 0.109, 0.156], rpy_deg: [0, 0, -37.4]}
