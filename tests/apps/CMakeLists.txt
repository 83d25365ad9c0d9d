# The subcommands through the real command line, on a tiny rendered pair set. The inputs are made
# once by a ctest fixture (make_inputs.sh); run directly, a test binary makes them (cli.h).
set(CLI_STEREO_DIR ${CMAKE_BINARY_DIR}/test_out/cli_stereo)
add_test(NAME cli_stereo.inputs
         COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/make_inputs.sh $<TARGET_FILE:omni3d>
                 ${CMAKE_SOURCE_DIR} ${CLI_STEREO_DIR})
set_tests_properties(cli_stereo.inputs PROPERTIES FIXTURES_SETUP cli_stereo_inputs TIMEOUT 300)

# omni3d_cli_test(NAME SOURCE [NO_INPUTS | FIXTURE F] [DEPS...]): a GoogleTest binary that drives
# the built omni3d; NO_INPUTS: without the cli_stereo fixture; FIXTURE: with fixture F instead.
function(omni3d_cli_test name source)
  cmake_parse_arguments(ARG "NO_INPUTS" "FIXTURE" "" ${ARGN})
  set(fixture FIXTURES_REQUIRED cli_stereo_inputs)
  if(ARG_NO_INPUTS)
    set(fixture)
  endif()
  if(ARG_FIXTURE)
    set(fixture FIXTURES_REQUIRED ${ARG_FIXTURE})
  endif()
  add_executable(${name} ${source})
  target_link_libraries(${name} PRIVATE ${ARG_UNPARSED_ARGUMENTS} GTest::gtest GTest::gtest_main)
  target_include_directories(${name} PRIVATE ${CMAKE_SOURCE_DIR}/tests/support)
  target_compile_definitions(${name} PRIVATE OMNI3D_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
                                             OMNI3D_BINARY_DIR="${CMAKE_BINARY_DIR}")
  add_dependencies(${name} omni3d)
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60
                       PROPERTIES TIMEOUT 300 ${fixture})
  set_property(GLOBAL APPEND PROPERTY OMNI3D_TEST_TARGETS ${name})
endfunction()

# stereo-calibrate and epipolar.
omni3d_cli_test(cli_stereo_tests cli_stereo_test.cpp omni3d_io opencv_core opencv_imgproc)
# Output folders, output paths, flags and exit codes.
omni3d_cli_test(cli_output_tests cli_output_test.cpp)
# Issue 22's low items: image folders, calibration sizes and plausibility, epipolar pixels, the
# stereo sanity gate, CLI11's messages, a disk filled during a run.
omni3d_cli_test(cli_input_tests cli_input_test.cpp omni3d_io opencv_core)
# SIGKILL of render, run, calibrate and capture at random points.
omni3d_cli_test(kill_tests kill_test.cpp omni3d_io)
# ... and of capture, on the emulated cameras (tests/capture/v4l2_emu.cpp).
target_compile_definitions(kill_tests PRIVATE OMNI3D_EMU_LIB="$<TARGET_FILE:v4l2_emu>")
add_dependencies(kill_tests v4l2_emu)
# Outputs against inputs, links at staging names, mount points (issue 22 items 1, 2 and 7).
omni3d_cli_test(cli_inputs_tests cli_inputs_test.cpp)
# omni3d eval (issue 24) on trajectories written by the test.
omni3d_cli_test(cli_eval_tests cli_eval_test.cpp NO_INPUTS nlohmann_json::nlohmann_json)
# Issue 25: calibrate --model physical on corners projected through the exact reflection.
omni3d_cli_test(cli_physical_tests cli_physical_test.cpp NO_INPUTS omni3d_calib omni3d_board omni3d_pipelines omni3d_io)
# Progress lines on a terminal and their absence elsewhere (issue 24).
omni3d_cli_test(cli_progress_tests cli_progress_test.cpp)
# Issue 22: mono sequences, coordinates, blurs, frame gaps, signals in a realtime replay's sleep,
# SLAM that tracks nothing, object counts and POV-Ray texture sizes.
omni3d_cli_test(cli_bad_input_tests cli_bad_input_test.cpp omni3d_pipelines omni3d_camera_files)
# Wide-angle lenses without a mirror (issue 26 part 5): render, stereo-calibrate, slam.
omni3d_cli_test(cli_wide_angle_tests cli_wide_angle_test.cpp NO_INPUTS omni3d_io)
# Issue 23: a map saved from one drive and a second drive localised in it (make_slam_map_inputs.sh
# renders both once, the fixture cli_slam_map.inputs).
add_test(NAME cli_slam_map.inputs
         COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/make_slam_map_inputs.sh $<TARGET_FILE:omni3d>
                 ${CMAKE_SOURCE_DIR} ${CMAKE_BINARY_DIR}/test_out/cli_slam_map)
set_tests_properties(cli_slam_map.inputs PROPERTIES FIXTURES_SETUP cli_slam_map_inputs TIMEOUT 300)
omni3d_cli_test(cli_slam_map_tests cli_slam_map_test.cpp FIXTURE cli_slam_map_inputs omni3d_eval omni3d_pipelines
                nlohmann_json::nlohmann_json)
# The exit codes' mapping (apps/exit_codes.h), every code of the README including 1.
omni3d_test(exit_codes_tests
  SOURCES exit_codes_test.cpp
  DEPS omni3d_runner omni3d_capture omni3d_io)
target_include_directories(exit_codes_tests PRIVATE ${CMAKE_SOURCE_DIR}/apps)
