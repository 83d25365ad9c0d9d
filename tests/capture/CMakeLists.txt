# The emulated V4L2 device (LD_PRELOAD) and the tests that drive the real capture code through it.
add_library(v4l2_emu SHARED v4l2_emu.cpp)
target_link_libraries(v4l2_emu PRIVATE opencv_imgcodecs ${CMAKE_DL_LIBS})
add_executable(capture_tests pairing_test.cpp pair_writer_test.cpp capture_cli_test.cpp live_cli_test.cpp)
target_link_libraries(capture_tests PRIVATE omni3d_capture omni3d_io nlohmann_json::nlohmann_json
                                            opencv_imgcodecs GTest::gtest GTest::gtest_main)
target_compile_definitions(capture_tests PRIVATE OMNI3D_BINARY_DIR="${CMAKE_BINARY_DIR}"
                                                 OMNI3D_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
                                                 OMNI3D_EMU_LIB="$<TARGET_FILE:v4l2_emu>")
add_dependencies(capture_tests omni3d v4l2_emu)
set_property(GLOBAL APPEND PROPERTY OMNI3D_TEST_TARGETS capture_tests)
# The round trip plays the cli_stereo fixture's render through the emulated cameras.
gtest_discover_tests(capture_tests DISCOVERY_TIMEOUT 60
                     PROPERTIES TIMEOUT 300 FIXTURES_REQUIRED cli_stereo_inputs)
