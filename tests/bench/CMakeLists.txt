# Speed is measured here (Google Benchmark), never by timed unit tests. Not run by ctest.
# omni3d_bench(NAME SOURCES... DEPS...)
function(omni3d_bench name)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_DEPS} benchmark::benchmark benchmark::benchmark_main)
endfunction()

omni3d_bench(model_bench SOURCES model_bench.cpp DEPS omni3d_model)

# The renderer's whole pipeline vs bare Embree traversal of the same rays (its own main).
add_executable(render_bench render_bench.cpp)
target_link_libraries(render_bench PRIVATE omni3d_sim benchmark::benchmark)
target_compile_definitions(render_bench PRIVATE OMNI3D_SOURCE_DIR="${CMAKE_SOURCE_DIR}")

omni3d_bench(calib_bench SOURCES calib_bench.cpp DEPS omni3d_calib omni3d_camera_files opencv_ccalib)

# Boards found per real image set, ours beside OpenCV's detectors (its own main; a tool, no truth).
add_executable(realdata_detect realdata_detect.cpp)
target_link_libraries(realdata_detect PRIVATE omni3d_board omni3d_calib omni3d_features omni3d_pipelines
                      omni3d_io opencv_calib3d CLI11::CLI11)
target_compile_definitions(realdata_detect PRIVATE OMNI3D_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
omni3d_bench(detect_bench SOURCES detect_bench.cpp DEPS omni3d_board omni3d_calib omni3d_io opencv_imgproc)
target_compile_definitions(detect_bench PRIVATE OMNI3D_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
# SLAM front end and tracking on a rendered sequence (OMNI3D_SLAM_SEQUENCE), per stage.
omni3d_bench(slam_bench SOURCES slam_bench.cpp DEPS omni3d_pipelines omni3d_slam omni3d_features)
# Corner refinements compared on the real sets through our solver (its own main; a tool, no truth).
add_executable(corner_compare corner_compare.cpp)
target_link_libraries(corner_compare PRIVATE omni3d_board omni3d_calib omni3d_io omni3d_pipelines
                      opencv_calib3d)
target_compile_definitions(corner_compare PRIVATE OMNI3D_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
# The real fisheye sets through cv::omnidir and omni3d's calibrate on OpenCV's corners (a tool).
add_executable(fisheye_calib fisheye_calib.cpp)
target_link_libraries(fisheye_calib PRIVATE omni3d_board omni3d_calib omni3d_pipelines omni3d_io opencv_calib3d
                                            opencv_ccalib)
target_compile_definitions(fisheye_calib PRIVATE OMNI3D_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
# The gnomonic corner refinement's CPU per corner on real views and a render (refine_corners_gnomonic).
omni3d_bench(refine_bench SOURCES refine_bench.cpp DEPS omni3d_board omni3d_io opencv_imgproc)
target_compile_definitions(refine_bench PRIVATE OMNI3D_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
