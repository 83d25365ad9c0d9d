# The stereo subcommands through the real command line, on a tiny rendered pair set. The inputs
# are made once by a ctest fixture (make_inputs.sh); run directly, the test binary makes them.
set(CLI_STEREO_DIR ${CMAKE_BINARY_DIR}/test_out/cli_stereo)
add_executable(cli_stereo_tests cli_stereo_test.cpp)
target_link_libraries(cli_stereo_tests PRIVATE omni3d_io opencv_core opencv_imgproc GTest::gtest GTest::gtest_main)
target_compile_definitions(cli_stereo_tests PRIVATE OMNI3D_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
                                                    OMNI3D_BINARY_DIR="${CMAKE_BINARY_DIR}")
add_dependencies(cli_stereo_tests omni3d)
add_test(NAME cli_stereo.inputs
         COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/make_inputs.sh $<TARGET_FILE:omni3d>
                 ${CMAKE_SOURCE_DIR} ${CLI_STEREO_DIR})
set_tests_properties(cli_stereo.inputs PROPERTIES FIXTURES_SETUP cli_stereo_inputs TIMEOUT 300)
gtest_discover_tests(cli_stereo_tests DISCOVERY_TIMEOUT 60
                     PROPERTIES TIMEOUT 300 FIXTURES_REQUIRED cli_stereo_inputs)
