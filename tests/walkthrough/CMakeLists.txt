# docs/walkthrough.md, from two cameras to a map: its marked commands run as written, on the
# emulated cameras (tests/capture/v4l2_emu.cpp) fed with the cli_stereo fixture's board render and
# a drive rendered by the script; then its score and rig are held against the renders' truth.
add_test(NAME walkthrough.two_cameras_to_a_map
         COMMAND ${OMNI3D_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/run_walkthrough.py
                 --omni3d $<TARGET_FILE:omni3d> --emu $<TARGET_FILE:v4l2_emu>
                 --fixture ${CMAKE_BINARY_DIR}/test_out/cli_stereo --source ${CMAKE_SOURCE_DIR}
                 --work ${CMAKE_BINARY_DIR}/test_out/walkthrough
                 ${CMAKE_SOURCE_DIR}/docs/walkthrough.md)
set_tests_properties(walkthrough.two_cameras_to_a_map PROPERTIES
  TIMEOUT 300 FIXTURES_REQUIRED cli_stereo_inputs)
