omni3d_test(calib_tests
  SOURCES calibration_test.cpp view_coverage_test.cpp physical_calibration_test.cpp
  DEPS omni3d_calib omni3d_board omni3d_pipelines opencv_imgproc)
# Real images (tests/data/realdata): boards found per set and a calibration of each. The whole
# run (42 images, about a CPU second each) is build/tests/calib/realdata_tests; ctest runs the
# VMRImage set (10 images, a few seconds on 2 threads) as realdata_vmrimage. The figures of every
# set beside OpenCV's: build/tests/bench/realdata_detect (docs/realdata.md).
add_executable(realdata_tests realdata_test.cpp)
target_link_libraries(realdata_tests PRIVATE omni3d_board omni3d_calib omni3d_pipelines omni3d_io opencv_calib3d
                                             GTest::gtest GTest::gtest_main)
target_compile_definitions(realdata_tests PRIVATE OMNI3D_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
add_test(NAME realdata_vmrimage COMMAND realdata_tests --gtest_filter=*VMRImage*)
set_tests_properties(realdata_vmrimage PROPERTIES TIMEOUT 300)
# Issue 26: every board OpenCV's findChessboardCorners finds in the fisheye set Fisheye1 (15
# images, no mirror) is found (about 0.1 CPU s per image).
add_test(NAME realdata_fisheye COMMAND realdata_tests --gtest_filter=FisheyeRealData.*)
set_tests_properties(realdata_fisheye PROPERTIES TIMEOUT 120)
# Issue 26 part 1: a grid of the raw image's exhaustive search, through a mirror, gives the corners
# of a perspective view (KaidanOmni17, about 2 CPU s).
add_test(NAME realdata_kaidan_exhaustive COMMAND realdata_tests --gtest_filter=RealDataKaidanOmni.*)
set_tests_properties(realdata_kaidan_exhaustive PROPERTIES TIMEOUT 120)
# Issue 26 part 1: the raw image's wide search, through a mirror, finds every board OpenCV finds
# on three KaidanOmni images, and on KaidanOmni 4 and 16 its refined grid is kept without a view
# centred on it (about 2.5 CPU s).
add_test(NAME realdata_kaidan_wide COMMAND realdata_tests --gtest_filter=RealDataKaidanOmniWide.*)
set_tests_properties(realdata_kaidan_wide PROPERTIES TIMEOUT 120)
# Issue 26 part 1: the raw image's exhaustive search, confined around a part of the board (its
# largest grid), still finds MiniOmni12's board (about 0.5 CPU s).
add_test(NAME realdata_miniomni_exhaustive COMMAND realdata_tests --gtest_filter=RealDataMiniOmni.*)
set_tests_properties(realdata_miniomni_exhaustive PROPERTIES TIMEOUT 120)
# Issue 26 part 1: a --board larger than KaidanOmni's is named from the raw image's largest grid,
# or reported without the raw image's exhaustive search where that grid is no whole board (seven
# detections, KaidanOmni3, 8 and VMRImage0 among them, about 4 CPU s in all).
add_test(NAME realdata_kaidan_wrong_board
         COMMAND realdata_tests --gtest_filter=RealDataKaidanOmniWrongBoard.*)
set_tests_properties(realdata_kaidan_wrong_board PROPERTIES TIMEOUT 120)
set_property(GLOBAL APPEND PROPERTY OMNI3D_TEST_TARGETS realdata_tests)
