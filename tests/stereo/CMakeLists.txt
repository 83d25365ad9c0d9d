omni3d_test(stereo_tests
  SOURCES absolute_orientation_test.cpp stereo_calibration_test.cpp
          board_order_test.cpp board_pairs_test.cpp physical_stereo_test.cpp
  DEPS omni3d_stereo opencv_imgcodecs)
omni3d_test(stereo_scenario_tests
  SOURCES paper_scenarios_test.cpp
  DEPS omni3d_runner)

# Issue 26 part 3: stereo-calibrate's default (no --calib-*) on 6 renders of an unseen mirror
# (cv::omnidir beside it by hand: stereo_unseen.sh without --omnidir 0); the goal, baseline error
# <= 0.02 %, is the check; swapped or shifted pairs must be refused, and a board seen by one
# sensor only used. About 14 s of CPU.
add_executable(stereo_unseen stereo_unseen.cpp)
target_link_libraries(stereo_unseen PRIVATE omni3d_stereo omni3d_pipelines omni3d_io opencv_ccalib)
add_test(NAME stereo.unseen_mirror_default
         COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/stereo_unseen.sh $<TARGET_FILE:omni3d>
                 $<TARGET_FILE:stereo_unseen> ${CMAKE_SOURCE_DIR}
                 ${CMAKE_BINARY_DIR}/test_out/stereo_unseen --max-pct 0.02 --omnidir 0)
set_tests_properties(stereo.unseen_mirror_default PROPERTIES TIMEOUT 300)
