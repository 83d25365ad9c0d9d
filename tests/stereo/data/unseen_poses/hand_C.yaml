# Rig poses for tests/stereo/stereo_unseen.sh --trajectory (issue 26 part 3): 6 poses by hand,
# as scenes/trajectories/stereo_pairs.yaml.
kind: poses
frame_rate: 1
poses:
  - {translation: [-0.02, 0.04, 0.17], rpy_deg: [0, 0, -10]}
  - {translation: [-0.15, -0.02, 0.10], rpy_deg: [0, 0, 40]}
  - {translation: [0.06, 0.03, 0.14], rpy_deg: [0, 0, 100]}
  - {translation: [-0.10, 0.10, 0.18], rpy_deg: [0, 0, 200]}
  - {translation: [0.01, -0.12, 0.13], rpy_deg: [0, 0, -80]}
  - {translation: [-0.04, 0.02, 0.20], rpy_deg: [0, 0, 240]}
