# Issue 23's map test, the second drive (localised in the first one's map): another line, 0.3 to
# 0.5 m beside the first, 1.5 m, a frame every 0.5 m.
kind: spline
frame_rate: 1
speed: 0.5
height: 0.8
waypoints: [[0.3, 0.5], [1.8, 0.5]]
odometry: {distance_sigma_per_m: 0.02, heading_sigma_per_m: 0.01, heading_sigma_per_rad: 0.03}
