include(GoogleTest)
find_package(nlohmann_json REQUIRED)  # parses the dashboard snapshot in its test
add_executable(roomwise_app_tests
  background_loop_test.cpp
  dashboard_snapshot_test.cpp
  config_test.cpp
  malloc_tuning_test.cpp
  metrics_test.cpp
  sim_clock_start_test.cpp
  predictor_flag_test.cpp
  active_prediction_source_test.cpp
)
target_link_libraries(roomwise_app_tests PRIVATE roomwise::server_app roomwise::warnings nlohmann_json::nlohmann_json
  GTest::gtest GTest::gmock GTest::gtest_main)
gtest_discover_tests(roomwise_app_tests PROPERTIES LABELS unit)

# /metrics read back by the Prometheus client library's text parser (python3-prometheus-client).
add_executable(roomwise_metrics_dump metrics_dump.cpp)
target_link_libraries(roomwise_metrics_dump PRIVATE roomwise::server_app roomwise::vda5050
  roomwise::warnings)
add_test(NAME metrics_prometheus_parser
  COMMAND ${ROOMWISE_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/metrics_parse_test.py $<TARGET_FILE:roomwise_metrics_dump>)
set_tests_properties(metrics_prometheus_parser PROPERTIES LABELS unit)
