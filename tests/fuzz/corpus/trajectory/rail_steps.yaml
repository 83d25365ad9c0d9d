# The rail: 0, 100, ..., 600 mm along the rig's x axis, one frame per step.
kind: poses
frame_rate: 1
poses:
  - {translation: [0.0, 0, 0.8], rpy_deg: [0, 0, 0]}
  - {translation: [0.1, 0, 0.8], rpy_deg: [0, 0, 0]}
  - {translation: [0.2, 0, 0.8], rpy_deg: [0, 0, 0]}
  - {translation: [0.3, 0, 0.8], rpy_deg: [0, 0, 0]}
  - {translation: [0.4, 0, 0.8], rpy_deg: [0, 0, 0]}
  - {translation: [0.5, 0, 0.8], rpy_deg: [0, 0, 0]}
  - {translation: [0.6, 0, 0.8], rpy_deg: [0, 0, 0]}
