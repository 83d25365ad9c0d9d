# Rig poses for tests/stereo/stereo_unseen.sh --trajectory (issue 26 part 3): 6 random poses,
# seed 105, yaws about 60 degrees apart, as scenes/trajectories/stereo_pairs.yaml.
kind: poses
frame_rate: 1
poses:
  - {translation: [0.006, 0.108, 0.131], rpy_deg: [0, 0, 48.2]}
  - {translation: [-0.113, -0.081, 0.135], rpy_deg: [0, 0, 120.7]}
  - {translation: [-0.162, 0.038, 0.135], rpy_deg: [0, 0, -179.8]}
  - {translation: [-0.088, -0.027, 0.146], rpy_deg: [0, 0, -137.2]}
  - {translation: [0.039, -0.065, 0.199], rpy_deg: [0, 0, -55.9]}
  - {translation: [0.050, 0.076, 0.153], rpy_deg: [0, 0, -4.0]}
