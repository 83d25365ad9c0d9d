# omni3d_sim: the Embree ray tracer, scenes, ground truth, POV-Ray export (issue 3, 4).
omni3d_library(omni3d_sim
  SOURCES src/pov_geometry.cpp src/povray_runner.cpp
  DEPS omni3d_io omni3d_model opencv_core opencv_imgproc)
