# The evaluation report (tools/roomwise_eval_report.py): intervals against scipy's t-quantiles.
add_test(NAME eval_report
  COMMAND ${ROOMWISE_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/eval_report_test.py ${PROJECT_SOURCE_DIR})
set_tests_properties(eval_report PROPERTIES LABELS unit TIMEOUT 120)
