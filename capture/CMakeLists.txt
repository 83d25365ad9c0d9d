# omni3d_capture: V4L2 stereo capture into a sequence folder (io/SEQUENCE.md). Linux only.
omni3d_library(omni3d_capture
  SOURCES src/v4l2_device.cpp src/pairing.cpp src/stereo_capture.cpp src/live_source.cpp
  DEPS omni3d_io opencv_core nlohmann_json::nlohmann_json
  PRIVATE_DEPS opencv_imgcodecs Threads::Threads)
