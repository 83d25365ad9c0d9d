omni3d_test(reports_tests
  SOURCES report_test.cpp
  DEPS omni3d_reports)
