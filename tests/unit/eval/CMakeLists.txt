# The evaluation report (tools/roomwise_eval_report.py): intervals against scipy's t-quantiles.
add_test(NAME eval_report
  COMMAND ${ROOMWISE_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/eval_report_test.py ${PROJECT_SOURCE_DIR})
set_tests_properties(eval_report PROPERTIES LABELS unit TIMEOUT 120)

# The results document's metrics (tools/eval_results): deadline misses.
include(GoogleTest)
add_executable(roomwise_eval_results_tests run_results_test.cpp)
target_link_libraries(roomwise_eval_results_tests PRIVATE roomwise::eval_results roomwise::warnings
  GTest::gtest GTest::gtest_main)
gtest_discover_tests(roomwise_eval_results_tests PROPERTIES LABELS unit)
# The fleet-sizing report (tools/roomwise_sizing_report.py): intervals against scipy, the plot.
add_test(NAME sizing_report
  COMMAND ${ROOMWISE_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/sizing_report_test.py ${PROJECT_SOURCE_DIR})
set_tests_properties(sizing_report PROPERTIES LABELS unit TIMEOUT 120)
