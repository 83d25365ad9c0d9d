# Speed is measured here (Google Benchmark), never by timed unit tests. Not run by ctest.
# omni3d_bench(NAME SOURCES... DEPS...)
function(omni3d_bench name)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_DEPS} benchmark::benchmark benchmark::benchmark_main)
endfunction()

omni3d_bench(calib_bench SOURCES calib_bench.cpp DEPS omni3d_calib omni3d_camera_files opencv_ccalib)
