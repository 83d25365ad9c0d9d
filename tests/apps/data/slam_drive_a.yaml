# Issue 23's map test, the first drive (the one mapped): 2 m along the building front
# (scenes/building_front.yaml), a frame every 0.5 m.
kind: spline
frame_rate: 1
speed: 0.5
height: 0.8
waypoints: [[0, 0], [2, 0.1]]
odometry: {distance_sigma_per_m: 0.02, heading_sigma_per_m: 0.01, heading_sigma_per_rad: 0.03}
