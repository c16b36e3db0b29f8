# Real-browser test of the dashboard (Debian's chromium + playwright-core from npm); exit code 77
# means a prerequisite is missing and the test is reported as skipped.
add_test(NAME dashboard_browser_e2e
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/dashboard_e2e.sh ${PROJECT_BINARY_DIR} ${PROJECT_SOURCE_DIR})
set_tests_properties(dashboard_browser_e2e PROPERTIES
  LABELS e2e TIMEOUT 300 RUN_SERIAL TRUE SKIP_RETURN_CODE 77)
