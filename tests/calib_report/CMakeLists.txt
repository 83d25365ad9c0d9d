# The calibration report's data and folder (omni3d_calib_report), from synthetic calibrations.
omni3d_test(calib_report_tests
  SOURCES calib_report_test.cpp
  DEPS omni3d_calib_report)
target_include_directories(calib_report_tests PRIVATE ${CMAKE_SOURCE_DIR}/tests/board)
# The reports of `calibrate --report` and `stereo-calibrate --report` on the cli_stereo fixture's
# renders (fixture calib_reports; tests/reports loads them in the browser).
set(OMNI3D_CALIB_REPORTS ${CMAKE_BINARY_DIR}/test_out/calib_reports)
set(OMNI3D_CALIB_REPORTS ${OMNI3D_CALIB_REPORTS} PARENT_SCOPE)
add_test(NAME calib_report.cli_reports
         COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/calib_reports.sh $<TARGET_FILE:omni3d>
                 ${CMAKE_BINARY_DIR}/test_out/cli_stereo ${OMNI3D_CALIB_REPORTS})
set_tests_properties(calib_report.cli_reports PROPERTIES TIMEOUT 300
  FIXTURES_REQUIRED cli_stereo_inputs FIXTURES_SETUP calib_reports)
