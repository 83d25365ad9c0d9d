# Rig poses for tests/stereo/stereo_unseen.sh --trajectory (issue 26 part 3): 6 poses by hand,
# as scenes/trajectories/stereo_pairs.yaml.
kind: poses
frame_rate: 1
poses:
  - {translation: [0.05, 0.02, 0.13], rpy_deg: [0, 0, 20]}
  - {translation: [-0.12, 0.08, 0.16], rpy_deg: [0, 0, 80]}
  - {translation: [0.02, -0.08, 0.11], rpy_deg: [0, 0, 150]}
  - {translation: [-0.18, 0.03, 0.17], rpy_deg: [0, 0, -160]}
  - {translation: [0.03, 0.12, 0.12], rpy_deg: [0, 0, -100]}
  - {translation: [-0.08, -0.06, 0.19], rpy_deg: [0, 0, -35]}
