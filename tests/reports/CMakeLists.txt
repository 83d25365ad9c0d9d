omni3d_test(reports_tests
  SOURCES report_test.cpp figures_test.cpp
  DEPS omni3d_reports)

# The report in a browser: headless Chromium must catch a console error, a missing image, a
# blank image, a figure without one and a link to a missing file (a broken report made here), and
# then pass every report that the end-to-end runs wrote (their fixture), keeping a screenshot of
# each.
set(OMNI3D_BROWSER_CHECK ${CMAKE_CURRENT_SOURCE_DIR}/check_reports_in_browser.py)
add_test(NAME report.browser_catches_broken_reports
         COMMAND ${OMNI3D_PYTHON} ${OMNI3D_BROWSER_CHECK}
                 --screenshots ${CMAKE_BINARY_DIR}/report_screenshots/broken
                 ${CMAKE_CURRENT_SOURCE_DIR}/broken_report)
set_tests_properties(report.browser_catches_broken_reports PROPERTIES
  TIMEOUT 180
  PASS_REGULAR_EXPRESSION "console error: broken.*image did not load: missing.png.*single colour.*figure without an image.*link to a missing file: [^\n]*broken_report/missing/report.html")
add_test(NAME report.browser_e2e_reports
         COMMAND ${OMNI3D_PYTHON} ${OMNI3D_BROWSER_CHECK} --min-figures 5
                 --screenshots ${CMAKE_BINARY_DIR}/report_screenshots/e2e ${CMAKE_BINARY_DIR}/e2e_out)
set_tests_properties(report.browser_e2e_reports PROPERTIES
  TIMEOUT 300 FIXTURES_REQUIRED e2e_reports)

# The calibration reports that tests/calib_report writes (fixture calib_reports), in the browser
# (each of their figures loaded and not blank).
add_test(NAME report.browser_calib_reports
         COMMAND ${OMNI3D_PYTHON} ${OMNI3D_BROWSER_CHECK} --min-figures 20
                 --screenshots ${CMAKE_BINARY_DIR}/report_screenshots/calib ${OMNI3D_CALIB_REPORTS})
set_tests_properties(report.browser_calib_reports PROPERTIES
  TIMEOUT 300 FIXTURES_REQUIRED calib_reports)
# The front page of a run of several scenarios (tests/e2e's e2e.paper_index): it, the scenarios'
# reports it links and the combined report, each loaded.
add_test(NAME report.browser_front_page
         COMMAND ${OMNI3D_PYTHON} ${OMNI3D_BROWSER_CHECK}
                 --screenshots ${CMAKE_BINARY_DIR}/report_screenshots/paper_index
                 ${CMAKE_BINARY_DIR}/e2e_out/paper_index/index.html
                 ${CMAKE_BINARY_DIR}/e2e_out/paper_index)
set_tests_properties(report.browser_front_page PROPERTIES
  TIMEOUT 180 FIXTURES_REQUIRED paper_index)
