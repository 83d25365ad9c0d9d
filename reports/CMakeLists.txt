# omni3d_reports: report writers (Markdown, HTML) from metrics JSON, the paper's reference values,
# and the figures (drawn by plots/figures.py with Debian's python3-matplotlib).
omni3d_library(omni3d_reports
  SOURCES src/format.cpp src/report.cpp src/figures.cpp src/figure_data.cpp
  DEPS omni3d_io Eigen3::Eigen nlohmann_json::nlohmann_json)
# Debian's interpreter, where python3-matplotlib is (not a virtualenv's python3 on PATH).
set(OMNI3D_PYTHON /usr/bin/python3 CACHE FILEPATH "Python 3 with matplotlib, for the report figures")
target_compile_definitions(omni3d_reports PRIVATE
  OMNI3D_PYTHON="${OMNI3D_PYTHON}"
  OMNI3D_FIGURES_SCRIPT="${CMAKE_CURRENT_SOURCE_DIR}/plots/figures.py")
