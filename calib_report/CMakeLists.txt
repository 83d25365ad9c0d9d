# omni3d_calib_report: the calibration report of `omni3d calibrate / stereo-calibrate --report`
# (residuals, coverage, parameters with their std devs and correlations, the rig's epipolar
# curves), written as the scenario reports are (omni3d_reports).
omni3d_library(omni3d_calib_report
  SOURCES src/residuals.cpp src/sensor_stage.cpp src/rig_stage.cpp src/report_figures.cpp
          src/write_report.cpp src/disc.cpp
  DEPS omni3d_reports omni3d_image omni3d_board omni3d_calib omni3d_stereo omni3d_geometry omni3d_io nlohmann_json::nlohmann_json)
