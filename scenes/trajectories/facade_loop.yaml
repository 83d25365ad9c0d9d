# A loop in front of the building (scenes/building_front.yaml): an ellipse 8 m x 3 m between the
# facade (y = 4) and the hedges (y = -3.5), driven 1.1 times so that the last 2 m pass the start
# again (the loop to close). A frame every 0.5 m, the facade drive's wheel odometry noise.
kind: loop
frame_rate: 1
speed: 0.5
height: 0.8
centre: [5, 0.25]
radii: [4, 1.5]
laps: 1.1
odometry: {distance_sigma_per_m: 0.02, heading_sigma_per_m: 0.01, heading_sigma_per_rad: 0.03}
