# omni3d_camera_files: the file formats of a UnifiedCamera, beside io (which holds the formats that
# know no camera): our own named YAML fields, OpenCV omnidir and Kalibr omni-radtan files, and
# the conversions to and from the peers' parameters at that file boundary. The estimator takes
# and returns cameras as data.
omni3d_library(omni3d_camera_files
  SOURCES src/conversions.cpp src/files.cpp
  DEPS omni3d_model omni3d_io opencv_core)
