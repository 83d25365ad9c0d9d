# omni3d_reports: report writers (Markdown, HTML) from metrics JSON, the paper's reference values,
# and the figures (drawn by plots/figures.py with Debian's python3-matplotlib).
omni3d_library(omni3d_reports
  SOURCES src/format.cpp src/report.cpp src/figures.cpp src/figure_data.cpp
  DEPS omni3d_io Eigen3::Eigen nlohmann_json::nlohmann_json)
# Debian's interpreter, where python3-matplotlib is (not a virtualenv's python3 on PATH).
set(OMNI3D_PYTHON /usr/bin/python3 CACHE FILEPATH "Python 3 with matplotlib, for the report figures")
target_compile_definitions(omni3d_reports PRIVATE OMNI3D_PYTHON="${OMNI3D_PYTHON}")
# plots/figures.py goes into the library (src/figures_script.h.in), not its path: an installed
# omni3d runs no file of the source tree. Editing the script re-runs this configuration.
file(READ ${CMAKE_CURRENT_SOURCE_DIR}/plots/figures.py OMNI3D_FIGURES_PY)
configure_file(src/figures_script.h.in ${CMAKE_CURRENT_BINARY_DIR}/generated/figures_script.h
               @ONLY)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS plots/figures.py)
target_include_directories(omni3d_reports PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated)
