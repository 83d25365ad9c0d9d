# The first 6 m of facade_drive.yaml (0.5 m per frame, 13 frames), for the SLAM run in ctest.
kind: spline
frame_rate: 1
speed: 0.5
height: 0.8
waypoints: [[0, 0], [3, 0.2], [6, 0.1]]
odometry: {distance_sigma_per_m: 0.02, heading_sigma_per_m: 0.01, heading_sigma_per_rad: 0.03}
