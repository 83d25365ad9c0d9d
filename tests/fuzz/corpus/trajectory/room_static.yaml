# One frame: the rig at the room's origin, low focus 0.8 m above the floor.
kind: poses
poses:
  - {translation: [0, 0, 0.8], rpy_deg: [0, 0, 0]}
