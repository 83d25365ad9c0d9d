# omni3d_reports: report writers (Markdown, HTML) from metrics JSON, and the paper's reference values.
omni3d_library(omni3d_reports
  SOURCES src/format.cpp src/report.cpp
  DEPS nlohmann_json::nlohmann_json)
