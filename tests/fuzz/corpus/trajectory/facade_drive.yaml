# 30 m along the building front at 0.5 m/s, a frame every 0.5 m; a gentle S curve.
kind: spline
frame_rate: 1
speed: 0.5
height: 0.8
waypoints: [[0, 0], [7.5, 0.4], [15, -0.3], [22.5, 0.3], [30, 0]]
odometry: {distance_sigma_per_m: 0.02, heading_sigma_per_m: 0.01, heading_sigma_per_rad: 0.03}
