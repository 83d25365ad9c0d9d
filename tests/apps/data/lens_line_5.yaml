# 1 m along building_front.yaml's facade, 0.25 m per frame (5 frames), for the wide-angle SLAM run.
kind: spline
frame_rate: 1
speed: 0.25
height: 0.8
waypoints: [[0, 0], [0.5, 0.02], [1.0, 0.0]]
