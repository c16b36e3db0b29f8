include(GoogleTest)
find_package(nlohmann_json REQUIRED)  # parses the dashboard snapshot in its test
add_executable(roomwise_app_tests
  background_loop_test.cpp
  dashboard_snapshot_test.cpp
  config_test.cpp
  metrics_test.cpp
  sim_clock_start_test.cpp
  predictor_flag_test.cpp
)
target_link_libraries(roomwise_app_tests PRIVATE roomwise::server_app roomwise::warnings nlohmann_json::nlohmann_json
  GTest::gtest GTest::gmock GTest::gtest_main)
gtest_discover_tests(roomwise_app_tests PROPERTIES LABELS unit)
