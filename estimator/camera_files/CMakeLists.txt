# omni3d_camera_files: a UnifiedCamera to and from OpenCV omnidir, Kalibr omni-radtan and our own
# named YAML fields.
omni3d_library(omni3d_camera_files
  SOURCES src/conversions.cpp src/files.cpp
  DEPS omni3d_model omni3d_io opencv_core)
